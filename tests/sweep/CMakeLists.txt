set(SWEEP_TEST_LIBS tecs::sweep tecs::core)
tecs_add_test(sweep_file_test sweep_file_test.cpp LIBS ${SWEEP_TEST_LIBS})
tecs_add_test(case_scenario_test case_scenario_test.cpp LIBS ${SWEEP_TEST_LIBS})
tecs_add_test(pareto_test pareto_test.cpp LIBS ${SWEEP_TEST_LIBS})
# In process: short sweeps of the paper's crawl on worker threads (~20 s).
tecs_add_test(sweep_runner_test sweep_runner_test.cpp LIBS ${SWEEP_TEST_LIBS} tecs::loop LABELS threads LONG)

# These run the `tecs` executable: build it with them.
foreach(t sweep_command_test)
  tecs_add_test(${t} ${t}.cpp LIBS ${SWEEP_TEST_LIBS} nlohmann_json::nlohmann_json LONG)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../analysis)
  add_dependencies(${t} tecs)
endforeach()

# A one-node Slurm cluster (scripts/slurm_cluster.sh: munged, slurmctld, slurmd on loopback),
# the sweep as a job array, sbatch --wait, collect: the rows equal the local sweep's (~40 s).
tecs_add_test(slurm_sweep_test slurm_sweep_test.cpp LIBS ${SWEEP_TEST_LIBS} nlohmann_json::nlohmann_json LABELS slurm RESOURCE_LOCK slurm)
target_include_directories(slurm_sweep_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../analysis)
add_dependencies(slurm_sweep_test tecs)
