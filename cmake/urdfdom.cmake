# The URDF parser and what it needs, as static, position-independent libraries with hidden
# symbols, linked into every binary that loads a URDF: the FMU's shared library carries its own
# copies and needs nothing beyond glibc (Debian ships them as shared libraries only, which need the
# system's libstdc++.so.6 and libgcc_s.so.1). urdfdom 3.0.1 (urdfdom_model, the parser),
# console_bridge 1.0.1 (its log) and TinyXML 2.6.2 (its XML parser, which the loader also uses for
# its own checks), from Debian bookworm's source packages of exactly the versions of its binary
# packages: urdfdom 3.0.1-1, console-bridge 1.0.1+dfsg2-3, tinyxml 2.6.2-6+deb12u1
# (cmake/debian_source.cmake; nothing of them is in the repository). Of Debian's patches TinyXML's
# matter (TIXML_USE_STL forced in tinyxml.h, the entity encoding fix, two CVE fixes); urdfdom's and
# console_bridge's touch their tests only. The file lists are those that urdfdom's and
# console_bridge's CMakeLists.txt and TinyXML's debian/rules build. urdfdom_headers (header-only)
# comes from Debian's liburdfdom-headers-dev.
include(${CMAKE_SOURCE_DIR}/cmake/debian_source.cmake)

vh_debian_source(tinyxml_root tinyxml-2.6.2-6+deb12u1
  tinyxml_2.6.2.orig.tar.gz 15bdfdcec58a7da30adc87ac2b078e4417dbe5392f3afb719f9ba6d062645593
  tinyxml_2.6.2-6+deb12u1.debian.tar.xz
  577ca162ec4db57e0be5f64a8e4813a72dcdab928ef690585f3300387262df78)
vh_debian_source(console_bridge_root console-bridge-1.0.1+dfsg2-3
  console-bridge_1.0.1+dfsg2.orig.tar.xz
  d5ae857cd3bb3d6f6715a4d7a18ced55540ca9ad864e80a8c8258dba12ccf659
  console-bridge_1.0.1+dfsg2-3.debian.tar.xz
  9c527d787b3219fff919fbb0827d602a2a3865145104ab878ebf8be1ffe75b1b)
vh_debian_source(urdfdom_root urdfdom-3.0.1-1
  urdfdom_3.0.1.orig.tar.xz 1483b56c22c40ffd2e083fb74fbf02716ec7790f6ea692ad26d476fe776f2aac
  urdfdom_3.0.1-1.debian.tar.xz 3652a2ad85a39fc9c97f368a377c1690333f38e599d3c3eaedf46c50ba55790d)

# Its headers are in /usr/include, which a cross compiler must not search (the host's C library
# is there): they are copied into the build tree, whose copy every build includes.
find_package(urdfdom_headers 1.0 REQUIRED CONFIG)
set(urdfdom_headers_copy "${CMAKE_BINARY_DIR}/_deps/urdfdom_headers-include")
foreach(folder urdf_exception urdf_model urdf_model_state urdf_sensor urdf_world)
  file(COPY "${urdfdom_headers_INCLUDE_DIRS}/${folder}" DESTINATION "${urdfdom_headers_copy}")
endforeach()

# Their code, their warnings: not shown (-w), so not errors in our -Werror build; their headers
# are system headers for our code. Hidden symbols: the libraries mark their API with
# visibility("default") unless told that they are static (URDFDOM_STATIC,
# CONSOLE_BRIDGE_STATIC_DEFINE); TinyXML marks nothing.
function(vh_third_party_library target)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(${target} PRIVATE -w)
endfunction()

# TinyXML: the three objects of debian/rules (tinystr.cpp is empty with TIXML_USE_STL).
add_library(vh_tinyxml STATIC ${tinyxml_root}/tinyxml.cpp ${tinyxml_root}/tinyxmlparser.cpp
  ${tinyxml_root}/tinyxmlerror.cpp)
target_include_directories(vh_tinyxml SYSTEM PUBLIC ${tinyxml_root})
target_compile_definitions(vh_tinyxml PUBLIC TIXML_USE_STL)
vh_third_party_library(vh_tinyxml)

# console_bridge: console.cpp, and the export header its CMakeLists.txt generates.
include(GenerateExportHeader)
add_library(vh_console_bridge STATIC ${console_bridge_root}/src/console.cpp)
set(console_bridge_generated "${CMAKE_BINARY_DIR}/_deps/console-bridge-include")
generate_export_header(vh_console_bridge BASE_NAME console_bridge
  EXPORT_MACRO_NAME CONSOLE_BRIDGE_DLLAPI
  EXPORT_FILE_NAME ${console_bridge_generated}/console_bridge_export.h)
target_include_directories(vh_console_bridge SYSTEM PUBLIC ${console_bridge_root}/include
  ${console_bridge_generated})
target_compile_definitions(vh_console_bridge PUBLIC CONSOLE_BRIDGE_STATIC_DEFINE)
vh_third_party_library(vh_console_bridge)

# urdfdom_model: the sources of that library in urdf_parser/CMakeLists.txt.
set(urdfdom_sources)
foreach(name pose model link joint)
  list(APPEND urdfdom_sources "${urdfdom_root}/urdf_parser/src/${name}.cpp")
endforeach()
add_library(vh_urdfdom_model STATIC ${urdfdom_sources})
target_include_directories(vh_urdfdom_model SYSTEM PUBLIC ${urdfdom_root}/urdf_parser/include
  ${urdfdom_headers_copy})
target_compile_definitions(vh_urdfdom_model PUBLIC URDFDOM_STATIC)
target_link_libraries(vh_urdfdom_model PUBLIC vh_tinyxml PRIVATE vh_console_bridge)
vh_third_party_library(vh_urdfdom_model)
