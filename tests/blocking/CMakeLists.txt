# Tests of the blocking engine; buildable from gpu/ alone (no Qt, no CGAL needed).
include(GoogleTest)
add_executable(unbolt_blocking_tests
  broad_sampling_test.cpp
  catalog_test.cpp
  contact_graph_test.cpp
  erosion_test.cpp
  part_erosion_test.cpp
  mesh_preparation_test.cpp
  large_buffer_test.cpp
  thread_pool_test.cpp
  principal_frame_test.cpp
  test_meshes.h
)
target_link_libraries(unbolt_blocking_tests PRIVATE unbolt::blocking GTest::gtest_main)
unbolt_target_defaults(unbolt_blocking_tests)
gtest_discover_tests(unbolt_blocking_tests DISCOVERY_TIMEOUT 60)
# The generators' assemblies through erosion and contact detection.
target_sources(unbolt_blocking_tests PRIVATE generated_examples_test.cpp)
target_link_libraries(unbolt_blocking_tests PRIVATE unbolt::examples)
# Dense cones, depths, dual translations, cascaded paths and fused partitions.
target_sources(unbolt_blocking_tests PRIVATE motion_sampling_test.cpp motion_examples_test.cpp)
# Gauss-map index of generatePrimitives() against its brute-force loops.
target_sources(unbolt_blocking_tests PRIVATE gauss_map_index_test.cpp)
# Coplanar grouping of tied planar faces against the ungrouped primitives.
target_sources(unbolt_blocking_tests PRIVATE coplanar_grouping_test.cpp)
# Solid cores and the samples they settle without a cast, against the uncored store.
target_sources(unbolt_blocking_tests PRIVATE solid_core_test.cpp)
# Both ways of building the primitive BVH against a scan of every primitive.
target_sources(unbolt_blocking_tests PRIVATE primitive_bvh_test.cpp)
# The Morton tree built node by node as on the device, and primitives assembled from feature pairs.
target_sources(unbolt_blocking_tests PRIVATE radix_tree_test.cpp)
# Geometries already eroded at import: taken as they are, and rebuilt from their reports.
target_sources(unbolt_blocking_tests PRIVATE already_eroded_test.cpp)
# The benchmarks' scene files (bench/blocking_snapshot.cpp) written and read back.
target_sources(unbolt_blocking_tests PRIVATE scene_file_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../../bench/blocking_snapshot.cpp)
target_include_directories(unbolt_blocking_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../bench)
