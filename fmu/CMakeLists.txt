# The FMI 2.0 layer: the variable table and the instance (a static library the tests and the
# model description writer share), the shared library VirtualHuman.so, and the packed FMU.
add_library(vh_fmu_interface STATIC variable_table.cpp instance.cpp)
target_include_directories(vh_fmu_interface PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vh_fmu_interface PUBLIC vh_model)
target_compile_definitions(vh_fmu_interface PRIVATE VH_VERSION="${PROJECT_VERSION}")

add_library(VirtualHuman SHARED fmi2_functions.cpp)
target_link_libraries(VirtualHuman PRIVATE vh_fmu_interface)
set_target_properties(VirtualHuman PROPERTIES PREFIX "" OUTPUT_NAME VirtualHuman
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.map
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
# Only the fmi2* functions are exported. Linked in and hidden: the C++ runtime (libstdc++,
# libgcc), SUNDIALS, DAQP, urdfdom, console_bridge and TinyXML (static, cmake/urdfdom.cmake), so
# that the binary needs nothing beyond glibc and NLopt. NLopt's shared library, which needs only
# glibc, is shipped next to the binary and found through RPATH $ORIGIN.
target_link_options(VirtualHuman PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.map
  -Wl,--exclude-libs,ALL -Wl,--disable-new-dtags)
if(NOT VH_SANITIZE)
  target_link_options(VirtualHuman PRIVATE -static-libstdc++ -static-libgcc -Wl,--no-undefined)
endif()

# The shared library the binary needs besides glibc, from the -dev package's runtime files
# (Debian has no static NLopt).
set(VH_SHIPPED_LIBRARIES libnlopt.so.0)
set(fmu_dir ${CMAKE_CURRENT_BINARY_DIR}/VirtualHuman)
set(fmu_file ${CMAKE_CURRENT_BINARY_DIR}/VirtualHuman.fmu)
set(copy_libraries)
foreach(library ${VH_SHIPPED_LIBRARIES})
  find_file(VH_LIB_${library} ${library} PATHS /usr/lib/x86_64-linux-gnu /usr/lib REQUIRED
    NO_DEFAULT_PATH)
  list(APPEND copy_libraries COMMAND ${CMAKE_COMMAND} -E copy ${VH_LIB_${library}}
    ${fmu_dir}/binaries/linux64/${library})
endforeach()
add_custom_command(OUTPUT ${fmu_file}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${fmu_dir} ${fmu_file}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fmu_dir}/binaries/linux64 ${fmu_dir}/resources
    ${fmu_dir}/documentation
  COMMAND vh_write_model_description ${VH_URDF} ${fmu_dir}/modelDescription.xml
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:VirtualHuman> ${fmu_dir}/binaries/linux64/
  ${copy_libraries}
  COMMAND ${CMAKE_COMMAND} -E copy ${VH_URDF} ${fmu_dir}/resources/virtual_human.urdf
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html
    ${fmu_dir}/documentation/index.html
  COMMAND cd ${fmu_dir} && zip -q -r -X ${fmu_file} modelDescription.xml binaries resources
    documentation
  DEPENDS VirtualHuman vh_write_model_description ${VH_URDF}
    ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html
  COMMENT "Packing VirtualHuman.fmu"
  VERBATIM)
add_custom_target(VirtualHuman_fmu ALL DEPENDS ${fmu_file})
