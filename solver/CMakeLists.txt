# Numerical engines: CVODE time integration, the least-distance QP through DAQP (the default) or
# NLopt's SLSQP, and the CoM's static-equilibrium support region (its LPs through DAQP).
# The host's SUNDIALS (Debian's libsundials-dev) for the host; built from the same sources for
# any other target (cmake/sundials.cmake).
if(CMAKE_CROSSCOMPILING)
  include(${CMAKE_SOURCE_DIR}/cmake/sundials.cmake)
else()
  find_package(SUNDIALS 6.4 REQUIRED CONFIG)
endif()
include(${CMAKE_SOURCE_DIR}/cmake/nlopt.cmake)
include(${CMAKE_SOURCE_DIR}/cmake/daqp.cmake)

# Static SUNDIALS, so that the FMU binary loads on machines without SUNDIALS installed.
# libsundials_cvode.a (SUNDIALS 6) already bundles the generic core, the serial N_Vector, the dense
# SUNMatrix, the dense SUNLinearSolver and the Newton solver, so it is the only archive linked.
# Debian's export of SUNDIALS::sunlinsoldense_static lists SUNDIALS::sunmatrixdense_shared in its
# interface, which would add a runtime dependency on the shared library again.
if(TARGET SUNDIALS::cvode_static)
  set(VH_SUNDIALS_LIBRARIES SUNDIALS::cvode_static)
else()
  message(WARNING "Static SUNDIALS not found: linking the shared libraries")
  set(VH_SUNDIALS_LIBRARIES SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                            SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
endif()

add_library(vh_solver STATIC
  cvode_integrator.cpp
  eigen_dense_linear_solver.cpp
  system_newton_solver.cpp
  least_distance_qp.cpp
  qp_kkt_check.cpp
  shifted_qp.cpp
  slsqp_engine.cpp
  daqp_engine.cpp
  convex_polygon.cpp
  support_region.cpp
)
set_source_files_properties(daqp_engine.cpp support_region.cpp PROPERTIES COMPILE_OPTIONS "${VH_DAQP_INCLUDE_OPTIONS}")
# Includes read "solver/cvode_integrator.hpp".
target_include_directories(vh_solver PUBLIC ${CMAKE_SOURCE_DIR})
# SUNDIALS is public so that callers can compare IntegrationStatus::flag with CV_* constants.
target_link_libraries(vh_solver PUBLIC Eigen3::Eigen ${VH_SUNDIALS_LIBRARIES})
# NLopt's SLSQP, static (cmake/nlopt.cmake). Public so that callers can compare
# QpResult::engine_code with the NLOPT_* constants.
target_link_libraries(vh_solver PUBLIC vh_nlopt)
# DAQP is linked statically (its static library goes along wherever vh_solver is linked).
target_link_libraries(vh_solver PRIVATE vh_daqp)
