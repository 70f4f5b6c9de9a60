# Integration tests that start real processes talking DDS on loopback. Each launch picks its
# own domain and partition, so ctest -j2 is safe.
set(DDS_TEST_LIBS tecs::core)
tecs_add_test(stack_test stack_test.cpp LIBS ${DDS_TEST_LIBS})
