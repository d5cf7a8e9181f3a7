#!/usr/bin/env bash
# Configures and builds one tree, quiet unless it fails: scripts/build.sh DIR [cmake options...]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
dir=$1
shift
mkdir -p "$root/$dir"
log="$root/$dir/build.log"
if ! { cmake -S "$root" -B "$root/$dir" -G Ninja "$@" && cmake --build "$root/$dir" -- -j2; } >"$log" 2>&1; then
  cat "$log"
  echo "build of $dir failed" >&2
  exit 1
fi
