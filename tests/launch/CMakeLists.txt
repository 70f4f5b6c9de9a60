# The launch library (launch/): plans and their command lines, the supervisor's policy, the
# --swap parser. The supervisor's policy runs against scripted processes; the system's processes
# are tested beside a thread that runs commands of its own.
tecs_add_test(swap_spec_test swap_spec_test.cpp LIBS tecs::launch)
tecs_add_test(launch_plan_test launch_plan_test.cpp LIBS tecs::launch)
tecs_add_test(supervisor_test supervisor_test.cpp LIBS tecs::launch)
tecs_add_test(posix_processes_test posix_processes_test.cpp LIBS tecs::launch)
