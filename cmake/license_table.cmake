# The license table (cmake/licenses.cmake says how it is used): every component an FMU's binary
# can hold, and each unit's components. A new library, or another toolchain's runtime (LLVM's
# libc++, libc++abi, libunwind and compiler-rt, Apache-2.0 WITH LLVM-exception; mingw-w64's),
# is one vh_license_component entry, and one name in the list of the unit or the toolchain.
# tests/python/test_fmu_licenses.py fails on an archive in a link map that no entry claims.
include(${CMAKE_SOURCE_DIR}/cmake/licenses.cmake)

# This project: its own libraries, and the FMU binaries' own objects (the test takes those from
# the binary's object directory).
set(VH_PROJECT_LICENSE_COMPONENT VirtualHuman)
vh_license_component(VirtualHuman SPDX BSD-3-Clause KIND linked
  TARGETS vh_model vh_solver vh_snapshot vh_fmu_core vh_fmu_interface vh_box_model vh_box_fmu
  TEXTS LICENSE ${CMAKE_SOURCE_DIR}/LICENSE)

# The figures the body (resources/virtual_human.urdf) is built from: the publications.
vh_license_component(body-data SPDX "attribution (published data)" KIND data
  TEXTS body_data_sources.txt ${CMAKE_SOURCE_DIR}/licenses/body_data_sources.txt)

# Built from the pinned sources of .cache/deps/ (cmake/daqp.cmake, nlopt.cmake, urdfdom.cmake):
# the texts from the extracted trees, upstream's and Debian's (debian/copyright names every
# copyright holder).
vh_license_component(DAQP SPDX MIT KIND linked TARGETS vh_daqp
  TEXTS LICENSE ${VH_DAQP_ROOT}/LICENSE)
# SLSQP only (cmake/nlopt.cmake): NLopt's API and utilities (MIT), SLSQP (BSD-3-Clause), the
# Mersenne Twister of src/util (BSD-3-Clause, its text in the source file only). Not COPYING: it
# speaks of the whole library, whose luksan part (LGPL) is not built.
vh_license_component(NLopt SPDX "MIT AND BSD-3-Clause" KIND linked TARGETS vh_nlopt
  TEXTS COPYRIGHT ${VH_NLOPT_ROOT}/COPYRIGHT
    slsqp-COPYRIGHT ${VH_NLOPT_ROOT}/src/algs/slsqp/COPYRIGHT
    debian-copyright ${VH_NLOPT_ROOT}/debian/copyright
  EXCERPTS mt19937ar-LICENSE ${VH_NLOPT_ROOT}/src/util/mt19937ar.c
    "Copyright (C) 1997 - 2002, Makoto Matsumoto" "OF THE POSSIBILITY OF SUCH DAMAGE.")
vh_license_component(urdfdom SPDX BSD-3-Clause KIND linked TARGETS vh_urdfdom_model
  TEXTS LICENSE ${urdfdom_root}/LICENSE debian-copyright ${urdfdom_root}/debian/copyright)
vh_license_component(console_bridge SPDX BSD-3-Clause KIND linked TARGETS vh_console_bridge
  TEXTS LICENSE ${console_bridge_root}/LICENSE
    debian-copyright ${console_bridge_root}/debian/copyright)
# TinyXML's license is at the top of its sources; Debian's copyright file holds it whole.
vh_license_component(TinyXML SPDX Zlib KIND linked TARGETS vh_tinyxml
  TEXTS debian-copyright ${tinyxml_root}/debian/copyright)

# SUNDIALS: a tree that builds it from Debian's source package (cmake/sundials.cmake) takes the
# texts from that tree; the native tree links Debian's libsundials-dev, built from the same source
# package, whose copyright file is its debian/copyright.
if(VH_SUNDIALS_ROOT)
  vh_license_component(SUNDIALS SPDX BSD-3-Clause KIND linked ARCHIVES libsundials_cvode.a
    TEXTS LICENSE ${VH_SUNDIALS_ROOT}/LICENSE debian-copyright ${VH_SUNDIALS_ROOT}/debian/copyright)
else()
  vh_license_component(SUNDIALS SPDX BSD-3-Clause KIND linked ARCHIVES libsundials_cvode.a
    TEXTS copyright /usr/share/doc/libsundials-dev/copyright)
endif()

# From Debian's -dev packages: their copyright files (every license in full).
vh_license_component(Eigen SPDX MPL-2.0 KIND header-only
  TEXTS copyright /usr/share/doc/libeigen3-dev/copyright)
vh_license_component(urdfdom_headers SPDX BSD-3-Clause KIND header-only
  TEXTS copyright /usr/share/doc/liburdfdom-headers-dev/copyright)

# The toolchain's runtime, in every binary. GCC's: libstdc++ and libgcc, linked statically
# (-static-libstdc++ -static-libgcc), and its startup objects; the GPL and the Runtime Library
# Exception, which Debian's copyright file of GCC holds whole (with every other notice of GCC).
# glibc is linked dynamically, but its startup objects and libc_nonshared.a are in the binary.
string(REGEX MATCH "^[0-9]+" gcc_major "${CMAKE_CXX_COMPILER_VERSION}")
set(gcc_copyright /usr/share/doc/gcc-${gcc_major}-base/copyright)
vh_license_component(gcc-runtime SPDX "GPL-3.0-or-later WITH GCC-exception-3.1" KIND linked
  ARCHIVES libstdc++.a libgcc.a libgcc_eh.a OBJECTS crtbeginS.o crtendS.o
  TEXTS GPL-3 /usr/share/common-licenses/GPL-3 copyright ${gcc_copyright}
  EXCERPTS GCC-RUNTIME-LIBRARY-EXCEPTION-3.1 ${gcc_copyright}
    "GCC RUNTIME LIBRARY EXCEPTION" "requirements of the license of GCC.")
vh_license_component(glibc SPDX LGPL-2.1-or-later KIND linked
  ARCHIVES libc_nonshared.a OBJECTS crti.o crtn.o
  TEXTS LGPL-2.1 /usr/share/common-licenses/LGPL-2.1 copyright /usr/share/doc/libc6/copyright)
# Zig's clang (cmake/toolchains/zig.cmake): LLVM's libc++, libc++abi and libunwind and Zig's own
# compiler_rt, built by zig from the sources its wheel ships, with their license files there;
# glibc's startup objects (Linux) or mingw-w64's C runtime and import libraries (Windows), from
# the same wheel.
if(VH_ZIG)
  get_filename_component(zig_dir "${VH_ZIG}" DIRECTORY)
  vh_license_component(llvm-runtime SPDX "Apache-2.0 WITH LLVM-exception" KIND linked
    ARCHIVES libc++.a libc++abi.a libunwind.a
    TEXTS libcxx-LICENSE.TXT ${zig_dir}/lib/libcxx/LICENSE.TXT
      libcxxabi-LICENSE.TXT ${zig_dir}/lib/libcxxabi/LICENSE.TXT
      libunwind-LICENSE.TXT ${zig_dir}/lib/libunwind/LICENSE.TXT)
  vh_license_component(zig-compiler-rt SPDX MIT KIND linked ARCHIVES libcompiler_rt.a
    TEXTS LICENSE ${zig_dir}/LICENSE)
  vh_license_component(mingw-w64 SPDX "ZPL-2.1 AND MIT AND BSD-3-Clause AND public domain"
    KIND linked ARCHIVES libmingw32.a libmingwex.a libmoldname.a libucrt.a libucrtbase.a
      libkernel32.a libntdll.a libadvapi32.a libbcrypt.a libmsvcrt.a
    OBJECTS crt2.obj dllcrt2.obj crt2.o dllcrt2.o
    TEXTS COPYING ${zig_dir}/lib/libc/mingw/COPYING)
  vh_license_component(glibc-zig SPDX LGPL-2.1-or-later KIND linked
    ARCHIVES libc_nonshared.a OBJECTS crti.o crtn.o
    TEXTS LICENSES ${zig_dir}/lib/libc/glibc/LICENSES LGPL-2.1 /usr/share/common-licenses/LGPL-2.1)
endif()
# Debian's mingw-w64 g++ (cmake/toolchains/gcc-cross.cmake, a measured candidate): GCC's runtime
# as above, with the copyright file of Debian's gcc-mingw-w64; mingw-w64's C runtime and import
# libraries, with the copyright file of Debian's mingw-w64-common.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_NAME STREQUAL "Windows")
  set(mingw_gcc_copyright /usr/share/doc/gcc-mingw-w64-base/copyright)
  vh_license_component(gcc-runtime-mingw-w64 SPDX "GPL-3.0-or-later WITH GCC-exception-3.1"
    KIND linked ARCHIVES libstdc++.a libgcc.a libgcc_eh.a OBJECTS crtbegin.o crtend.o
    TEXTS GPL-3 /usr/share/common-licenses/GPL-3 copyright ${mingw_gcc_copyright}
    EXCERPTS GCC-RUNTIME-LIBRARY-EXCEPTION-3.1 ${mingw_gcc_copyright}
      "GCC RUNTIME LIBRARY EXCEPTION" "requirements of the license of GCC.")
  vh_license_component(mingw-w64-debian SPDX "ZPL-2.1 AND MIT AND BSD-3-Clause AND public domain"
    KIND linked ARCHIVES libmingw32.a libmingwex.a libmoldname.a libmsvcrt.a libkernel32.a
      libadvapi32.a libshell32.a libuser32.a libwinpthread.a
    OBJECTS crt2.o dllcrt2.o
    TEXTS copyright /usr/share/doc/mingw-w64-common/copyright)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  set(VH_TOOLCHAIN_LICENSE_COMPONENTS gcc-runtime glibc)
elseif(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_NAME STREQUAL "Windows")
  set(VH_TOOLCHAIN_LICENSE_COMPONENTS gcc-runtime-mingw-w64 mingw-w64-debian)
elseif(VH_ZIG AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  set(VH_TOOLCHAIN_LICENSE_COMPONENTS llvm-runtime zig-compiler-rt glibc-zig)
elseif(VH_ZIG AND CMAKE_SYSTEM_NAME STREQUAL "Windows")
  set(VH_TOOLCHAIN_LICENSE_COMPONENTS llvm-runtime zig-compiler-rt mingw-w64)
else()
  message(FATAL_ERROR "cmake/license_table.cmake has no runtime for ${CMAKE_CXX_COMPILER_ID} on "
    "${CMAKE_SYSTEM_NAME}: add its components and VH_TOOLCHAIN_LICENSE_COMPONENTS")
endif()

# Each unit's binaries (vh_fmu_binary's <unit>), besides this project and the toolchain's runtime.
vh_unit_license_components(vh_fmu_interface body-data SUNDIALS NLopt DAQP urdfdom urdfdom_headers
  console_bridge TinyXML Eigen)
vh_unit_license_components(vh_box_fmu Eigen)
