# The tick engine (engine/): the rules of a tick, and the one control-authority policy.
tecs_add_test(tick_engine_test tick_engine_test.cpp LIBS tecs::engine)
tecs_add_test(control_authority_test control_authority_test.cpp LIBS tecs::engine)
