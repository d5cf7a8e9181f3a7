cmake_minimum_required(VERSION 3.22)
project(VirtualHuman VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VH_BUILD_TESTS "Build the tests" ON)
option(VH_BUILD_BENCHMARKS "Build the benchmarks" ON)
# A tree of one target platform's FMU binaries (a cross build, cmake/toolchains/zig.cmake): the
# shared libraries only. The FMUs are packed from the native tree's model descriptions and
# resources with every platform's binaries (scripts/package.sh).
option(VH_FMU_BINARIES_ONLY "Build only the FMU binaries (no model description, tests, tools)" OFF)

# Warnings on, and errors: a new warning fails the build.
add_compile_options(-Wall -Wextra -Wpedantic -Werror)
if(VH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED CONFIG)
include(${CMAKE_SOURCE_DIR}/cmake/urdfdom.cmake)

set(VH_URDF "${CMAKE_SOURCE_DIR}/model/urdf/virtual_human.urdf")

# An executable on the model that finds the URDF of the source tree by default.
function(vh_model_executable name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE vh_model)
  target_compile_definitions(${name} PRIVATE VH_DEFAULT_URDF="${VH_URDF}")
endfunction()

add_subdirectory(model)
add_subdirectory(solver)
# What each FMU's documentation/licenses/ holds (after solver/: NLopt's and DAQP's source trees).
include(${CMAKE_SOURCE_DIR}/cmake/license_table.cmake)
add_subdirectory(fmu)
add_subdirectory(tests/platforms)
if(VH_FMU_BINARIES_ONLY)
  return()
endif()
add_subdirectory(modelDescription)
add_subdirectory(examples)
if(VH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
