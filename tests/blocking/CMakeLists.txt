# Tests of the blocking engine; buildable from gpu/ alone (no Qt, no CGAL needed).
include(GoogleTest)
add_executable(unbolt_blocking_tests
  broad_sampling_test.cpp
  catalog_test.cpp
  contact_graph_test.cpp
  erosion_test.cpp
  mesh_preparation_test.cpp
  thread_pool_test.cpp
  principal_frame_test.cpp
  test_meshes.h
)
target_link_libraries(unbolt_blocking_tests PRIVATE unbolt::blocking GTest::gtest_main)
unbolt_target_defaults(unbolt_blocking_tests)
gtest_discover_tests(unbolt_blocking_tests DISCOVERY_TIMEOUT 60)
