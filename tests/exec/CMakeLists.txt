# The flight-side executive (exec/): rate groups, deadlines, mailboxes, placement, priority, the log.
tecs_add_test(deadline_wait_test deadline_wait_test.cpp LIBS tecs::exec LABELS threads)
tecs_add_test(wall_second_ticks_test wall_second_ticks_test.cpp LIBS tecs::exec)
tecs_add_test(period_error_histogram_test period_error_histogram_test.cpp LIBS tecs::exec)
tecs_add_test(rate_group_test rate_group_test.cpp LIBS tecs::exec LABELS threads)
tecs_add_test(tick_slot_test tick_slot_test.cpp LIBS tecs::exec LABELS threads)
tecs_add_test(cpu_placement_test cpu_placement_test.cpp LIBS tecs::exec tecs::launch)
tecs_add_test(log_test log_test.cpp LIBS tecs::exec LABELS threads)
tecs_add_test(stop_signal_test stop_signal_test.cpp LIBS tecs::exec)
