"""The 3-D replay page: one self-contained HTML file (examples/replay/page.html with the viewer
bundle, three.js included, and the runs' data inlined) that replays runs side by side."""
from __future__ import annotations

import hashlib
import html
import json
import os
import re
from pathlib import Path
from typing import Mapping, Sequence

from .fmu_file import REPO
from .replay_data import ReplayModel

REPLAY_SOURCES = REPO / "examples" / "replay"
PAGE_TEMPLATE = REPLAY_SOURCES / "page.html"
# Built by scripts/setup.sh (npm ci, esbuild): git-ignored.
VIEWER_BUNDLE = REPO / ".cache" / "replay-web" / "viewer.bundle.js"
VIEWER_STAMP = REPO / ".cache" / "replay-web" / "viewer.bundle.sha256"
LEGEND = ("Drag: orbit, wheel: zoom, right drag: pan. Dots: the hand targets (solid) and the "
          "targets as the constraint shrank them (pale). Black dot: the CoM; the sphere around "
          "its target: the admissible domain, orange while the constraint is active. Green "
          "arrows: the contact forces at the sole corners, {scale:g} m per body weight "
          "({weight:.0f} N). Magenta arrows: the interaction forces at the hands and the pelvis, "
          "{interaction_scale:g} m per body weight (none below {threshold:g} N). Triads (x red, "
          "y green, z blue): the hands' orientation targets at the targets (long) and the "
          "hands' orientations (short). Tan box: a partner box, lines from the hands to its "
          "nearest points.")


class ViewerBundleError(RuntimeError):
    """The viewer bundle is missing or older than its sources."""


def viewer_sources_sha256() -> str:
    """sha256 of the lock file and the viewer's sources in name order, as scripts/setup.sh
    computes it for the bundle's stamp."""
    digest = hashlib.sha256()
    for path in [REPLAY_SOURCES / "package-lock.json"] + sorted(
            (REPLAY_SOURCES / "src").glob("*.js"), key=lambda p: p.name.encode()):
        digest.update(path.read_bytes())
    return digest.hexdigest()


def viewer_bundle() -> str:
    """The bundled viewer's script, checked to be built from the current sources."""
    if not VIEWER_BUNDLE.is_file():
        raise ViewerBundleError(f"the replay viewer is not built ({VIEWER_BUNDLE} is missing): "
                                f"run scripts/setup.sh")
    stamp = VIEWER_STAMP.read_text().strip() if VIEWER_STAMP.is_file() else ""
    if stamp != viewer_sources_sha256():
        raise ViewerBundleError(f"the replay viewer {VIEWER_BUNDLE} is older than its sources "
                                f"(examples/replay/): run scripts/setup.sh")
    return VIEWER_BUNDLE.read_text(encoding="utf-8")


def _inline_script(text: str) -> str:
    """Text safe inside <script>...</script>: no `</script` can end it early (`<\\/` means
    `</` in JavaScript strings and regular expressions, and in JSON)."""
    return re.sub(r"</(?=script)", r"<\\/", text, flags=re.IGNORECASE)


def render_page(title: str, model: Mapping, runs: Sequence, camera: Mapping, viewer: str,
                legend: str) -> str:
    """The page's HTML: the template with the title, the legend, the data and the viewer."""
    data = json.dumps({"model": model, "runs": list(runs), "camera": camera},
                      separators=(",", ":"), allow_nan=False)
    fields = {"TITLE": html.escape(title), "LEGEND": html.escape(legend),
              "DATA": _inline_script(data), "VIEWER": _inline_script(viewer)}
    template = PAGE_TEMPLATE.read_text(encoding="utf-8")
    return re.sub(r"@(TITLE|LEGEND|DATA|VIEWER)@", lambda m: fields[m.group(1)], template)


def partners_by_run(partners: Sequence, runs: int) -> list:
    """The partners grouped by the run they belong to (a partner's "run", default 0): a
    co-simulation master pairs each body run with its own partners' series."""
    grouped = [[] for _ in range(runs)]
    for k, partner in enumerate(partners):
        run = partner.get("run", 0)
        if not (isinstance(run, int) and 0 <= run < runs):
            raise ValueError(f"partner {k}: run {run!r}, not one of the {runs} run(s)")
        grouped[run].append(partner)
    return grouped


def write_replay_page(path: str | os.PathLike, urdf: bytes, runs: Sequence, title: str,
                      partners: Sequence = ()) -> int:
    """Writes the page replaying `runs`, a sequence of (label, columns, source): columns maps a
    column name to its samples (time, q[1]..q[46] required, see ReplayModel.page_run), source
    names it in errors. `partners`: FMUs co-simulated with the body, drawn with it; each a
    dict {"kind": "box", "series": columns (box.{x,y,z}, box.rotation.{x,y,z}; with a time
    column, each of the run's instants takes the box's last sample at or before it, else one
    sample per instant), "size": (sx, sy, sz) m (optional: else the series' box.size.*, else
    0.4 x 0.3 x 0.3), "run": index of the run it goes with (optional, 0)}. Returns the page's
    size in bytes. Raises MissingColumnError, ViewerBundleError, ValueError."""
    viewer = viewer_bundle()  # first: no work for a page that cannot be written
    model = ReplayModel(urdf)
    grouped = partners_by_run(partners, len(runs))
    page_runs = [model.page_run(label, columns, source, run_partners)
                 for (label, columns, source), run_partners in zip(runs, grouped)]
    page_model = model.page_model()
    legend = LEGEND.format(scale=page_model["forceScale"], weight=page_model["bodyWeight"],
                           interaction_scale=page_model["interactionForceScale"],
                           threshold=page_model["interactionForceThreshold"])
    text = render_page(title, page_model, page_runs, model.camera(runs[0][1]), viewer, legend)
    path = Path(path)
    path.write_text(text, encoding="utf-8")
    return path.stat().st_size
