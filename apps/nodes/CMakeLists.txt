# The DDS node processes: each wires its own job's library to DDS through tecs::dds, on the
# flight-side executive (tecs::exec). The plant node links the plant and no control law; the
# controller nodes the control laws and no plant code (tests/dds/binary_contents_test.cpp).
add_library(tecs_node_common STATIC node_options.cpp node_scenario.cpp health_report.cpp)
target_include_directories(tecs_node_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(tecs_node_common PUBLIC tecs::dds tecs::exec tecs::core tecs::credentials CLI11::CLI11 nlohmann_json::nlohmann_json)

# The executive of a node that answers the plant's ticks (reel controller, crawler planner).
add_library(tecs_tick_node STATIC tick_node.cpp)
target_link_libraries(tecs_tick_node PUBLIC tecs_node_common tecs::controllers)

# The recording (an MCAP file of the run's topics): the plant records in process
# (plant_recording.cpp); tecs-recorder and `tecs record` for a plant that is not ours.
add_library(tecs_recorder STATIC recording_session.cpp recorder.cpp)
target_include_directories(tecs_recorder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tecs_recorder PUBLIC tecs_node_common tecs::dds tecs::cdr tecs::recording tecs::core
                      PRIVATE nlohmann_json::nlohmann_json)
add_executable(tecs-recorder recorder_main.cpp)
target_link_libraries(tecs-recorder PRIVATE tecs_recorder)

# The plant's inbox for the controllers' commands (a library of its own for its threads' test,
# tests/dds/command_inbox_test.cpp).
add_library(tecs_command_inbox STATIC command_inbox.cpp)
target_include_directories(tecs_command_inbox PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tecs_command_inbox PUBLIC tecs::dds)

add_executable(tecs-plant plant_main.cpp plant_node.cpp plant_cycle.cpp plant_drivers.cpp control_authority.cpp plant_recording.cpp)
target_link_libraries(tecs-plant PRIVATE tecs_node_common tecs::plant tecs_recorder tecs_command_inbox)

add_executable(tecs-reel-controller reel_controller_main.cpp)
target_link_libraries(tecs-reel-controller PRIVATE tecs_tick_node tecs::controllers)

add_executable(tecs-crawler crawler_main.cpp)
target_link_libraries(tecs-crawler PRIVATE tecs_tick_node tecs::controllers)

