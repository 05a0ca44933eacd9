# STEP, IGES and BREP import through Open CASCADE (built only with it): the tests write their
# own files with OCCT, kept in one small library so that its headers are compiled once.
include(GoogleTest)
add_library(unbolt_cad_test_files STATIC cad_test_files.cpp cad_test_files.h)
target_include_directories(unbolt_cad_test_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unbolt_cad_test_files PUBLIC Qt6::Core Eigen3::Eigen PRIVATE unbolt::occt)
unbolt_qt_defaults(unbolt_cad_test_files)

add_executable(unbolt_cad_tests cad_import_test.cpp cli_cad_test.cpp ../model/test_files.cpp ../model/test_main.cpp)
target_link_libraries(unbolt_cad_tests PRIVATE unbolt_cad_test_files unbolt::model GTest::gtest Qt6::Core)
target_include_directories(unbolt_cad_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../model
  ${CMAKE_CURRENT_SOURCE_DIR}/../blocking ${CMAKE_CURRENT_SOURCE_DIR}/../app)
target_compile_definitions(unbolt_cad_tests PRIVATE UNBOLT_CLI="$<TARGET_FILE:unbolt-cli>")
add_dependencies(unbolt_cad_tests unbolt-cli)
unbolt_qt_defaults(unbolt_cad_tests)
gtest_discover_tests(unbolt_cad_tests DISCOVERY_TIMEOUT 60)
