# The planning core (DESIGN.md §5) on its own: the blocking engine and Eigen, no Qt, so the GPU
# machine builds it for `unbolt-bench plan` (UNBOLT_CORE_ONLY); the model builds on it.
add_library(unbolt_planner STATIC
  src/planner.cpp
  src/planner_cache.cpp
  src/planner_cache.h
  src/planner_graph.cpp
  src/planner_graph.h
  src/planner_motions.cpp
  src/planner_order.cpp
  src/planner_order.h
  src/planner_stuck.cpp
  src/planner_stuck.h
  src/planning_core.cpp
  include/unbolt/model/planning_core.h
)
add_library(unbolt::planner ALIAS unbolt_planner)
target_include_directories(unbolt_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(unbolt_planner PUBLIC unbolt::blocking)
unbolt_target_defaults(unbolt_planner)
if(UNBOLT_CORE_ONLY)
  return()
endif()

# The document, import/export and persistence: Qt Core/Gui/Sql, no widgets.
find_package(SQLite3 REQUIRED)
add_library(unbolt_model STATIC
  src/assembly.cpp
  src/assembly_import.cpp
  src/assembly_info.cpp
  src/blocking_scene.cpp
  src/constraint_commands.cpp
  src/constraint_propagation.cpp
  src/constraint_list_model.cpp
  src/document_commands.cpp
  src/step_view_commands.cpp
  include/unbolt/model/step_view_commands.h
  src/example_assembly.cpp
  src/geometry_identity.cpp
  src/import_support.cpp
  src/import_support.h
  src/cad_import.h
  src/gltf_writer.cpp
  src/ldraw_colours.cpp
  src/ldraw_import.cpp
  src/ldraw_import.h
  src/ldraw_library.cpp
  src/ldraw_library.h
  src/official_order.cpp
  src/open_part_closing.cpp
  src/open_part_closing.h
  include/unbolt/model/official_order.h
  src/volumetric_repair.h
  src/json_values.h
  src/part_commands.cpp
  src/parts_tree_model.cpp
  src/plan_job.cpp
  src/motion_inspection.cpp
  include/unbolt/model/motion_inspection.h
  src/planning_context.cpp
  include/unbolt/model/planning_context.h
  src/project.cpp
  src/project_data.cpp
  src/project_statistics.cpp
  src/recurrences.cpp
  src/reimport.cpp
  include/unbolt/model/reimport.h
  src/planner_note_text.cpp
  include/unbolt/model/planner_note_text.h
  src/sequence_json.cpp
  src/sequence_step_model.cpp
  src/split_stack.cpp
  src/step_authoring.cpp
  include/unbolt/model/step_authoring.h
  src/step_tools.cpp
  include/unbolt/model/step_tools.h
  src/step_presentation.cpp
  include/unbolt/model/step_presentation.h
  src/web_manual.cpp
  include/unbolt/model/web_manual.h
  include/unbolt/model/constraint_list_model.h
  include/unbolt/model/parts_tree_model.h
  include/unbolt/model/project.h
  include/unbolt/model/sequence_step_model.h
)
add_library(unbolt::model ALIAS unbolt_model)
target_include_directories(unbolt_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(unbolt_model
  PUBLIC unbolt::planner unbolt::blocking unbolt::examples unbolt::project_file Qt6::Core Qt6::Gui Qt6::Sql
  PRIVATE assimp::assimp)
set_target_properties(unbolt_model PROPERTIES AUTOMOC ON)
# STEP, IGES and BREP import: one translation unit, built only with Open CASCADE, as an object
# library so that OCCT's headers and definitions reach that file alone (the model's other files
# compile the same with and without OCCT, and share ccache entries between the two builds).
if(UNBOLT_HAVE_OCCT)
  add_library(unbolt_cad_import OBJECT src/cad_import.cpp)
  target_include_directories(unbolt_cad_import PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(unbolt_cad_import PRIVATE unbolt::blocking Qt6::Core Eigen3::Eigen
    $<BUILD_INTERFACE:unbolt::occt>)
  target_link_libraries(unbolt_cad_import INTERFACE $<TARGET_PROPERTY:unbolt_occt,INTERFACE_LINK_LIBRARIES>)
  unbolt_qt_defaults(unbolt_cad_import)
  target_link_libraries(unbolt_model PRIVATE unbolt_cad_import)
  set_source_files_properties(src/assembly_import.cpp PROPERTIES COMPILE_DEFINITIONS UNBOLT_HAVE_OCCT)
endif()
# The volumetric repair of open LDraw parts: every OpenVDB include stays in this one translation
# unit, built only with OpenVDB (as the OCCT importer above).
if(UNBOLT_HAVE_OPENVDB)
  add_library(unbolt_volumetric_repair OBJECT src/volumetric_repair.cpp)
  target_include_directories(unbolt_volumetric_repair PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(unbolt_volumetric_repair PRIVATE unbolt::blocking Eigen3::Eigen
    $<BUILD_INTERFACE:unbolt::openvdb>)
  target_link_libraries(unbolt_volumetric_repair INTERFACE $<TARGET_PROPERTY:unbolt_openvdb,INTERFACE_LINK_LIBRARIES>)
  unbolt_target_defaults(unbolt_volumetric_repair)
  target_link_libraries(unbolt_model PRIVATE unbolt_volumetric_repair)
  set_source_files_properties(src/ldraw_import.cpp PROPERTIES COMPILE_DEFINITIONS UNBOLT_HAVE_OPENVDB)
endif()
unbolt_qt_defaults(unbolt_model)
include(UnboltWebManual)

# The .unbolt reader and writer on their own, so that the corruption test can build them again
# under AddressSanitizer (tests/model) without the rest of the model.
set(UNBOLT_PROJECT_FILE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/project_codec.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/project_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/project_file_sections.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/step_view_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sqlite_database.cpp
  CACHE INTERNAL "")
add_library(unbolt_project_file STATIC ${UNBOLT_PROJECT_FILE_SOURCES})
add_library(unbolt::project_file ALIAS unbolt_project_file)
target_include_directories(unbolt_project_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(unbolt_project_file PUBLIC unbolt::blocking Qt6::Core SQLite::SQLite3)
unbolt_qt_defaults(unbolt_project_file)
