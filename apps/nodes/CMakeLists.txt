# The DDS node processes: each wires a library to DDS through tecs::dds.
add_library(tecs_node_common STATIC node_options.cpp cpu_affinity.cpp real_time_priority.cpp deadline_wait.cpp responder.cpp)
target_include_directories(tecs_node_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(tecs_node_common PUBLIC tecs::dds tecs::core CLI11::CLI11)

add_executable(tecs-plant plant_main.cpp plant_node.cpp plant_cycle.cpp plant_drivers.cpp command_inbox.cpp)
target_link_libraries(tecs-plant PRIVATE tecs_node_common tecs::plant tecs::loop nlohmann_json::nlohmann_json)

add_executable(tecs-reel-controller reel_controller_main.cpp)
target_link_libraries(tecs-reel-controller PRIVATE tecs_node_common tecs::controllers tecs::plant)

add_executable(tecs-crawler crawler_main.cpp)
target_link_libraries(tecs-crawler PRIVATE tecs_node_common tecs::controllers tecs::plant)

# The recorder (needs the MCAP library): tecs-recorder, and the library `tecs record` uses.
if(TECS_WITH_RECORDING)
  add_library(tecs_recorder STATIC recorder.cpp)
  target_include_directories(tecs_recorder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tecs_recorder PUBLIC tecs_node_common tecs::dds tecs::cdr tecs::recording tecs::core
                        PRIVATE nlohmann_json::nlohmann_json)
  add_executable(tecs-recorder recorder_main.cpp)
  target_link_libraries(tecs-recorder PRIVATE tecs_recorder)
endif()
