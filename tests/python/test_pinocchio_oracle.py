"""Our dynamics against Pinocchio's on the same URDF, for 100 random states.

The C++ side runs in tests/probe/vh_dynamics_probe (its header comment gives the file layout);
every quantity must agree with Pinocchio to a relative error of at most 1e-9.
"""
import subprocess

import numpy as np
import pinocchio as pin
import pytest

STATES = 100
TOLERANCE = 1e-9


@pytest.fixture(scope="module")
def pin_model(urdf_path):
    return pin.buildModelFromUrdf(str(urdf_path), pin.JointModelFreeFlyer())


def random_states(model, count, random_configuration, seed=20261212):
    """q within the joint limits with a uniformly random unit quaternion (the
    random_configuration fixture); random v, a, tau."""
    rng = np.random.default_rng(seed)
    states = []
    for _ in range(count):
        q = random_configuration(model, rng)
        v, a = rng.normal(size=model.nv), rng.normal(size=model.nv)
        tau = 10.0 * rng.normal(size=model.nv)
        states.append((q, v, a, tau))
    return states


def read_probe_output(path, count):
    """Splits the probe's output into one dict of arrays per state."""
    raw = path.read_bytes()
    header, body = raw.split(b"\n", 1)
    fields = header.decode().split()
    nq, nv, nframes = (int(x) for x in fields[:3])
    frames = fields[3:3 + nframes]
    values = np.frombuffer(body, dtype="<f8")
    layout = [("M", (nv, nv)), ("nle", (nv,)), ("g", (nv,)), ("rnea", (nv,)), ("aba", (nv,)),
              ("com", (3,)), ("vcom", (3,)), ("Jcom", (3, nv)), ("energies", (2,))]
    for name in frames:
        layout += [(f"{name}.p", (3,)), (f"{name}.R", (3, 3)), (f"{name}.J", (6, nv))]
    per_state = sum(int(np.prod(shape)) for _, shape in layout)
    assert values.size == per_state * count, "probe output has the wrong size"
    results, offset = [], 0
    for _ in range(count):
        record = {}
        for name, shape in layout:
            size = int(np.prod(shape))
            record[name] = values[offset:offset + size].reshape(shape)
            offset += size
        results.append(record)
    return nq, nv, frames, results


@pytest.fixture(scope="module")
def probe_results(pin_model, build_dir, urdf_path, tmp_path_factory, random_configuration):
    states = random_states(pin_model, STATES, random_configuration)
    work = tmp_path_factory.mktemp("probe")
    inputs, outputs = work / "states.bin", work / "results.bin"
    np.concatenate([np.concatenate(s) for s in states]).astype("<f8").tofile(inputs)
    probe = build_dir / "tests" / "probe" / "vh_dynamics_probe"
    subprocess.run([str(probe), str(urdf_path), str(inputs), str(outputs)], check=True)
    return states, read_probe_output(outputs, STATES)


def pinocchio_reference(model, data, q, v, a, tau, frames):
    ref = {}
    M = pin.crba(model, data, q)
    ref["M"] = np.triu(M) + np.triu(M, 1).T  # Pinocchio fills the upper triangle
    ref["nle"] = pin.nonLinearEffects(model, data, q, v).copy()
    ref["g"] = pin.computeGeneralizedGravity(model, data, q).copy()
    ref["rnea"] = pin.rnea(model, data, q, v, a).copy()
    ref["aba"] = pin.aba(model, data, q, v, tau).copy()
    pin.centerOfMass(model, data, q, v)
    ref["com"], ref["vcom"] = data.com[0].copy(), data.vcom[0].copy()
    ref["Jcom"] = pin.jacobianCenterOfMass(model, data, q).copy()
    ref["energies"] = np.array([pin.computeKineticEnergy(model, data, q, v),
                                pin.computePotentialEnergy(model, data, q)])
    pin.framesForwardKinematics(model, data, q)
    for name in frames:
        fid = model.getFrameId(name)
        ref[f"{name}.p"] = data.oMf[fid].translation.copy()
        ref[f"{name}.R"] = data.oMf[fid].rotation.copy()
        ref[f"{name}.J"] = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED).copy()
    return ref


def relative_error(ours, theirs):
    scale = max(np.linalg.norm(theirs), np.linalg.norm(ours))
    return 0.0 if scale == 0.0 else np.linalg.norm(ours - theirs) / scale


def test_same_joint_order_and_sizes(pin_model, probe_results):
    _, (nq, nv, _, _) = probe_results
    assert (nq, nv) == (pin_model.nq, pin_model.nv) == (46, 45)
    # root_joint then the 39 revolute joints, depth-first in URDF order
    assert list(pin_model.names)[1] == "root_joint"
    assert all(pin_model.joints[j].nq == 1 for j in range(2, pin_model.njoints))
    assert abs(sum(i.mass for i in pin_model.inertias) - 70.0) < 0.5


def test_dynamics_agree_with_pinocchio(pin_model, probe_results):
    states, (_, _, frames, ours) = probe_results
    data = pin_model.createData()
    worst = {}
    for (q, v, a, tau), mine in zip(states, ours):
        ref = pinocchio_reference(pin_model, data, q, v, a, tau, frames)
        for key, value in ref.items():
            worst[key] = max(worst.get(key, 0.0), relative_error(mine[key], value))
    report = ", ".join(f"{k} {e:.1e}" for k, e in sorted(worst.items(), key=lambda kv: -kv[1])[:6])
    failing = {k: e for k, e in worst.items() if e > TOLERANCE}
    assert not failing, f"relative errors above {TOLERANCE}: {failing}"
    print(f"worst relative errors over {STATES} states: {report}")
