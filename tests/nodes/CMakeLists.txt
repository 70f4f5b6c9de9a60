# The node runtime (nodes/): a law on the runtime against the runtime's stand-in plant, in one
# process on a private domain (no node spawned). Label threads: the runtime's threads under
# ThreadSanitizer too.
tecs_add_test(tick_node_test tick_node_test.cpp LIBS tecs::nodes LABELS threads)
# The engine as the time master behind the stand-in plant, the reel controller and the planner on
# the runtime, against the in-process loop: bit-identical, in one process.
tecs_add_test(engine_stand_in_test engine_stand_in_test.cpp LIBS tecs::controller_nodes tecs::engine tecs::loop LABELS threads)
