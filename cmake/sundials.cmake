# SUNDIALS 6.4.1 (CVODE, the plant's integrator) built from Debian bookworm's source package, that
# of the native tree's libsundials-dev (cmake/debian_source.cmake), for a tree whose target is not
# the host's: a cross build, or the old-glibc build of the shipped Linux binary. CVODE only, static,
# position-independent and hidden, with the configuration of Debian's build that CVODE sees
# (double precision, 64-bit indices), so that every platform integrates with the same code.
include(${CMAKE_SOURCE_DIR}/cmake/debian_source.cmake)
include(${CMAKE_SOURCE_DIR}/cmake/dependency_build.cmake)

vh_debian_source(sundials_root sundials-6.4.1+dfsg1-3
  sundials_6.4.1+dfsg1.orig.tar.xz c61157f1d4be06c704bea40cb131eb63ba2dada161989071604d0a0959cdf04a
  sundials_6.4.1+dfsg1-3.debian.tar.xz
  24e9a089401d34a244553c790c5ea32fa794d097005ef4fe7565cc04ba294824)
file(READ "${sundials_root}/.vh-prepared" sundials_stamp)
# For the license table (cmake/license_table.cmake, read in the top directory).
set(VH_SUNDIALS_ROOT "${sundials_root}" CACHE INTERNAL "SUNDIALS' patched source tree")
# Its code, its warnings: not shown (-w).
vh_build_dependency(sundials_prefix sundials "${sundials_root}" "${sundials_stamp}"
  -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=OFF -DBUILD_STATIC_LIBS=ON
  -DCMAKE_POSITION_INDEPENDENT_CODE=ON "-DCMAKE_C_FLAGS=-fvisibility=hidden -w"
  -DSUNDIALS_PRECISION=double -DSUNDIALS_INDEX_SIZE=64
  -DBUILD_CVODE=ON -DBUILD_ARKODE=OFF -DBUILD_CVODES=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF
  -DBUILD_KINSOL=OFF -DBUILD_FORTRAN_MODULE_INTERFACE=OFF -DEXAMPLES_ENABLE_C=OFF
  -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF -DENABLE_MPI=OFF -DENABLE_OPENMP=OFF
  -DENABLE_PTHREAD=OFF -DENABLE_LAPACK=OFF -DENABLE_KLU=OFF -DENABLE_HYPRE=OFF -DENABLE_PETSC=OFF
  -DSUNDIALS_BUILD_WITH_MONITORING=OFF -DCMAKE_INSTALL_LIBDIR=lib)
unset(SUNDIALS_DIR CACHE)
find_package(SUNDIALS 6.4.1 EXACT REQUIRED CONFIG PATHS "${sundials_prefix}" NO_DEFAULT_PATH)
