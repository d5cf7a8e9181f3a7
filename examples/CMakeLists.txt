add_executable(vh_model_summary model_summary.cpp)
target_link_libraries(vh_model_summary PRIVATE vh_model)
target_compile_definitions(vh_model_summary PRIVATE VH_DEFAULT_URDF="${VH_URDF}")
