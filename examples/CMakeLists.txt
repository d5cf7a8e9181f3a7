add_executable(vh_model_summary model_summary.cpp)
target_link_libraries(vh_model_summary PRIVATE vh_model)
target_compile_definitions(vh_model_summary PRIVATE VH_DEFAULT_URDF="${VH_URDF}")

add_executable(vh_run_scenario run_scenario_cli.cpp)
target_link_libraries(vh_run_scenario PRIVATE vh_model)
target_compile_definitions(vh_run_scenario PRIVATE VH_DEFAULT_URDF="${VH_URDF}")
