# vh_build_dependency(): a third-party CMake project built once, at configure time, as a static
# library for this tree's target, and installed into a cache shared by every clone and tree on the
# machine: ${VH_DEPENDENCY_CACHE}/<name>-<key>, where the key is the sha256 of the sources' stamp,
# the options and the compiler (id, version, target). A fresh clone, or a second tree for the same
# target, finds it there and builds nothing. Written under a temporary name and renamed when
# complete, so that an interrupted build leaves nothing that looks complete.
include_guard(GLOBAL)
if(DEFINED ENV{XDG_CACHE_HOME})
  set(vh_default_dependency_cache "$ENV{XDG_CACHE_HOME}/virtualhuman/deps")
else()
  set(vh_default_dependency_cache "$ENV{HOME}/.cache/virtualhuman/deps")
endif()
set(VH_DEPENDENCY_CACHE "${vh_default_dependency_cache}" CACHE PATH
  "Where the third-party libraries built for each target are kept (shared by clones)")

# The settings a sub-build needs to compile for this tree's target: the toolchain file and its
# variables (a cross build), or the compilers of a native build.
function(vh_target_toolchain_options var)
  set(options -G ${CMAKE_GENERATOR} -DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM})
  if(CMAKE_TOOLCHAIN_FILE)
    list(APPEND options -DCMAKE_TOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}
      -DVH_ZIG=${VH_ZIG} -DVH_ZIG_WRAPPERS=${VH_ZIG_WRAPPERS})
  else()
    list(APPEND options -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
      -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
  endif()
  set(${var} "${options}" PARENT_SCOPE)
endfunction()

# vh_build_dependency(<prefix var> <name> <source dir> <source stamp text> <cmake options...>):
# the install prefix of the built library in <prefix var>.
function(vh_build_dependency var name source stamp_text)
  set(options ${ARGN})
  set(compiler "${CMAKE_C_COMPILER_ID} ${CMAKE_C_COMPILER_VERSION} ${CMAKE_SYSTEM_NAME}")
  string(APPEND compiler " ${CMAKE_SYSTEM_PROCESSOR} ${VH_ZIG_TARGET}")
  if(CMAKE_C_FLAGS)  # the toolchain's own flags (aarch64: -ffp-contract=off)
    string(APPEND compiler " ${CMAKE_C_FLAGS}")
  endif()
  string(SHA256 key "${stamp_text}\n${options}\n${compiler}\n")
  string(SUBSTRING "${key}" 0 16 key)
  set(prefix "${VH_DEPENDENCY_CACHE}/${name}-${key}")
  set(${var} "${prefix}" PARENT_SCOPE)
  if(EXISTS "${prefix}/.vh-built")
    return()
  endif()
  set(build "${CMAKE_BINARY_DIR}/_deps/${name}-build")
  set(log "${build}.log")
  message(STATUS "${name}: building the static library for ${compiler} (log: ${log})")
  file(REMOVE_RECURSE "${build}" "${log}" "${prefix}.tmp")
  vh_target_toolchain_options(toolchain)
  foreach(step "-S;${source};-B;${build};${toolchain};${options};-DCMAKE_INSTALL_PREFIX=${prefix}.tmp"
      "--build;${build};-j;2" "--install;${build}")
    execute_process(COMMAND ${CMAKE_COMMAND} ${step} RESULT_VARIABLE failed OUTPUT_VARIABLE out
      ERROR_VARIABLE out)
    file(APPEND "${log}" "${out}")
    if(failed)
      string(REPLACE ";" " " command "${step}")
      message(FATAL_ERROR "${name}: cmake ${command} failed:\n${out}")
    endif()
  endforeach()
  file(WRITE "${prefix}.tmp/.vh-built" "${stamp_text}\n${options}\n${compiler}\n")
  file(REMOVE_RECURSE "${prefix}")
  file(RENAME "${prefix}.tmp" "${prefix}")
endfunction()
