# conform/ — tecs::conform: a node someone brings held to the node contract (tecs conform): the
# checks and their report, the faults fed, and the stand-in for the rest of the stack (the
# scenario's plant stepped by the node's commands, the crawler planner's guidance, the run
# control) over DDS.
add_library(tecs_conform
  src/conform_report.cpp
  src/fault_plan.cpp
  src/qos_mismatch.cpp
  src/controller_conformance.cpp
)
add_library(tecs::conform ALIAS tecs_conform)
target_include_directories(tecs_conform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tecs_conform PUBLIC tecs::nodes tecs::engine tecs::controllers tecs::plant nlohmann_json::nlohmann_json)
