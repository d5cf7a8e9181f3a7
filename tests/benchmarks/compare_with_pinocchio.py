#!/usr/bin/env python3
"""Compares the C++ dynamics benchmark with Pinocchio's same calls on the same URDF.

    compare_with_pinocchio.py [BENCHMARK_BINARY] [--urdf PATH] [--seconds S]

Runs vh_dynamics_benchmark (default build/tests/benchmarks/vh_dynamics_benchmark), then times
Pinocchio from Python on random states drawn like the C++ ones, and prints a table. It reports;
it does not judge: the exit status is 0 whatever the ratios (non-zero only if something fails
to run).

Python call overhead is of the order of a microsecond per call, comparable with the algorithms
themselves, so it is measured rather than ignored: every timed Python function is also run,
unchanged, on a one-body model (a free flyer carrying one body and the same number of frames).
That run costs the same interpreter loop, argument conversions, dispatch and result arrays but
almost no dynamics, so its time is taken as the overhead of the call. Subtracting it slightly
overstates the overhead (the one body still costs a few tens of nanoseconds) and leaves in the
copy of the full-size result into a fresh numpy array (largest for crba's 45 x 45 matrix).
"""

import argparse
import gc
import itertools
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_BINARY = REPO_ROOT / "build" / "tests" / "benchmarks" / "vh_dynamics_benchmark"
DEFAULT_URDF = REPO_ROOT / "model" / "urdf" / "virtual_human.urdf"
FRAME_NAMES = ["lhand", "rhand", "lfoot_c1", "lfoot_c2", "lfoot_c3", "lfoot_c4",
               "rfoot_c1", "rfoot_c2", "rfoot_c3", "rfoot_c4"]
ALGORITHMS = ["rnea", "crba", "aba", "com_jacobian", "task_jacobians"]
NUM_STATES = 100
NUM_BATCHES = 7
RATIO_GOAL = 1.5


def random_states(model, rng):
    """States drawn as vh::randomConfiguration does, plus random v, a and tau."""
    states = []
    for _ in range(NUM_STATES):
        q = np.empty(model.nq)
        q[:3] = rng.uniform(-1.0, 1.0, 3)
        quat = rng.normal(size=4)
        q[3:7] = quat / np.linalg.norm(quat)
        q[7:] = rng.uniform(model.lowerPositionLimit[7:], model.upperPositionLimit[7:])
        v = rng.uniform(-1.0, 1.0, model.nv)
        a = rng.uniform(-1.0, 1.0, model.nv)
        tau = 10.0 * rng.uniform(-1.0, 1.0, model.nv)
        states.append((q, v, a, tau))
    return states


def make_calls(model, data, frame_ids):
    """The timed Python functions of one state; the same code serves both models."""
    lwa = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED

    def task_jacobians(s):
        pin.computeJointJacobians(model, data, s[0])
        pin.updateFramePlacements(model, data)
        for f in frame_ids:
            pin.getFrameJacobian(model, data, f, lwa)

    return {
        "rnea": lambda s: pin.rnea(model, data, s[0], s[1], s[2]),
        "crba": lambda s: pin.crba(model, data, s[0]),
        "aba": lambda s: pin.aba(model, data, s[0], s[1], s[3]),
        "com_jacobian": lambda s: pin.jacobianCenterOfMass(model, data, s[0]),
        "task_jacobians": task_jacobians,
    }


def run_calls(call, states, n):
    start = time.perf_counter()
    for s in itertools.islice(itertools.cycle(states), n):
        call(s)
    return time.perf_counter() - start


def time_call(call, states, budget):
    """Median microseconds per call over NUM_BATCHES batches filling about `budget` seconds."""
    n = NUM_STATES
    elapsed = run_calls(call, states, n)  # also warms up
    while elapsed < 0.01 * budget:
        n *= 2
        elapsed = run_calls(call, states, n)
    batch = max(1, int(budget / NUM_BATCHES / (elapsed / n)))
    return statistics.median(1e6 * run_calls(call, states, batch) / batch
                             for _ in range(NUM_BATCHES))


def one_body_model(num_frames):
    """A free flyer carrying one body and num_frames operational frames: the overhead probe."""
    model = pin.Model()
    joint = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root_joint")
    model.appendBodyToJoint(joint, pin.Inertia.FromBox(1.0, 0.1, 0.2, 0.3), pin.SE3.Identity())
    body_frame = model.addBodyFrame("body", joint, pin.SE3.Identity(), 0)
    frame_ids = []
    for k in range(num_frames):
        frame = pin.Frame("frame%d" % k, joint, body_frame, pin.SE3.Identity(),
                          pin.FrameType.OP_FRAME)
        frame_ids.append(model.addFrame(frame))
    return model, frame_ids


def run_ours(binary, urdf, seconds):
    done = subprocess.run([str(binary), str(urdf), "--json", "--seconds", str(seconds)],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit("%s failed (%d):\n%s" % (binary, done.returncode, done.stderr))
    return json.loads(done.stdout)["results"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary", nargs="?", default=str(DEFAULT_BINARY))
    parser.add_argument("--urdf", default=str(DEFAULT_URDF))
    parser.add_argument("--seconds", type=float, default=0.3,
                        help="time budget per algorithm and per side (default 0.3)")
    args = parser.parse_args()

    # Ours first, alone, so that the two sides do not compete for the cores.
    ours = run_ours(args.binary, args.urdf, args.seconds)

    rng = np.random.default_rng(42)
    model = pin.buildModelFromUrdf(args.urdf, pin.JointModelFreeFlyer())
    data = model.createData()
    frame_ids = [model.getFrameId(name) for name in FRAME_NAMES]
    missing = [n for n, f in zip(FRAME_NAMES, frame_ids) if f >= model.nframes]
    if missing:
        sys.exit("frames not in %s: %s" % (args.urdf, ", ".join(missing)))
    tiny, tiny_frames = one_body_model(len(FRAME_NAMES))
    tiny_data = tiny.createData()

    calls = make_calls(model, data, frame_ids)
    tiny_calls = make_calls(tiny, tiny_data, tiny_frames)
    states = random_states(model, rng)
    tiny_states = random_states(tiny, rng)

    gc.disable()  # as timeit does: a collection inside a batch is not the algorithm's cost
    try:
        raw = {name: time_call(calls[name], states, args.seconds) for name in ALGORITHMS}
        overhead = {name: time_call(tiny_calls[name], tiny_states, args.seconds)
                    for name in ALGORITHMS}
        trivial = time_call(lambda s: pin.isNormalized(tiny, s[0]), tiny_states, args.seconds)
        empty = time_call(lambda s: None, tiny_states, args.seconds)
    finally:
        gc.enable()

    print("URDF %s: nq %d, nv %d, %d joints; pinocchio %s, python %s"
          % (args.urdf, model.nq, model.nv, model.njoints - 1, pin.__version__,
             sys.version.split()[0]))
    print("Python per-call overhead for reference: empty loop + lambda %.3f us, "
          "trivial pinocchio call (isNormalized) %.3f us" % (empty, trivial))
    print("overhead = the same Python call on a one-body model (task_jacobians: 12 calls)")
    print()
    header = "%-15s %10s %10s %10s %12s %8s" % ("algorithm", "ours", "pin raw", "overhead",
                                                 "pin - ovh", "ratio")
    print(header)
    print("%-15s %10s %10s %10s %12s %8s" % ("", "(us)", "(us)", "(us)", "(us)",
                                             "ours/pin"))
    print("-" * len(header))
    for name in ALGORITHMS:
        corrected = raw[name] - overhead[name]
        if corrected > 0.0:
            ratio = ours[name] / corrected
            ratio_text = "%8.2f" % ratio
            mark = "  > %.1f" % RATIO_GOAL if ratio > RATIO_GOAL else ""
        else:
            ratio_text, mark = "%8s" % "n/a", "  (overhead >= raw)"
        print("%-15s %10.3f %10.3f %10.3f %12.3f %s%s" % (name, ours[name], raw[name],
                                                          overhead[name], corrected,
                                                          ratio_text, mark))
    return 0


if __name__ == "__main__":
    sys.exit(main())
