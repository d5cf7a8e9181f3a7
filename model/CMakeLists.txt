# The snapshot format of FMU states (serialization/): shared by every unit (the body, the box).
add_library(vh_snapshot STATIC serialization/snapshot_archive.cpp)
target_include_directories(vh_snapshot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vh_snapshot PUBLIC Eigen3::Eigen)

# Contact geometry: shapes, narrow phase (the contact points of a pair), broad phase. Free of
# the model, so that it builds and tests alone until the plant uses it.
add_library(vh_contact_geometry STATIC
  contact/geometry/box_distance.cpp
  contact/geometry/plane_pairs.cpp
  contact/geometry/box_pairs.cpp
  contact/geometry/box_box.cpp
  contact/geometry/broad_phase.cpp
)
target_include_directories(vh_contact_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vh_contact_geometry PUBLIC Eigen3::Eigen)

# The virtual human: multibody model (URDF loader, Model/Data) and its dynamics algorithms.
add_library(vh_model STATIC
  multibody/model.cpp
  multibody/data.cpp
  multibody/urdf_file.cpp
  multibody/urdf_loader.cpp
  dynamics/kinematics.cpp
  dynamics/jacobians.cpp
  dynamics/center_of_mass.cpp
  dynamics/rnea.cpp
  dynamics/crba.cpp
  dynamics/aba.cpp
  dynamics/energy.cpp
  dynamics/configuration.cpp
  contact/ground_contact.cpp
  plant/plant.cpp
  plant/plant_jacobian.cpp
  plant/plant_newton.cpp
  plant/balance_monitor.cpp
  plant/standing_posture.cpp
  control/joint_posture.cpp
  simulation/plant_ode.cpp
  simulation/plant_simulator.cpp
  simulation/closed_loop.cpp
  simulation/scenario.cpp
  simulation/cosimulation.cpp
  control/motion_constraint.cpp
  control/priority_levels.cpp
  control/controller.cpp
)
target_include_directories(vh_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# urdfdom and TinyXML: the static builds of cmake/urdfdom.cmake, so that the tests parse with the
# same code as the FMU.
target_link_libraries(vh_model PUBLIC Eigen3::Eigen vh_solver vh_snapshot
  PRIVATE vh_urdfdom_model vh_tinyxml vh_console_bridge)

# The partners of the body in co-simulation: the box carried in both hands.
add_subdirectory(partners/box)
