# The FMI 2.0 layer: the variable table and the instance (a static library the tests and the
# model description writer share), the shared library VirtualHuman.so, and the packed FMU.
add_library(vh_fmu_interface STATIC variable_table.cpp instance.cpp)
target_include_directories(vh_fmu_interface PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vh_fmu_interface PUBLIC vh_model)
target_compile_definitions(vh_fmu_interface PRIVATE VH_VERSION="${PROJECT_VERSION}")

add_library(VirtualHuman SHARED fmi2_functions.cpp runtime_release.cpp)
target_link_libraries(VirtualHuman PRIVATE vh_fmu_interface)
set_target_properties(VirtualHuman PROPERTIES PREFIX "" OUTPUT_NAME VirtualHuman
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.map)
# Only the fmi2* functions are exported. Everything else is linked in and hidden: the C++ runtime
# (libstdc++, libgcc), SUNDIALS, DAQP, NLopt, urdfdom, console_bridge and TinyXML (static; see
# cmake/), so that the binary needs nothing beyond glibc and the FMU ships no other library.
# runtime_release.cpp frees the static C++ runtime's emergency exception pool when the library is
# unloaded.
target_link_options(VirtualHuman PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.map -Wl,--exclude-libs,ALL)
if(NOT VH_SANITIZE)
  # libstdc++'s own vtables refer to __cxa_pure_virtual weakly, which alone would leave it for a
  # host's C++ runtime to supply: --undefined links libstdc++'s definition in (hidden) as well.
  target_link_options(VirtualHuman PRIVATE -static-libstdc++ -static-libgcc -Wl,--no-undefined
    -Wl,--undefined=__cxa_pure_virtual)
endif()

set(fmu_dir ${CMAKE_CURRENT_BINARY_DIR}/VirtualHuman)
set(fmu_file ${CMAKE_CURRENT_BINARY_DIR}/VirtualHuman.fmu)
add_custom_command(OUTPUT ${fmu_file}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${fmu_dir} ${fmu_file}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fmu_dir}/binaries/linux64 ${fmu_dir}/resources
    ${fmu_dir}/documentation
  COMMAND vh_write_model_description ${VH_URDF} ${fmu_dir}/modelDescription.xml
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:VirtualHuman> ${fmu_dir}/binaries/linux64/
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
