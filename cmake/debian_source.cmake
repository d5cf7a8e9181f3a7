# vh_debian_source(): the patched source tree of a Debian source package, from its upstream and
# Debian tarballs, which scripts/setup.sh downloads into .cache/deps/ (git-ignored) from
# deb.debian.org. Here they are checked against the pinned sha256 again, extracted into the build
# tree, and Debian's patches applied in the order of debian/patches/series, as dpkg-source does.
include_guard(GLOBAL)
set(VH_DEBIAN_SOURCES_DIR "${CMAKE_SOURCE_DIR}/.cache/deps" CACHE PATH
  "Where scripts/setup.sh puts the Debian source tarballs")
find_program(VH_PATCH_EXECUTABLE patch REQUIRED)

# vh_debian_source(<var> <name> <orig tarball> <sha256> <debian tarball> <sha256>): the patched
# source tree of one Debian source package in the build tree, in <var>; prepared once (a stamp
# holds both archives' sha256), again when an archive changes.
function(vh_debian_source var name orig orig_sha256 debian debian_sha256)
  foreach(pair "${orig};${orig_sha256}" "${debian};${debian_sha256}")
    list(GET pair 0 file)
    list(GET pair 1 want)
    set(path "${VH_DEBIAN_SOURCES_DIR}/${file}")
    if(NOT EXISTS "${path}")
      message(FATAL_ERROR "${name}: ${path} is missing; run scripts/setup.sh, which downloads it "
        "from deb.debian.org")
    endif()
    file(SHA256 "${path}" got)
    if(NOT got STREQUAL want)
      message(FATAL_ERROR "${name}: ${path} has sha256 ${got}, expected ${want}; delete it and "
        "run scripts/setup.sh again")
    endif()
  endforeach()
  set(dir "${CMAKE_BINARY_DIR}/_deps/${name}")
  set(stamp "${dir}/.vh-prepared")
  set(stamp_text "${orig_sha256} ${debian_sha256}\n")
  if(EXISTS "${stamp}")
    file(READ "${stamp}" have)
    if(have STREQUAL stamp_text)
      set(${var} "${dir}" PARENT_SCOPE)
      return()
    endif()
  endif()
  message(STATUS "${name}: extracting ${orig} and ${debian}, applying debian/patches")
  set(scratch "${CMAKE_BINARY_DIR}/_deps/${name}.extract")
  file(REMOVE_RECURSE "${dir}" "${scratch}")
  file(ARCHIVE_EXTRACT INPUT "${VH_DEBIAN_SOURCES_DIR}/${orig}" DESTINATION "${scratch}")
  file(GLOB top LIST_DIRECTORIES true "${scratch}/*")
  list(LENGTH top count)
  if(NOT count EQUAL 1 OR NOT IS_DIRECTORY "${top}")
    message(FATAL_ERROR "${name}: ${orig} does not hold one top-level directory")
  endif()
  file(RENAME "${top}" "${dir}")
  file(REMOVE_RECURSE "${scratch}")
  file(ARCHIVE_EXTRACT INPUT "${VH_DEBIAN_SOURCES_DIR}/${debian}" DESTINATION "${dir}")
  set(series "${dir}/debian/patches/series")
  if(EXISTS "${series}")
    file(STRINGS "${series}" patches)
    foreach(patch ${patches})
      string(STRIP "${patch}" patch)
      if(patch STREQUAL "" OR patch MATCHES "^#")
        continue()
      endif()
      execute_process(COMMAND "${VH_PATCH_EXECUTABLE}" -p1 --forward --batch --silent
          -i "debian/patches/${patch}"
        WORKING_DIRECTORY "${dir}" RESULT_VARIABLE failed OUTPUT_VARIABLE out ERROR_VARIABLE out)
      if(failed)
        message(FATAL_ERROR "${name}: debian/patches/${patch} does not apply:\n${out}")
      endif()
    endforeach()
  endif()
  file(WRITE "${stamp}" "${stamp_text}")
  set(${var} "${dir}" PARENT_SCOPE)
endfunction()
