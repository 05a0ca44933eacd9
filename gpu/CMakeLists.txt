# The blocking engine: C++20, Eigen and optionally CUDA, nothing else (DESIGN.md §1).
# Also a project of its own, so the GPU machine (no Qt, no assimp) builds it, its tests and the
# blocking benchmarks with `cmake -S gpu -B build-gpu`.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.24)
  project(UnboltBlocking VERSION 0.1.0 LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
  include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/UnboltCompiler.cmake)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(Threads REQUIRED)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../examples examples)
  set(UNBOLT_BLOCKING_STANDALONE ON)
  set(UNBOLT_CUDA AUTO CACHE STRING "CUDA backend of the blocking engine: AUTO, ON or OFF")
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/UnboltCuda.cmake)

add_library(unbolt_blocking STATIC
  src/backend.cpp
  src/blocking_engine.cpp
  src/blocking_store.cpp
  src/constellation_catalog.cpp
  src/contact_graph.cpp
  src/contact_serialization.cpp
  src/cspace_primitives.cpp
  src/direction_samplers.cpp
  src/entry_sampling.cpp
  src/erosion.cpp
  src/inward_simplification.cpp
  src/gauss_map_index.cpp
  src/large_buffer.cpp
  src/mesh.cpp
  src/mesh_preparation.cpp
  src/motion_queries.cpp
  src/motion_sampling.cpp
  src/pair_sampling.cpp
  src/prepared_geometry.cpp
  src/primitive_bvh.cpp
  src/ray_executor.cpp
  src/planar_faces.cpp
  src/principal_frame.cpp
  src/sample_mask.cpp
  src/scene.cpp
  src/solid_core.cpp
  src/thread_pool.cpp
  src/triangle_bvh.cpp
  src/triangle_geometry.cpp
)
add_library(unbolt::blocking ALIAS unbolt_blocking)
target_include_directories(unbolt_blocking PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(unbolt_blocking PUBLIC Eigen3::Eigen Threads::Threads)
unbolt_target_defaults(unbolt_blocking)

if(UNBOLT_HAVE_CUDA)
  target_sources(unbolt_blocking PRIVATE cuda/cuda_device.cu cuda/cuda_rays.cu cuda/cuda_trees.cu)
  target_compile_definitions(unbolt_blocking PUBLIC UNBOLT_HAVE_CUDA=1)
  target_compile_options(unbolt_blocking PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--fmad=false -Werror all-warnings>)
  target_link_libraries(unbolt_blocking PRIVATE CUDA::cudart_static)
  set_target_properties(unbolt_blocking PROPERTIES CUDA_ARCHITECTURES 90)
endif()

if(UNBOLT_BLOCKING_STANDALONE)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../bench bench)
  find_package(GTest QUIET)
  if(GTest_FOUND)
    enable_testing()
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../tests/blocking tests)
  endif()
endif()
