# The FMI core every unit shares (core/: state machine, logging, FMU states); the body's unit on
# it: the variable table and the instance (a static library the tests and the model description
# writer link too); then the FMI 2.0 layer: the shared library VirtualHuman.so and the packed
# FMU; the FMI 3.0 layer: fmi3/CMakeLists.txt; the box, a second unit: box/CMakeLists.txt.
add_library(vh_fmu_core STATIC core/component.cpp core/model_description_text.cpp
  core/native_path.cpp)
target_include_directories(vh_fmu_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vh_fmu_core PUBLIC vh_snapshot)

# The table is built area by area (variables/, one file each; variables/areas.hpp says the order).
add_library(vh_fmu_interface STATIC variable_table.cpp
  variables/table_builder.cpp
  variables/task_parameters.cpp variables/levels.cpp variables/plant_parameters.cpp
  variables/run_parameters.cpp variables/body_parameters.cpp
  variables/target_inputs.cpp
  variables/task_outputs.cpp variables/energy_outputs.cpp variables/constraint_outputs.cpp
  variables/qp_outputs.cpp variables/state_outputs.cpp variables/contact_outputs.cpp
  variables/status_outputs.cpp variables/interaction_ports.cpp
  model_description_parts.cpp model_description_fmi2.cpp model_description_fmi3.cpp
  instance.cpp instance_values.cpp body_component.cpp)
target_include_directories(vh_fmu_interface PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vh_fmu_interface PUBLIC vh_model vh_fmu_core)
target_compile_definitions(vh_fmu_interface PRIVATE VH_VERSION="${PROJECT_VERSION}")

# A binary of one FMI layer for one unit (its library, which defines instantiateComponent): only
# that version's functions are exported (its symbol map).
# Everything else is linked in and hidden: the C++ runtime (libstdc++ and libgcc with g++, LLVM's
# libc++ with Zig's clang), SUNDIALS, DAQP, NLopt, urdfdom, console_bridge and TinyXML (static; see
# cmake/), so that the binary needs nothing beyond glibc and an FMU ships no other library.
# runtime_release.cpp frees the static libstdc++'s emergency exception pool when the library is
# unloaded. The linker writes a link map (<target>.map: every archive member and object the binary
# holds), which tests/python/test_fmu_licenses.py checks against the license table
# (cmake/license_table.cmake: <unit> names the unit's components there).
function(vh_fmu_binary target output_name glue symbol_map unit)
  add_library(${target} SHARED ${glue})
  target_link_libraries(${target} PRIVATE ${unit})
  # Zig's linker writes no map: the license table's list of its runtime stands for it there.
  set(link_map "")
  if(VH_ZIG)
    # Zig keeps the debug information of its runtime (~90 MB): the shipped binary is stripped.
    target_link_options(${target} PRIVATE -s)
  else()
    set(link_map ${CMAKE_CURRENT_BINARY_DIR}/${target}.map)
    target_link_options(${target} PRIVATE -Wl,-Map=${link_map})
  endif()
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME ${output_name}
    LINK_DEPENDS ${symbol_map} VH_UNIT ${unit} VH_LINK_MAP "${link_map}")
  if(WIN32)
    # A DLL exports what fmi{2,3}_abi.h marks __declspec(dllexport), nothing else; Zig links the
    # C++ runtime (LLVM's libc++) and mingw-w64's C runtime statically.
    return()
  endif()
  # The symbol map leaves only the FMI functions global; --exclude-libs (GNU ld) also keeps the
  # archives' own symbols out of the table of exports, which Zig's linker does not take.
  target_link_options(${target} PRIVATE -Wl,--version-script=${symbol_map}
    $<$<NOT:$<BOOL:${VH_ZIG}>>:-Wl,--exclude-libs,ALL>)
  if(VH_SANITIZE)
    return()
  endif()
  target_link_options(${target} PRIVATE -Wl,--no-undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # libstdc++'s own vtables refer to __cxa_pure_virtual weakly, which alone would leave it for a
    # host's C++ runtime to supply: --undefined links libstdc++'s definition in (hidden) as well.
    target_sources(${target} PRIVATE ${CMAKE_SOURCE_DIR}/fmu/runtime_release.cpp)
    target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc
      -Wl,--undefined=__cxa_pure_virtual)
  endif()
endfunction()

vh_fmu_binary(VirtualHuman VirtualHuman fmi2/fmi2_functions.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fmi2/exported_symbols.map vh_fmu_interface)

if(VH_FMU_BINARIES_ONLY)
  vh_binary_licenses(VirtualHuman VirtualHuman.fmu)
else()
set(fmu_dir ${CMAKE_CURRENT_BINARY_DIR}/VirtualHuman)
set(fmu_file ${CMAKE_CURRENT_BINARY_DIR}/VirtualHuman.fmu)
vh_fmu_licenses(VirtualHuman ${fmu_file} licenses)
add_custom_command(OUTPUT ${fmu_file}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${fmu_dir} ${fmu_file}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fmu_dir}/binaries/linux64 ${fmu_dir}/resources
    ${fmu_dir}/documentation
  COMMAND vh_write_model_description ${VH_URDF} ${fmu_dir}/modelDescription.xml
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:VirtualHuman> ${fmu_dir}/binaries/linux64/
  COMMAND ${CMAKE_COMMAND} -E copy ${VH_URDF} ${fmu_dir}/resources/virtual_human.urdf
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html
    ${fmu_dir}/documentation/index.html
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${licenses_DIR} ${fmu_dir}/documentation/licenses
  COMMAND cd ${fmu_dir} && zip -q -r -X ${fmu_file} modelDescription.xml binaries resources
    documentation
  DEPENDS VirtualHuman vh_write_model_description ${VH_URDF}
    ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html ${licenses}
  COMMENT "Packing VirtualHuman.fmu"
  VERBATIM)
add_custom_target(VirtualHuman_fmu ALL DEPENDS ${fmu_file})

endif()

# The FMI 3.0 FMU, from the same core and the shipped libraries above.
add_subdirectory(fmi3)
# The box carried in both hands, the body's partner FMU, on the same core and glue.
add_subdirectory(box)
