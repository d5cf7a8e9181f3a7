# Builds of the FMU binaries with Zig's clang, from PyPI's ziglang wheel, for the Zig target
# triple VH_ZIG_TARGET, which each target's toolchain file beside this one sets before it
# includes this one (so that every project configured with it, try_compile's too, knows it):
#   zig-x86_64-linux-gnu.2.17.cmake   Linux x86_64, glibc 2.17 at most (manylinux2014's baseline)
#   zig-aarch64-linux-gnu.2.17.cmake  Linux aarch64, glibc 2.17 at most
#   zig-x86_64-windows-gnu.cmake      Windows x86_64 (mingw-w64's headers and C runtime, UCRT)
# Zig links LLVM's libc++, libc++abi and libunwind statically, and links against stubs of the
# chosen glibc version, so that a binary needs nothing beyond glibc (or Windows' system DLLs).
#   cmake -S . -B build-x86_64-linux \
#     -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/zig-x86_64-linux-gnu.2.17.cmake
# The compiler is a generated wrapper script per target (zig cc/c++ -target ...), in the build
# tree's zig/ folder; VH_ZIG names the zig binary (by default the one of .venv's ziglang).
set(VH_ZIG "" CACHE FILEPATH "The zig binary (empty: ziglang's, in the source tree's .venv)")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES VH_ZIG VH_ZIG_WRAPPERS)

if(VH_ZIG_TARGET MATCHES "^x86_64-linux")
  set(CMAKE_SYSTEM_NAME Linux)
  set(CMAKE_SYSTEM_PROCESSOR x86_64)
elseif(VH_ZIG_TARGET MATCHES "^aarch64-linux")
  set(CMAKE_SYSTEM_NAME Linux)
  set(CMAKE_SYSTEM_PROCESSOR aarch64)
  # clang fuses a * b + c into one fused multiply-add where the target has one (aarch64 always
  # does, x86_64's baseline never): rounded once instead of twice, which moved S1's CoM by 2e-6 m
  # in 10 s. Not fused, aarch64 computes what x86_64 computes.
  set(CMAKE_C_FLAGS_INIT "-ffp-contract=off")
  set(CMAKE_CXX_FLAGS_INIT "-ffp-contract=off")
elseif(VH_ZIG_TARGET MATCHES "^x86_64-windows-gnu")
  set(CMAKE_SYSTEM_NAME Windows)
  set(CMAKE_SYSTEM_PROCESSOR AMD64)
else()
  message(FATAL_ERROR "zig.cmake: VH_ZIG_TARGET '${VH_ZIG_TARGET}' is none of "
    "x86_64-linux-gnu.<glibc>, aarch64-linux-gnu.<glibc>, x86_64-windows-gnu")
endif()

if(NOT VH_ZIG)
  get_filename_component(source_root "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
  file(GLOB zig_found "${source_root}/.venv/lib/python3*/site-packages/ziglang/zig")
  if(NOT zig_found)
    message(FATAL_ERROR "zig.cmake: no zig in ${source_root}/.venv (the ziglang wheel: "
      "scripts/setup.sh installs it), and VH_ZIG is not set")
  endif()
  list(GET zig_found 0 zig_first)
  set(VH_ZIG "${zig_first}" CACHE FILEPATH "The zig binary" FORCE)
endif()

# The wrappers are written once, by the top-level configure; a try_compile finds them there.
if(NOT VH_ZIG_WRAPPERS)
  set(VH_ZIG_WRAPPERS "${CMAKE_BINARY_DIR}/zig")
endif()
execute_process(COMMAND "${VH_ZIG}" version OUTPUT_VARIABLE zig_version
  OUTPUT_STRIP_TRAILING_WHITESPACE)
# Named *clang*, so that ccache knows the compiler's options; the zig version in the text, so
# that ccache (compiler_check=content) tells two zig releases apart. Zig is named relative to the
# wrapper when both are in the source tree, so that the wrappers of every clone read the same and
# ccache serves a fresh clone from what another compiled.
get_filename_component(source_root "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
file(RELATIVE_PATH zig_from_wrappers "${VH_ZIG_WRAPPERS}" "${VH_ZIG}")
file(RELATIVE_PATH wrappers_in_source "${source_root}" "${VH_ZIG_WRAPPERS}")
file(RELATIVE_PATH zig_in_source "${source_root}" "${VH_ZIG}")
if(NOT wrappers_in_source MATCHES "^\\.\\./" AND NOT zig_in_source MATCHES "^\\.\\./")
  set(zig_command "\"$(dirname \"$0\")/${zig_from_wrappers}\"")
else()
  set(zig_command "\"${VH_ZIG}\"")
endif()
foreach(tool cc:zig-clang c++:zig-clang++ ar:zig-ar ranlib:zig-ranlib)
  string(REPLACE ":" ";" tool "${tool}")
  list(GET tool 0 command)
  list(GET tool 1 name)
  set(target_option "")
  if(command MATCHES "^c")
    set(target_option " -target ${VH_ZIG_TARGET}")
  endif()
  set(text "#!/bin/sh\n# zig ${zig_version}\nexec ${zig_command} ${command}${target_option} \"$@\"\n")
  set(wrapper "${VH_ZIG_WRAPPERS}/${name}")
  set(have "")
  if(EXISTS "${wrapper}")
    file(READ "${wrapper}" have)
  endif()
  if(NOT have STREQUAL text)
    file(WRITE "${wrapper}" "${text}")
    file(CHMOD "${wrapper}" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
      GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  endif()
endforeach()

# CMake's Windows platform files enable the resource compiler for every GNU-like compiler: binutils'
# windres (Debian's binutils-mingw-w64-x86-64) stands for it; nothing of ours has resources.
if(CMAKE_SYSTEM_NAME STREQUAL "Windows")
  find_program(VH_WINDRES x86_64-w64-mingw32-windres)
  if(NOT VH_WINDRES)
    message(FATAL_ERROR "zig.cmake: x86_64-w64-mingw32-windres is missing (Debian's "
      "binutils-mingw-w64-x86-64: scripts/setup_cross.sh installs it)")
  endif()
  set(CMAKE_RC_COMPILER "${VH_WINDRES}")
endif()
set(CMAKE_C_COMPILER "${VH_ZIG_WRAPPERS}/zig-clang")
set(CMAKE_CXX_COMPILER "${VH_ZIG_WRAPPERS}/zig-clang++")
set(CMAKE_AR "${VH_ZIG_WRAPPERS}/zig-ar" CACHE FILEPATH "Archiver" FORCE)
set(CMAKE_RANLIB "${VH_ZIG_WRAPPERS}/zig-ranlib" CACHE FILEPATH "Ranlib" FORCE)
# Host programs only: nothing of the target's is searched on the host's paths.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
