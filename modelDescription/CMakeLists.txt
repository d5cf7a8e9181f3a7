# modelDescription.xml is generated from the variable table (fmu/variable_table.cpp) by this
# program; the checked-in copy here is what users read, and a test checks it is what the table
# gives (in the release build: the start values of the targets are computed in floating point).
add_executable(vh_write_model_description write_model_description.cpp)
target_link_libraries(vh_write_model_description PRIVATE vh_fmu_interface)

add_custom_target(update_model_description
  COMMAND vh_write_model_description ${VH_URDF} ${CMAKE_CURRENT_SOURCE_DIR}/modelDescription.xml
  COMMENT "Writing modelDescription/modelDescription.xml from the variable table")
