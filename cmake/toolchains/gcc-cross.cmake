# Builds of the FMU binaries with Debian's cross g++ (12) for the GNU triple VH_GCC_TRIPLE, which
# each target's toolchain file beside this one sets before it includes this one (so that every
# project configured with it, try_compile's and the third-party builds' too, knows it):
#   gcc-x86_64-w64-mingw32.cmake  Windows x86_64: mingw-w64's g++, posix thread model
#                                 (g++-mingw-w64-x86-64-posix), msvcrt.dll's C runtime
#   gcc-aarch64-linux-gnu.cmake   Linux aarch64: g++-aarch64-linux-gnu, against Debian's arm64
#                                 glibc in /usr/aarch64-linux-gnu (libc6-dev-arm64-cross)
# Measured candidates against Zig's clang (tests/benchmarks/toolchain_benchmark.py), not what
# scripts/package.sh ships. The C++ runtime (libstdc++, libgcc) is linked statically. On Windows
# the posix thread model: g++ 12's win32 model has no std::mutex, which console_bridge uses; its
# libstdc++ needs winpthread, linked statically too (-static), so that the DLL imports only
# KERNEL32 and msvcrt. On aarch64 the binary needs the glibc it was linked
# against (Debian 12's 2.36), which is above the 2.17 bound.
#   cmake -S . -B build-gcc-x86_64-windows \
#     -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/gcc-x86_64-w64-mingw32.cmake
if(VH_GCC_TRIPLE STREQUAL "x86_64-w64-mingw32")
  set(CMAKE_SYSTEM_NAME Windows)
  set(CMAKE_SYSTEM_PROCESSOR AMD64)
  set(compiler_suffix "-posix")
  # libgcc, libstdc++ and winpthread in the DLL (and the loader), not libgcc_s_seh-1.dll,
  # libstdc++-6.dll and libwinpthread-1.dll; Windows' own DLLs through their import libraries
  set(static_runtime "-static")
  set(CMAKE_SHARED_LINKER_FLAGS_INIT "${static_runtime}")
  set(CMAKE_MODULE_LINKER_FLAGS_INIT "${static_runtime}")
  set(CMAKE_EXE_LINKER_FLAGS_INIT "${static_runtime}")
elseif(VH_GCC_TRIPLE STREQUAL "aarch64-linux-gnu")
  set(CMAKE_SYSTEM_NAME Linux)
  set(CMAKE_SYSTEM_PROCESSOR aarch64)
  set(compiler_suffix "")
  # As zig.cmake: g++ contracts a * b + c into one fused multiply-add by default (outside ISO C
  # mode) where the target has one, which x86_64's baseline has not; not fused, aarch64 computes
  # what x86_64 computes. The FMU binary links libstdc++ and libgcc statically (fmu/CMakeLists.txt)
  set(CMAKE_C_FLAGS_INIT "-ffp-contract=off")
  set(CMAKE_CXX_FLAGS_INIT "-ffp-contract=off")
else()
  message(FATAL_ERROR "gcc-cross.cmake: VH_GCC_TRIPLE '${VH_GCC_TRIPLE}' is neither "
    "x86_64-w64-mingw32 nor aarch64-linux-gnu")
endif()

foreach(tool gcc g++)
  find_program(VH_GCC_${tool} ${VH_GCC_TRIPLE}-${tool}${compiler_suffix})
  if(NOT VH_GCC_${tool})
    message(FATAL_ERROR "gcc-cross.cmake: ${VH_GCC_TRIPLE}-${tool}${compiler_suffix} is missing "
      "(Debian's g++-mingw-w64-x86-64-win32 or g++-aarch64-linux-gnu)")
  endif()
endforeach()
set(CMAKE_C_COMPILER "${VH_GCC_gcc}")
set(CMAKE_CXX_COMPILER "${VH_GCC_g++}")
if(CMAKE_SYSTEM_NAME STREQUAL "Windows")
  set(CMAKE_RC_COMPILER ${VH_GCC_TRIPLE}-windres)
endif()
# Host programs only: nothing of the target's is searched on the host's paths.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
