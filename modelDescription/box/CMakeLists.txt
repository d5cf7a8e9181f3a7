# The Box FMU's modelDescription.xml (FMI 2.0) and modelDescription-fmi3.xml (FMI 3.0), generated
# from its variable table (fmu/box/box_variables.cpp); the checked-in copies here are what users
# read, and tests/cpp/box_fmu_test.cpp checks they are what the table gives.
add_executable(vh_write_box_model_description write_box_model_description.cpp)
target_link_libraries(vh_write_box_model_description PRIVATE vh_box_fmu)

add_custom_target(update_box_model_description
  COMMAND vh_write_box_model_description --fmi2 ${CMAKE_CURRENT_SOURCE_DIR}/modelDescription.xml
  COMMAND vh_write_box_model_description --fmi3 ${CMAKE_CURRENT_SOURCE_DIR}/modelDescription-fmi3.xml
  COMMENT "Writing modelDescription/box/modelDescription{,-fmi3}.xml from the box's table")
