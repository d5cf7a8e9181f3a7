#!/usr/bin/env bash
# Sets up, builds and runs every test: C++ unit tests (ctest) in a release build and again under
# AddressSanitizer + UndefinedBehaviorSanitizer, the FMUs of every platform (scripts/package.sh),
# then the Python tests (pytest). Each phase says when it starts (minutes:seconds since the start).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
phase() { printf '== [%d:%02d] %s\n' $((SECONDS / 60)) $((SECONDS % 60)) "$1"; }
phase "set-up"
bash scripts/setup.sh
phase "format (clang-format, .clang-format)"
git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run --Werror
phase "release build"
bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release -DVH_BUILD_TESTS=ON -DVH_BUILD_BENCHMARKS=ON
phase "ASan + UBSan build"
bash scripts/build.sh build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DVH_SANITIZE=ON -DVH_BUILD_BENCHMARKS=OFF
phase "C++ tests (release)"
ctest --test-dir build --output-on-failure -j2
phase "C++ tests (ASan + UBSan)"
# The 10 s scenario runs (Paper/*, PaperReference.*: S1-S3; Scenarios/EveryLevel.*,
# ExtendedBound.*: S1-S5) take ~15x longer under the sanitizers; they run in the release build
# above, and the closed loop runs here through StandingStill (10 s, every part) and the motion
# constraint's unit tests (MotionConstraint.*). The support region's brute-force comparison
# (25 000 QPs) and its timing run in the release build too; its other tests run here.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure -j2 \
  -E '^(Paper/|PaperReference\.|Scenarios/EveryLevel\.|ExtendedBound\.|SupportRegion\.(AgreesWith|TimeOf))'
phase "FMUs of every platform (scripts/package.sh)"
bash scripts/package.sh
phase "Python tests"
VH_BUILD_DIR="$root/build" .venv/bin/python -m pytest -q tests/python
phase "done"
