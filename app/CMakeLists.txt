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
)
target_link_libraries(unbolt-cli PRIVATE unbolt::model unbolt::examples Qt6::Core)
target_compile_definitions(unbolt-cli PRIVATE UNBOLT_VERSION="${PROJECT_VERSION}")
unbolt_qt_defaults(unbolt-cli)

if(UNBOLT_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Concurrent)
  add_library(unbolt_editor STATIC
    src/auto_planner.cpp
    src/auto_planner.h
    src/main_window.cpp
    src/main_window.h
    src/main_window_actions.cpp
    src/main_window_central.cpp
    src/main_window_docks.cpp
    src/main_window_planning.cpp
    src/main_window_project.cpp
    src/preprocess_dialog.cpp
    src/preprocess_dialog.h
  )
  add_library(unbolt::editor ALIAS unbolt_editor)
  target_include_directories(unbolt_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(unbolt_editor PUBLIC unbolt::views Qt6::Widgets Qt6::Concurrent)
  set_target_properties(unbolt_editor PROPERTIES AUTOMOC ON)
  unbolt_qt_defaults(unbolt_editor)

  add_executable(unbolt src/gui_main.cpp)
  target_link_libraries(unbolt PRIVATE unbolt::editor)
  target_compile_definitions(unbolt PRIVATE UNBOLT_VERSION="${PROJECT_VERSION}")
  unbolt_qt_defaults(unbolt)
endif()
