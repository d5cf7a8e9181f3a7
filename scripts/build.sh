#!/usr/bin/env bash
# Configures and builds one tree, quiet unless it fails:
#   scripts/build.sh DIR [cmake options...] [-- targets...]   (no targets: all)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
dir=$1
shift
options=()
targets=()
while (($#)); do
  if [ "$1" = "--" ]; then
    shift
    targets=(--target "$@")
    break
  fi
  options+=("$1")
  shift
done
mkdir -p "$root/$dir"
log="$root/$dir/build.log"
# ccache, when there: compiled objects are kept in its cache outside the clone (~/.cache/ccache),
# keyed by the preprocessed source and the flags, with paths taken relative to the clone (base
# dir, no hashed working directory), so that a fresh clone on the same machine rebuilds only what
# changed.
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true CCACHE_COMPILERCHECK=content
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
if ! { cmake -S "$root" -B "$root/$dir" -G Ninja "${launcher[@]}" "${options[@]}" &&
  cmake --build "$root/$dir" "${targets[@]}" -- -j2; } >"$log" 2>&1; then
  cat "$log"
  echo "build of $dir failed" >&2
  exit 1
fi
