# Tests of the model library: import, geometry identity, glTF output, the project document,
# its item models and its file, recurring constellations and split stack, the web manual's folder.
include(GoogleTest)
find_package(Qt6 REQUIRED COMPONENTS Test)
find_package(SQLite3 REQUIRED)
add_executable(unbolt_model_tests
  assembly_import_test.cpp
  bad_input_test.cpp
  example_contacts.cpp
  example_contacts.h
  geometry_identity_test.cpp
  gltf_writer_test.cpp
  item_models_test.cpp
  ldraw_import_test.cpp
  ldraw_test_models.h
  motion_inspection_test.cpp
  open_part_closing_test.cpp
  project_file_test.cpp
  project_fixtures.cpp
  project_fixtures.h
  project_undo_test.cpp
  recurrences_test.cpp
  reimport_test.cpp
  split_stack_test.cpp
  step_authoring_test.cpp
  step_presentation_test.cpp
  step_views_test.cpp
  sqlite_fault_vfs.cpp
  sqlite_fault_vfs.h
  test_files.cpp
  test_files.h
  test_main.cpp
  web_manual_test.cpp
)
target_link_libraries(unbolt_model_tests PRIVATE unbolt::model assimp::assimp GTest::gtest Qt6::Core Qt6::Sql Qt6::Test SQLite::SQLite3)
target_include_directories(unbolt_model_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../blocking)
unbolt_qt_defaults(unbolt_model_tests)
gtest_discover_tests(unbolt_model_tests DISCOVERY_TIMEOUT 60)

# The project file reader under AddressSanitizer: only the file's own sources, the store and
# contact decoders and what the fixtures need are built instrumented (the rest of the blocking
# engine links uninstrumented), so this stays a small, fast target.
set(_root ${PROJECT_SOURCE_DIR})
add_executable(unbolt_project_file_asan_test
  ${UNBOLT_PROJECT_FILE_SOURCES}
  ${_root}/model/src/assembly.cpp
  ${_root}/model/src/blocking_scene.cpp
  ${_root}/model/src/example_assembly.cpp
  ${_root}/model/src/planner_motions.cpp
  ${_root}/model/src/project_data.cpp
  ${_root}/gpu/src/blocking_store.cpp
  ${_root}/gpu/src/contact_serialization.cpp
  ${_root}/gpu/src/motion_queries.cpp
  ${_root}/gpu/src/sample_mask.cpp
  project_file_corruption_test.cpp
  project_fixtures.cpp
  test_main.cpp
)
target_include_directories(unbolt_project_file_asan_test PRIVATE ${_root}/model/include)
target_link_libraries(unbolt_project_file_asan_test PRIVATE unbolt::blocking unbolt::examples GTest::gtest Qt6::Core
  SQLite::SQLite3)
target_compile_options(unbolt_project_file_asan_test PRIVATE -fsanitize=address -fno-omit-frame-pointer)
target_link_options(unbolt_project_file_asan_test PRIVATE -fsanitize=address)
unbolt_qt_defaults(unbolt_project_file_asan_test)
gtest_discover_tests(unbolt_project_file_asan_test DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1")
