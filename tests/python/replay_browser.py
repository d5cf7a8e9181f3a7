"""Debian's chromium, headless, driven by Playwright, for the replay page's tests: offline (every
request that is not file:// is aborted and recorded), with the page's console errors and
uncaught exceptions recorded. Playwright never downloads a browser here: it runs
/usr/bin/chromium (scripts/setup.sh installs it)."""
from __future__ import annotations

import io
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

CHROMIUM = Path("/usr/bin/chromium")
# What works as root on a machine without a GPU: WebGL on SwiftShader (software), nothing in
# the background that would reach the network.
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
                 "--enable-unsafe-swiftshader", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
VIEWPORT = {"width": 1280, "height": 720}
BACKGROUND = (0xF4, 0xF5, 0xF7)  # the viewer's scene background (examples/replay/src/viewer.js)
BACKGROUND_TOLERANCE = 12  # a channel further than this from BACKGROUND: something is drawn


class OfflineBrowser:
    """One headless chromium with a fresh profile (a temporary --user-data-dir). Playwright's
    sync API runs once per thread: a second browser takes the first one's `playwright`."""

    def __init__(self, playwright=None):
        from playwright.sync_api import sync_playwright

        if not CHROMIUM.is_file():
            raise RuntimeError(f"{CHROMIUM} is missing: run scripts/setup.sh (Debian's chromium)")
        self._profile = tempfile.TemporaryDirectory(prefix="vh-chromium-")
        self._own_playwright = playwright is None
        self.playwright = sync_playwright().start() if playwright is None else playwright
        self.context = self.playwright.chromium.launch_persistent_context(
            self._profile.name, executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS,
            viewport=VIEWPORT)
        self.blocked: list = []  # the URLs of the requests that were not file://
        self.errors: list = []  # console errors and uncaught exceptions
        self.context.route("**/*", self._route)

    def _route(self, route):
        url = route.request.url
        if url.startswith("file://"):
            route.continue_()
        else:
            self.blocked.append(url)
            route.abort()

    def open(self, path: Path, timeout_ms: float = 30000, fake_clock: bool = False):
        """(page, seconds from navigation to the viewer's first frame) for a page that sets
        document.body.dataset.ready once it has drawn. With `fake_clock`, the page runs on
        Playwright's clock from its first script on: its time (requestAnimationFrame, timers,
        performance.now) moves, once the page is ready, only by page.clock.run_for. The clock
        is the browser context's: every page this browser opens later runs on it too."""
        page = self.context.new_page()
        page.on("console", lambda m: self.errors.append(f"console: {m.text}")
                if m.type == "error" else None)
        page.on("pageerror", lambda e: self.errors.append(f"pageerror: {e}"))
        start = time.perf_counter()
        if fake_clock:
            page.clock.install()
        page.goto(path.resolve().as_uri())
        page.wait_for_function("document.body.dataset.ready === '1'", timeout=timeout_ms)
        if fake_clock:  # the clock flows until it is paused, a second ahead of the page's time
            page.clock.pause_at(page.evaluate("Date.now()") + 1000)
        return page, time.perf_counter() - start

    def close(self):
        self.context.close()
        if self._own_playwright:
            self.playwright.stop()
        self._profile.cleanup()


def next_frames(page, count: int = 3):
    """Waits until the page has drawn `count` more animation frames."""
    page.evaluate("""n => new Promise(done => {
        const step = () => (n-- > 0 ? requestAnimationFrame(step) : done());
        requestAnimationFrame(step);
    })""", count)


def screenshot(page, selector: str):
    """The pixels inside an element, [height, width, 3] uint8 (CSS pixels: device scale factor
    1), and where they start on the page, (x, y). The element's box is shrunk to whole pixels,
    so that no pixel of its neighbours (a border above it at a fractional y) is taken."""
    from PIL import Image

    box = page.locator(selector).bounding_box()
    left, top = math.ceil(box["x"]), math.ceil(box["y"])
    clip = {"x": left, "y": top, "width": math.floor(box["x"] + box["width"]) - left,
            "height": math.floor(box["y"] + box["height"]) - top}
    png = page.screenshot(clip=clip)
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")), (left, top)


def drawn_mask(pixels: np.ndarray) -> np.ndarray:
    """Where the pixels differ from the scene's background."""
    return np.abs(pixels.astype(int) - np.array(BACKGROUND)).max(axis=2) > BACKGROUND_TOLERANCE


def bounding_box(mask: np.ndarray):
    """(left, top, right, bottom) of the True pixels (right and bottom inclusive), None if none."""
    rows, cols = np.nonzero(mask)
    if len(rows) == 0:
        return None
    return int(cols.min()), int(rows.min()), int(cols.max()), int(rows.max())


def main(argv=None) -> int:
    """Screenshot of a replay page at an instant, as the tests see it: for the README's figure
    (docs/figures/front_replay.png, from the page scripts/main.sh writes)."""
    import argparse

    parser = argparse.ArgumentParser(description=main.__doc__.split(":")[0])
    parser.add_argument("page", type=Path)
    parser.add_argument("--time", type=float, default=0.0, help="the slider's time, s")
    parser.add_argument("--out", type=Path, required=True, help="the PNG")
    args = parser.parse_args(argv)
    browser = OfflineBrowser()
    try:
        page, seconds = browser.open(args.page)
        page.evaluate("""t => {
            const slider = document.getElementById('time');
            slider.value = String(t);
            slider.dispatchEvent(new Event('input'));
        }""", args.time)
        next_frames(page)
        page.screenshot(path=str(args.out))
        if browser.errors or browser.blocked:
            print(f"errors: {browser.errors}, blocked requests: {browser.blocked}", file=sys.stderr)
            return 1
    finally:
        browser.close()
    print(f"{args.out}: {args.page} at t = {args.time:g} s (first frame {seconds:.2f} s after "
          f"navigation)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
