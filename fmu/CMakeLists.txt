# The core both FMI layers share: the variable table and the instance (a static library the
# tests and the model description writer link too); then the FMI 2.0 layer: the shared library
# VirtualHuman.so and the packed FMU; the FMI 3.0 layer: fmi3/CMakeLists.txt.
add_library(vh_fmu_interface STATIC variable_table.cpp model_description_fmi3.cpp instance.cpp
  instance_values.cpp)
target_include_directories(vh_fmu_interface PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vh_fmu_interface PUBLIC vh_model)
target_compile_definitions(vh_fmu_interface PRIVATE VH_VERSION="${PROJECT_VERSION}")

add_library(VirtualHuman SHARED fmi2/fmi2_functions.cpp)
target_link_libraries(VirtualHuman PRIVATE vh_fmu_interface)
set_target_properties(VirtualHuman PROPERTIES PREFIX "" OUTPUT_NAME VirtualHuman
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fmi2/exported_symbols.map
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
# Only the fmi2* functions are exported; the C++ runtime and SUNDIALS (static) are linked in and
# hidden; the shared libraries of NLopt and urdfdom are shipped next to the binary and found
# through RPATH $ORIGIN (DT_RPATH, which also serves their own dependencies).
target_link_options(VirtualHuman PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fmi2/exported_symbols.map
  -Wl,--exclude-libs,ALL -Wl,--disable-new-dtags)
if(NOT VH_SANITIZE)
  target_link_options(VirtualHuman PRIVATE -static-libstdc++ -static-libgcc -Wl,--no-undefined)
endif()

# The shared libraries the binary needs besides glibc, from the -dev packages' runtime files.
set(VH_SHIPPED_LIBRARIES libnlopt.so.0 liburdfdom_model.so.3.0 libconsole_bridge.so.1.0
  libtinyxml.so.2.6.2)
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

# The FMI 3.0 FMU, from the same core and the shipped libraries above.
add_subdirectory(fmi3)
