# Unbolt: interactive disassembly planning for CAD assemblies.
cmake_minimum_required(VERSION 3.24)
project(Unbolt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(UNBOLT_GUI "Build the Qt GUI (views/ and the unbolt editor)" ON)
option(UNBOLT_TESTS "Build the tests" ON)
option(UNBOLT_BENCH "Build unbolt-bench" ON)
set(UNBOLT_CUDA AUTO CACHE STRING "CUDA backend of the blocking engine: AUTO, ON or OFF")
set_property(CACHE UNBOLT_CUDA PROPERTY STRINGS AUTO ON OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(UnboltCompiler)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_subdirectory(examples)
add_subdirectory(gpu)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Sql)
find_package(assimp REQUIRED)
add_subdirectory(model)
if(UNBOLT_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets PrintSupport Svg LinguistTools)
  add_subdirectory(views)
endif()
add_subdirectory(app)

if(UNBOLT_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(UNBOLT_BENCH)
  add_subdirectory(bench)
endif()
