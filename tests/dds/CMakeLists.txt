# Integration tests that start real processes talking DDS on loopback. Each launch picks its
# own domain and partition, so ctest -j2 is safe.
set(DDS_TEST_LIBS tecs::core)
# Full-speed stacks: one at a time with the recorded ones (tests/tools/CMakeLists.txt).
tecs_add_test(stack_test stack_test.cpp LIBS ${DDS_TEST_LIBS} tecs_node_common RESOURCE_LOCK recorded_stack)
tecs_add_test(cpu_placement_test cpu_placement_test.cpp LIBS tecs_node_common)
tecs_add_test(deadline_wait_test deadline_wait_test.cpp LIBS tecs_node_common)
tecs_add_test(wall_second_ticks_test wall_second_ticks_test.cpp LIBS tecs_node_common)
tecs_add_test(period_error_histogram_test period_error_histogram_test.cpp LIBS tecs_node_common)
target_sources(cpu_placement_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/tecs/node_placement.cpp)
target_include_directories(cpu_placement_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/tecs)
tecs_add_test(writer_instance_test writer_instance_test.cpp LIBS tecs::dds)
