# DAQP 0.11.0, the dual active-set QP solver of the controller (MIT license), built from the C
# sources of its PyPI sdist, which scripts/setup.sh downloads into .cache/deps/ (git-ignored;
# nothing of DAQP is in the repository). Checked against the pinned sha256 here too, extracted
# into the build tree, and compiled as a static, position-independent library with hidden
# symbols, so that the FMU binary links it in and exports none of it.
set(VH_DAQP_VERSION 0.11.0)
set(VH_DAQP_SHA256 2f27baf18d2acca14186498e651b34e0bed455627e777d3fd8ba655e7e40f920)
set(VH_DAQP_ARCHIVE "${CMAKE_SOURCE_DIR}/.cache/deps/daqp-${VH_DAQP_VERSION}.tar.gz" CACHE FILEPATH
  "The sdist of DAQP ${VH_DAQP_VERSION} from PyPI (scripts/setup.sh downloads it)")

if(NOT EXISTS "${VH_DAQP_ARCHIVE}")
  message(FATAL_ERROR "DAQP: ${VH_DAQP_ARCHIVE} is missing; run scripts/setup.sh, which "
    "downloads daqp==${VH_DAQP_VERSION} from PyPI")
endif()
file(SHA256 "${VH_DAQP_ARCHIVE}" daqp_sha256)
if(NOT daqp_sha256 STREQUAL VH_DAQP_SHA256)
  message(FATAL_ERROR "DAQP: ${VH_DAQP_ARCHIVE} has sha256 ${daqp_sha256}, expected "
    "${VH_DAQP_SHA256}; delete it and run scripts/setup.sh again")
endif()
set(daqp_root "${CMAKE_BINARY_DIR}/_deps/daqp-${VH_DAQP_VERSION}")
if(NOT EXISTS "${daqp_root}/csrc/src/api.c")
  file(ARCHIVE_EXTRACT INPUT "${VH_DAQP_ARCHIVE}" DESTINATION "${CMAKE_BINARY_DIR}/_deps")
endif()
# For the license table (cmake/license_table.cmake, read in the top directory).
set(VH_DAQP_ROOT "${daqp_root}" CACHE INTERNAL "DAQP's extracted sdist")

# Every source: daqp_solve dispatches to branch and bound, the proximal and AVI solvers, the
# hierarchical solver and the equality elimination, even if the controller's QP uses none.
set(daqp_sources)
foreach(name api auxiliary avi bnb daqp daqp_prox eq_elim factorization hierarchical presolve
    utils)
  list(APPEND daqp_sources "${daqp_root}/csrc/src/${name}.c")
endforeach()
add_library(vh_daqp STATIC ${daqp_sources})
target_include_directories(vh_daqp PRIVATE "${daqp_root}/csrc/include")
# For the one file that includes DAQP's headers (their names, api.h, types.h, utils.h, are too
# generic to put on every include path): set_source_files_properties(... COMPILE_OPTIONS
# ${VH_DAQP_INCLUDE_OPTIONS}).
set(VH_DAQP_INCLUDE_OPTIONS "-isystem;${daqp_root}/csrc/include")
set_target_properties(vh_daqp PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden
  C_STANDARD 99 C_EXTENSIONS ON)
# Their code, their warnings: shown, but not errors in our -Werror build.
target_compile_options(vh_daqp PRIVATE -Wno-error)
target_link_libraries(vh_daqp PRIVATE m)
