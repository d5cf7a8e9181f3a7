# The Box FMU: the box's variable table and instance on the shared FMI core (a static library the
# tests and the model description writer link too), the FMI 2.0 and FMI 3.0 binaries (Box.so,
# from the same glue as VirtualHuman.so) and the packed Box.fmu and Box-fmi3.fmu.
add_library(vh_box_fmu STATIC box_variables.cpp box_instance.cpp box_component.cpp)
target_include_directories(vh_box_fmu PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vh_box_fmu PUBLIC vh_fmu_core vh_box_model)
target_compile_definitions(vh_box_fmu PRIVATE VH_VERSION="${PROJECT_VERSION}")

vh_fmu_binary(Box Box ${CMAKE_SOURCE_DIR}/fmu/fmi2/fmi2_functions.cpp
  ${CMAKE_SOURCE_DIR}/fmu/fmi2/exported_symbols.map vh_box_fmu)
vh_fmu_binary(Box_fmi3 Box ${CMAKE_SOURCE_DIR}/fmu/fmi3/fmi3_functions.cpp
  ${CMAKE_SOURCE_DIR}/fmu/fmi3/exported_symbols.map vh_box_fmu)
# Both are Box.so (the modelIdentifier): the FMI 3.0 one in a directory of its own.
# (A DLL is a runtime artefact, with an import library beside it: those in fmi3/ too.)
set_target_properties(Box_fmi3 PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fmi3
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fmi3
  ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fmi3)

# Each FMU: modelDescription.xml from the table, the binary, the documentation (with the licenses
# of what the binary holds).
if(VH_FMU_BINARIES_ONLY)
  vh_binary_licenses(Box Box.fmu)
  vh_binary_licenses(Box_fmi3 Box-fmi3.fmu)
  return()
endif()
function(vh_box_fmu_package target binary fmu_file platform flag)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${target})
  vh_fmu_licenses(${binary} ${fmu_file} licenses)
  add_custom_command(OUTPUT ${fmu_file}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${dir} ${fmu_file}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}/binaries/${platform} ${dir}/documentation
    COMMAND vh_write_box_model_description ${flag} ${dir}/modelDescription.xml
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${binary}> ${dir}/binaries/${platform}/
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html
      ${dir}/documentation/index.html
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${licenses_DIR} ${dir}/documentation/licenses
    COMMAND cd ${dir} && zip -q -r -X ${fmu_file} modelDescription.xml binaries documentation
    DEPENDS ${binary} vh_write_box_model_description
      ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html ${licenses}
    COMMENT "Packing ${fmu_file}"
    VERBATIM)
  add_custom_target(${target} ALL DEPENDS ${fmu_file})
endfunction()

vh_box_fmu_package(Box_fmu Box ${CMAKE_BINARY_DIR}/fmu/Box.fmu linux64 --fmi2)
vh_box_fmu_package(Box_fmi3_fmu Box_fmi3 ${CMAKE_BINARY_DIR}/fmu/Box-fmi3.fmu x86_64-linux --fmi3)
