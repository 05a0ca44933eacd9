# Compiler settings shared by every Unbolt target (also when gpu/ is built on its own).
include_guard(GLOBAL)

find_program(UNBOLT_CCACHE ccache)
if(UNBOLT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${UNBOLT_CCACHE}")
  set(CMAKE_CUDA_COMPILER_LAUNCHER "${UNBOLT_CCACHE}")
endif()

# Our own code: warnings are errors. -ffp-contract=off keeps every backend's floating point
# identical (DESIGN.md §3: no FMA contraction).
function(unbolt_target_defaults target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Werror -ffp-contract=off>)
endfunction()

# Qt code additionally gets the strict string and deprecation defines of STYLE.md.
function(unbolt_qt_defaults target)
  unbolt_target_defaults(${target})
  target_compile_definitions(${target} PRIVATE
    QT_NO_CAST_FROM_ASCII QT_NO_FOREACH QT_DISABLE_DEPRECATED_BEFORE=0x060400)
endfunction()
