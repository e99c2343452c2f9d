"""Viewer frame rate while poking a display mesh in headless Chromium (issue 7: ≥ 60 fps with
an 8,000-vertex display mesh on this machine).

Two synthetic sphere behavior models: 8,002 display vertices (a 127-vertex Fibonacci sphere
subdivided 3 times, the paper's tiger/pot scale) and 10,242 (an icosphere subdivided 5 times),
each with its Green's function on the ~500-vertex level. In Debian's Chromium (Playwright,
physcan.viewer.browser; SwiftShader WebGL, frames unpaced), a poke sweeps in and out every
frame: the contact solver, the prolongation to every display vertex, normals, the buffer
upload and the render. Each render configuration (antialias, material; the page's query,
see viewer/src/render/RenderOptions.ts) is loaded in a fresh page on a 1280×720 canvas;
configurations are interleaved and repeated ``REPEATS`` times and the medians printed, with
the machine's load average (the machine is shared: absolute numbers move with the load).
JSON to benchmarks/results/viewer_fps.json.

Run: .venv/bin/python benchmarks/viewer_fps/run.py [--quick]
"""
from __future__ import annotations

import json
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "viewer"))
import viewer_models  # noqa: E402  (the browser tests' synthetic models)

from physcan.modelfile import write_model  # noqa: E402
from physcan.viewer import serve_viewer  # noqa: E402
from physcan.viewer.browser import UNPACED_ARGS, launched_chromium  # noqa: E402

SECONDS = 4.0
REPEATS = 3
DEPTH_M = 0.012
CANVAS = (1280, 720)
PANEL_PX = 300          # the side panel beside the canvas (viewer.css)
#: (label, page query, deform every frame)
CONFIGS = [
    ("PBR standard, MSAA (GPU defaults)", "material=standard&aa=1", True),
    ("PBR standard, no MSAA", "material=standard&aa=0", True),
    ("Lambert per pixel, no MSAA (before)", "material=lambert&aa=0", True),
    ("Lambert per vertex, no MSAA (default)", "", True),
    ("default, poke held (no deformation)", "", False),
]
MESHES = [("8k", dict(levels=4, base="fibonacci127", deformation_level=1)),
          ("10k", dict(levels=6, deformation_level=3))]


def _child_cpu_seconds() -> float:
    """CPU time (user + system, s) of this process's descendants: the Playwright driver and the
    Chromium it started (browser, GPU/SwiftShader, renderer). Unlike fps it barely moves with the
    machine's load, so it says what a frame costs."""
    kids: dict[int, list[int]] = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                ppid = int(Path(f"/proc/{d}/stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            kids.setdefault(ppid, []).append(int(d))
    total, todo, tck = 0.0, [os.getpid()], os.sysconf("SC_CLK_TCK")
    while todo:
        for c in kids.get(todo.pop(), []):
            todo.append(c)
            try:
                f = Path(f"/proc/{c}/stat").read_text().rsplit(")", 1)[1].split()
                total += (int(f[11]) + int(f[12])) / tck
            except (OSError, IndexError, ValueError):
                pass
    return total


def run_page(browser, url: str, query: str, deform: bool, canvas, seconds: float) -> dict:
    w, h = canvas
    page = browser.new_page(viewport={"width": w + PANEL_PX, "height": h})
    try:
        page.goto(url + (f"?{query}" if query else ""))
        page.wait_for_function("document.body.dataset.state === 'ready'", timeout=60_000)
        page.wait_for_timeout(500)
        c0 = _child_cpu_seconds()
        r = page.evaluate("([s, d, f]) => physcan.benchmarkPoke(40, d, s, f)", [seconds, DEPTH_M, deform])
        r["cpuMsPerFrame"] = 1000 * (_child_cpu_seconds() - c0) / max(r["frames"], 1)
        r["info"] = page.evaluate("physcan.renderInfo()")
    finally:
        page.close()
    return r


def main(quick: bool = False) -> dict:
    seconds, repeats = (2.0, 1) if quick else (SECONDS, REPEATS)
    rows = {}
    loads = []
    with tempfile.TemporaryDirectory() as tmp, launched_chromium(UNPACED_ARGS) as browser:
        servers = []
        try:
            urls = {}
            for name, kw in MESHES:
                model = viewer_models.make_model(f"fps{name}", **kw)
                url, server = serve_viewer(write_model(model, Path(tmp) / f"fps{name}.glb"), open_browser=False, quiet=True)
                servers.append(server)
                urls[name] = (url, len(model.mesh.vertices), len(model.deformation.free_ids))
            for rep in range(repeats):
                loads.append(os.getloadavg()[0])
                for mesh, (url, V, n) in urls.items():
                    for label, query, deform in CONFIGS:
                        r = run_page(browser, url, query, deform, CANVAS, seconds)
                        rows.setdefault((mesh, label), {"mesh": mesh, "vertices": V, "free": n, "config": label,
                                                        "query": query, "deform": deform, "runs": []})["runs"].append(r)
            loads.append(os.getloadavg()[0])
        finally:
            for s in servers:
                s.shutdown()
                s.server_close()
    out_rows = []
    for row in rows.values():
        runs = row["runs"]
        row.update(fps=statistics.median(r["fps"] for r in runs), fps_all=[round(r["fps"], 1) for r in runs],
                   work_mean_ms=statistics.median(r["workMeanMs"] for r in runs),
                   work_p95_ms=statistics.median(r["workP95Ms"] for r in runs),
                   cpu_ms_per_frame=statistics.median(r["cpuMsPerFrame"] for r in runs), info=runs[0]["info"])
        out_rows.append(row)
    info = out_rows[0]["info"]
    out = {"benchmark": "viewer_fps", "canvas": f"{CANVAS[0]}x{CANVAS[1]}", "seconds": seconds, "repeats": repeats,
           "browser": f"Debian chromium, headless, frames unpaced; GL: {info['gl']}; pixel ratio {info['pixelRatio']}",
           "machine": f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores",
           "load_average_1min": loads, "time": time.strftime("%Y-%m-%dT%H:%M:%S"), "rows": out_rows}
    print(f"viewer poke benchmark: canvas {out['canvas']} CSS px at pixel ratio {info['pixelRatio']}, "
          f"{info['gl']}; median of {repeats} × {seconds:g} s; 1-min load average {min(loads):.1f}–{max(loads):.1f}")
    print("fps: frames per second (median; each run's in 'runs'); CPU ms: Chromium's CPU time per frame, all "
          "processes and threads (2 cores: fps can exceed 1000/CPU ms); JS ms: the frame's own script work")
    print(f"{'mesh':>5} {'vertices':>8}  {'configuration':<40} {'fps':>6}  {'runs':<14} {'CPU ms':>7} {'JS ms':>6} {'JS p95':>7}")
    for r in out_rows:
        print(f"{r['mesh']:>5} {r['vertices']:>8}  {r['config']:<40} {r['fps']:6.1f}  "
              f"{' '.join(f'{x:.0f}' for x in r['fps_all']):<14} {r['cpu_ms_per_frame']:7.1f} "
              f"{r['work_mean_ms']:6.2f} {r['work_p95_ms']:7.2f}")
    res = ROOT / "benchmarks" / "results"
    res.mkdir(parents=True, exist_ok=True)
    (res / "viewer_fps.json").write_text(json.dumps(out, indent=2))
    return out


if __name__ == "__main__":
    main(quick="--quick" in sys.argv[1:])
