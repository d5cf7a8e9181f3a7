#!/usr/bin/env bash
# Builds the FMU binaries of every platform with Zig's clang (cmake/toolchains/zig-*.cmake: Linux
# x86_64 and aarch64 for glibc 2.17 and later, Windows x86_64), each in a tree of its own
# (build-<platform>/, the binaries only), and packs the FMUs that carry them into dist/:
#   VirtualHuman.fmu, Box.fmu                FMI 2.0: linux64, win64
#   VirtualHuman-fmi3.fmu, Box-fmi3.fmu      FMI 3.0: x86_64-linux, aarch64-linux, x86_64-windows
#   VirtualHuman-aarch64.fmu, Box-aarch64.fmu  FMI 2.0 for aarch64 Linux (in linux64: FMI 2.0 has
#                                              no name of its own for it)
# Model descriptions, resources and documentation come from the native tree (build/). The
# third-party libraries are built once per target into ~/.cache/virtualhuman/deps, objects are
# kept by ccache: a second run rebuilds only what changed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bash scripts/setup_main.sh
bash scripts/setup_cross.sh
bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release -- VirtualHuman_fmu VirtualHuman_fmi3_fmu \
  Box_fmu Box_fmi3_fmu
trees=()
for target in x86_64-linux-gnu.2.17 aarch64-linux-gnu.2.17 x86_64-windows-gnu; do
  platform=${target%%-gnu*}
  echo "== FMU binaries for $platform ($target, Zig)"
  bash scripts/build.sh "build-$platform" -DCMAKE_BUILD_TYPE=Release -DVH_FMU_BINARIES_ONLY=ON \
    "-DCMAKE_TOOLCHAIN_FILE=$root/cmake/toolchains/zig-$target.cmake"
  trees+=("$platform=$root/build-$platform")
done
.venv/bin/python scripts/pack_fmus.py "$root/build" "$root/dist" "${trees[@]}"
