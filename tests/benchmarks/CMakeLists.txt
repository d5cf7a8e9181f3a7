add_executable(vh_dynamics_benchmark dynamics_benchmark.cpp)
target_link_libraries(vh_dynamics_benchmark PRIVATE vh_model)
target_compile_definitions(vh_dynamics_benchmark PRIVATE VH_DEFAULT_URDF="${VH_URDF}")

add_executable(vh_plant_benchmark plant_benchmark.cpp)
target_link_libraries(vh_plant_benchmark PRIVATE vh_model)
target_compile_definitions(vh_plant_benchmark PRIVATE VH_DEFAULT_URDF="${VH_URDF}")

add_executable(vh_controller_benchmark controller_benchmark.cpp)
target_link_libraries(vh_controller_benchmark PRIVATE vh_model)
target_compile_definitions(vh_controller_benchmark PRIVATE VH_DEFAULT_URDF="${VH_URDF}")
