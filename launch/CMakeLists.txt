# tecs::launch — a launch as a plan made and checked before anything starts (launch_plan.hpp:
# every node's command line, one function per node kind, node_command_lines.hpp), supervised by
# a policy table (supervisor.hpp), on hosts of its own when asked (network_hosts.hpp), with its
# record (launch.json) and reports; one spawn utility (spawn.hpp) and one --swap parser
# (swap_spec.hpp) for `tecs run` and `tecs launch`. `tecs launch` and `tecs swap` use it.
add_library(tecs_launch
  src/swap_spec.cpp
  src/spawn.cpp
  src/node_placement.cpp
  src/idle_pollers.cpp
  src/network_hosts.cpp
  src/node_command_lines.cpp
  src/launch_plan.cpp
  src/launch_record.cpp
  src/supervisor.cpp
  src/run_reports.cpp
  src/launch_run.cpp
)
add_library(tecs::launch ALIAS tecs_launch)
target_include_directories(tecs_launch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tecs_launch PUBLIC tecs::core tecs::dds tecs::exec tecs::credentials nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp)
