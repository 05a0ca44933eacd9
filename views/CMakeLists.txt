# Widgets, the 3D viewport and the panels of the editor.
add_library(unbolt_views STATIC
  include/unbolt/views/constraints_panel.h
  src/constraints_panel.cpp
  include/unbolt/views/diagnostics_panel.h
  src/diagnostics_panel.cpp
  include/unbolt/views/part_selection.h
  src/part_selection.cpp
  src/panel_placeholder.h
  src/part_names.h
  include/unbolt/views/parts_panel.h
  src/parts_panel.cpp
  include/unbolt/views/statistics_panel.h
  src/statistics_panel.cpp
  include/unbolt/views/steps_panel.h
  src/steps_panel.cpp
  include/unbolt/views/tool_icons.h
  src/tool_icons.cpp
  # The sequence views (paper §4.2): one current step, pictures drawn through the offscreen view.
  include/unbolt/views/current_step.h
  src/current_step.cpp
  include/unbolt/views/sequence_picture.h
  src/sequence_picture.cpp
  include/unbolt/views/step_camera.h
  src/step_camera.cpp
  include/unbolt/views/viewport_step_display.h
  src/viewport_step_display.cpp
  include/unbolt/views/sequence_canvas.h
  src/sequence_canvas.cpp
  include/unbolt/views/sequence_view_panel.h
  src/sequence_view_panel.cpp
  include/unbolt/views/exploded_view_panel.h
  src/exploded_view_panel.cpp
  include/unbolt/views/fast_forward_panel.h
  src/fast_forward_panel.cpp
  include/unbolt/views/action_diagram_panel.h
  src/action_diagram_panel.cpp
  include/unbolt/views/progressive_animation_panel.h
  src/progressive_animation_panel.cpp
  include/unbolt/views/timeline_panel.h
  src/timeline_panel.cpp
  # Publishing: the manual's page layout, painted for print, PDF, preview and step pictures.
  include/unbolt/views/manual_layout.h
  src/manual_layout.cpp
  include/unbolt/views/manual_printer.h
  src/manual_printer.cpp
  # The 3D viewport, in layers: widget adapter -> view (camera, tools) -> render list -> GL.
  include/unbolt/views/viewport_widget.h
  src/viewport_widget.cpp
  # Tools drawn over the viewport: the overlay interface, removal arrows, the path preview.
  include/unbolt/views/viewport_overlay.h
  include/unbolt/views/motion_arrows.h
  src/motion_arrows.cpp
  include/unbolt/views/path_preview.h
  src/path_preview.cpp
  include/unbolt/views/removal_panel.h
  src/removal_panel.cpp
  include/unbolt/views/path_panel.h
  src/path_panel.cpp
  include/unbolt/views/offscreen_view.h
  src/offscreen_view.cpp
  include/unbolt/views/assembly_view.h
  src/assembly_view.cpp
  src/assembly_view_input.cpp
  include/unbolt/views/camera.h
  src/camera.cpp
  include/unbolt/views/render_list.h
  src/render_list.cpp
  include/unbolt/views/render_mesh.h
  src/render_mesh.cpp
  src/assembly_renderer.h
  src/assembly_renderer.cpp
  src/gl_context.h
  src/gl_context.cpp
)
add_library(unbolt::views ALIAS unbolt_views)
target_include_directories(unbolt_views PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(unbolt_views PUBLIC unbolt::model Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::PrintSupport Qt6::Svg)
set_target_properties(unbolt_views PROPERTIES AUTOMOC ON)
unbolt_qt_defaults(unbolt_views)

# The viewport's shaders, as :/unbolt/shaders/<name>. The target form of qt_add_resources links
# an initializer object into everything that links unbolt_views, so no Q_INIT_RESOURCE is needed.
set(_unbolt_shader_dir ${PROJECT_SOURCE_DIR}/resources/shaders)
set(_unbolt_shaders part.vert part_fill.frag part_edge.frag part_id.frag background.vert background.frag)
list(TRANSFORM _unbolt_shaders PREPEND ${_unbolt_shader_dir}/)
qt_add_resources(unbolt_views unbolt_view_shaders
  PREFIX /unbolt/shaders
  BASE ${_unbolt_shader_dir}
  FILES ${_unbolt_shaders}
)
# The icons of the steps' tools and actions (step_tools.h), as :/unbolt/tools/<id>.svg.
set(_unbolt_tool_dir ${PROJECT_SOURCE_DIR}/resources/tools)
set(_unbolt_tool_icons unscrew.svg screw.svg lift.svg push.svg pull.svg hex_key.svg screwdriver.svg hammer.svg
  wrench.svg)
list(TRANSFORM _unbolt_tool_icons PREPEND ${_unbolt_tool_dir}/)
qt_add_resources(unbolt_views unbolt_tool_icons
  PREFIX /unbolt/tools
  BASE ${_unbolt_tool_dir}
  FILES ${_unbolt_tool_icons}
)
