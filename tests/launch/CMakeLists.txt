# The launch library (launch/): plans and their command lines, the supervisor's policy, the
# --swap parser. No process is started: the supervisor runs against scripted processes.
tecs_add_test(swap_spec_test swap_spec_test.cpp LIBS tecs::launch)
tecs_add_test(launch_plan_test launch_plan_test.cpp LIBS tecs::launch)
tecs_add_test(supervisor_test supervisor_test.cpp LIBS tecs::launch)
