# One test executable per library; GUI tests run under xvfb-run (see .ci/run).
include(GoogleTest)
add_subdirectory(examples)
add_subdirectory(blocking)
add_subdirectory(model)
add_subdirectory(app)
if(UNBOLT_GUI)
  add_subdirectory(gui)
endif()
