# tecs::engine — the rules of a tick, written once (tick_engine.hpp): sense, the one applied
# source (control_authority.hpp), check or hold, step, rows every output interval. Driven by
# tecs sim and run (through tecs::loop), a sweep's case and the plant node. Plant side only: no
# control law, no DDS.
add_library(tecs_engine
  src/handover.cpp
  src/control_authority.cpp
  src/tick_engine.cpp
  src/run_to_end.cpp
)
add_library(tecs::engine ALIAS tecs_engine)
target_include_directories(tecs_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tecs_engine PUBLIC tecs::plant tecs::core tecs::exec nlohmann_json::nlohmann_json)
