# tecs::loop — plant and controllers together in one process (the in-process twin of the DDS
# stack, for `tecs run`, tests, sweeps and benchmarks). No node links it.
add_library(tecs_loop
  src/closed_loop.cpp
  src/closed_loop_run.cpp
)
add_library(tecs::loop ALIAS tecs_loop)
target_include_directories(tecs_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tecs_loop PUBLIC tecs::engine tecs::plant tecs::controllers tecs::core)
