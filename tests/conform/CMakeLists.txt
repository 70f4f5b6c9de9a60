# tecs conform (conform/): the fault plan and the answer judge without DDS; then our reel
# controller and two broken on purpose (broken_reel_controller.cpp) checked over DDS.
tecs_add_test(fault_plan_test fault_plan_test.cpp LIBS tecs::conform)
add_executable(tecs-broken-reel-controller broken_reel_controller.cpp)
target_link_libraries(tecs-broken-reel-controller PRIVATE tecs::controller_nodes tecs::nodes CLI11::CLI11)
set_target_properties(tecs-broken-reel-controller PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
tecs_add_test(conform_test conform_test.cpp LIBS tecs::core nlohmann_json::nlohmann_json RESOURCE_LOCK recorded_stack)
add_dependencies(conform_test tecs tecs-reel-controller tecs-broken-reel-controller)
