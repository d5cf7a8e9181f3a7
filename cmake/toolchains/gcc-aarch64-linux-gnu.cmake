# Linux aarch64, with Debian's aarch64 cross g++ against Debian 12's arm64 glibc (gcc-cross.cmake).
set(VH_GCC_TRIPLE aarch64-linux-gnu)
include(${CMAKE_CURRENT_LIST_DIR}/gcc-cross.cmake)
