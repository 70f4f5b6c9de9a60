add_executable(tecs
  main.cpp
  error_status.cpp
  run_driver.cpp
  sim_command.cpp
  run_command.cpp
  launch_command.cpp
  swap_command.cpp
  analyze_command.cpp
  security_command.cpp
  config_command.cpp
  contract_command.cpp
  conform_command.cpp
  sweep_command.cpp
)
target_link_libraries(tecs PRIVATE tecs::nodes tecs::conform tecs::launch tecs::exec tecs::core tecs::plant tecs::loop tecs::engine tecs::launch tecs::controllers tecs::analysis tecs::sweep tecs::dds tecs::keystore nlohmann_json::nlohmann_json CLI11::CLI11 spdlog::spdlog)

# The recording tools: record, export, verify, replay.
target_sources(tecs PRIVATE record_command.cpp recording_decoders.cpp export_command.cpp verify_command.cpp verify_compare.cpp verify_recording.cpp replay_command.cpp mcap_run_reader.cpp bridge_command.cpp)
target_link_libraries(tecs PRIVATE tecs::recorder_node tecs::bridge tecs::cdr tecs::recording)
