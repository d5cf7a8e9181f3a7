#!/usr/bin/env bash
# Sets up, builds, and runs the main job: the model's summary, then the paper's scenario S1
# (front) in closed loop with and without the motion constraint, written to out/ as CSV and a
# figure (hand task force, CoM in the horizontal plane). Through the C++ runner for now; the
# FMU through fmpy comes with it.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bash scripts/setup.sh
bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release
./build/examples/vh_model_summary
mkdir -p out
echo "running S1 (front), 10 s, with and without the constraint ..."
./build/examples/vh_run_scenario front --out out/front_constrained.csv
./build/examples/vh_run_scenario front --no-constraint --out out/front_unconstrained.csv ||
  echo "(without the constraint the VH falls; the run stops where CVODE gave up, see above)"
.venv/bin/python examples/plot_scenario.py out/front_constrained.csv out/front_unconstrained.csv \
  out/front.png "S1 front: hand targets 2 m ahead at shoulder height"
echo "wrote out/front_constrained.csv, out/front_unconstrained.csv, out/front.png"
