# build/ssp/lift.ssp, the lift system (body + box), written by make_lift_ssp.py from the two
# FMUs this build makes: `cmake --build build --target lift_ssp`. Not part of `all` (it needs
# the project's Python venv, .venv, with fmpy and lxml; scripts/setup.sh makes it), and only
# where the build has the Box FMU. The tests write their own copy (tests/python/test_cosim.py).
if(TARGET Box_fmu AND TARGET VirtualHuman_fmu)
  set(vh_python "${CMAKE_SOURCE_DIR}/.venv/bin/python")
  set(lift_ssp "${CMAKE_BINARY_DIR}/ssp/lift.ssp")
  add_custom_command(OUTPUT ${lift_ssp}
    COMMAND ${vh_python} ${CMAKE_CURRENT_SOURCE_DIR}/make_lift_ssp.py
      --body ${CMAKE_BINARY_DIR}/fmu/VirtualHuman.fmu --box ${CMAKE_BINARY_DIR}/fmu/Box.fmu
      --out ${lift_ssp}
    DEPENDS VirtualHuman_fmu Box_fmu ${CMAKE_BINARY_DIR}/fmu/VirtualHuman.fmu
      ${CMAKE_BINARY_DIR}/fmu/Box.fmu ${CMAKE_CURRENT_SOURCE_DIR}/make_lift_ssp.py
      ${CMAKE_SOURCE_DIR}/examples/vhfmu/lift.py ${CMAKE_SOURCE_DIR}/examples/vhfmu/ssd_write.py
    COMMENT "Writing ${lift_ssp}"
    VERBATIM)
  add_custom_target(lift_ssp DEPENDS ${lift_ssp})
endif()
