"""The replay page's writer without a browser: the URDF's visual shapes, the rotation ->
quaternion conversion, the link poses the page carries (the numpy forward kinematics, itself
tested against Pinocchio, in float32), examples/replay.py's columns and errors, the viewer
bundle's check, the inlining."""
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
    assert set(run["series"]) == set(vhfmu.replay_data.SERIES_COLUMNS)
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
