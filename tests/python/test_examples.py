"""The fmpy examples (the package examples/vhfmu/, run_scenario.py, sweep.py).

- the stick figure's kinematics against Pinocchio (joint order, frame placements);
- run_scenario.py writes its files and its CSV holds the FMU's numbers, bit for bit equal to a
  direct fmpy.simulate_fmu of the same run; bad --set arguments exit 2 and list the valid names;
- one FMU instance reused with fmi2Reset gives the numbers of a fresh simulate_fmu;
- a sweep on a 2-worker LocalCluster gives the same per-run numbers as the same runs serially,
  and a run the FMU rejects (radius 0) is a failed row with the FMU's message.

Simulated runs are kept to 1-2 s: the FMU runs at about 2x real time on the 2-core machine.
"""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
sys.path.insert(0, str(EXAMPLES))
import sweep  # noqa: E402
import vhfmu  # noqa: E402

HAND_AND_FOOT_FRAMES = ["lhand", "rhand"] + [f"{s}foot_c{i}" for s in "lr" for i in range(1, 5)]


def assert_same_kinematics(urdf, frames, random_configuration, count=5, seed=7):
    """Our forward kinematics and Pinocchio's: same q layout, frame positions within 1e-9, at
    `count` random configurations (the random_configuration fixture)."""
    kin = vhfmu.UrdfKinematics(urdf)
    model = pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
    data = model.createData()
    assert kin.nq == model.nq
    assert kin.moving_joints == list(model.names)[2:]  # after 'universe' and the free flyer
    rng = np.random.default_rng(seed)
    for _ in range(count):
        q = random_configuration(model, rng)
        pin.framesForwardKinematics(model, data, q)
        placements = kin.placements(q)
        for name in frames:
            oMf = data.oMf[model.getFrameId(name)]
            R, p = placements[name]
            np.testing.assert_allclose(p, oMf.translation, rtol=0, atol=1e-9, err_msg=name)
            np.testing.assert_allclose(R, oMf.rotation, rtol=0, atol=1e-9, err_msg=name)
    return kin


# ------------------------------------------------------------------ kinematics (no FMU needed)


def test_stick_figure_kinematics_match_pinocchio(urdf_path, random_configuration):
    kin = assert_same_kinematics(urdf_path, HAND_AND_FOOT_FRAMES, random_configuration)
    assert kin.root == "pelvis" and kin.nq == 46 and len(kin.moving_joints) == 39
    # Every link, not just the extremities: a wrong joint anywhere would show.
    assert_same_kinematics(urdf_path, kin.links, random_configuration, count=3, seed=11)


def test_joint_order_is_depth_first_by_joint_name(tmp_path, random_configuration):
    """Where the rules differ: urdfdom (hence Pinocchio) visits a link's children in the order
    of their joint's name, not their link's name nor the file's order; origins with roll, pitch,
    yaw and a prismatic joint, which the body's URDF does not have, are covered here too."""
    def joint(name, parent, child, kind="revolute", xyz="0.1 0.2 0.3", rpy="0.3 -0.4 0.5",
              axis="0.6 0 0.8"):
        limit = '<limit lower="-1" upper="1" effort="1" velocity="1"/>' if kind != "fixed" else ""
        return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/>'
                f'<child link="{child}"/><origin xyz="{xyz}" rpy="{rpy}"/>'
                f'<axis xyz="{axis}"/>{limit}</joint><link name="{child}"/>')

    urdf = tmp_path / "order.urdf"
    urdf.write_text('<robot name="order"><link name="base"/>'
                    + joint("c_joint", "base", "a_link")
                    + joint("a_joint", "base", "z_link", rpy="1.0 0.2 -2.0")
                    + joint("b_slide", "z_link", "m_link", kind="prismatic", axis="0 1 1")
                    + joint("a_tip", "z_link", "y_link", kind="fixed")
                    + joint("b_joint", "base", "b_link", axis="0 0 -1")
                    + "</robot>")
    kin = assert_same_kinematics(urdf, ["a_link", "z_link", "m_link", "y_link", "b_link"],
                                 random_configuration)
    assert kin.moving_joints == ["a_joint", "b_slide", "b_joint", "c_joint"]


def test_stick_figure_stands_on_its_soles(urdf_path):
    """Zero posture with the pelvis 0.929 m up (README: straight legs, flat feet): the eight
    sole corners are on the ground, the hands hang straight under the shoulders (0.18 m to
    each side, URDF), below the hips."""
    kin = vhfmu.UrdfKinematics(urdf_path)
    q = np.zeros(kin.nq)
    q[2], q[6] = 0.929, 1.0
    pos = kin.positions(q)
    corners = np.array([pos[f] for f in HAND_AND_FOOT_FRAMES[2:]])
    np.testing.assert_allclose(corners[:, 2], 0.0, atol=1e-3)
    assert pos["lhand"][:2] == pytest.approx([0.0, 0.18], abs=1e-12)
    assert pos["rhand"][:2] == pytest.approx([0.0, -0.18], abs=1e-12)
    assert 0.6 < pos["lhand"][2] < 0.929
    segments = kin.segments(q)
    sole = [s for s in segments if s[0] == "lfoot_sole"]
    assert len(sole) == 4
    outline = {tuple(np.round(p, 12)) for _, a, b in sole for p in (a, b)}
    assert outline == {tuple(np.round(pos[f"lfoot_c{i}"], 12)) for i in range(1, 5)}


def test_collision_shapes_match_pinocchio(urdf_path, random_configuration):
    """Each <collision> element placed as pin.buildGeomFromUrdf and updateGeometryPlacements
    place it (Pinocchio names it link_index), with the same size; each cylinder grouped with the
    two spheres on its ends (a capsule)."""
    kin = vhfmu.UrdfKinematics(urdf_path)
    model = pin.buildModelFromUrdf(str(urdf_path), pin.JointModelFreeFlyer())
    geom = pin.buildGeomFromUrdf(model, str(urdf_path), pin.GeometryType.COLLISION)
    data, gdata = model.createData(), geom.createData()
    assert len(kin.shapes) == geom.ngeoms == 40 and len(kin.capsules) == 11
    rng = np.random.default_rng(5)
    for _ in range(3):
        q = random_configuration(model, rng)
        pin.updateGeometryPlacements(model, data, geom, gdata, q)
        placed = kin.shape_placements(q)
        ours = {f"{shape.link}_{shape.index}": (shape, R, p) for shape, R, p in placed}
        for obj, oMg in zip(geom.geometryObjects, gdata.oMg):
            shape, R, p = ours[obj.name]
            np.testing.assert_allclose(p, oMg.translation, rtol=0, atol=1e-9, err_msg=obj.name)
            np.testing.assert_allclose(R, oMg.rotation, rtol=0, atol=1e-9, err_msg=obj.name)
            g = obj.geometry
            size = {"sphere": lambda: (g.radius,), "cylinder": lambda: (g.radius, 2 * g.halfLength),
                    "box": lambda: tuple(2 * g.halfSide)}[shape.kind]()
            np.testing.assert_allclose(shape.size, size, rtol=0, atol=1e-12, err_msg=obj.name)
        for cylinder, ends in kin.capsules:
            _, R, p = placed[cylinder]
            radius, length = kin.shapes[cylinder].size
            tips = sorted([tuple(p - 0.5 * length * R[:, 2]), tuple(p + 0.5 * length * R[:, 2])])
            np.testing.assert_allclose(tips, sorted(tuple(placed[e][2]) for e in ends), atol=1e-6)
            assert all(kin.shapes[e].size == (radius,) for e in ends)


def test_shape_outlines_are_the_projected_extents(urdf_path, random_configuration):
    """A solid's outline in a view is convex and counter-clockwise and spans what the solid
    spans along the view's two axes: a sphere its centre +- r, a capsule its ends +- r, a box
    its corners."""
    kin = vhfmu.UrdfKinematics(urdf_path)
    model = pin.buildModelFromUrdf(str(urdf_path), pin.JointModelFreeFlyer())
    q = random_configuration(model, np.random.default_rng(9))
    solids = kin.solids(q)
    assert sorted(kind for _, kind, _ in solids).count("capsule") == 11 and len(solids) == 18
    for view, axes in vhfmu.VIEWS.items():
        for link, kind, data in solids:
            outline = vhfmu.shape_outline(kind, data, view)
            edges = np.roll(outline, -1, axis=0) - outline
            following = np.roll(edges, -1, axis=0)
            turns = edges[:, 0] * following[:, 1] - edges[:, 1] * following[:, 0]
            assert np.all(turns > 0), (link, view)
            if kind == "box":
                R, centre, sides = data
                signs = np.array(np.meshgrid([-0.5, 0.5], [-0.5, 0.5], [-0.5, 0.5])).reshape(3, -1).T
                extent = centre + (signs * np.asarray(sides)) @ R.T
                lo, hi = extent.min(axis=0), extent.max(axis=0)
            else:
                centres = np.array([data[0]] if kind == "sphere" else data[:2])
                lo, hi = centres.min(axis=0) - data[-1], centres.max(axis=0) + data[-1]
            np.testing.assert_allclose(outline.min(axis=0), lo[list(axes)], atol=1e-12, err_msg=link)
            np.testing.assert_allclose(outline.max(axis=0), hi[list(axes)], atol=1e-12, err_msg=link)


# ------------------------------------------------------------------ the FMU


# fmu_file (the built FMU): conftest.py


@pytest.fixture(scope="session")
def md(fmu_file):
    return vhfmu.model_description(fmu_file)


@pytest.fixture(scope="session")
def pose(fmu_file):
    return vhfmu.read_initial_pose(fmu_file)


def run_script(name, *args, timeout=600):
    return subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)],
                          capture_output=True, text=True, timeout=timeout)


def direct_simulate_fmu(fmu, csv, duration):
    """fmpy.simulate_fmu, called here without the examples' helpers, with the run's inputs (as
    the CSV recorded them) held constant, recording the CSV's columns."""
    import fmpy

    names = [n for n in csv if n != "time"]
    targets = [n for n in names if n.startswith("target.") and "_constrained" not in n]
    dtype = [("time", float)] + [(n, float) for n in targets] + [("constraint.enabled", bool)]
    values = tuple(csv[n][0] for n in targets) + (bool(csv["constraint.enabled"][0]),)
    # Held from t = 0 on: two rows at t = 0 (see vhfmu.input_signals for why not one row, nor
    # rows at 0 and the end).
    signals = np.array([(0.0,) + values] * 2, dtype=dtype)
    return fmpy.simulate_fmu(str(fmu), stop_time=duration, output_interval=0.01, input=signals,
                             output=names)


def test_scenario_targets_are_the_papers(pose):
    """S1-S3 as DESIGN.md and model/simulation/scenario.cpp define them."""
    com, lh, rh, h = pose.com, pose.lhand, pose.rhand, pose.shoulder_height
    assert 69.0 < pose.mass < 71.0 and 1.2 < h < 1.6 and 0.9 < com[2] < 1.1
    front = vhfmu.scenario_targets("front", pose)
    assert [front[f"target.com.{a}"] for a in "xyz"] == list(com)
    assert [front[f"target.lhand.{a}"] for a in "xyz"] == [com[0] + 2.0, lh[1], h]
    assert [front[f"target.rhand.{a}"] for a in "xyz"] == [com[0] + 2.0, rh[1], h]
    right = vhfmu.scenario_targets("right", pose)
    assert [right[f"target.lhand.{a}"] for a in "xyz"] == [lh[0], -2.0, h]
    assert [right[f"target.rhand.{a}"] for a in "xyz"] == [rh[0], -2.0, h]
    ground = vhfmu.scenario_targets("ground", pose)
    assert [ground[f"target.lhand.{a}"] for a in "xyz"] == [com[0] + 0.35, lh[1], 0.05]
    near = vhfmu.scenario_targets("front", pose, distance=0.5)
    assert near["target.rhand.x"] == com[0] + 0.5


def test_run_scenario_writes_the_fmus_numbers(fmu_file, pose, tmp_path):
    # S3 (ground): it does not fall without the constraint, so both 2 s runs stay quick (a
    # falling VH slows the integration ~10-fold).
    duration = 2.0
    done = run_script("run_scenario.py", "ground", "--duration", duration, "--out", tmp_path,
                      "--fmu", fmu_file)
    assert done.returncode == 0, done.stderr
    for name in ("ground_constrained.csv", "ground_unconstrained.csv", "ground_force.png",
                 "ground_com.png", "ground_snapshots.png"):
        assert (tmp_path / name).stat().st_size > 1000, name
    targets = vhfmu.scenario_targets("ground", pose)
    for constrained in (True, False):
        csv = vhfmu.read_csv(tmp_path / f"ground_{'' if constrained else 'un'}constrained.csv")
        assert np.all(csv["constraint.enabled"] == constrained)
        for name, value in targets.items():  # the FMU saw exactly the scenario's targets
            assert np.all(csv[name] == value), name
        assert len(csv["time"]) == int(round(duration / 0.01)) + 1
        np.testing.assert_array_equal(np.diff(csv["time"]) > 0, True)
        for required in ("com.x", "force.lhand.norm", "q[46]", "tau[39]", "domain.radius",
                         "status.fallen", "qp.status"):
            assert required in csv
        reference = direct_simulate_fmu(fmu_file, csv, duration)
        for name in csv:
            np.testing.assert_array_equal(csv[name], reference[name].astype(float), err_msg=name)
        # Reaching for the ground: a task force on both hands from the first period on.
        assert csv["force.lhand.norm"][1] > 1.0 and csv["force.rhand.norm"][1] > 1.0
    constrained = vhfmu.read_csv(tmp_path / "ground_constrained.csv")
    free = vhfmu.read_csv(tmp_path / "ground_unconstrained.csv")
    assert constrained["force.lhand.norm"].mean() < 0.5 * free["force.lhand.norm"].mean()
    assert constrained["com.distance"].max() <= constrained["domain.radius"][0]


def test_run_scenario_keeps_a_run_the_fmu_stops(fmu_file, tmp_path):
    """With the fewest CVODE steps per period solver.max_steps allows, the unconstrained S1's
    landing fails: the FMU returns fmi2Discard with fmi2Terminated, fmpy stops there, and the
    script says so
    and still writes the CSV (equal to the same run on a reused instance) and the figures."""
    done = run_script("run_scenario.py", "front", "--no-constraint", "--duration", 2.0,
                      "--set", "solver.max_steps=200",
                      "--out", tmp_path, "--fmu", fmu_file)
    assert done.returncode == 0, done.stderr
    assert "note: the FMU stopped the run at t = " in done.stdout
    assert not (tmp_path / "front_constrained.csv").exists()
    for name in ("front_force.png", "front_com.png", "front_snapshots.png"):
        assert (tmp_path / name).stat().st_size > 1000, name
    csv = vhfmu.read_csv(tmp_path / "front_unconstrained.csv")
    assert 0.0 <= csv["time"][-1] < 2.0 - 0.01
    with vhfmu.FmuSession(fmu_file) as session:
        tolerances = {"solver.max_steps": 200}
        pose = session.initial_pose(tolerances)
        run = session.run(vhfmu.scenario_targets("front", pose), False, 2.0, tolerances)
    assert run.stopped_early and run.t_end == csv["time"][-1]
    assert any(m.status == vhfmu.FMI2_DISCARD for m in run.messages)
    for name in csv:
        np.testing.assert_array_equal(csv[name], run.data[name].astype(float), err_msg=name)


def test_run_scenario_rejects_unknown_parameter(fmu_file, md, tmp_path):
    done = run_script("run_scenario.py", "front", "--set", "hand.kpp=400", "--out", tmp_path,
                      "--fmu", fmu_file)
    assert done.returncode == 2
    assert "unknown parameter 'hand.kpp'" in done.stderr
    for name in vhfmu.parameter_variables(md):
        assert f"  {name}:" in done.stderr, name
    assert not list(tmp_path.iterdir())  # nothing run, nothing written
    bad = run_script("run_scenario.py", "front", "--set", "hand.kp=fast", "--out", tmp_path,
                     "--fmu", fmu_file)
    assert bad.returncode == 2 and "bad value 'fast'" in bad.stderr and "  com.kp:" in bad.stderr


def test_validate_parameters(md):
    assert vhfmu.validate_parameters(md, {"hand.kp": "250", "domain.radius": 0.1}) == {
        "hand.kp": 250.0, "domain.radius": 0.1}
    with pytest.raises(ValueError, match="(?s)unknown parameter 'nope'.*valid parameters:.*  domain.radius:"):
        vhfmu.validate_parameters(md, {"nope": 1})
    with pytest.raises(ValueError, match="bad value 'nan'"):
        vhfmu.validate_parameters(md, {"hand.kp": "nan"})
    radius = vhfmu.parameter_variables(md)["domain.radius"]
    lo = vhfmu._bound(radius, "min")
    if lo is not None:  # the declared range is checked when the model description has one
        with pytest.raises(ValueError, match="outside"):
            vhfmu.validate_parameters(md, {"domain.radius": lo - 1.0})


def test_reused_instance_matches_simulate_fmu(fmu_file, pose):
    """Runs on one instance: a run with other parameters, then one the FMU rejects (it leaves
    the instance in its error state), then the run under test: after fmi2Reset it gives exactly
    what a fresh fmpy.simulate_fmu gives."""
    targets = vhfmu.scenario_targets("right", pose)
    with vhfmu.FmuSession(fmu_file) as session:
        first, rejected, reused = vhfmu.run_many(session, [
            {"targets": vhfmu.scenario_targets("front", pose), "constraint": False,
             "duration": 0.5, "parameters": {"hand.kp": 200.0}},
            {"targets": targets, "duration": 0.5, "parameters": {"domain.radius": -1.0}},
            {"targets": targets, "constraint": True, "duration": 1.0}])
        assert session.runs == 2 and not session.broken
    assert first.t_end == pytest.approx(0.5) and not first.stopped_early
    assert isinstance(rejected, vhfmu.FmuRunError) and rejected.status == vhfmu.FMI2_ERROR
    assert "domain.radius" in str(rejected) and any(
        m.status == vhfmu.FMI2_ERROR and "domain.radius" in m.message for m in rejected.messages)
    fresh = vhfmu.simulate(fmu_file, targets, True, 1.0)
    assert reused.data.dtype.names == fresh.data.dtype.names
    for name in fresh.data.dtype.names:
        np.testing.assert_array_equal(reused.data[name], fresh.data[name], err_msg=name)
    assert not np.array_equal(first.data["com.y"][:50], reused.data["com.y"][:50])


SWEEP_YAML = """\
duration: 1.0
grid:
  distance: [0.5, 1.0, 2.0]
  direction: [front, right]
  constraint: [on]
runs:
  - {direction: right, distance: 0.5, constraint: off}
  - {direction: front, distance: 2.0, radius: 0.0}
"""


def test_sweep_on_dask_equals_serial(fmu_file, tmp_path):
    import yaml

    grid = tmp_path / "grid.yaml"
    grid.write_text(SWEEP_YAML)
    done = run_script("sweep.py", "--grid", grid, "--workers", 2, "--out", tmp_path,
                      "--fmu", fmu_file)
    assert done.returncode == 0, done.stderr
    assert "8/8 runs done, 1 failed" in done.stderr
    assert (tmp_path / "sweep.png").stat().st_size > 1000
    rows = sweep.read_table(tmp_path / "sweep.csv")
    assert len(rows) == 8
    assert len({r["pid"] for r in rows if r["ok"]}) == 2  # both workers ran some

    bad = rows[7]
    assert bad["domain.radius"] == 0.0 and not bad["ok"]
    assert "fmi2SetReal" in bad["message"] and "FMU log:" in bad["message"]
    assert "domain.radius" in bad["message"].split("FMU log:")[1]
    assert all(r["ok"] for r in rows[:7]), [r["message"] for r in rows[:7]]

    runs = sweep.build_runs(yaml.safe_load(SWEEP_YAML), {k: None for k in sweep.AXES}, None, {})
    serial = sweep.run_serial(runs, fmu_file)
    for i, (distributed, local) in enumerate(zip(rows, serial)):
        assert distributed["ok"] == local["ok"], i
        assert (distributed["direction"], distributed["distance"], distributed["constraint"]) == (
            local["direction"], local["distance"], local["constraint"])
        if local["ok"]:
            assert distributed["fell"] == local["fell"], i
            for key in ("excursion_xy_over_radius", "excursion_3d_over_radius",
                        "excursion_xy_max", "mean_hand_force", "t_end"):
                assert distributed[key] == local[key], (i, key)
        else:
            assert distributed["message"] == local["message"]
    # The numbers say something: reaching farther pulls the hands harder, and the constrained
    # front run at 2 m keeps its CoM inside the sphere in the first second.
    front = [r for r in serial[:6] if r["direction"] == "front"]
    assert front[0]["mean_hand_force"] < front[-1]["mean_hand_force"]
    assert serial[4]["excursion_3d_over_radius"] <= 1.0


def test_sweep_stops_a_run_at_its_fall(fmu_file, tmp_path):
    """--stop-at-fall: the unconstrained S1 stops at its first sample with status.fallen; fell
    and fall_time come from the FMU's outputs, the same whether the run is stopped there or
    goes on; the CSV keeps them."""
    runs = sweep.build_runs({}, {"distance": "2", "direction": "front", "radius": None,
                                 "hand_kp": None, "constraint": "off"}, 3.0, {},
                            stop_at_fall=True)
    runs += sweep.build_runs({}, {"distance": "2", "direction": "front", "radius": None,
                                  "hand_kp": None, "constraint": "off"}, 3.0, {})
    stopped, full = sweep.run_serial(runs, fmu_file)
    assert stopped["ok"] and full["ok"], (stopped["message"], full["message"])
    assert stopped["fell"] and full["fell"]
    assert 0.1 <= stopped["fall_time"] <= 3.0
    assert stopped["fall_time"] == full["fall_time"]
    # declared fall.duration (0.2 s) after it began, at a 10 ms sample
    assert stopped["t_end"] == pytest.approx(stopped["fall_time"] + 0.2, abs=0.011)
    assert full["t_end"] == pytest.approx(3.0)
    assert "stopped at the fall" in stopped["message"]
    sweep.write_table(tmp_path / "sweep.csv", [stopped, full])
    rows = sweep.read_table(tmp_path / "sweep.csv")
    assert [r["stop_at_fall"] for r in rows] == [True, False]
    assert [r["fall_time"] for r in rows] == [stopped["fall_time"], full["fall_time"]]
