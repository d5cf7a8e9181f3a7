#!/usr/bin/env python3
"""FMI overhead: fmpy.simulate_fmu of VirtualHuman.fmu against the C++ runner on the same run,
S1 (front, 2 m, with the constraint), 10 s, an output every 10 ms. Prints figures; not a test.

    .venv/bin/python tests/benchmarks/fmu_overhead.py [--repeat 3] [--duration 10]
                                                      [--build-dir build]

- FMU: wall time of one fmpy.simulate_fmu call on the .fmu file, every output recorded (fmpy's
  default), the targets as an input time series. The call as a user makes it, so it includes
  fmpy reading and validating the model description, unzipping the FMU, loading the library and
  instantiating (the standing equilibrium); also shown: the same on an FMU extracted once.
- C++: wall time of `vh_run_scenario front --duration 10 --out FILE` (time.perf_counter around
  subprocess.run): process start, URDF, the same closed loop, its CSV written.
- Overhead ratio = FMU / C++ (goal <= 1.2); real-time factor = simulated time / wall time.
Each figure is the best of --repeat runs (the least disturbed by the other load on the machine).
"""
from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tests" / "python"))
import fmu_helpers as H  # noqa: E402

RADIUS = 0.05


def best(times):
    return min(times)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs of each, the best counts")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated seconds")
    parser.add_argument("--build-dir", type=Path, default=REPO / "build")
    args = parser.parse_args()

    import fmpy

    fmu = args.build_dir / "fmu" / "VirtualHuman.fmu"
    runner = args.build_dir / "examples" / "vh_run_scenario"
    for path in (fmu, runner):
        if not path.is_file():
            print(f"{path} not found: build it (cmake --build build --target VirtualHuman_fmu "
                  "vh_run_scenario)", file=sys.stderr)
            return 2

    md = fmpy.read_model_description(str(fmu))
    with tempfile.TemporaryDirectory() as tmp:
        unzipdir = Path(tmp) / "fmu"
        fmpy.extract(str(fmu), str(unzipdir))
        initial = H.initial_values(unzipdir, md, {"domain.radius": RADIUS})
        targets = H.scenario_targets("front", initial)
        signal = H.input_signal(targets)
        start_values = {"domain.radius": RADIUS}
        n_outputs = len(H.output_variables(md))

        fmu_times, extracted_times, cpp_times = [], [], []
        rows = None
        for i in range(args.repeat):
            t = time.perf_counter()
            result = fmpy.simulate_fmu(str(fmu), stop_time=args.duration, output_interval=0.01,
                                       input=signal, start_values=start_values)
            fmu_times.append(time.perf_counter() - t)
            rows = len(result)

            t = time.perf_counter()
            fmpy.simulate_fmu(str(unzipdir), model_description=md, stop_time=args.duration,
                              output_interval=0.01, input=signal, start_values=start_values)
            extracted_times.append(time.perf_counter() - t)

            out = Path(tmp) / "front.csv"
            t = time.perf_counter()
            done = subprocess.run([str(runner), "front", "--duration", repr(args.duration),
                                   "--out", str(out)], capture_output=True, text=True)
            cpp_times.append(time.perf_counter() - t)
            if done.returncode != 0:
                print(f"vh_run_scenario failed: {done.stderr}", file=sys.stderr)
                return 1
            print(f"  run {i + 1}/{args.repeat}: simulate_fmu {fmu_times[-1]:.3f} s, "
                  f"extracted {extracted_times[-1]:.3f} s, C++ {cpp_times[-1]:.3f} s", flush=True)

    f, e, c = best(fmu_times), best(extracted_times), best(cpp_times)
    d = args.duration
    print(f"S1 front, {d:g} s simulated, output every 10 ms ({rows} rows x {n_outputs} outputs), "
          f"best of {args.repeat}:")
    print(f"  fmpy.simulate_fmu (.fmu file)      {f:8.3f} s   real-time factor {d / f:6.2f}")
    print(f"  fmpy.simulate_fmu (extracted FMU)  {e:8.3f} s   real-time factor {d / e:6.2f}")
    print(f"  C++ vh_run_scenario                {c:8.3f} s   real-time factor {d / c:6.2f}")
    verdict = "meets" if f / c <= 1.2 else "MISSES"
    print(f"  FMI overhead ratio {f / c:.3f} (.fmu file), {e / c:.3f} (extracted): "
          f"{verdict} the goal <= 1.2")
    return 0


if __name__ == "__main__":
    sys.exit(main())
