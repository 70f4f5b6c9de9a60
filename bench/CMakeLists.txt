# Benchmarks: built with the project, run by hand (never timed inside tests).
add_executable(plant_bench plant_bench.cpp)
target_link_libraries(plant_bench PRIVATE tecs::core tecs::plant)
target_compile_definitions(plant_bench PRIVATE TECS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(environment_bench environment_bench.cpp)
target_link_libraries(environment_bench PRIVATE tecs::core tecs::plant)
target_compile_definitions(environment_bench PRIVATE TECS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(TECS_WITH_RECORDING)
  add_executable(recording_bench recording_bench.cpp)
  target_link_libraries(recording_bench PRIVATE tecs::recording)
endif()

# The lockstep tick's message pattern with no DDS and no physics (plain UDP on loopback).
add_executable(tick_floor_bench tick_floor_bench.cpp)
target_link_libraries(tick_floor_bench PRIVATE tecs::exec)

# The paper's environment: the Station's front and the elevator's thermal line against space
# weather, drag coefficient and area (docs/physics.md). A study, run by hand (~2.5 min).
add_executable(environment_study environment_study.cpp)
target_link_libraries(environment_study PRIVATE tecs::loop tecs::analysis tecs::core)
target_compile_definitions(environment_study PRIVATE TECS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The bare plant stepping across ticks (dopri45, dense output) against RK4, speed and accuracy
# side by side (docs/physics.md, Integrators). ~1 min for 3 orbits.
add_executable(free_stepping_bench free_stepping_bench.cpp)
target_link_libraries(free_stepping_bench PRIVATE tecs::plant tecs::core)
target_compile_definitions(free_stepping_bench PRIVATE TECS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Tethers with mass: the environment run's cost against the beads per segment (docs/physics.md).
add_executable(bead_bench bead_bench.cpp)
target_link_libraries(bead_bench PRIVATE tecs::plant tecs::core)
target_compile_definitions(bead_bench PRIVATE TECS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
