# tecs::exec — the flight-side executive every node runs on: rate groups with their health,
# deadlines, input mailboxes, CPU placement, real-time priority and the node's log (spdlog). Knows neither DDS nor the
# plant nor the control laws (docs/architecture.md).
add_library(tecs_exec
  src/clock.cpp
  src/deadline_wait.cpp
  src/rate_group.cpp
  src/cpu_placement.cpp
  src/real_time_priority.cpp
  src/log.cpp
  src/stop_signal.cpp
  src/launcher_watch.cpp
)
add_library(tecs::exec ALIAS tecs_exec)
target_include_directories(tecs_exec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(tecs_exec PUBLIC Threads::Threads spdlog::spdlog)
