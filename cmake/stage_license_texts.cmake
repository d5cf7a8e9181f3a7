# cmake -DLIST=<file> -DOUT=<dir> -DSTAMP=<file> -DSOURCE_DIR=<repository> -DDEPS_DIR=<build>/_deps
#   -P stage_license_texts.cmake: fills <dir> with the
# license texts that <file> lists (written by vh_fmu_licenses, cmake/licenses.cmake), verbatim:
#   component|<name>|<license>                 a component, for the index README.txt
#   text|<file>|<source>                       <file> is a copy of <source>
#   excerpt|<file>|<source>|<first>|<last>     <file> is the lines of <source> from the first that
#                                              holds <first> to the next that holds <last>
# and writes README.txt, the index: each component, its license and where each text came from
# (paths in the repository and in the extracted source packages relative, not this machine's).
# A source that is missing, or an excerpt whose lines are not found, fails the build: an FMU is
# never packed with a license text short.
cmake_minimum_required(VERSION 3.22)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
file(STRINGS "${LIST}" entries)
set(index "The licenses of what this FMU's binary holds, one folder per component, each file \
with where it was copied from: the repository, a source package (Debian's, or DAQP's sdist from \
PyPI) as extracted for the build, or the Debian system the FMU was built on.\n")
foreach(entry IN LISTS entries)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 kind)
  list(GET fields 1 file)
  if(kind STREQUAL "component")
    list(GET fields 2 license)
    string(APPEND index "\n${file}/ (${license}):\n")
    continue()
  endif()
  list(GET fields 2 source)
  if(NOT EXISTS "${source}")
    message(FATAL_ERROR "license text ${file}: ${source} is missing")
  endif()
  string(REPLACE "${DEPS_DIR}/" "" origin "${source}")
  string(REPLACE "${SOURCE_DIR}/" "" origin "${origin}")
  get_filename_component(folder "${OUT}/${file}" DIRECTORY)
  file(MAKE_DIRECTORY "${folder}")
  if(kind STREQUAL "text")
    file(COPY_FILE "${source}" "${OUT}/${file}")
    string(APPEND index "  ${file}: ${origin}\n")
  else()
    list(GET fields 3 first)
    list(GET fields 4 last)
    # Lines as they are (no ; or [ ] handling: read as one string, split at newlines by index).
    file(READ "${source}" content)
    string(FIND "${content}" "${first}" begin)
    if(begin LESS 0)
      message(FATAL_ERROR "license text ${file}: no '${first}' in ${source}")
    endif()
    string(SUBSTRING "${content}" 0 ${begin} before)
    string(FIND "${before}" "\n" line_start REVERSE)
    math(EXPR line_start "${line_start} + 1")
    string(SUBSTRING "${content}" ${line_start} -1 rest)
    string(FIND "${rest}" "${last}" end)
    if(end LESS 0)
      message(FATAL_ERROR "license text ${file}: no '${last}' after '${first}' in ${source}")
    endif()
    string(LENGTH "${last}" last_length)
    math(EXPR end "${end} + ${last_length}")
    string(SUBSTRING "${rest}" ${end} -1 tail)
    string(FIND "${tail}" "\n" line_end)
    if(line_end LESS 0)
      string(LENGTH "${tail}" line_end)
    endif()
    math(EXPR end "${end} + ${line_end}")
    string(SUBSTRING "${rest}" 0 ${end} excerpt)
    file(WRITE "${OUT}/${file}" "${excerpt}\n")
    string(APPEND index "  ${file}: ${origin}, the lines from '${first}' to '${last}'\n")
  endif()
endforeach()
file(WRITE "${OUT}/README.txt" "${index}")
file(TOUCH "${STAMP}")
