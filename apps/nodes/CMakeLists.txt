# The DDS node processes: each main wires its own job's library (nodes/) to the command line.
# The plant node links the plant and no control law; the controller nodes the control laws and
# no plant code (tests/dds/binary_contents_test.cpp).
add_executable(tecs-plant plant_main.cpp)
target_link_libraries(tecs-plant PRIVATE tecs::plant_node)

add_executable(tecs-reel-controller reel_controller_main.cpp)
target_link_libraries(tecs-reel-controller PRIVATE tecs::controller_nodes)

add_executable(tecs-crawler crawler_main.cpp)
target_link_libraries(tecs-crawler PRIVATE tecs::controller_nodes)

add_executable(tecs-recorder recorder_main.cpp)
target_link_libraries(tecs-recorder PRIVATE tecs::recorder_node)
