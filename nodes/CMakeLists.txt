# The node processes' libraries (docs/architecture.md): each node's binary links only its own
# job's (tests/dds/binary_contents_test.cpp).
#   tecs::nodes             the node runtime: options, the scenario from the run, health reports,
#                           waits for peers, the tick-node runtime (tick_law.hpp, tick_node.hpp)
#   tecs::controller_nodes  the reel controller's and the crawler planner's laws on the runtime
#   tecs::plant_node        the plant node: the engine behind DDS in both time modes, its inbox,
#                           its control authority, its own recording
#   tecs::recorder_node     the recording (an MCAP file of the run's topics): tecs-recorder,
#                           `tecs record`, and the plant's own
add_library(tecs_nodes
  src/node_options.cpp
  src/cli_checks.cpp
  src/node_scenario.cpp
  src/health_report.cpp
  src/peer_wait.cpp
  src/stand_in_plant.cpp
  src/tick_cycle.cpp
  src/supervision.cpp
  src/tick_node.cpp
  src/tick_node_realtime.cpp
)
add_library(tecs::nodes ALIAS tecs_nodes)
target_include_directories(tecs_nodes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tecs_nodes PUBLIC tecs::dds tecs::exec tecs::core tecs::credentials CLI11::CLI11 nlohmann_json::nlohmann_json)

add_library(tecs_controller_nodes src/reel_controller_node.cpp src/crawler_node.cpp)
add_library(tecs::controller_nodes ALIAS tecs_controller_nodes)
target_link_libraries(tecs_controller_nodes PUBLIC tecs::nodes tecs::controllers)

add_library(tecs_recorder_node src/recording_session.cpp src/recorder.cpp)
add_library(tecs::recorder_node ALIAS tecs_recorder_node)
target_link_libraries(tecs_recorder_node PUBLIC tecs::nodes tecs::dds tecs::cdr tecs::recording tecs::core)

add_library(tecs_plant_node
  src/command_inbox.cpp
  src/plant_authority.cpp
  src/plant_cycle.cpp
  src/plant_drivers.cpp
  src/plant_recording.cpp
  src/plant_node.cpp
  src/disk_reserve.cpp
)
add_library(tecs::plant_node ALIAS tecs_plant_node)
target_link_libraries(tecs_plant_node PUBLIC tecs::nodes tecs::recorder_node tecs::engine tecs::plant)
