# The document, import/export, persistence and planning core: Qt Core/Gui/Sql, no widgets.
add_library(unbolt_model STATIC
  src/assembly.cpp
  src/assembly_import.cpp
  src/assembly_info.cpp
  src/blocking_scene.cpp
  src/example_assembly.cpp
  src/geometry_identity.cpp
  src/gltf_writer.cpp
  src/plan_job.cpp
  src/planner.cpp
  src/planner_cache.cpp
  src/planner_cache.h
  src/planner_graph.cpp
  src/planner_graph.h
  src/planner_motions.cpp
  src/planner_stuck.cpp
  src/planner_stuck.h
  src/project_file.cpp
  src/sequence_json.cpp
)
add_library(unbolt::model ALIAS unbolt_model)
target_include_directories(unbolt_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(unbolt_model
  PUBLIC unbolt::blocking unbolt::examples Qt6::Core Qt6::Gui Qt6::Sql
  PRIVATE assimp::assimp)
unbolt_qt_defaults(unbolt_model)
