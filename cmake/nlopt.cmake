# NLopt 2.7.1 (SLSQP, the controller's second QP engine) as a static, position-independent
# library with hidden symbols, linked into every binary that solves a QP, so that the FMU ships no
# shared library of it (Debian has libnlopt.so.0 only; loaded next to another FMU's or a host's
# libnlopt.so.0, the dynamic loader would take whichever came first, by soname). From Debian
# bookworm's source package nlopt 2.7.1-5, that of libnlopt0 (cmake/debian_source.cmake; its
# patches touch the C++ library's soname, the documentation and Octave only), built by its own
# CMakeLists.txt with the options of Debian's C-only build of libnlopt0 (-DNLOPT_CXX=OFF, no
# bindings), static: once per build tree, at configure time, into _deps/nlopt-install, where
# find_package takes NLopt::nlopt from.
include(${CMAKE_SOURCE_DIR}/cmake/debian_source.cmake)

vh_debian_source(nlopt_root nlopt-2.7.1-5
  nlopt_2.7.1.orig.tar.gz db88232fa5cef0ff6e39943fc63ab6074208831dc0031cf1545f6ecd31ae2a1a
  nlopt_2.7.1-5.debian.tar.xz e2130402d3f8c9440c17f793166dcfb3bbc0785141f659b4303f8fe60b2a0153)

set(nlopt_build "${CMAKE_BINARY_DIR}/_deps/nlopt-build")
set(nlopt_prefix "${CMAKE_BINARY_DIR}/_deps/nlopt-install")
# Its code, its warnings: not shown (-w). CMAKE_POLICY_VERSION_MINIMUM lets a CMake >= 4 configure
# its cmake_minimum_required(VERSION 3.2).
set(nlopt_options -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=OFF
  "-DCMAKE_C_FLAGS=-fPIC -fvisibility=hidden -w" "-DCMAKE_CXX_FLAGS=-fPIC -fvisibility=hidden -w"
  -DNLOPT_CXX=OFF -DNLOPT_FORTRAN=OFF -DNLOPT_PYTHON=OFF -DNLOPT_OCTAVE=OFF -DNLOPT_MATLAB=OFF
  -DNLOPT_GUILE=OFF -DNLOPT_SWIG=OFF -DNLOPT_TESTS=OFF -DCMAKE_INSTALL_PREFIX=${nlopt_prefix}
  -DCMAKE_INSTALL_LIBDIR=lib -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
  -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DCMAKE_POLICY_VERSION_MINIMUM=3.5)
set(nlopt_stamp "${nlopt_prefix}/.vh-built")
file(READ "${nlopt_root}/.vh-prepared" nlopt_stamp_text)
string(APPEND nlopt_stamp_text "${nlopt_options}\n")
set(nlopt_have "")
if(EXISTS "${nlopt_stamp}")
  file(READ "${nlopt_stamp}" nlopt_have)
endif()
function(vh_nlopt_step)
  execute_process(COMMAND ${CMAKE_COMMAND} ${ARGN} RESULT_VARIABLE failed OUTPUT_VARIABLE out
    ERROR_VARIABLE out)
  file(APPEND "${nlopt_build}.log" "${out}")
  if(failed)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "NLopt: cmake ${command} failed:\n${out}")
  endif()
endfunction()
if(NOT nlopt_have STREQUAL nlopt_stamp_text)
  message(STATUS "NLopt: building the static library (log: ${nlopt_build}.log)")
  file(REMOVE_RECURSE "${nlopt_build}" "${nlopt_prefix}" "${nlopt_build}.log")
  vh_nlopt_step(-S ${nlopt_root} -B ${nlopt_build} -G ${CMAKE_GENERATOR}
    -DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM} ${nlopt_options})
  vh_nlopt_step(--build ${nlopt_build} -j 2)
  vh_nlopt_step(--install ${nlopt_build})
  file(WRITE "${nlopt_stamp}" "${nlopt_stamp_text}")
endif()
# Not the system's NLopt, even if an earlier configure of this tree found it (NLopt_DIR cached).
unset(NLopt_DIR CACHE)
find_package(NLopt 2.7.1 EXACT REQUIRED CONFIG PATHS "${nlopt_prefix}" NO_DEFAULT_PATH)
