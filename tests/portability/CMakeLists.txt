# The C loader that tests/python/test_portability.py runs inside a Debian root without a C++
# runtime: C99 and glibc only, so that what fails to load there is the FMU, never the loader.
add_executable(vh_fmu_loader fmu_loader.c)
set_target_properties(vh_fmu_loader PROPERTIES OUTPUT_NAME fmu_loader C_STANDARD 99
  C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(vh_fmu_loader PRIVATE ${CMAKE_SOURCE_DIR})  # fmu/fmi2/fmi2_abi.h
target_link_libraries(vh_fmu_loader PRIVATE ${CMAKE_DL_LIBS} m)
