"""Viewer frame rate while poking a ~10k-vertex model in headless Chromium (issue 7: ≥ 60 fps).

Builds an icosphere behavior model (10,242 display vertices ≥ the issue's 8,000; Green's
function on the 642-vertex level), serves it with physcan.viewer.serve_viewer, and in
Debian's Chromium (Playwright, SwiftShader WebGL) sweeps a poke in and out every frame for
a few seconds: each frame runs the contact solver, prolongs the displacement to every
display vertex, recomputes normals and renders. Prints a table; JSON to
benchmarks/results/viewer_fps.json. Note: headless Chromium paces frames at 60 Hz, so fps
is capped there; the frame's own work time says how much headroom is left.
"""
from __future__ import annotations

import json
import platform
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "viewer"))
import viewer_models  # noqa: E402
from conftest import ARGS, CHROMIUM  # noqa: E402

from physcan.modelfile import write_model  # noqa: E402
from physcan.viewer import serve_viewer  # noqa: E402

SECONDS = 5.0
DEPTH_M = 0.012
#: let headless Chromium present frames as fast as they are made (no 60 Hz / vsync pacing)
EXTRA_ARGS = ["--disable-frame-rate-limit", "--disable-gpu-vsync"]


def main() -> dict:
    from playwright.sync_api import sync_playwright

    model = viewer_models.make_model("fpsball", levels=6, deformation_level=3)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        path = write_model(model, Path(tmp) / "fpsball.glb")
        url, server = serve_viewer(path, open_browser=False, quiet=True)
        try:
            with sync_playwright() as p:
                b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS + EXTRA_ARGS)
                for w, h in ((800, 600), (1280, 800)):
                    page = b.new_page(viewport={"width": w + 300, "height": h})
                    page.goto(url)
                    page.wait_for_function("document.body.dataset.state === 'ready'", timeout=60_000)
                    page.wait_for_timeout(500)
                    r = page.evaluate("([s, d]) => physcan.benchmarkPoke(40, d, s)", [SECONDS, DEPTH_M])
                    r.update(canvas=f"{w}x{h}")
                    rows.append(r)
                    page.close()
                b.close()
        finally:
            server.shutdown()
            server.server_close()
    V = len(model.mesh.vertices)
    n = len(model.deformation.free_ids)
    out = {"benchmark": "viewer_fps", "display_vertices": V, "free_vertices": n, "seconds": SECONDS,
           "browser": "Debian chromium, headless, SwiftShader WebGL", "machine": platform.processor() or platform.machine(),
           "time": time.strftime("%Y-%m-%dT%H:%M:%S"), "rows": rows}
    print(f"viewer poke benchmark: {V} display vertices, Green's function on {n} free vertices")
    print(f"{'canvas':>10} {'fps':>7} {'frames':>7} {'work mean ms':>13} {'work p95 ms':>12}")
    for r in rows:
        print(f"{r['canvas']:>10} {r['fps']:7.1f} {r['frames']:7d} {r['workMeanMs']:13.2f} {r['workP95Ms']:12.2f}")
    res = ROOT / "benchmarks" / "results"
    res.mkdir(parents=True, exist_ok=True)
    (res / "viewer_fps.json").write_text(json.dumps(out, indent=2))
    return out


if __name__ == "__main__":
    main()
