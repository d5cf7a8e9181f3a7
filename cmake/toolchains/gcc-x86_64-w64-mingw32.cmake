# Windows x86_64, with Debian's mingw-w64 g++ (posix thread model, all static; gcc-cross.cmake).
set(VH_GCC_TRIPLE x86_64-w64-mingw32)
include(${CMAKE_CURRENT_LIST_DIR}/gcc-cross.cmake)
