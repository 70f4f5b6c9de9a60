# DDS Security: the keystore and the credentials check (no DDS), and the secure stack over DDS
# (real processes, private domains; the wire capture in a network namespace of its own).
tecs_add_test(keystore_test keystore_test.cpp LIBS tecs::keystore)
