# The license texts an FMU carries in documentation/licenses/, one folder per component of what
# its binary holds, from the table of cmake/license_table.cmake: each component (a library, a
# toolchain's runtime, header-only code, the body data, this project) with its license, what is
# its code in a link map (archives, objects, targets of ours), and the files its text is taken
# from; each unit with the components its binaries link. The texts are copied, or cut out of a
# longer file, at build time from where they come (the source trees extracted from .cache/deps/,
# Debian's copyright files, the repository): none is written by hand here. Each FMU gets a
# manifest (build/licenses/<FMU>.json) from which tests/python/test_fmu_licenses.py checks its
# link map against the table and the packed FMU against both.
include_guard(GLOBAL)

# vh_license_component(<name> SPDX <license expression> KIND linked|header-only|data
#   [ARCHIVES <file name>...] [OBJECTS <file name>...] [TARGETS <target>...]
#   [TEXTS <file> <source>...] [EXCERPTS <file> <source> <first line> <last line>...])
# KIND linked: its code is in a link map, as the ARCHIVES and OBJECTS (file names) or the
# archives of the TARGETS; header-only and data: nothing in the map says so, the table does.
# TEXTS: <file> in the component's folder is a copy of <source>; EXCERPTS: <file> is the lines of
# <source> from the first that holds <first line> to the next that holds <last line>.
function(vh_license_component name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SPDX;KIND"
    "ARCHIVES;OBJECTS;TARGETS;TEXTS;EXCERPTS")
  if(NOT arg_KIND MATCHES "^(linked|header-only|data)$" OR NOT arg_SPDX)
    message(FATAL_ERROR "vh_license_component(${name}): SPDX and KIND linked|header-only|data")
  endif()
  list(LENGTH arg_TEXTS texts)
  list(LENGTH arg_EXCERPTS excerpts)
  math(EXPR texts_odd "${texts} % 2")
  math(EXPR excerpts_rest "${excerpts} % 4")
  if(texts_odd OR excerpts_rest OR (texts EQUAL 0 AND excerpts EQUAL 0))
    message(FATAL_ERROR "vh_license_component(${name}): TEXTS in pairs, EXCERPTS in fours, and "
      "at least one text")
  endif()
  set_property(GLOBAL APPEND PROPERTY VH_LICENSE_COMPONENTS ${name})
  foreach(key SPDX KIND ARCHIVES OBJECTS TARGETS TEXTS EXCERPTS)
    set_property(GLOBAL PROPERTY VH_LICENSE_${name}_${key} "${arg_${key}}")
  endforeach()
endfunction()

# vh_unit_license_components(<unit library> <component>...): what a unit's binaries hold besides
# this project and the toolchain's runtime (VH_TOOLCHAIN_LICENSE_COMPONENTS).
function(vh_unit_license_components unit)
  set_property(GLOBAL PROPERTY VH_LICENSE_UNIT_${unit} ${ARGN})
endfunction()

function(vh_license_property var name key)
  get_property(value GLOBAL PROPERTY VH_LICENSE_${name}_${key})
  set(${var} "${value}" PARENT_SCOPE)
endfunction()

# A JSON array of strings (none holds a quote or a backslash: file names and paths).
function(vh_json_array var)
  set(items "")
  foreach(item ${ARGN})
    list(APPEND items "\"${item}\"")
  endforeach()
  list(JOIN items ", " joined)
  set(${var} "[${joined}]" PARENT_SCOPE)
endfunction()

# The files of a component's folder, in the table's order.
function(vh_license_files var name)
  vh_license_property(texts ${name} TEXTS)
  vh_license_property(excerpts ${name} EXCERPTS)
  set(files "")
  while(texts)
    list(POP_FRONT texts file source)
    list(APPEND files ${name}/${file})
  endwhile()
  while(excerpts)
    list(POP_FRONT excerpts file source first last)
    list(APPEND files ${name}/${file})
  endwhile()
  set(${var} ${files} PARENT_SCOPE)
endfunction()

# vh_fmu_licenses(<binary target> <FMU file> <var>): stages the license folder of the FMU that
# packs <binary target> (a vh_fmu_binary, whose VH_UNIT property names its unit) at build time,
# writes the FMU's manifest, and sets <var> to the staged folder's stamp file, which the packing
# command depends on; the folder is <var>_DIR.
function(vh_fmu_licenses binary fmu_file var)
  get_target_property(unit ${binary} VH_UNIT)
  get_property(unit_components GLOBAL PROPERTY VH_LICENSE_UNIT_${unit})
  if(NOT unit_components)
    message(FATAL_ERROR "vh_fmu_licenses: no vh_unit_license_components(${unit} ...) in "
      "cmake/license_table.cmake")
  endif()
  set(components ${VH_PROJECT_LICENSE_COMPONENT} ${unit_components}
    ${VH_TOOLCHAIN_LICENSE_COMPONENTS})
  get_property(known GLOBAL PROPERTY VH_LICENSE_COMPONENTS)
  get_filename_component(fmu_name ${fmu_file} NAME)
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/${binary}-licenses")
  set(stamp "${dir}.stamp")
  set(list_file "${CMAKE_BINARY_DIR}/licenses/${fmu_name}.texts")

  # What the staging script copies: one line per text, "component|file|source[|first|last]".
  set(lines "")
  set(sources "")
  foreach(name ${components})
    if(NOT name IN_LIST known)
      message(FATAL_ERROR "vh_fmu_licenses(${binary}): ${name} is not in the license table")
    endif()
    vh_license_property(license ${name} SPDX)
    vh_license_property(texts ${name} TEXTS)
    vh_license_property(excerpts ${name} EXCERPTS)
    string(APPEND lines "component|${name}|${license}\n")
    while(texts)
      list(POP_FRONT texts file source)
      string(APPEND lines "text|${name}/${file}|${source}\n")
      list(APPEND sources ${source})
    endwhile()
    while(excerpts)
      list(POP_FRONT excerpts file source first last)
      string(APPEND lines "excerpt|${name}/${file}|${source}|${first}|${last}\n")
      list(APPEND sources ${source})
    endwhile()
  endforeach()
  file(GENERATE OUTPUT ${list_file} CONTENT "${lines}")
  list(REMOVE_DUPLICATES sources)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DLIST=${list_file} -DOUT=${dir} -DSTAMP=${stamp}
      -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DDEPS_DIR=${CMAKE_BINARY_DIR}/_deps -P ${CMAKE_SOURCE_DIR}/cmake/stage_license_texts.cmake
    DEPENDS ${list_file} ${sources} ${CMAKE_SOURCE_DIR}/cmake/stage_license_texts.cmake
    COMMENT "Staging the license texts of ${fmu_name}"
    VERBATIM)

  # The manifest: the FMU, its binary and link map, its components, and the whole table (so that
  # a test can tell an archive of a component the FMU does not list from one of no component).
  set(entries "")
  foreach(name ${known})
    vh_license_property(license ${name} SPDX)
    vh_license_property(kind ${name} KIND)
    vh_license_property(archives ${name} ARCHIVES)
    vh_license_property(objects ${name} OBJECTS)
    vh_license_property(targets ${name} TARGETS)
    foreach(target ${targets})
      list(APPEND archives "$<TARGET_FILE_NAME:${target}>")
    endforeach()
    vh_license_files(files ${name})
    vh_json_array(archives_json ${archives})
    vh_json_array(objects_json ${objects})
    vh_json_array(files_json ${files})
    list(APPEND entries "    \"${name}\": {\"license\": \"${license}\", \"kind\": \"${kind}\", \
\"archives\": ${archives_json}, \"objects\": ${objects_json}, \"files\": ${files_json}}")
  endforeach()
  list(JOIN entries ",\n" table_json)
  vh_json_array(components_json ${components})
  get_target_property(link_map ${binary} VH_LINK_MAP)
  file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/licenses/${fmu_name}.json" CONTENT "{
  \"fmu\": \"${fmu_file}\",
  \"binary\": \"$<TARGET_FILE:${binary}>\",
  \"link_map\": \"${link_map}\",
  \"components\": ${components_json},
  \"table\": {
${table_json}
  }
}
")
  set(${var} ${stamp} PARENT_SCOPE)
  set(${var}_DIR ${dir} PARENT_SCOPE)
endfunction()

# vh_binary_licenses(<binary target> <FMU name>): in a tree of one platform's binaries only
# (VH_FMU_BINARIES_ONLY), the license folder and manifest of what <binary target> holds, staged as
# part of the build, for scripts/pack_fmus.py to put into the FMU <FMU name> beside the binary.
function(vh_binary_licenses binary fmu_name)
  vh_fmu_licenses(${binary} ${CMAKE_BINARY_DIR}/${fmu_name} staged)
  add_custom_target(${binary}_licenses ALL DEPENDS ${staged})
endfunction()
