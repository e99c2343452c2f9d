"""Viewer frame rate in headless Chromium (issue 7: ≥ 60 fps with an 8,000-vertex display
mesh on this machine), per Chromium configuration and per case.

Two synthetic sphere behavior models: 8,002 display vertices (a 127-vertex Fibonacci sphere
subdivided 3 times, the paper's tiger/pot scale; indexed, 16,000 triangles) and 10,242 (an
icosphere subdivided 5 times), each with its Green's function on the ~500-vertex level. Cases
(TestApi.benchmark): **poke** — a held poke sweeping in and out, deforming every frame (the
contact solver, the prolongation to every display vertex, normals, the buffer upload and the
render); **orbit** — the camera circles the model, nothing deforms (the rasteriser's share);
**idle** — nothing happens: the viewer renders on demand, so it should draw no frames and cost
(almost) no CPU. Render configurations (antialias, material: the page's query, see
viewer/src/render/RenderOptions.ts) are compared on the default browser; Chromium
configurations (``BROWSERS``: how WebGL and compositing run without a GPU) on the default
render. Each row is loaded in a fresh page on a 1280×720 canvas, frames unpaced; rows are
interleaved and repeated ``REPEATS`` times and the medians printed, with the machine's load
average — the machine is shared, so fps moves with the load; CPU ms per frame (Chromium's CPU
time, all processes and threads) is the robust figure. JSON to benchmarks/results/viewer_fps.json.

Run: .venv/bin/python benchmarks/viewer_fps/run.py [--quick]
"""
from __future__ import annotations

import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "viewer"))
sys.path.insert(0, str(ROOT / "benchmarks"))
from record import write_result  # noqa: E402
import viewer_models  # noqa: E402  (the browser tests' synthetic models)

from physcan.modelfile import write_model  # noqa: E402
from physcan.viewer import serve_viewer  # noqa: E402
from physcan.viewer.browser import SWIFTSHADER_GPU_ARGS, UNPACED_ARGS, launched_chromium  # noqa: E402

SECONDS = 4.0
REPEATS = 3
DEPTH_M = 0.012
CANVAS = (1280, 720)
PANEL_PX = 300          # the side panel beside the canvas (viewer.css)
#: Chromium configurations: (label, extra flags, flags dropped from browser.ARGS)
BROWSERS = [
    ("default: --disable-gpu", (), ()),
    ("--use-angle=swiftshader (GPU process)", SWIFTSHADER_GPU_ARGS, ("--disable-gpu",)),
    ("  + --enable-gpu-rasterization", (*SWIFTSHADER_GPU_ARGS, "--enable-gpu-rasterization"), ("--disable-gpu",)),
    ("  + --disable-gpu-compositing", (*SWIFTSHADER_GPU_ARGS, "--disable-gpu-compositing"), ("--disable-gpu",)),
    ("--disable-gpu --in-process-gpu", ("--in-process-gpu",), ()),
]
#: render configurations on the default browser: (label, page query)
RENDERS = [
    ("PBR standard, MSAA (GPU defaults)", "material=standard&aa=1"),
    ("PBR standard, no MSAA", "material=standard&aa=0"),
    ("Lambert per pixel, no MSAA", "material=lambert&aa=0"),
    ("Lambert per vertex, no MSAA (default)", ""),
]
MESHES = [("8k", dict(levels=4, base="fibonacci127", deformation_level=1)),
          ("10k", dict(levels=6, deformation_level=3))]


def plan() -> list[tuple[int, str, str, str, str]]:
    """Rows: (browser index, mesh, render label, query, case)."""
    rows = [(0, "8k", label, q, "poke") for label, q in RENDERS]
    rows += [(0, "8k", RENDERS[-1][0], "", c) for c in ("orbit", "idle")]
    rows += [(0, "10k", RENDERS[-1][0], "", c) for c in ("poke", "orbit")]
    rows += [(b, "8k", RENDERS[-1][0], "", c) for b in range(1, len(BROWSERS)) for c in ("poke", "orbit", "idle")]
    return rows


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


def run_page(browser, url: str, query: str, case: str, canvas, seconds: float) -> dict:
    w, h = canvas
    # Playwright's polling wait_for_function uses eval(), which the server's CSP forbids (as tests/viewer/viewer_pages.py)
    page = browser.new_page(viewport={"width": w + PANEL_PX, "height": h}, bypass_csp=True)
    try:
        page.goto(url + "?test=1" + (f"&{query}" if query else ""))   # test=1: the scripted API (physcan.*)
        page.wait_for_function("document.body.dataset.state === 'ready'", timeout=60_000)
        page.wait_for_timeout(500)
        c0, t0 = _child_cpu_seconds(), time.perf_counter()
        r = page.evaluate("([k, s, d]) => physcan.benchmark(k, 40, d, s)", [case, seconds, DEPTH_M])
        cpu, wall = _child_cpu_seconds() - c0, time.perf_counter() - t0
        r["cpuMsPerFrame"] = 1000 * cpu / r["frames"] if r["frames"] else None
        r["cpuMsPerSecond"] = 1000 * cpu / wall
        r["info"] = page.evaluate("physcan.renderInfo()")
    finally:
        page.close()
    return r


def _median(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def main(quick: bool = False) -> dict:
    seconds, repeats = (2.0, 1) if quick else (SECONDS, REPEATS)
    rows: dict = {}
    loads = []
    todo = plan()
    with tempfile.TemporaryDirectory() as tmp:
        servers, urls = [], {}
        try:
            for name, kw in MESHES:
                model = viewer_models.make_model(f"fps{name}", **kw)
                url, server = serve_viewer(write_model(model, Path(tmp) / f"fps{name}.glb"), open_browser=False, quiet=True)
                servers.append(server)
                urls[name] = (url, len(model.mesh.vertices), len(model.deformation.free_ids))
            for rep in range(repeats):
                for bi, (blabel, extra, without) in enumerate(BROWSERS):
                    loads.append(os.getloadavg()[0])
                    with launched_chromium((*UNPACED_ARGS, *extra), without=without) as browser:
                        for b, mesh, label, query, case in todo:
                            if b != bi:
                                continue
                            url, V, n = urls[mesh]
                            r = run_page(browser, url, query, case, CANVAS, seconds)
                            key = (bi, mesh, label, case)
                            rows.setdefault(key, {"browser": blabel, "browser_args": [*extra], "browser_without": [*without],
                                                  "mesh": mesh, "vertices": V, "free": n, "config": label, "query": query,
                                                  "case": case, "runs": []})["runs"].append(r)
            loads.append(os.getloadavg()[0])
        finally:
            for s in servers:
                s.shutdown()
                s.server_close()
    out_rows = []
    for row in rows.values():
        runs = row["runs"]
        row.update(fps=_median(r["fps"] for r in runs), fps_all=[round(r["fps"], 1) for r in runs],
                   work_mean_ms=_median(r["workMeanMs"] for r in runs), work_p95_ms=_median(r["workP95Ms"] for r in runs),
                   cpu_ms_per_frame=_median(r["cpuMsPerFrame"] for r in runs),
                   cpu_ms_per_s=_median(r["cpuMsPerSecond"] for r in runs), info=runs[0]["info"])
        out_rows.append(row)
    info = out_rows[0]["info"]
    out = {"benchmark": "viewer_fps", "canvas": f"{CANVAS[0]}x{CANVAS[1]}", "seconds": seconds, "repeats": repeats,
           "browser": f"Debian chromium, headless, frames unpaced; GL: {info['gl']}; pixel ratio {info['pixelRatio']}",
           "load_average_1min": loads, "rows": out_rows}
    print(f"viewer benchmark: canvas {out['canvas']} CSS px at pixel ratio {info['pixelRatio']}, "
          f"{info['gl']}; median of {repeats} × {seconds:g} s; 1-min load average {min(loads):.1f}–{max(loads):.1f}")
    print("fps: frames drawn per second (median; each run's in 'runs'); CPU ms/frame: Chromium's CPU time per "
          "drawn frame, all processes and threads (2 cores: fps can exceed 1000/CPU ms); CPU ms/s: per wall second; "
          "JS ms: the frame's own script work; calls/tris: the last frame's draw calls and triangles")
    print(f"{'browser':<38} {'mesh':>4} {'render':<38} {'case':<5} {'fps':>6}  {'runs':<14} {'CPU ms/f':>8} "
          f"{'CPU ms/s':>8} {'JS ms':>6} {'calls':>5} {'tris':>6}")
    for r in out_rows:
        fps = "" if r["fps"] is None else f"{r['fps']:6.1f}"
        cpf = "" if r["cpu_ms_per_frame"] is None else f"{r['cpu_ms_per_frame']:8.1f}"
        print(f"{r['browser']:<38} {r['mesh']:>4} {r['config']:<38} {r['case']:<5} {fps:>6}  "
              f"{' '.join(f'{x:.0f}' for x in r['fps_all']):<14} {cpf:>8} {r['cpu_ms_per_s']:8.0f} "
              f"{r['work_mean_ms']:6.2f} {r['info']['calls']:5d} {r['info']['triangles']:6d}")
    write_result("viewer_fps", out, indent=2)
    return out


if __name__ == "__main__":
    main(quick="--quick" in sys.argv[1:])
