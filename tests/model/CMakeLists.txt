# Tests of the model library: import, geometry identity, glTF output.
include(GoogleTest)
add_executable(unbolt_model_tests
  assembly_import_test.cpp
  bad_input_test.cpp
  geometry_identity_test.cpp
  project_file_test.cpp
  gltf_writer_test.cpp
  test_files.cpp
  test_files.h
)
target_link_libraries(unbolt_model_tests PRIVATE unbolt::model GTest::gtest Qt6::Core Qt6::Sql)
target_include_directories(unbolt_model_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../blocking)
unbolt_qt_defaults(unbolt_model_tests)
gtest_discover_tests(unbolt_model_tests DISCOVERY_TIMEOUT 60)
target_sources(unbolt_model_tests PRIVATE test_main.cpp)
