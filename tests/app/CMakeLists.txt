# Tests of the command-line contract (DESIGN.md §7): run unbolt-cli as a process.
include(GoogleTest)
add_executable(unbolt_cli_tests cli_test.cpp ../model/test_files.cpp ../model/test_main.cpp)
target_link_libraries(unbolt_cli_tests PRIVATE unbolt::model assimp::assimp GTest::gtest Qt6::Core)
target_include_directories(unbolt_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../model ${CMAKE_CURRENT_SOURCE_DIR}/../blocking)
target_compile_definitions(unbolt_cli_tests PRIVATE UNBOLT_CLI="$<TARGET_FILE:unbolt-cli>")
add_dependencies(unbolt_cli_tests unbolt-cli)
unbolt_qt_defaults(unbolt_cli_tests)
gtest_discover_tests(unbolt_cli_tests DISCOVERY_TIMEOUT 60)
