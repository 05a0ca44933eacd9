# Widgets, the 3D viewport and the panels of the editor.
add_library(unbolt_views STATIC
  include/unbolt/views/constraints_panel.h
  src/constraints_panel.cpp
  include/unbolt/views/diagnostics_panel.h
  src/diagnostics_panel.cpp
  include/unbolt/views/part_selection.h
  src/part_selection.cpp
  include/unbolt/views/parts_panel.h
  src/parts_panel.cpp
  include/unbolt/views/statistics_panel.h
  src/statistics_panel.cpp
  include/unbolt/views/steps_panel.h
  src/steps_panel.cpp
)
add_library(unbolt::views ALIAS unbolt_views)
target_include_directories(unbolt_views PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(unbolt_views PUBLIC unbolt::model Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::PrintSupport Qt6::Svg)
set_target_properties(unbolt_views PROPERTIES AUTOMOC ON)
unbolt_qt_defaults(unbolt_views)
