# The FMI fuzzer: the FMI 2.0 and 3.0 functions linked in (fmu/fmi2/fmi2_functions.cpp and
# fmu/fmi3/fmi3_functions.cpp with the FMU's own code, so that the sanitizer build covers them),
# or the packed FMU's binary through --binary; --fmi3 fuzzes FMI 3.0.
add_executable(vh_fmi_fuzzer
  fmi_fuzzer.cpp
  fmi_functions.cpp
  log_sink.cpp
  model_description.cpp
  oracle.cpp
  ops_lifecycle.cpp
  ops_states.cpp
  ops_values.cpp
  ops3_lifecycle.cpp
  runner.cpp
  sequence.cpp
  sequence3.cpp
  session.cpp
  session3.cpp
  urdf_files.cpp
  values.cpp
  ${CMAKE_SOURCE_DIR}/fmu/fmi2/fmi2_functions.cpp
  ${CMAKE_SOURCE_DIR}/fmu/fmi3/fmi3_functions.cpp)
target_link_libraries(vh_fmi_fuzzer PRIVATE vh_fmu_interface ${CMAKE_DL_LIBS})
# The oracle reads what the build generates: the packed FMU's modelDescription.xml.
add_dependencies(vh_fmi_fuzzer VirtualHuman_fmu Box_fmu VirtualHuman_fmi3_fmu Box_fmi3_fmu)

# The fixed-seed share CI runs (scripts/test.sh: ctest in both trees), each entry at most 20 s
# in the release tree, 45 s under ASan + UBSan (2 jobs):
# - release: FMI 2.0 sequences 1-2000 linked in, 2001-2500 through the packed FMU's binary,
#   1-1000 through the box's; FMI 3.0 sequences 1-600 through the body's packed binary, 1-1000
#   through the box's;
# - ASan + UBSan (a sequence about 10 times slower): FMI 2.0 sequences 1-140, FMI 3.0 1-120,
#   both linked in.
# A failure prints the command that replays its seed. The long run (1e5 sequences on each
# interface): tests/fuzz/long_run.
set(fuzz_fmu ${CMAKE_BINARY_DIR}/fmu/VirtualHuman)
set(fuzz_fmu3 ${CMAKE_BINARY_DIR}/fmu/fmi3/VirtualHuman)
set(fuzz_arguments --model-description ${fuzz_fmu}/modelDescription.xml
  --resources ${fuzz_fmu}/resources --jobs 2)  # hang after 20 s (120 s under the sanitizers)
set(fuzz3_arguments --fmi3 --model-description ${fuzz_fmu3}/modelDescription.xml
  --resources ${fuzz_fmu3}/resources --jobs 2)
if(VH_SANITIZE)
  add_test(NAME Fuzz.FixedSeeds COMMAND vh_fmi_fuzzer ${fuzz_arguments} --seed 1 --sequences 140
    --out ${CMAKE_CURRENT_BINARY_DIR}/out-fixed --replay "tests/fuzz/run --sanitize")
  add_test(NAME Fuzz.Fmi3FixedSeeds COMMAND vh_fmi_fuzzer ${fuzz3_arguments} --seed 1
    --sequences 120 --out ${CMAKE_CURRENT_BINARY_DIR}/out-fixed3
    --replay "tests/fuzz/run --sanitize --fmi3")
else()
  add_test(NAME Fuzz.FixedSeeds COMMAND vh_fmi_fuzzer ${fuzz_arguments} --seed 1 --sequences 2000
    --out ${CMAKE_CURRENT_BINARY_DIR}/out-fixed --replay "tests/fuzz/run")
  add_test(NAME Fuzz.ProductBinary COMMAND vh_fmi_fuzzer ${fuzz_arguments}
    --binary ${fuzz_fmu}/binaries/linux64/VirtualHuman.so --seed 2001 --sequences 500
    --out ${CMAKE_CURRENT_BINARY_DIR}/out-product --replay "tests/fuzz/run --product")
  add_test(NAME Fuzz.Fmi3ProductBinary COMMAND vh_fmi_fuzzer ${fuzz3_arguments}
    --binary ${fuzz_fmu3}/binaries/x86_64-linux/VirtualHuman.so --seed 1 --sequences 600
    --out ${CMAKE_CURRENT_BINARY_DIR}/out-product3 --replay "tests/fuzz/run --product --fmi3")
  # The Box FMU's packed binaries, by the same oracles (about 5 ms a sequence).
  set(box_fmu ${CMAKE_BINARY_DIR}/fmu/box/Box_fmu)
  set(box_fmu3 ${CMAKE_BINARY_DIR}/fmu/box/Box_fmi3_fmu)
  add_test(NAME Fuzz.BoxBinary COMMAND vh_fmi_fuzzer
    --model-description ${box_fmu}/modelDescription.xml --resources ${CMAKE_SOURCE_DIR}/model/urdf
    --binary ${box_fmu}/binaries/linux64/Box.so --jobs 2 --seed 1 --sequences 1000
    --out ${CMAKE_CURRENT_BINARY_DIR}/out-box --replay "tests/fuzz/run --box")
  add_test(NAME Fuzz.Fmi3BoxBinary COMMAND vh_fmi_fuzzer --fmi3
    --model-description ${box_fmu3}/modelDescription.xml --resources ${CMAKE_SOURCE_DIR}/model/urdf
    --binary ${box_fmu3}/binaries/x86_64-linux/Box.so --jobs 2 --seed 1 --sequences 1000
    --out ${CMAKE_CURRENT_BINARY_DIR}/out-box3 --replay "tests/fuzz/run --box --fmi3")
  set_tests_properties(Fuzz.ProductBinary Fuzz.Fmi3ProductBinary Fuzz.BoxBinary
    Fuzz.Fmi3BoxBinary PROPERTIES PROCESSORS 2 TIMEOUT 300)
endif()
set_tests_properties(Fuzz.FixedSeeds PROPERTIES PROCESSORS 2 TIMEOUT 300)
if(VH_SANITIZE)
  set_tests_properties(Fuzz.Fmi3FixedSeeds PROPERTIES PROCESSORS 2 TIMEOUT 300)
endif()
