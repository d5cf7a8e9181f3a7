# Windows x86_64, with Zig's clang (zig.cmake).
set(VH_ZIG_TARGET x86_64-windows-gnu)
include(${CMAKE_CURRENT_LIST_DIR}/zig.cmake)
