# The planner (issue 9): sequences on the example assemblies and randomized stacks, replayed by
# an independent validator on the exact oracle of tests/oracle (unbolt_oracle).
include(GoogleTest)
# The fixtures and the validator, shared with unbolt-bench's LDraw benchmark.
add_library(unbolt_planner_fixtures STATIC
  planned_example.cpp
  planned_example.h
  sequence_validator.cpp
  sequence_validator.h
)
target_include_directories(unbolt_planner_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unbolt_planner_fixtures PUBLIC unbolt::model unbolt_oracle Qt6::Core)
unbolt_qt_defaults(unbolt_planner_fixtures)
add_executable(unbolt_planner_tests
  planner_examples_test.cpp
  planner_constraints_test.cpp
  planner_incremental_test.cpp
  ldraw_blocking_test.cpp
  test_main.cpp
)
# The planner's own graph code (model/src/planner_graph.h) is tested directly.
target_include_directories(unbolt_planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/model/src ${PROJECT_SOURCE_DIR}/tests/model)
target_link_libraries(unbolt_planner_tests PRIVATE unbolt_planner_fixtures GTest::gtest)
unbolt_qt_defaults(unbolt_planner_tests)
gtest_discover_tests(unbolt_planner_tests DISCOVERY_TIMEOUT 60)
