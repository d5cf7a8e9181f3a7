add_executable(vh_unit_tests
  urdf_model_test.cpp
  urdf_errors_test.cpp
  spatial_test.cpp
  dynamics_identities_test.cpp
  kinematics_test.cpp
  plant_test.cpp
  plant_newton_test.cpp
  balance_monitor_test.cpp
  controller_test.cpp
  cvode_integrator_test.cpp
  least_distance_qp_test.cpp
  convex_polygon_test.cpp
  support_region_test.cpp
  closed_loop_state_test.cpp
  paper_reference_test.cpp
  extended_bound_test.cpp
  interaction_test.cpp
  external_work_bound_test.cpp
  contact_geometry_test.cpp
)
target_link_libraries(vh_unit_tests PRIVATE vh_model vh_solver vh_contact_geometry GTest::gtest_main)
target_compile_definitions(vh_unit_tests PRIVATE VH_DEFAULT_URDF="${VH_URDF}"
  VH_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
gtest_discover_tests(vh_unit_tests DISCOVERY_TIMEOUT 60)

# malloc is interposed there, which the sanitizers do themselves.
if(NOT VH_SANITIZE)
  add_executable(vh_allocation_tests allocation_test.cpp)
  target_link_libraries(vh_allocation_tests PRIVATE vh_model vh_solver vh_contact_geometry
    GTest::gtest_main)
  target_compile_definitions(vh_allocation_tests PRIVATE VH_DEFAULT_URDF="${VH_URDF}")
  gtest_discover_tests(vh_allocation_tests DISCOVERY_TIMEOUT 60)
endif()

# The FMI 2.0 and 3.0 functions with the FMU's own code, linked in (sanitizers cover them in
# that build).
add_executable(vh_fmu_api_tests fmu_api_test.cpp fmu_robustness_test.cpp fmu3_api_test.cpp
  ${CMAKE_SOURCE_DIR}/fmu/fmi2/fmi2_functions.cpp ${CMAKE_SOURCE_DIR}/fmu/fmi3/fmi3_functions.cpp)
target_link_libraries(vh_fmu_api_tests PRIVATE vh_fmu_interface GTest::gtest_main)
target_compile_definitions(vh_fmu_api_tests PRIVATE
  VH_URDF_DIRECTORY="${CMAKE_SOURCE_DIR}/model/urdf")
gtest_discover_tests(vh_fmu_api_tests DISCOVERY_TIMEOUT 60)

# The checked-in modelDescription.xml is what the variable table gives (release build: the
# targets' start values are floating-point results of the standing equilibrium).
if(NOT VH_SANITIZE)
  add_test(NAME ModelDescription.CheckedInMatchesTheVariableTable
    COMMAND ${CMAKE_COMMAND} -E compare_files
      ${CMAKE_SOURCE_DIR}/modelDescription/modelDescription.xml
      ${CMAKE_BINARY_DIR}/fmu/VirtualHuman/modelDescription.xml)
  add_test(NAME ModelDescription.CheckedInFmi3MatchesTheVariableTable
    COMMAND ${CMAKE_COMMAND} -E compare_files
      ${CMAKE_SOURCE_DIR}/modelDescription/modelDescription-fmi3.xml
      ${CMAKE_BINARY_DIR}/fmu/fmi3/VirtualHuman/modelDescription.xml)
endif()

# The paper's two-level results from before the orientation targets and priority levels were
# added (tests/data/), see paper_reference.hpp.
add_executable(vh_write_paper_reference write_paper_reference.cpp)
target_link_libraries(vh_write_paper_reference PRIVATE vh_model vh_solver GTest::gtest)
target_compile_definitions(vh_write_paper_reference PRIVATE VH_DEFAULT_URDF="${VH_URDF}")

# The box carried in both hands: its physics, and its FMU through the shared FMI 2.0 and 3.0
# glue linked in with the box's unit.
add_executable(vh_box_tests box_model_test.cpp box_fmu_test.cpp
  ${CMAKE_SOURCE_DIR}/fmu/fmi2/fmi2_functions.cpp ${CMAKE_SOURCE_DIR}/fmu/fmi3/fmi3_functions.cpp)
target_link_libraries(vh_box_tests PRIVATE vh_box_fmu GTest::gtest_main)
target_compile_definitions(vh_box_tests PRIVATE VH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(vh_box_tests DISCOVERY_TIMEOUT 60)
