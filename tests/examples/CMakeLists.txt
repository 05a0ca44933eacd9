# Tests of the example-assembly generators (C++20, Eigen and GoogleTest only).
include(GoogleTest)
add_executable(unbolt_examples_tests
  geometry_checks.cpp
  geometry_checks.h
  example_cases.cpp
  example_cases.h
  generator_geometry_test.cpp
  generator_facts_test.cpp
  mesh_builder_test.cpp
)
target_link_libraries(unbolt_examples_tests PRIVATE unbolt::examples GTest::gtest_main)
unbolt_target_defaults(unbolt_examples_tests)
gtest_discover_tests(unbolt_examples_tests DISCOVERY_TIMEOUT 60)
