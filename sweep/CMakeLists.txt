# tecs::sweep — parametric sweeps of the crawl (`tecs sweep`): a sweep file's cases, each the
# base scenario with its settings, run in process (tecs::loop, on worker threads) into a folder
# of one file per case, collected into results.csv/.json; a Slurm job array of them; the
# report (tecs::analysis's figures of merit, gnuplot, Pareto front). No node links it.
find_package(Threads REQUIRED)
add_library(tecs_sweep
  src/key_path.cpp
  src/sweep_sampling.cpp
  src/sweep_file.cpp
  src/case_scenario.cpp
  src/case_result.cpp
  src/case_run.cpp
  src/sweep_folder.cpp
  src/sweep_runner.cpp
  src/slurm_job.cpp
  src/pareto.cpp
  src/sweep_report.cpp
)
add_library(tecs::sweep ALIAS tecs_sweep)
target_include_directories(tecs_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tecs_sweep PUBLIC tecs::core tecs::analysis nlohmann_json::nlohmann_json
                      PRIVATE tecs::loop tecs::plant yaml-cpp Threads::Threads)
