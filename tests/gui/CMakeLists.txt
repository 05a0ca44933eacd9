# GUI tests: drive the real main window under a virtual display (xvfb-run) and keep
# screenshots of the window and each panel in $UNBOLT_SCREENSHOT_DIR.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_library(unbolt_gui_test_support STATIC gui_test_support.cpp gui_test_support.h ../model/test_files.cpp
  ../views/reference_images.cpp ../views/reference_images.h)
target_link_libraries(unbolt_gui_test_support PUBLIC unbolt::editor unbolt::examples Qt6::Test)
target_include_directories(unbolt_gui_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../model ${CMAKE_CURRENT_SOURCE_DIR}/../blocking ${CMAKE_CURRENT_SOURCE_DIR}/../views)
target_compile_definitions(unbolt_gui_test_support PUBLIC UNBOLT_GUI_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/references"
  UNBOLT_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations")
unbolt_qt_defaults(unbolt_gui_test_support)

set(_unbolt_gui_tests main_window_test panels_test language_test editing_tools_test)
if(UNBOLT_HAVE_OCCT)
  list(APPEND _unbolt_gui_tests cad_import_gui_test)  # writes its STEP file with Open CASCADE
endif()
foreach(name ${_unbolt_gui_tests})
  add_executable(unbolt_gui_${name} ${name}.cpp)
  target_link_libraries(unbolt_gui_${name} PRIVATE unbolt_gui_test_support)
  if(name STREQUAL "cad_import_gui_test")
    target_link_libraries(unbolt_gui_${name} PRIVATE unbolt_cad_test_files)
  endif()
  set_target_properties(unbolt_gui_${name} PROPERTIES AUTOMOC ON)
  unbolt_qt_defaults(unbolt_gui_${name})
  add_test(NAME unbolt_gui_${name} COMMAND unbolt_gui_${name})
  set_tests_properties(unbolt_gui_${name} PROPERTIES
    ENVIRONMENT "UNBOLT_SCREENSHOT_DIR=${CMAKE_BINARY_DIR}/screenshots;QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
endforeach()
