# Tests of the views library: the 3D viewport rendered offscreen and compared with reference
# images, picking through the id buffer, the camera and the on-screen widget. They need a
# display: run under xvfb-run (Mesa llvmpipe keeps the images deterministic).
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(unbolt_views_tests
  views_test_main.cpp
  reference_images.cpp
  reference_images.h
  view_fixtures.cpp
  view_fixtures.h
  camera_test.cpp
  render_mesh_test.cpp
  viewport_render_test.cpp
  viewport_picking_test.cpp
  viewport_widget_test.cpp
)
target_link_libraries(unbolt_views_tests PRIVATE unbolt::views Qt6::Test)
target_compile_definitions(unbolt_views_tests PRIVATE
  UNBOLT_VIEWS_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/references")
set_target_properties(unbolt_views_tests PROPERTIES AUTOMOC ON)
unbolt_qt_defaults(unbolt_views_tests)
add_test(NAME unbolt_views_tests COMMAND unbolt_views_tests)
set_tests_properties(unbolt_views_tests PROPERTIES
  ENVIRONMENT "UNBOLT_SCREENSHOT_DIR=${CMAKE_BINARY_DIR}/screenshots/views;QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
