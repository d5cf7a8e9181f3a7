#!/usr/bin/env bash
# The set-up of the FMU binaries of every platform (scripts/package.sh): Zig's clang (PyPI's
# ziglang wheel, requirements-cross.txt) in .venv, and the Debian source package of SUNDIALS
# (built for each target; the native build takes Debian's libsundials-dev), and binutils' windres
# and objdump for Windows (CMake's Windows platform asks for a resource compiler; the tests read
# the DLL's imports). Idempotent.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup_lib.sh"

install_debian_packages binutils-mingw-w64-x86-64
install_python_requirements requirements-cross.txt
download_debian_sources \
  s/sundials/sundials_6.4.1+dfsg1.orig.tar.xz \
    c61157f1d4be06c704bea40cb131eb63ba2dada161989071604d0a0959cdf04a \
  s/sundials/sundials_6.4.1+dfsg1-3.debian.tar.xz \
    24e9a089401d34a244553c790c5ea32fa794d097005ef4fe7565cc04ba294824
