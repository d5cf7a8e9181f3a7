#!/usr/bin/env python3
"""What the interaction ports cost a body that has no partner: instruction counts (valgrind's
callgrind) of the FMI 2.0 binary standing and running S1 with every interaction input at 0,
against the same runs of a baseline revision built by the same compiler with the same flags
(by default the last commit before the ports, 4788dab^). Prints figures; not a test.

Each run is the C plan loader (tests/platforms/plan_loader.c) driving the FMU through FMI 2.0
with a 10 ms communication step; the stepping's count is the run's count less that of a run of
one step (loading, instantiation and initialization drop out). The runs of both revisions must
print the same outputs bit for bit, so that the two count the same trajectory. Goal: the ports
add at most 2 % (current / baseline <= 1.02).

    .venv/bin/python tests/benchmarks/zero_port_cost.py [--baseline REV] [--seconds 2]
                                                         [--build-dir build]

The baseline is extracted with git archive into .cache/port-cost/<commit>/ and built there once
(Release, the FMU target only, through ccache when it is installed).
"""
from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples"))
sys.path.insert(0, str(REPO / "tests" / "python"))
import plan_runs  # noqa: E402
import vhfmu  # noqa: E402

STEP = 0.01
OUTPUTS = ("com.x", "com.y", "com.z", "com.vx", "com.vy", "com.vz", "energy.balance_error")


def git(*args: str) -> str:
    return subprocess.run(["git", "-C", str(REPO), *args], check=True, capture_output=True,
                          text=True).stdout.strip()


def build_baseline(revision: str) -> Path:
    """The baseline revision's FMU, built once into .cache/port-cost/<commit>/build."""
    commit = git("rev-parse", "--verify", f"{revision}^{{commit}}")
    root = REPO / ".cache" / "port-cost" / commit
    fmu = root / "build" / "fmu" / "VirtualHuman.fmu"
    if fmu.is_file():
        return fmu
    source = root / "source"
    if not source.is_dir():
        source.mkdir(parents=True)
        archive = subprocess.run(["git", "-C", str(REPO), "archive", commit], check=True,
                                 capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", str(source)], input=archive, check=True)
    deps = REPO / ".cache" / "deps"
    configure = ["cmake", "-S", str(source), "-B", str(root / "build"), "-G", "Ninja",
                 "-DCMAKE_BUILD_TYPE=Release", "-DVH_BUILD_TESTS=OFF",
                 f"-DVH_DEBIAN_SOURCES_DIR={deps}",
                 f"-DVH_DAQP_ARCHIVE={deps / 'daqp-0.11.0.tar.gz'}"]
    if shutil.which("ccache"):
        configure += ["-DCMAKE_C_COMPILER_LAUNCHER=ccache", "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"]
    print(f"building the baseline {commit[:10]} in {root / 'build'} ...", flush=True)
    subprocess.run(configure, check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", str(root / "build"), "--target", "VirtualHuman_fmu"],
                   check=True, stdout=subprocess.DEVNULL)
    return fmu


def plan_for(fmu: Path, work: Path, inputs: dict, steps: int) -> Path:
    """A plan-loader plan running `fmu` (extracted into `work`) for `steps` 10 ms steps."""
    from fmpy import read_model_description

    with zipfile.ZipFile(fmu) as archive:
        archive.extractall(work)
    md = read_model_description(str(fmu))
    refs = {v.name: v.valueReference for v in md.modelVariables}
    # An input the baseline does not have (the interaction ports) can only be left at 0.
    missing = [name for name, value in inputs.items() if name not in refs and value != 0.0]
    if missing:
        raise RuntimeError(f"{fmu}: no inputs {missing}")
    text = plan_runs.plan_text(2, str(work / "binaries" / "linux64" / "VirtualHuman.so"),
                               (work / "resources").as_uri(), md,
                               {name: value for name, value in inputs.items() if name in refs},
                               list(OUTPUTS), STEP, steps)
    plan = work / f"plan-{steps}.txt"
    plan.write_text(text)
    return plan


def counted_run(loader: Path, plan: Path) -> tuple[int, str]:
    """(instructions, the loader's printed outputs) of one run under callgrind."""
    out = plan.with_suffix(".callgrind")
    done = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                           str(loader), str(plan)], capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{loader} {plan}: exit {done.returncode}\n{done.stderr[-2000:]}")
    for line in out.read_text().splitlines():
        if line.startswith(("summary:", "totals:")):
            return int(line.split()[1]), done.stdout
    raise RuntimeError(f"{out}: no instruction total")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", default="4788dab^",
                        help="the revision to compare with (default: the last before the ports)")
    parser.add_argument("--seconds", type=float, default=2.0)
    parser.add_argument("--build-dir", type=Path, default=REPO / "build")
    args = parser.parse_args()
    if shutil.which("valgrind") is None:
        print("valgrind is not installed (apt-get install valgrind)", file=sys.stderr)
        return 2
    current = args.build_dir / "fmu" / "VirtualHuman.fmu"
    loader = args.build_dir / "tests" / "platforms" / "vh_plan_loader"
    for path in (current, loader):
        if not path.is_file():
            print(f"{path} not found: build the tree first (scripts/test.sh)", file=sys.stderr)
            return 2
    baseline = build_baseline(args.baseline)
    pose = vhfmu.read_initial_pose(current)
    cases = {"standing": {},
             "S1 front": vhfmu.with_orientations(vhfmu.scenario_targets("front", pose))}
    steps = int(round(args.seconds / STEP))
    print(f"{args.seconds:g} s at a {STEP * 1e3:g} ms step through {loader.name}; instructions "
          f"of the stepping (a run less a one-step run), baseline {args.baseline}")
    print(f"{'case':<10} {'baseline':>15} {'current':>15} {'ratio':>7} {'same outputs':>13}")
    worst = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        for case, inputs in cases.items():
            counts, printed = {}, {}
            for name, fmu in (("baseline", baseline), ("current", current)):
                work = Path(tmp) / f"{case.replace(' ', '-')}-{name}"
                full, printed[name] = counted_run(loader, plan_for(fmu, work, inputs, steps))
                one, _ = counted_run(loader, plan_for(fmu, work, inputs, 1))
                counts[name] = full - one
            ratio = counts["current"] / counts["baseline"]
            worst = max(worst, ratio)
            same = "yes" if printed["current"] == printed["baseline"] else "NO"
            print(f"{case:<10} {counts['baseline']:>15,} {counts['current']:>15,} {ratio:>7.4f} "
                  f"{same:>13}", flush=True)
    print(f"worst ratio {worst:.4f} (goal <= 1.02)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
