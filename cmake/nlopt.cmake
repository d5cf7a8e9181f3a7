# NLopt 2.7.1, for its SLSQP only (the controller's second QP engine), as a static,
# position-independent library with hidden symbols, linked into every binary that solves a QP, so
# that the FMU ships no shared library of it (Debian has libnlopt.so.0 only; loaded next to another
# FMU's or a host's libnlopt.so.0, the dynamic loader would take whichever came first, by soname).
# From Debian bookworm's source package nlopt 2.7.1-5, that of libnlopt0
# (cmake/debian_source.cmake; its patches touch the C++ library's soname, the documentation and
# Octave only).
#
# Only what SLSQP needs is compiled: NLopt's C API, its utilities and src/algs/slsqp. NLopt's own
# build compiles every algorithm, and the combined library is LGPL-2.1+ (COPYING: the luksan
# algorithms are LGPL); without them what is linked is MIT (NLopt's own code), BSD-3-Clause
# (SLSQP, and the Mersenne Twister of src/util) only. optimize.c calls every algorithm's entry
# point, so the ones not compiled are stubs that refuse (nlopt_unbuilt_algorithms.c, ours).
# NLopt's CMakeLists.txt is still run, configure only (once per build tree, at configure time,
# with the options of Debian's C-only build of libnlopt0), for its platform checks:
# nlopt_config.h.
include(${CMAKE_SOURCE_DIR}/cmake/debian_source.cmake)
include(${CMAKE_SOURCE_DIR}/cmake/dependency_build.cmake)

vh_debian_source(nlopt_root nlopt-2.7.1-5
  nlopt_2.7.1.orig.tar.gz db88232fa5cef0ff6e39943fc63ab6074208831dc0031cf1545f6ecd31ae2a1a
  nlopt_2.7.1-5.debian.tar.xz e2130402d3f8c9440c17f793166dcfb3bbc0785141f659b4303f8fe60b2a0153)
# For the license table (cmake/license_table.cmake, read in the top directory).
set(VH_NLOPT_ROOT "${nlopt_root}" CACHE INTERNAL "NLopt's patched source tree")

set(nlopt_config "${CMAKE_BINARY_DIR}/_deps/nlopt-config")
# CMAKE_POLICY_VERSION_MINIMUM lets a CMake >= 4 configure its cmake_minimum_required(VERSION 3.2).
set(nlopt_options -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=OFF -DNLOPT_CXX=OFF
  -DNLOPT_FORTRAN=OFF -DNLOPT_PYTHON=OFF -DNLOPT_OCTAVE=OFF -DNLOPT_MATLAB=OFF -DNLOPT_GUILE=OFF
  -DNLOPT_SWIG=OFF -DNLOPT_TESTS=OFF -DCMAKE_POLICY_VERSION_MINIMUM=3.5)
# Its checks are of this tree's target: its compiler, or its toolchain file.
vh_target_toolchain_options(nlopt_toolchain)
list(APPEND nlopt_options ${nlopt_toolchain})
set(nlopt_stamp "${nlopt_config}/.vh-configured")
file(READ "${nlopt_root}/.vh-prepared" nlopt_stamp_text)
string(APPEND nlopt_stamp_text "${nlopt_options}\n")
set(nlopt_have "")
if(EXISTS "${nlopt_stamp}")
  file(READ "${nlopt_stamp}" nlopt_have)
endif()
if(NOT nlopt_have STREQUAL nlopt_stamp_text)
  message(STATUS "NLopt: running its configure for nlopt_config.h (log: ${nlopt_config}.log)")
  file(REMOVE_RECURSE "${nlopt_config}" "${nlopt_config}.log")
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${nlopt_root} -B ${nlopt_config} ${nlopt_options}
    RESULT_VARIABLE failed OUTPUT_VARIABLE out ERROR_VARIABLE out)
  file(WRITE "${nlopt_config}.log" "${out}")
  if(failed OR NOT EXISTS "${nlopt_config}/nlopt_config.h")
    message(FATAL_ERROR "NLopt: its configure failed:\n${out}")
  endif()
  file(WRITE "${nlopt_stamp}" "${nlopt_stamp_text}")
endif()

# The API (without f77api.c: no Fortran), the utilities SLSQP and the API use (not sobolseq,
# redblack, qsort_r, rescale: only the algorithms not built use them), SLSQP.
set(nlopt_sources)
foreach(name api/general api/options api/optimize api/deprecated util/mt19937ar util/timer
    util/stop algs/slsqp/slsqp)
  list(APPEND nlopt_sources "${nlopt_root}/src/${name}.c")
endforeach()
add_library(vh_nlopt STATIC ${nlopt_sources} ${CMAKE_SOURCE_DIR}/cmake/nlopt_unbuilt_algorithms.c)
# optimize.c includes every algorithm's header (declarations only).
file(GLOB nlopt_algorithm_dirs LIST_DIRECTORIES true "${nlopt_root}/src/algs/*")
target_include_directories(vh_nlopt PRIVATE ${nlopt_config} ${nlopt_root}/src/util
  ${nlopt_algorithm_dirs})
# Callers see nlopt.h alone (its directory holds NLopt's internal headers too), where NLopt's own
# install put it: the compile lines of every caller, and so their ccache entries, stay the same.
set(nlopt_include "${CMAKE_BINARY_DIR}/_deps/nlopt-install/include")
configure_file("${nlopt_root}/src/api/nlopt.h" "${nlopt_include}/nlopt.h" COPYONLY)
target_include_directories(vh_nlopt PRIVATE ${nlopt_root}/src/api)
target_include_directories(vh_nlopt SYSTEM INTERFACE ${nlopt_include})
set_target_properties(vh_nlopt PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden
  C_STANDARD 99 C_EXTENSIONS ON)
# Its code, its warnings: not shown (-w), so not errors in our -Werror build (the stubs are ours:
# warnings on). Not instrumented under VH_SANITIZE, as when NLopt was built by its own CMake.
set_source_files_properties(${nlopt_sources} PROPERTIES COMPILE_OPTIONS -w)
target_compile_options(vh_nlopt PRIVATE $<$<BOOL:${VH_SANITIZE}>:-fno-sanitize=all>)
target_link_libraries(vh_nlopt PRIVATE $<$<NOT:$<BOOL:${WIN32}>>:m>)
