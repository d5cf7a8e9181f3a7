# The FMI fuzzer: the FMI functions linked in (fmu/fmi2_functions.cpp with the FMU's own code,
# so that the sanitizer build covers them), or the packed FMU's binary through --binary.
add_executable(vh_fmi_fuzzer
  fmi_fuzzer.cpp
  fmi_functions.cpp
  log_sink.cpp
  model_description.cpp
  oracle.cpp
  ops_lifecycle.cpp
  ops_states.cpp
  ops_values.cpp
  runner.cpp
  sequence.cpp
  session.cpp
  urdf_files.cpp
  values.cpp
  ${CMAKE_SOURCE_DIR}/fmu/fmi2_functions.cpp)
target_link_libraries(vh_fmi_fuzzer PRIVATE vh_fmu_interface ${CMAKE_DL_LIBS})
# The oracle reads what the build generates: the packed FMU's modelDescription.xml.
add_dependencies(vh_fmi_fuzzer VirtualHuman_fmu)
