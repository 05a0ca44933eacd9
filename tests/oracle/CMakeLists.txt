# The blocking engine against the exact brute-force oracle (DESIGN.md §3, issue 5). CGAL is a
# test-only dependency and stays in oracle.cpp: it compiles slowly, so one translation unit.
include(GoogleTest)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)

# The oracle itself, shared with the planner's sequence validator (tests/planner).
add_library(unbolt_oracle STATIC
  oracle.cpp
  oracle.h
  agreement.cpp
  agreement.h
)
target_include_directories(unbolt_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unbolt_oracle PUBLIC unbolt::blocking unbolt::examples PRIVATE CGAL::CGAL)
unbolt_target_defaults(unbolt_oracle)

add_executable(unbolt_oracle_tests
  shapes.h
  oracle_self_test.cpp
  engine_agreement_test.cpp
  example_facts_test.cpp
  motion_agreement_test.cpp
)
target_link_libraries(unbolt_oracle_tests PRIVATE unbolt_oracle GTest::gtest_main)
unbolt_target_defaults(unbolt_oracle_tests)
gtest_discover_tests(unbolt_oracle_tests DISCOVERY_TIMEOUT 60)
