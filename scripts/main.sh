#!/usr/bin/env bash
# Sets up, builds, and runs the main job: the model's summary, then the paper's scenario S1
# (front) through VirtualHuman.fmu with fmpy, with and without the motion constraint, written to
# out/ as CSV and figures (hand task force, CoM in the horizontal plane, snapshots of the body)
# and the 3-D replay page out/front.html (both runs side by side; one self-contained file).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bash scripts/setup_main.sh
# Only what the job runs: the model's summary and the FMI 2.0 FMU (the tests build the rest).
bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release -DVH_BUILD_TESTS=OFF \
  -DVH_BUILD_BENCHMARKS=OFF -- vh_model_summary VirtualHuman_fmu
./build/examples/vh_model_summary
echo "running S1 (front), 10 s, with and without the constraint, through build/fmu/VirtualHuman.fmu ..."
.venv/bin/python examples/run_scenario.py front --fmu build/fmu/VirtualHuman.fmu --out out
echo "wrote out/ (CSV, PNG, and the 3-D replay out/front.html: open it in a browser)"
