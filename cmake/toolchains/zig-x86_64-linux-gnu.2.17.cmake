# Linux x86_64, glibc 2.17 at most, with Zig's clang (zig.cmake).
set(VH_ZIG_TARGET x86_64-linux-gnu.2.17)
include(${CMAKE_CURRENT_LIST_DIR}/zig.cmake)
