# The node runtime (nodes/): a law on the runtime against the runtime's stand-in plant, in one
# process on a private domain (no node spawned). Label threads: the runtime's threads under
# ThreadSanitizer too.
tecs_add_test(tick_node_test tick_node_test.cpp LIBS tecs::nodes LABELS threads)
