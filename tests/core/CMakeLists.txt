tecs_add_test(scenario_loader_test scenario_loader_test.cpp LIBS tecs::core)
tecs_add_test(orbit_geometry_test orbit_geometry_test.cpp LIBS tecs::core)
tecs_add_test(radial_equilibrium_test radial_equilibrium_test.cpp LIBS tecs::core)
tecs_add_test(bead_chain_test bead_chain_test.cpp LIBS tecs::core)
