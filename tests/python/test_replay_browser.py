"""The 3-D replay page in a real browser (Debian's chromium, headless, offline): the page that
run_scenario.py writes for S1 (front, 10 s, with and without the constraint) opens from file://
without a request leaving the machine or a console error, shows the standing body where the
forward kinematics puts it, shows the unconstrained run's body on the ground at the run's end,
and stays under 5 MB. A page of a pushed body carrying a box draws the box and the interaction
arrows where the projection puts them, in their colours, offline and without an error."""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from replay_browser import (BACKGROUND_TOLERANCE, OfflineBrowser, bounding_box, drawn_mask,
                            next_frames, screenshot)
from replay_interaction_data import BOX_SIZE, box_series, interaction_run

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples"))
import vhfmu  # noqa: E402

DURATION = 10.0
MAX_PAGE_BYTES = 5_000_000
OVERLAYS = ("#show-ground", "#show-targets", "#show-com", "#show-forces", "#show-interaction",
            "#show-orientations", "#show-partners")
EDGE_PX = 4  # antialiasing and the round-off of a projected extreme point, in pixels


@pytest.fixture(scope="module")
def s1_run(fmu_file, tmp_path_factory):
    """run_scenario.py front, 10 s, into a temporary folder: (folder, {run index: columns})."""
    out = tmp_path_factory.mktemp("replay_s1")
    done = subprocess.run([sys.executable, str(REPO / "examples" / "run_scenario.py"), "front",
                           "--duration", str(DURATION), "--out", str(out), "--fmu", str(fmu_file)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert "3-D replay: " in done.stdout
    runs = {0: vhfmu.read_csv(out / "front_constrained.csv"),
            1: vhfmu.read_csv(out / "front_unconstrained.csv")}
    return out, runs


@pytest.fixture(scope="module")
def browser():
    b = OfflineBrowser()
    yield b
    b.close()


@pytest.fixture()
def page(browser, s1_run):
    """The S1 page, opened, with no request blocked and no error so far."""
    page, seconds = browser.open(s1_run[0] / "front.html")
    page.seconds_to_first_frame = seconds
    yield page
    page.close()


@pytest.fixture(scope="module")
def model(fmu_file):
    return vhfmu.ReplayModel(vhfmu.urdf_source(fmu_file))


def q_at(columns, row, model):
    return np.array([columns[name][row] for name in model.q_names])


def body_points(model, q):
    """World points the body's outline reaches at q: its links' origins, the sole corners (the
    lowest points when standing) and the top of the head's sphere."""
    placed = model.kinematics.placements(q)
    points = [p for _, p in placed.values()]
    head = [v for v in model.visuals if v.link == "head" and v.kind == "sphere"][0]
    R, p = placed["head"]
    points.append(p + R @ head.translation + np.array([0.0, 0.0, head.size[0]]))
    return np.array(points)


def projected(page, points, run):
    return np.array(page.evaluate("([p, k]) => window.replayViewer.project(p, k)",
                                  [[list(map(float, point)) for point in points], run]))


def body_pixels(page):
    """The viewport with the ground, targets, CoM and forces switched off in the page (its
    checkboxes), so that only the bodies are drawn: (mask of drawn pixels, its origin in
    viewport coordinates (x, y))."""
    for box in OVERLAYS:
        if page.is_visible(box):  # a toggle of what no run has is hidden
            page.uncheck(box)
    next_frames(page)
    pixels, (x0, y0) = screenshot(page, "#viewport")
    mask = drawn_mask(pixels)
    for k in (0, 1):  # the readouts are HTML over the canvas, not the picture
        r = page.locator(f"#readout-{k}").bounding_box()
        left, top = int(r["x"]) - x0, int(r["y"]) - y0
        bottom, right = top + int(r["height"]) + 2, left + int(r["width"]) + 2
        mask[max(top, 0):bottom, max(left, 0):right] = False
    viewport = page.locator("#viewport").bounding_box()
    return mask, (x0 - viewport["x"], y0 - viewport["y"])


def half(mask, run):
    """The panel of run 0 (left) or 1 (right), side by side, and its left edge in the mask."""
    width = mask.shape[1]
    left = 0 if run == 0 else width // 2
    return mask[:, left:left + width // 2], left


def test_page_is_one_offline_file(s1_run):
    """Scripts and data inlined: no element loads anything, no URL to fetch."""
    text = (s1_run[0] / "front.html").read_text()
    assert not re.search(r"<(script|link|img|iframe)\b[^>]*\b(src|href)=", text, re.IGNORECASE)
    assert "default-src 'none'" in text  # the page's CSP forbids loading, should anything try


def test_page_opens_offline_without_errors(browser, page, s1_run):
    next_frames(page, 10)
    page.click("#play")  # a few frames of playback as well
    page.wait_for_timeout(500)
    page.click("#play")
    assert browser.blocked == []
    assert browser.errors == []
    assert page.locator("canvas").count() == 1
    # S1 records the interaction inputs (0) and the orientation targets, not a partner.
    assert page.is_visible("#show-interaction") and page.is_visible("#show-orientations")
    assert not page.is_visible("#show-partners")
    for k, columns in s1_run[1].items():
        assert page.inner_text(f"#readout-{k}").splitlines()[0] == (
            "with constraint", "without constraint")[k]


def test_screenshot_shows_the_standing_body(page, s1_run, model):
    everything = drawn_mask(screenshot(page, "#viewport")[0])
    assert everything.mean() > 0.3  # ground, grid, bodies: the canvas is not blank
    mask, origin = body_pixels(page)
    for run, columns in s1_run[1].items():
        panel, left = half(mask, run)
        box = bounding_box(panel)
        assert box is not None, f"run {run}: no body drawn"
        l, t, r, b = box
        assert (b - t) > 2.0 * (r - l), f"run {run}: {box} is not a standing figure"
        assert (b - t) > 0.25 * panel.shape[0], f"run {run}: {box} too small"
        # The picture's extremes are where the forward kinematics puts the soles and the head.
        points = projected(page, body_points(model, q_at(columns, 0, model)), run)
        points -= np.asarray(origin) + [left, 0]
        assert abs(b - points[:, 1].max()) <= EDGE_PX, (box, points[:, 1].max())
        assert abs(t - points[:, 1].min()) <= EDGE_PX, (box, points[:, 1].min())
        assert l - EDGE_PX <= points[:, 0].min() and points[:, 0].max() <= r + EDGE_PX


def test_slider_to_the_end_shows_the_fall(browser, page, s1_run, model):
    constrained, free = s1_run[1][0], s1_run[1][1]
    assert free["status.fallen"][-1] == 1.0 and constrained["status.fallen"][-1] == 0.0
    start, origin = body_pixels(page)
    page.focus("#time")
    page.keyboard.press("End")
    next_frames(page)
    end, _ = body_pixels(page)
    for k, columns in s1_run[1].items():
        lines = page.inner_text(f"#readout-{k}").splitlines()
        assert lines[1] == f"t = {columns['time'][-1]:.2f} s", lines
        assert f"{columns['time'][-1]:.2f}" == f"{DURATION:.2f}"
    assert "fallen" in page.inner_text("#readout-1").splitlines()
    before, left = half(start, 1)
    after, _ = half(end, 1)
    assert (before != after).mean() > 0.01  # the unconstrained run's picture changed
    l, t, r, b = bounding_box(after)
    assert (r - l) > 1.5 * (b - t), f"{(l, t, r, b)}: not a body lying on the ground"
    points = projected(page, body_points(model, q_at(free, -1, model)), 1)
    points -= np.asarray(origin) + [left, 0]
    assert l - EDGE_PX <= points[:, 0].min() and points[:, 0].max() <= r + EDGE_PX
    assert t - EDGE_PX <= points[:, 1].min() and points[:, 1].max() <= b + EDGE_PX
    # ... and it lies: the head within 0.35 m of the ground.
    assert model.kinematics.placements(q_at(free, -1, model))["head"][1][2] < 0.35
    assert browser.errors == [] and browser.blocked == []


def test_page_size_and_load_time(page, s1_run):
    size = (s1_run[0] / "front.html").stat().st_size
    print(f"\nreplay page, S1 {DURATION:g} s, 2 runs x {len(s1_run[1][0]['time'])} instants: "
          f"{size / 1e6:.2f} MB, first frame {page.seconds_to_first_frame:.2f} s after navigation "
          f"(headless chromium, SwiftShader)")
    assert size < MAX_PAGE_BYTES


def test_the_offline_browser_catches_what_leaves(browser, tmp_path):
    """The harness itself: a page that fetches from the network and throws has its request
    aborted and recorded, and its errors recorded (in a browser of its own, not the pages')."""
    page_file = tmp_path / "leaky.html"
    page_file.write_text("<!DOCTYPE html><html><body><img src='https://example.com/x.png'>"
                         "<script>document.body.dataset.ready = '1'; console.error('boom');"
                         "setTimeout(() => { throw new Error('late'); });</script></body></html>")
    leaky = OfflineBrowser(browser.playwright)
    try:
        page, _ = leaky.open(page_file)
        page.wait_for_timeout(300)
        assert leaky.blocked == ["https://example.com/x.png"]
        assert "console: boom" in leaky.errors
        assert any(e.startswith("pageerror: ") and "late" in e for e in leaky.errors)
    finally:
        leaky.close()


def test_replay_of_csvs_a_run_that_ended_early_and_one_run_shown(browser, s1_run, fmu_file,
                                                                  tmp_path):
    """replay.py on the CSVs, the unconstrained one cut at 1 s (as a run the FMU stopped):
    at the slider's end that run stays at its last instant and says so; shown alone, a run
    takes the whole width."""
    out, runs = s1_run
    free = runs[1]
    keep = free["time"] <= 1.0 + 1e-9
    with open(tmp_path / "cut.csv", "w", newline="") as f:
        f.write(",".join(free) + "\n")
        for row in zip(*[free[name][keep] for name in free]):
            f.write(",".join(repr(float(x)) for x in row) + "\n")
    page_file = tmp_path / "replayed.html"
    done = subprocess.run([sys.executable, str(REPO / "examples" / "replay.py"),
                           str(out / "front_constrained.csv"), str(tmp_path / "cut.csv"),
                           "--fmu", str(fmu_file), "--out", str(page_file)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    page, _ = browser.open(page_file)
    try:
        page.focus("#time")
        page.keyboard.press("End")
        next_frames(page)
        assert page.inner_text("#readout-0").splitlines()[1] == "t = 10.00 s"
        assert page.inner_text("#readout-1").splitlines()[:2] == [
            "without constraint", "t = 1.00 s (run ended)"]
        page.select_option("#layout", "1")
        next_frames(page)
        assert not page.locator("#readout-0").is_visible()
        width = page.locator("#viewport").bounding_box()["width"]
        centre = page.evaluate("([p, k]) => window.replayViewer.project(p, k)",
                               [[[0.0, 0.0, 0.0]], 1])[0]
        assert page.evaluate("([p, k]) => window.replayViewer.project(p, k)",
                             [[[0.0, 0.0, 0.0]], 0]) is None
        assert 0.25 * width < centre[0] < 0.75 * width  # the origin: mid-page, not mid-half
        assert browser.errors == [] and browser.blocked == []
    finally:
        page.close()


def test_play_runs_at_the_chosen_speed_and_pause_stops(browser, s1_run):
    """Play at 4x for 400 ms of the page's clock: the slider moves 4 x 0.4 s forward (less the
    first frame, which only starts the count); pause holds it. The page runs on Playwright's
    fake clock, so a loaded machine neither draws fewer frames nor lets the play reach the end
    of the run before the pause."""
    on_fake_clock = OfflineBrowser(browser.playwright)  # its own context: its own clock
    try:
        page, _ = on_fake_clock.open(s1_run[0] / "front.html", fake_clock=True)
        played_at_4x(page)
        assert on_fake_clock.errors == [] and on_fake_clock.blocked == []
    finally:
        on_fake_clock.close()


def played_at_4x(page):
    page.select_option("#speed", "4")
    page.click("#play")
    assert page.inner_text("#play") == "Pause"
    page.clock.run_for(400)
    page.click("#play")
    assert page.inner_text("#play") == "Play"
    played = float(page.input_value("#time"))
    frame = 0.02  # s: a frame of the fake clock's requestAnimationFrame (16 ms), and margin
    assert 4.0 * (0.4 - 2 * frame) <= played <= 4.0 * 0.4
    page.clock.run_for(200)
    assert float(page.input_value("#time")) == played
    # The readout: the last output instant at or before the time played (the slider shows
    # that time rounded to its 10 ms step).
    shown = float(re.fullmatch(r"t = (\S+) s", page.inner_text("#readout-0").splitlines()[1])[1])
    assert played - 0.01 - 1e-9 <= shown <= played + 1e-9


PUSH_TIME = 0.3  # s: within the pelvis push
MAGENTA_MARGIN = 60  # red and blue above green by this much: the interaction arrows' magenta


@pytest.fixture(scope="module")
def carrying(fmu_file, tmp_path_factory):
    """The page of a pushed body carrying a (synthesized) box: (page file, body run, box)."""
    run = interaction_run(fmu_file)
    box = box_series(run)
    path = tmp_path_factory.mktemp("replay_box") / "carrying.html"
    vhfmu.write_replay_page(path, vhfmu.urdf_source(fmu_file), [("carrying", run, "body")],
                            "pushed, carrying a box", [{"kind": "box", "series": box}])
    return path, run, box


@pytest.fixture()
def carrying_page(browser, carrying):
    page, _ = browser.open(carrying[0])
    page.evaluate("""t => {
        const slider = document.getElementById('time');
        slider.value = String(t);
        slider.dispatchEvent(new Event('input'));
    }""", PUSH_TIME)
    next_frames(page)
    yield page
    page.close()


def pixels_with(page, shown):
    """The viewport's pixels with only the body and the overlays `shown` drawn."""
    for box in OVERLAYS:
        page.set_checked(box, box in shown)
    next_frames(page)
    return screenshot(page, "#viewport")


def changed(with_it, without_it):
    return np.abs(with_it.astype(int) - without_it.astype(int)).max(axis=2) > BACKGROUND_TOLERANCE


def in_pixels(page, points, origin):
    """The points' projections in the screenshot's pixel coordinates (run 0, full width)."""
    viewport = page.locator("#viewport").bounding_box()
    return projected(page, points, 0) - (np.asarray(origin) - [viewport["x"], viewport["y"]])


def inside(mask, points, margin):
    """The fraction of the mask's pixels within the points' bounding box, widened by margin."""
    rows, cols = np.nonzero(mask)
    (l, t), (r, b) = points.min(axis=0) - margin, points.max(axis=0) + margin
    return np.mean((cols >= l) & (cols <= r) & (rows >= t) & (rows <= b))


def test_carrying_page_opens_offline_and_reads_out_the_push(browser, carrying_page):
    assert browser.errors == [] and browser.blocked == []
    for toggle in ("#show-interaction", "#show-orientations", "#show-partners"):
        assert carrying_page.is_visible(toggle)
    lines = carrying_page.inner_text("#readout-0").splitlines()
    assert lines[1] == f"t = {PUSH_TIME:.2f} s"
    assert lines[-1].startswith("interaction |F|: left 12.4 N, right 12.2 N, pelvis 150.0 N")


def test_the_box_is_drawn_where_it_is(browser, carrying_page, carrying):
    """Switching the box on changes the picture inside the projection of its corners (and its
    grips, to the hands), over most of it, in its tan."""
    _, run, box = carrying
    i = int(np.argmin(np.abs(run["time"] - PUSH_TIME)))
    on, origin = pixels_with(carrying_page, {"#show-partners"})
    off, _ = pixels_with(carrying_page, set())
    mask = changed(on, off)
    R = vhfmu.rotation_vector_matrix([box[f"box.rotation.{a}"][i] for a in "xyz"])
    centre = np.array([box[f"box.{a}"][i] for a in "xyz"])
    corners = np.array([centre + R @ (0.5 * np.array(BOX_SIZE) * s)
                        for s in np.array(np.meshgrid(*[[-1, 1]] * 3)).T.reshape(-1, 3)])
    hands = np.array([[run[f"{h}.{a}"][i] for a in "xyz"] for h in ("lhand", "rhand")])
    box_px = in_pixels(carrying_page, corners, origin)
    assert inside(mask, np.vstack([box_px, in_pixels(carrying_page, hands, origin)]),
                  EDGE_PX) == 1.0
    (l, t), (r, b) = box_px.min(axis=0), box_px.max(axis=0)
    assert mask.sum() > 0.3 * (r - l) * (b - t), (mask.sum(), (l, t, r, b))
    colours = on[mask].astype(int)
    assert np.mean(colours[:, 0] > colours[:, 2] + 30) > 0.7  # tan: red well above blue
    assert browser.errors == []


def test_the_push_arrow_is_drawn_from_the_pelvis(browser, carrying_page, carrying, model):
    """Switching the interaction forces on draws magenta along the pelvis arrow's projection
    (the push, 2 m per body weight) and nothing outside the three arrows' extent."""
    _, run, _ = carrying
    i = int(np.argmin(np.abs(run["time"] - PUSH_TIME)))
    on, origin = pixels_with(carrying_page, {"#show-interaction"})
    off, _ = pixels_with(carrying_page, set())
    mask = changed(on, off)
    scale = vhfmu.replay_data.INTERACTION_FORCE_SCALE / model.body_weight
    ends = []
    for frame in ("lhand", "rhand", "pelvis"):
        start = np.array([run[f"{frame}.{a}"][i] for a in "xyz"])
        force = np.array([run[f"interaction.{frame}.force.{a}"][i] for a in "xyz"])
        ends += [start, start + scale * force]
    ends = in_pixels(carrying_page, np.array(ends), origin)
    assert mask.sum() > 30
    assert inside(mask, ends, 2 * EDGE_PX) == 1.0
    colours = on.astype(int)
    magenta = ((colours[..., 0] - colours[..., 1] > MAGENTA_MARGIN)
               & (colours[..., 2] - colours[..., 1] > MAGENTA_MARGIN) & mask)
    assert magenta.sum() > 0.5 * mask.sum()
    pelvis_start, pelvis_end = ends[4], ends[5]
    assert np.linalg.norm(pelvis_end - pelvis_start) > 20  # px: a visible arrow
    for fraction in (0.25, 0.5, 0.75):  # along the shaft
        x, y = np.round(pelvis_start + fraction * (pelvis_end - pelvis_start)).astype(int)
        assert magenta[y - 3:y + 4, x - 3:x + 4].any(), (fraction, x, y)
    assert browser.errors == [] and browser.blocked == []
