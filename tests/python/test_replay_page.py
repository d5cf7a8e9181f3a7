"""The replay page's writer without a browser: the URDF's visual shapes, the rotation ->
quaternion conversion, the link poses the page carries (the numpy forward kinematics, itself
tested against Pinocchio, in float32), examples/replay.py's columns and errors, the viewer
bundle's check, the inlining; and what the page draws of the interaction: the force arrows are
the CSV's interaction forces at the hand and pelvis frames, the triads exp(r) R_0, the box's
pose per frame the box's series, and CSVs without these columns still make a page."""
from __future__ import annotations

import base64
import csv
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples"))
import vhfmu  # noqa: E402
from vhfmu import replay_page  # noqa: E402
from replay_interaction_data import (BOX_SIZE, HAND_FORCES, box_series,  # noqa: E402
                                     interaction_run, write_columns as write_plain_columns)

REPLAY = REPO / "examples" / "replay.py"


def decode(text, shape):
    return np.frombuffer(base64.b64decode(text), dtype="<f4").reshape(shape)


@pytest.fixture(scope="module")
def short_run(fmu_file, pose_targets):
    """0.3 s of S1 without the constraint: every column the FMU records."""
    result = vhfmu.simulate(fmu_file, pose_targets, False, 0.3)
    return {name: result.data[name].astype(float) for name in result.data.dtype.names}


@pytest.fixture(scope="module")
def pose_targets(fmu_file):
    return vhfmu.scenario_targets("front", vhfmu.read_initial_pose(fmu_file))


@pytest.fixture(scope="module")
def model(fmu_file):
    return vhfmu.ReplayModel(vhfmu.urdf_source(fmu_file))


def write_columns(path, columns: dict, quoting=csv.QUOTE_MINIMAL):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f, quoting=quoting)
        writer.writerow(list(columns))
        writer.writerows(zip(*[[repr(float(x)) for x in v] for v in columns.values()]))


def page_data(path) -> dict:
    text = Path(path).read_text()
    match = re.search(r'<script id="run-data" type="application/json">(.*?)</script>', text, re.S)
    return json.loads(match.group(1))


def test_matrix_quaternion_inverts_quaternion_matrix():
    rng = np.random.default_rng(14)
    quats = list(rng.normal(size=(200, 4)))
    # near each branch of the conversion: w, x, y or z the largest component
    quats += [np.eye(4)[k] + 0.01 * rng.normal(size=4) for k in range(4)]
    for quat in quats:
        quat = quat / np.linalg.norm(quat)
        got = vhfmu.matrix_quaternion(vhfmu.quaternion_matrix(quat))
        expected = quat if quat[3] >= 0 else -quat
        np.testing.assert_allclose(got, expected, atol=1e-12)


def test_visuals_are_the_urdfs(urdf_path):
    """40 visual shapes, the same solids as the collision shapes (the URDF makes them
    identical), coloured by their materials; 70 kg."""
    urdf = urdf_path.read_bytes()
    visuals = vhfmu.urdf_visuals(urdf)
    shapes = vhfmu.UrdfKinematics(urdf).shapes
    assert len(visuals) == len(shapes) == 40
    for visual, shape in zip(visuals, shapes):
        assert (visual.link, visual.kind, visual.size) == (shape.link, shape.kind, shape.size)
        np.testing.assert_array_equal(visual.rotation, shape.rotation)
        np.testing.assert_array_equal(visual.translation, shape.translation)
    colours = {v.link: v.colour for v in visuals}
    assert colours["pelvis"] == (0.6, 0.6, 0.6)
    assert colours["l_thigh"] == (0.12, 0.47, 0.71) and colours["r_thigh"] == (0.84, 0.15, 0.16)
    assert vhfmu.urdf_mass(urdf) == pytest.approx(70.0, abs=0.05)


def test_page_run_carries_the_kinematics(model, short_run):
    """The link poses and sole corners the page draws at each instant are the forward
    kinematics of that instant's q (to float32's precision), the series are the run's."""
    run = model.page_run("free", short_run, "short run")
    n, links = len(short_run["time"]), len(model.links)
    assert run["n"] == n and run["end"] == short_run["time"][-1]
    poses = decode(run["poses"], (n, links, 7))
    corners = decode(run["corners"], (n, 8, 3))
    for i in (0, n // 2, n - 1):
        q = np.array([short_run[name][i] for name in model.q_names])
        placed = model.kinematics.placements(q)
        for l, link in enumerate(model.links):
            R, p = placed[link]
            np.testing.assert_allclose(poses[i, l, :3], p, atol=1e-6, err_msg=link)
            np.testing.assert_allclose(vhfmu.quaternion_matrix(poses[i, l, 3:]), R, atol=1e-6,
                                       err_msg=link)
        for c, link in enumerate(vhfmu.replay_data.CORNER_LINKS):
            np.testing.assert_allclose(corners[i, c], placed[link][1], atol=1e-6)
    # S1 records its orientation targets (0: hold the standing orientation): triads.
    assert set(run["series"]) == set(vhfmu.replay_data.SERIES_COLUMNS) | {
        "lhandTargetOrientation", "rhandTargetOrientation"}
    fn = np.column_stack([short_run[f"contact.fn[{k}]"] for k in range(1, 9)])
    np.testing.assert_allclose(decode(run["series"]["contactFn"], (n, 8)), fn, rtol=1e-6)
    np.testing.assert_allclose(decode(run["series"]["alpha"], (n,)), short_run["constraint.alpha"],
                               rtol=1e-6)
    # The standing VH's soles carry its weight.
    assert decode(run["series"]["contactFn"], (n, 8))[0].sum() == pytest.approx(
        model.body_weight, rel=0.01)


def test_replay_names_a_missing_q_column(fmu_file, short_run, tmp_path):
    columns = {k: v for k, v in short_run.items() if k != "q[17]"}
    write_columns(tmp_path / "run.csv", columns)
    out = tmp_path / "run.html"
    done = subprocess.run([sys.executable, str(REPLAY), str(tmp_path / "run.csv"), "--fmu",
                           str(fmu_file), "--out", str(out)], capture_output=True, text=True)
    assert done.returncode == 2
    assert "no column 'q[17]'" in done.stderr and "run.csv" in done.stderr
    assert not out.exists()


def test_replay_reads_another_tools_csv(fmu_file, short_run, tmp_path):
    """Columns prefixed with an instance path (as OMSimulator writes them), quoted names, only
    time and q: the page is written, labelled by the file, without the series it lacks; a
    second CSV with constraint.enabled is labelled by it."""
    prefixed = {("time" if k == "time" else f"model.root.vh.{k}"): v for k, v in short_run.items()
                if k == "time" or k.startswith("q[")}
    write_columns(tmp_path / "omsimulator.csv", prefixed, csv.QUOTE_ALL)
    write_columns(tmp_path / "ours.csv", short_run)
    out = tmp_path / "both.html"
    done = subprocess.run([sys.executable, str(REPLAY), str(tmp_path / "omsimulator.csv"),
                           str(tmp_path / "ours.csv"), "--fmu", str(fmu_file), "--out", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    data = page_data(out)
    assert [r["label"] for r in data["runs"]] == ["omsimulator", "without constraint"]
    assert data["runs"][0]["series"] == {}
    assert data["runs"][0]["poses"] == data["runs"][1]["poses"]
    bad = subprocess.run([sys.executable, str(REPLAY), str(tmp_path / "nope.csv"), "--fmu",
                          str(fmu_file), "--out", str(out)], capture_output=True, text=True)
    assert bad.returncode == 2 and "nope.csv" in bad.stderr


def test_a_missing_or_stale_bundle_says_run_setup(monkeypatch, tmp_path, urdf_path, short_run):
    monkeypatch.setattr(replay_page, "VIEWER_BUNDLE", tmp_path / "viewer.bundle.js")
    monkeypatch.setattr(replay_page, "VIEWER_STAMP", tmp_path / "viewer.bundle.sha256")
    runs = [("run", short_run, "run")]
    missing = r"is not built .* is missing\): run scripts/setup.sh"
    with pytest.raises(vhfmu.ViewerBundleError, match=missing):
        vhfmu.write_replay_page(tmp_path / "page.html", urdf_path.read_bytes(), runs, "t")
    (tmp_path / "viewer.bundle.js").write_text("/* built from older sources */")
    (tmp_path / "viewer.bundle.sha256").write_text("0" * 64)
    with pytest.raises(vhfmu.ViewerBundleError, match="older than its sources.*scripts/setup.sh"):
        vhfmu.write_replay_page(tmp_path / "page.html", urdf_path.read_bytes(), runs, "t")
    assert not (tmp_path / "page.html").exists()


def test_inlined_text_cannot_end_its_script():
    page = replay_page.render_page("a </script> title", {"label": "</SCRIPT><b>"}, [], {},
                                   "var s = '</script>';", "legend")
    assert len(re.findall(r"</script", page, re.IGNORECASE)) == 2  # the template's own two
    assert "<title>a &lt;/script&gt; title</title>" in page
    data = re.search(r'<script id="run-data" type="application/json">(.*?)</script>', page, re.S)
    assert json.loads(data.group(1))["model"] == {"label": "</SCRIPT><b>"}


def test_run_scenario_writes_the_page_unless_told_not_to(fmu_file, tmp_path):
    script = REPO / "examples" / "run_scenario.py"
    for flags, written in (([], True), (["--no-html"], False)):
        out = tmp_path / ("html" if written else "no_html")
        done = subprocess.run([sys.executable, str(script), "ground", "--no-constraint",
                               "--duration", "0.2", "--out", str(out), "--fmu", str(fmu_file),
                               *flags], capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        assert (out / "ground_snapshots.png").is_file()
        assert (out / "ground.html").is_file() == written
        if written:
            data = page_data(out / "ground.html")
            assert [r["label"] for r in data["runs"]] == ["without constraint"]
            assert data["runs"][0]["n"] == 21


@pytest.fixture(scope="module")
def pushed_run(fmu_file):
    """0.6 s standing, pushed at the pelvis, the hands holding a box's weight and turning."""
    return interaction_run(fmu_file)


def rotation_of(columns, prefix, i):
    return vhfmu.rotation_vector_matrix([columns[f"{prefix}.{a}"][i] for a in "xyz"])


def test_rotation_vector_matrix_is_a_rotation_about_its_axis():
    rng = np.random.default_rng(3)
    for r in list(rng.normal(size=(50, 3))) + [np.zeros(3), np.array([1e-10, 0, 0])]:
        R = vhfmu.rotation_vector_matrix(r)
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0)
        np.testing.assert_allclose(R @ r, r, atol=1e-12)  # the axis stays
        angle = np.linalg.norm(r)  # the same rotation as the quaternion's
        axis = r / angle if angle > 0 else np.array([1.0, 0.0, 0.0])
        quat = np.concatenate([np.sin(angle / 2) * axis, [np.cos(angle / 2)]])
        np.testing.assert_allclose(R, vhfmu.quaternion_matrix(quat), atol=1e-12)


def test_interaction_arrows_are_the_csv_forces_at_the_frames(model, pushed_run):
    """Each arrow: the CSV's interaction force (the page scales it), from the origin of its
    frame, which is the FMU's lhand.*, rhand.*, pelvis.* output at that instant."""
    run = model.page_run("pushed", pushed_run, "pushed run")
    n = len(pushed_run["time"])
    frames = decode(run["frames"], (n, 3, 7))
    page = model.page_model()
    assert page["frames"] == ["lhand", "rhand", "pelvis"]
    assert page["interactionForceScale"] > 0 and 0 < page["interactionForceThreshold"] <= 5
    for f, frame in enumerate(page["frames"]):
        force = np.column_stack([pushed_run[f"interaction.{frame}.force.{a}"] for a in "xyz"])
        np.testing.assert_allclose(decode(run["series"][f"{frame}Interaction"], (n, 3)), force,
                                   rtol=1e-6, atol=1e-6)
        origin = np.column_stack([pushed_run[f"{frame}.{a}"] for a in "xyz"])
        np.testing.assert_allclose(frames[:, f, :3], origin, atol=1e-6, err_msg=frame)
    pelvis = decode(run["series"]["pelvisInteraction"], (n, 3))
    pushed = np.linalg.norm(pelvis, axis=1) > 1
    assert 15 <= pushed.sum() <= 25  # 0.2 s of the 150 N push, every 10 ms
    np.testing.assert_allclose(np.linalg.norm(pelvis[pushed], axis=1), 150.0, rtol=1e-6)
    np.testing.assert_allclose(decode(run["series"]["lhandInteraction"], (n, 3))[1],
                               HAND_FORCES["lhand"], rtol=1e-6)


def test_triads_are_the_orientation_targets_and_the_hands(model, pushed_run):
    """The target triad: R^d = exp(target rotation) R_0, R_0 = exp(*hand.rotation at the first
    row); the hand's triad: exp(*hand.rotation) at each row."""
    run = model.page_run("pushed", pushed_run, "pushed run")
    n = len(pushed_run["time"])
    frames = decode(run["frames"], (n, 3, 7))
    for h, hand in enumerate(("lhand", "rhand")):
        quats = decode(run["series"][f"{hand}TargetOrientation"], (n, 4))
        R0 = rotation_of(pushed_run, f"{hand}.rotation", 0)
        for i in (0, n // 2, n - 1):
            Rd = rotation_of(pushed_run, f"target.{hand}.rotation", i) @ R0
            np.testing.assert_allclose(vhfmu.quaternion_matrix(quats[i]), Rd, atol=1e-6)
            np.testing.assert_allclose(vhfmu.quaternion_matrix(frames[i, h, 3:]),
                                       rotation_of(pushed_run, f"{hand}.rotation", i), atol=1e-6)
    # The right hand's target turns 0.6 rad about x from where it started.
    R = vhfmu.quaternion_matrix(decode(run["series"]["rhandTargetOrientation"], (n, 4))[-1])
    R0 = rotation_of(pushed_run, "rhand.rotation", 0)
    assert np.arccos((np.trace(R @ R0.T) - 1) / 2) == pytest.approx(0.6, abs=1e-6)


def box_run(model, run, series, **partner):
    page = model.page_run("carrying", run, "body", [{"kind": "box", "series": series, **partner}])
    return page["partners"]


def test_the_box_is_drawn_at_its_pose_every_frame(model, pushed_run):
    """The box's centre and orientation (exp(box.rotation)) at each instant, its size from
    its series; the grips are the points of the box nearest to the hands."""
    n = len(pushed_run["time"])
    series = box_series(pushed_run)
    (box,) = box_run(model, pushed_run, series)
    assert box["kind"] == "box" and box["size"] == list(BOX_SIZE)
    poses = decode(box["poses"], (n, 7))
    grips = decode(box["grips"], (n, 2, 3))
    for i in range(n):
        np.testing.assert_allclose(poses[i, :3], [series[f"box.{a}"][i] for a in "xyz"],
                                   atol=1e-6)
        R = rotation_of(series, "box.rotation", i)
        np.testing.assert_allclose(vhfmu.quaternion_matrix(poses[i, 3:]), R, atol=1e-6)
        for h, hand in enumerate(("lhand", "rhand")):
            local = R.T @ (grips[i, h] - poses[i, :3])
            assert np.all(np.abs(local) <= 0.5 * np.array(BOX_SIZE) + 1e-5)
            hand_local = R.T @ (np.array([pushed_run[f"{hand}.{a}"][i] for a in "xyz"])
                                - poses[i, :3])
            np.testing.assert_allclose(local, np.clip(hand_local, -0.5 * np.array(BOX_SIZE),
                                                      0.5 * np.array(BOX_SIZE)), atol=1e-5)
    # The caller's size wins over the series'; without either, the Box FMU's default.
    assert box_run(model, pushed_run, series, size=(0.5, 0.5, 0.2))[0]["size"] == [0.5, 0.5, 0.2]
    bare = {k: v for k, v in series.items() if not k.startswith("box.size")}
    assert box_run(model, pushed_run, bare)[0]["size"] == list(vhfmu.BOX_DEFAULT_SIZE)


def test_a_box_recorded_less_often_is_held_between_its_samples(model, pushed_run):
    n = len(pushed_run["time"])
    series = box_series(pushed_run, every=3)
    poses = decode(box_run(model, pushed_run, series)[0]["poses"], (n, 7))
    for i in (0, 1, 2, 3, 4, n - 1):
        k = i // 3
        np.testing.assert_allclose(poses[i, :3], [series[f"box.{a}"][k] for a in "xyz"],
                                   atol=1e-6)
    without_time = {k: v for k, v in series.items() if k != "time"}
    with pytest.raises(ValueError, match="without a time column"):
        box_run(model, pushed_run, without_time)


def test_bad_partners_are_named(model, pushed_run, urdf_path, tmp_path):
    series = box_series(pushed_run)
    with pytest.raises(ValueError, match=r"box\.rotation"):
        box_run(model, pushed_run, {k: v for k, v in series.items()
                                    if not k.startswith("box.rotation")})
    with pytest.raises(ValueError, match="kind 'crate'"):
        model.page_run("x", pushed_run, "body", [{"kind": "crate", "series": series}])
    with pytest.raises(ValueError, match="three sides"):
        box_run(model, pushed_run, series, size=(0.4, 0.0, 0.3))
    with pytest.raises(ValueError, match="run 1, not one of the 1 run"):
        vhfmu.write_replay_page(tmp_path / "p.html", urdf_path.read_bytes(),
                                [("a", pushed_run, "a")], "t",
                                [{"kind": "box", "series": series, "run": 1}])


def test_csvs_without_the_interaction_columns_draw_none_of_it(model, short_run):
    """An older CSV (no interaction, no orientation targets, no partner): no arrows, triads or
    box in the page's data, the rest as before."""
    old = {k: v for k, v in short_run.items()
           if not k.startswith(("interaction.", "target.lhand.rotation", "target.rhand.rotation"))}
    run = model.page_run("old", old, "old run")
    assert not [k for k in run["series"] if "Interaction" in k or "Orientation" in k]
    assert run["partners"] == []
    assert set(run["series"]) == set(vhfmu.replay_data.SERIES_COLUMNS) - {
        "lhandInteraction", "rhandInteraction", "pelvisInteraction"}


def test_replay_draws_a_box_csv_with_the_first_run(fmu_file, pushed_run, tmp_path):
    """replay.py --box: the box CSV (OMSimulator-style prefixed names) goes with the first run;
    --box-size overrides its size; a box CSV without its pose exits with status 2."""
    write_plain_columns(tmp_path / "body.csv", pushed_run)
    series = box_series(pushed_run)
    write_plain_columns(tmp_path / "box.csv", {("time" if k == "time" else f"model.root.box.{k}"): v
                                               for k, v in series.items()})
    out = tmp_path / "box.html"
    command = [sys.executable, str(REPLAY), str(tmp_path / "body.csv"), str(tmp_path / "body.csv"),
               "--fmu", str(fmu_file), "--out", str(out), "--box", str(tmp_path / "box.csv")]
    done = subprocess.run(command, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    runs = page_data(out)["runs"]
    assert [len(r["partners"]) for r in runs] == [1, 0]
    assert runs[0]["partners"][0]["size"] == list(BOX_SIZE)
    n = len(pushed_run["time"])
    np.testing.assert_allclose(decode(runs[0]["partners"][0]["poses"], (n, 7))[:, 0],
                               series["box.x"], atol=1e-6)
    done = subprocess.run(command + ["--box-size", "0.5,0.4,0.2"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert page_data(out)["runs"][0]["partners"][0]["size"] == pytest.approx([0.5, 0.4, 0.2])
    write_plain_columns(tmp_path / "bad_box.csv",
                        {"time": series["time"], "box.x": series["box.x"]})
    bad = subprocess.run(command[:-1] + [str(tmp_path / "bad_box.csv")], capture_output=True,
                         text=True)
    assert bad.returncode == 2 and "box.rotation" in bad.stderr
