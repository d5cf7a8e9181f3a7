# NLopt 2.7.1 (SLSQP, the controller's second QP engine) as a static, position-independent
# library with hidden symbols, linked into every binary that solves a QP, so that the FMU ships no
# shared library of it (Debian has libnlopt.so.0 only; loaded next to another FMU's or a host's
# libnlopt.so.0, the dynamic loader would take whichever came first, by soname). From Debian
# bookworm's source package nlopt 2.7.1-5, that of libnlopt0 (cmake/debian_source.cmake; its
# patches touch the C++ library's soname, the documentation and Octave only), built by its own
# CMakeLists.txt with the options of Debian's C-only build of libnlopt0 (-DNLOPT_CXX=OFF, no
# bindings), static: once per target and machine, at configure time, into the dependency cache
# (cmake/dependency_build.cmake), where find_package takes NLopt::nlopt from.
include(${CMAKE_SOURCE_DIR}/cmake/debian_source.cmake)
include(${CMAKE_SOURCE_DIR}/cmake/dependency_build.cmake)

vh_debian_source(nlopt_root nlopt-2.7.1-5
  nlopt_2.7.1.orig.tar.gz db88232fa5cef0ff6e39943fc63ab6074208831dc0031cf1545f6ecd31ae2a1a
  nlopt_2.7.1-5.debian.tar.xz e2130402d3f8c9440c17f793166dcfb3bbc0785141f659b4303f8fe60b2a0153)

file(READ "${nlopt_root}/.vh-prepared" nlopt_stamp)
# Its code, its warnings: not shown (-w). CMAKE_POLICY_VERSION_MINIMUM lets a CMake >= 4 configure
# its cmake_minimum_required(VERSION 3.2).
vh_build_dependency(nlopt_prefix nlopt "${nlopt_root}" "${nlopt_stamp}"
  -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=OFF -DCMAKE_POSITION_INDEPENDENT_CODE=ON
  "-DCMAKE_C_FLAGS=-fvisibility=hidden -w" "-DCMAKE_CXX_FLAGS=-fvisibility=hidden -w"
  -DNLOPT_CXX=OFF -DNLOPT_FORTRAN=OFF -DNLOPT_PYTHON=OFF -DNLOPT_OCTAVE=OFF -DNLOPT_MATLAB=OFF
  -DNLOPT_GUILE=OFF -DNLOPT_SWIG=OFF -DNLOPT_TESTS=OFF -DCMAKE_INSTALL_LIBDIR=lib
  -DCMAKE_POLICY_VERSION_MINIMUM=3.5)
# Not the system's NLopt, even if an earlier configure of this tree found it (NLopt_DIR cached).
unset(NLopt_DIR CACHE)
find_package(NLopt 2.7.1 EXACT REQUIRED CONFIG PATHS "${nlopt_prefix}" NO_DEFAULT_PATH)
