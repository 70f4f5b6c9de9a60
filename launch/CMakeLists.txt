# tecs::launch — what `tecs launch` and `tecs run` share about a run's shape before it starts:
# the --swap parser (swap_spec.hpp).
add_library(tecs_launch
  src/swap_spec.cpp
)
add_library(tecs::launch ALIAS tecs_launch)
target_include_directories(tecs_launch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tecs_launch PUBLIC tecs::core)
