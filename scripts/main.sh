#!/usr/bin/env bash
# Sets up, builds, and runs the main job. For now: the virtual human's model summary (mass, DoF,
# standing CoM height); the paper's scenario through fmpy comes with the FMU.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bash scripts/setup.sh
bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release
./build/examples/vh_model_summary
