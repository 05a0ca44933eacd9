# Tests of the views library: the 3D viewport rendered offscreen and compared with reference
# images, picking through the id buffer, the camera and the on-screen widget; and the sequence
# views (exploded, fast-forward, action diagrams, progressive animation, timeline) on the planned
# press and valve. They need a display: run under xvfb-run (Mesa llvmpipe keeps the images
# deterministic).
find_package(Qt6 REQUIRED COMPONENTS Test)
function(unbolt_views_test name)
  add_executable(${name} ${ARGN} reference_images.cpp reference_images.h view_fixtures.cpp view_fixtures.h)
  target_link_libraries(${name} PRIVATE unbolt::views Qt6::Test)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/model)
  target_compile_definitions(${name} PRIVATE UNBOLT_VIEWS_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/references")
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  unbolt_qt_defaults(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "UNBOLT_SCREENSHOT_DIR=${CMAKE_BINARY_DIR}/screenshots/views;QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
endfunction()

unbolt_views_test(unbolt_views_tests
  views_test_main.cpp
  camera_test.cpp
  render_mesh_test.cpp
  viewport_render_test.cpp
  viewport_picking_test.cpp
  viewport_widget_test.cpp
)
unbolt_views_test(unbolt_sequence_views_tests sequence_views_test.cpp)
unbolt_views_test(unbolt_publishing_tests publishing_test.cpp)
