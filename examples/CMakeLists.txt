# Example-assembly generators: C++20 and Eigen only, so the GPU machine can build them too.
add_library(unbolt_examples STATIC
  src/mesh_builder.cpp
  src/grid_solid.cpp
  src/assembly_builder.cpp
  src/fasteners.cpp
  src/generators.cpp
  src/generator_container.cpp
  src/generator_press.cpp
  src/generator_valve.cpp
  src/generator_wall.cpp
  src/generator_studs.cpp
  src/generator_tower.cpp
  src/generator_engine.cpp
  src/generator_radial.cpp
  src/generator_interlock.cpp
)
add_library(unbolt::examples ALIAS unbolt_examples)
target_include_directories(unbolt_examples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(unbolt_examples PUBLIC Eigen3::Eigen)
unbolt_target_defaults(unbolt_examples)
