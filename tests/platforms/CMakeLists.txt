# The loader that runs an FMU binary on its own platform (plan_loader.c), built by every tree with
# that tree's toolchain: the native tree's runs the native binaries, a cross tree's (Windows,
# aarch64, old glibc) runs that platform's under wine, qemu or in an old Debian root
# (tests/python/test_platforms.py).
add_executable(vh_plan_loader plan_loader.c)
set_target_properties(vh_plan_loader PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
# dlsym's object pointer becomes a function pointer: what POSIX allows and ISO C does not.
target_compile_options(vh_plan_loader PRIVATE -Wno-pedantic)
target_link_libraries(vh_plan_loader PRIVATE ${CMAKE_DL_LIBS})
