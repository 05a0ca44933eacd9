# GUI tests: drive the real main window under a virtual display (xvfb-run) and keep screenshots.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(unbolt_gui_tests main_window_test.cpp ../model/test_files.cpp)
target_link_libraries(unbolt_gui_tests PRIVATE unbolt::editor Qt6::Test)
target_include_directories(unbolt_gui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../model ${CMAKE_CURRENT_SOURCE_DIR}/../blocking)
set_target_properties(unbolt_gui_tests PROPERTIES AUTOMOC ON)
unbolt_qt_defaults(unbolt_gui_tests)
add_test(NAME unbolt_gui_tests COMMAND unbolt_gui_tests)
set_tests_properties(unbolt_gui_tests PROPERTIES
  ENVIRONMENT "UNBOLT_SCREENSHOT_DIR=${CMAKE_BINARY_DIR}/screenshots;QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
