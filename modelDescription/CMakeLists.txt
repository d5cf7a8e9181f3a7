# modelDescription.xml (FMI 2.0) and modelDescription-fmi3.xml (FMI 3.0) are generated from the
# variable table (fmu/variable_table.cpp, fmu/variables/) by this program; the checked-in copies
# here are what users read, and tests check they are what the table gives (in the release build: the start values of the targets are computed in floating point).
add_executable(vh_write_model_description write_model_description.cpp)
target_link_libraries(vh_write_model_description PRIVATE vh_fmu_interface)

add_custom_target(update_model_description
  COMMAND vh_write_model_description ${VH_URDF} ${CMAKE_CURRENT_SOURCE_DIR}/modelDescription.xml
  COMMAND vh_write_model_description --fmi3 ${VH_URDF}
    ${CMAKE_CURRENT_SOURCE_DIR}/modelDescription-fmi3.xml
  COMMENT "Writing modelDescription/modelDescription{,-fmi3}.xml from the variable table")
add_subdirectory(box)
