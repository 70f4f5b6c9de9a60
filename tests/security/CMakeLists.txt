# DDS Security: the keystore and the credentials check (no DDS), and the secure stack over DDS
# (real processes, private domains; the wire capture in a network namespace of its own).
tecs_add_test(keystore_test keystore_test.cpp LIBS tecs::keystore)
tecs_add_test(secure_stack_test secure_stack_test.cpp LIBS tecs::keystore tecs::dds RESOURCE_LOCK recorded_stack)
target_include_directories(secure_stack_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds)
tecs_add_test(wire_capture_test wire_capture_test.cpp LIBS tecs::keystore tecs::recording RESOURCE_LOCK recorded_stack)
target_include_directories(wire_capture_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds)
