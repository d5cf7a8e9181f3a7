#!/usr/bin/env bash
# The test command's set-up (scripts/test.sh): the main job's (scripts/setup_main.sh), that of
# the FMU binaries of every platform (scripts/setup_cross.sh), then the tests' own tools:
# GoogleTest, clang-format, Debian's chromium (the replay page's browser tests, headless), wine
# and qemu-user with an aarch64 glibc (the Windows and aarch64 binaries run), libtbb12 (the binary
# of Ecos, ecospy, one of the engines that run examples/ssp/lift.ssp, links it), mmdebstrap and
# the Debian roots it builds for the portability tests, and the pinned Python packages of
# requirements.txt (pytest, Pinocchio, MuJoCo, Playwright, the co-simulation engines). Idempotent,
# and quiet when everything is there.
set -euo pipefail
scripts=$(dirname "${BASH_SOURCE[0]}")
bash "$scripts/setup_main.sh"
bash "$scripts/setup_cross.sh"
source "$scripts/setup_lib.sh"

install_debian_packages libgtest-dev clang-format mmdebstrap chromium libtbb12 wine wine64 \
  qemu-user libc6-arm64-cross
install_python_requirements requirements.txt

# The roots in which the FMUs run with nothing but glibc: Debian 12 (the native build's FMU,
# tests/python/test_portability.py) and Debian 11 (glibc 2.31: the shipped Linux binary,
# tests/python/test_platforms.py), each with its essential packages only, so without libstdc++.
# libc6 depends on libgcc-s1, so every Debian root has libgcc_s.so.1: dpkg is told not to install
# that file, so that the tests show the FMU needs nothing but glibc. Each built once (~30-50 s,
# ~145 MB) into the git-ignored .cache/, under a temporary name renamed when complete; rebuilt
# only when the command changes (the stamp holds it).
build_essential_root() {  # NAME SUITE
  local essential_root="$root/.cache/$1"
  local essential_cmd=(mmdebstrap --quiet --variant=essential --mode=root
    "--dpkgopt=path-exclude=*/libgcc_s.so.1" "$2")
  if [ ! -d "$essential_root" ] ||
    [ "$(cat "$essential_root.stamp" 2>/dev/null)" != "${essential_cmd[*]}" ]; then
    echo "setup: building a Debian $2 root of essential packages in .cache/$1"
    mkdir -p "$root/.cache"
    # --one-file-system: an interrupted mmdebstrap may leave /proc or /dev mounted in it
    "${sudo_cmd[@]}" rm -rf --one-file-system "$essential_root" "$essential_root.tmp"
    "${sudo_cmd[@]}" "${essential_cmd[@]}" "$essential_root.tmp"
    "${sudo_cmd[@]}" mv "$essential_root.tmp" "$essential_root"
    echo "${essential_cmd[*]}" >"$essential_root.stamp"
  fi
}
build_essential_root debian12-essential bookworm
build_essential_root debian11-essential bullseye
