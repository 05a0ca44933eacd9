# The executables: unbolt-cli (headless) and unbolt (the editor). The editor's window lives in
# a small library so the GUI tests drive the very same window.
add_executable(unbolt-cli
  src/cli_main.cpp
  src/cli_command.h
  src/cli_blocking.cpp
  src/cli_generate.cpp
  src/cli_info.cpp
  src/cli_plan.cpp
  src/cli_recurrences.cpp
  src/cli_export.cpp
)
target_link_libraries(unbolt-cli PRIVATE unbolt::model unbolt::examples Qt6::Core)
target_compile_definitions(unbolt-cli PRIVATE UNBOLT_VERSION="${PROJECT_VERSION}")
if(UNBOLT_GUI)
  # export draws the manual's pages and pictures through the views library.
  target_link_libraries(unbolt-cli PRIVATE unbolt::views)
  target_compile_definitions(unbolt-cli PRIVATE UNBOLT_CLI_PAGES)
endif()
unbolt_qt_defaults(unbolt-cli)

if(UNBOLT_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Concurrent)
  add_library(unbolt_editor STATIC
    src/auto_planner.cpp
    src/auto_planner.h
    src/language.cpp
    src/language.h
    src/main_window.cpp
    src/main_window.h
    src/main_window_actions.cpp
    src/main_window_central.cpp
    src/main_window_docks.cpp
    src/main_window_planning.cpp
    src/main_window_project.cpp
    src/main_window_steps.cpp
    src/main_window_publishing.cpp
    src/main_window_tools.cpp
    src/preprocess_dialog.cpp
    src/preprocess_dialog.h
    src/preferences_dialog.cpp
    src/preferences_dialog.h
    src/split_stack_dialog.cpp
    src/split_stack_dialog.h
  )
  add_library(unbolt::editor ALIAS unbolt_editor)
  target_include_directories(unbolt_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(unbolt_editor PUBLIC unbolt::views Qt6::Widgets Qt6::Concurrent)
  set_target_properties(unbolt_editor PROPERTIES AUTOMOC ON)
  unbolt_qt_defaults(unbolt_editor)

  # The editor's translations, embedded as :/i18n/unbolt_<language>.qm. German is a full
  # translation; the English file holds only the plural forms of the "%n part(s)" strings
  # (lupdate -pluralonly). `cmake --build . --target update_translations` refreshes both
  # from the sources: the editor's windows and panels and the item models they show.
  # Careful: lupdate does not see the model's own translation helpers (importTr, undoText, the
  # contexts AssemblyImport, Reimport, StepAuthoring, StepTools, WebManual, ProjectFile and
  # "Undo Commands"), whose entries were added by hand; -no-obsolete drops them, so put them
  # back (git diff shows them) after running it.
  set(_unbolt_ts_dir ${PROJECT_SOURCE_DIR}/translations)
  file(GLOB _unbolt_translated_sources CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/src/main_window*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/*dialog.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/language.cpp ${PROJECT_SOURCE_DIR}/views/src/*.cpp)
  list(APPEND _unbolt_translated_sources
    ${PROJECT_SOURCE_DIR}/model/src/constraint_list_model.cpp
    ${PROJECT_SOURCE_DIR}/model/src/parts_tree_model.cpp
    ${PROJECT_SOURCE_DIR}/model/src/sequence_step_model.cpp)
  set(_unbolt_translation_includes ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/views/include
    ${PROJECT_SOURCE_DIR}/model/include)
  qt_add_lupdate(unbolt_editor TS_FILES ${_unbolt_ts_dir}/unbolt_de.ts SOURCES ${_unbolt_translated_sources}
    INCLUDE_DIRECTORIES ${_unbolt_translation_includes} OPTIONS -no-obsolete -locations none)
  qt_add_lupdate(unbolt TS_FILES ${_unbolt_ts_dir}/unbolt_en.ts SOURCES ${_unbolt_translated_sources}
    INCLUDE_DIRECTORIES ${_unbolt_translation_includes} OPTIONS -pluralonly -no-obsolete -locations none)
  qt_add_lrelease(unbolt_editor TS_FILES ${_unbolt_ts_dir}/unbolt_de.ts ${_unbolt_ts_dir}/unbolt_en.ts
    QM_FILES_OUTPUT_VARIABLE _unbolt_qm_files)
  qt_add_resources(unbolt_editor unbolt_translations PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
    FILES ${_unbolt_qm_files})

  add_executable(unbolt src/gui_main.cpp)
  target_link_libraries(unbolt PRIVATE unbolt::editor)
  target_compile_definitions(unbolt PRIVATE UNBOLT_VERSION="${PROJECT_VERSION}")
  unbolt_qt_defaults(unbolt)
endif()
