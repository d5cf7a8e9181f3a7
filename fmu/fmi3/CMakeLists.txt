# The FMI 3.0 layer: the shared library (binaries/x86_64-linux/VirtualHuman.so, the
# modelIdentifier as for FMI 2.0) and the packed VirtualHuman-fmi3.fmu, next to VirtualHuman.fmu.
vh_fmu_binary(VirtualHuman_fmi3 VirtualHuman ${CMAKE_CURRENT_SOURCE_DIR}/fmi3_functions.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.map vh_fmu_interface)

if(VH_FMU_BINARIES_ONLY)
  vh_binary_licenses(VirtualHuman_fmi3 VirtualHuman-fmi3.fmu)
  return()
endif()
set(fmu3_dir ${CMAKE_CURRENT_BINARY_DIR}/VirtualHuman)
set(fmu3_file ${CMAKE_BINARY_DIR}/fmu/VirtualHuman-fmi3.fmu)
set(fmu3_binaries ${fmu3_dir}/binaries/x86_64-linux)
vh_fmu_licenses(VirtualHuman_fmi3 ${fmu3_file} licenses)
add_custom_command(OUTPUT ${fmu3_file}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${fmu3_dir} ${fmu3_file}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fmu3_binaries} ${fmu3_dir}/resources
    ${fmu3_dir}/documentation
  COMMAND vh_write_model_description --fmi3 ${VH_URDF} ${fmu3_dir}/modelDescription.xml
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:VirtualHuman_fmi3> ${fmu3_binaries}/
  COMMAND ${CMAKE_COMMAND} -E copy ${VH_URDF} ${fmu3_dir}/resources/virtual_human.urdf
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/fmu/documentation/index.html
    ${fmu3_dir}/documentation/index.html
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${licenses_DIR} ${fmu3_dir}/documentation/licenses
  COMMAND cd ${fmu3_dir} && zip -q -r -X ${fmu3_file} modelDescription.xml binaries resources
    documentation
  DEPENDS VirtualHuman_fmi3 vh_write_model_description ${VH_URDF}
    ${CMAKE_SOURCE_DIR}/fmu/documentation/index.html ${licenses}
  COMMENT "Packing VirtualHuman-fmi3.fmu"
  VERBATIM)
add_custom_target(VirtualHuman_fmi3_fmu ALL DEPENDS ${fmu3_file})
