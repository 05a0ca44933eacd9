# unbolt-bench: benchmarks that print tables; never part of the test run. The blocking
# benchmarks build from gpu/ alone, the planning one with the Qt-free planning core
# (UNBOLT_CORE_ONLY, the GPU machine), the model ones only in the full project.
add_executable(unbolt-bench
  bench_main.cpp
  bench_table.h
  bench_table.cpp
  blocking_bench.cpp
  example_scene.h
  bvh_bench.cpp
  catalog_bench.cpp
  gpu_check_bench.cpp
)
target_link_libraries(unbolt-bench PRIVATE unbolt::blocking unbolt::examples)
unbolt_target_defaults(unbolt-bench)
if(TARGET unbolt::planner)
  target_sources(unbolt-bench PRIVATE blocking_snapshot.h blocking_snapshot.cpp plan_bench.cpp)
  target_link_libraries(unbolt-bench PRIVATE unbolt::planner)
  target_compile_definitions(unbolt-bench PRIVATE UNBOLT_BENCH_SCENE_FILES=1)
endif()
if(TARGET unbolt::model)
  target_sources(unbolt-bench PRIVATE closing_bench.cpp import_bench.cpp project_bench.cpp recurrences_bench.cpp)
  target_link_libraries(unbolt-bench PRIVATE unbolt::model)
  target_compile_definitions(unbolt-bench PRIVATE UNBOLT_BENCH_MODEL=1)
endif()
# The LDraw benchmark plans and validates with the planner tests' fixtures (exact oracle).
if(TARGET unbolt_planner_fixtures)
  target_sources(unbolt-bench PRIVATE ldraw_bench.cpp stuck_bench.cpp)
  target_link_libraries(unbolt-bench PRIVATE unbolt_planner_fixtures)
endif()
