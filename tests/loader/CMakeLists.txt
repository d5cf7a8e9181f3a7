# A C host that loads and unloads the FMU's shared library in a loop (no C++ runtime in its
# process); tests/python/test_fmu_binaries.py runs it under valgrind.
add_executable(vh_load_loop load_loop.c)
target_include_directories(vh_load_loop PRIVATE ${CMAKE_SOURCE_DIR})
set_target_properties(vh_load_loop PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(vh_load_loop PRIVATE ${CMAKE_DL_LIBS})
