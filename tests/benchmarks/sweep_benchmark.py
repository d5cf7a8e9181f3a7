#!/usr/bin/env python3
"""Sweep throughput on Dask: runs per minute of S1-like runs (front, 2 m, with the constraint,
10 s each) on a LocalCluster of 1 worker and of 2 workers, and the scaling ratio between them
(goal: >= 1.8 on 2 cores). Prints figures; not a test.

    .venv/bin/python tests/benchmarks/sweep_benchmark.py [--runs 8] [--duration 10]
                                                         [--workers 1,2] [--fmu PATH]

Each worker is warmed up first (FMU extracted and instantiated, standing pose read), so the
timing covers the runs alone, as in a long sweep where the one-time cost vanishes.
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))
import vhfmu  # noqa: E402


def measure(fmu: Path, workers: int, runs: int, duration: float) -> dict:
    from distributed import Client, LocalCluster

    specs = [{"direction": "front", "distance": 2.0, "domain.radius": None, "hand.kp": None,
              "constraint": True, "duration": duration, "parameters": {}} for _ in range(runs)]
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        client.wait_for_workers(workers)
        client.run(vhfmu.warm_worker, str(fmu))
        start = time.perf_counter()
        rows = client.gather(client.map(vhfmu.sweep_run, specs, fmu=str(fmu), pure=False))
        elapsed = time.perf_counter() - start
    failed = [r for r in rows if not r["ok"]]
    if failed:
        raise RuntimeError(f"{len(failed)} runs failed, e.g.: {failed[0]['message']}")
    return {"workers": workers, "elapsed": elapsed, "runs_per_minute": 60.0 * runs / elapsed,
            "mean_run_wall": sum(r["wall_time"] for r in rows) / len(rows),
            "mean_run_cpu": sum(r["cpu_time"] for r in rows) / len(rows),
            "processes": len({r["pid"] for r in rows})}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=8, help="runs per measurement (8)")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated s per run (10)")
    parser.add_argument("--workers", default="1,2", help="worker counts to compare (1,2)")
    parser.add_argument("--fmu", help="the FMU (default $VH_FMU or build/fmu/VirtualHuman.fmu)")
    args = parser.parse_args(argv)
    fmu = vhfmu.fmu_path(args.fmu)
    counts = [int(w) for w in args.workers.split(",")]
    results = []
    print(f"{args.runs} runs of S1 (front, 2 m, constraint on), {args.duration:g} s simulated each")
    # wall s per run well above cpu s per run: the cores were shared with other work.
    print(f"{'workers':>8} {'elapsed s':>10} {'runs/min':>9} {'wall s/run':>11} "
          f"{'cpu s/run':>10} {'x real time':>12}")
    print(f"(load average before: {os.getloadavg()[0]:.2f}; other work on the cores skews "
          f"the ratio)")
    for w in counts:
        r = measure(fmu, w, args.runs, args.duration)
        results.append(r)
        print(f"{w:>8} {r['elapsed']:>10.1f} {r['runs_per_minute']:>9.2f} "
              f"{r['mean_run_wall']:>11.2f} {r['mean_run_cpu']:>10.2f} "
              f"{args.duration / r['mean_run_wall']:>12.2f}", flush=True)
    if len(results) >= 2:
        base, best = results[0], results[-1]
        ratio = best["runs_per_minute"] / base["runs_per_minute"]
        print(f"scaling {base['workers']} -> {best['workers']} workers: {ratio:.2f} "
              f"(ideal {best['workers'] / base['workers']:.1f}; goal >= 1.8 for 1 -> 2)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
