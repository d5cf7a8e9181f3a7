# The box carried in both hands (the Box FMU's physics, fmu/box/): a rigid body on two grip
# spring-dampers, integrated with fixed-substep RK4. Eigen and the snapshot format only.
add_library(vh_box_model STATIC box_model.cpp)
target_include_directories(vh_box_model PUBLIC ${CMAKE_SOURCE_DIR}/model)
target_link_libraries(vh_box_model PUBLIC Eigen3::Eigen vh_snapshot)
