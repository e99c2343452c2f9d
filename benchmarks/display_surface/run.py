"""The display surface (issue 17, item 4): viewer frame rate while poking, model size, and the
time binding adds — against the peer, the finest simulation level drawn as before.

Models: the viewer benchmark's 8,002-vertex sphere (16,000 triangles, Green's function on its
502-vertex level), drawn (a) as before — its finest level —, and with a display surface of
(b) 25,000 and (c) 100,000 triangles (an icosphere subdivided 7 times, decimated by
fast-simplification, bound to the finest level). Frame rate: ``viewer_fps``'s harness (a held
poke sweeping in and out, deforming every frame; headless Chromium, SwiftShader, 1280×720,
frames unpaced), rows interleaved and repeated, medians printed with the load average;
CPU ms per drawn frame is the figure that moves least with the shared machine's load.
Also: .glb size with and without the display, and the time to bind the display (closest
points on the finest level) and to build it from a mesh file (``--mesh FILE``, e.g. CGAL's
bunny00.off, read, decimated to ≤ 100k triangles, appearance kept).

Run: .venv/bin/python benchmarks/display_surface/run.py [--quick] [--mesh FILE]
JSON: benchmarks/results/display_surface.json
"""
from __future__ import annotations

import dataclasses
import importlib.util
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "viewer"))
sys.path.insert(0, str(ROOT / "benchmarks"))
from record import write_result  # noqa: E402
import viewer_models  # noqa: E402

from physcan.geometry.display import bind_display_surface  # noqa: E402
from physcan.modelfile import write_model  # noqa: E402
from physcan.viewer import serve_viewer  # noqa: E402
from physcan.viewer.browser import UNPACED_ARGS, launched_chromium  # noqa: E402


def _viewer_fps():
    """benchmarks/viewer_fps/run.py under its own name (several benchmarks are called run.py)."""
    spec = importlib.util.spec_from_file_location("viewer_fps_run", ROOT / "benchmarks" / "viewer_fps" / "run.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def display_mesh(model, triangles: int):
    """An icosphere around ``model`` decimated to about ``triangles``: (vertices, faces)."""
    import fast_simplification
    import trimesh
    s = trimesh.creation.icosphere(subdivisions=7, radius=1.0)
    v, f = fast_simplification.simplify(np.asarray(s.vertices), np.asarray(s.faces),
                                        target_reduction=1.0 - triangles / len(s.faces))
    mv = np.asarray(model.mesh.vertices, np.float64)
    centre = mv.mean(axis=0)
    return np.asarray(v) * np.linalg.norm(mv - centre, axis=1).mean() + centre, np.asarray(f)


def main(quick: bool = False, mesh_file: str | None = None) -> dict:
    vf = _viewer_fps()
    seconds, repeats = (2.0, 1) if quick else (4.0, 3)
    base = viewer_models.make_model("disp", levels=4, base="fibonacci127", deformation_level=1)
    cases, binds, sizes = [("finest level (peer)", base)], {}, {}
    for tri in (25_000, 100_000):
        v, f = display_mesh(base, tri)
        t0 = time.perf_counter()
        d = bind_display_surface(v, f, base.mesh)
        binds[tri] = {"seconds": time.perf_counter() - t0, "vertices": len(v), "triangles": len(f)}
        cases.append((f"display {len(f):,} triangles", dataclasses.replace(base, display=d)))
    rows, loads = {}, []
    with tempfile.TemporaryDirectory() as tmp:
        servers, urls = [], []
        try:
            for i, (label, m) in enumerate(cases):
                path = write_model(m, Path(tmp) / f"disp{i}.glb")
                sizes[label] = path.stat().st_size
                url, server = serve_viewer(path, open_browser=False, quiet=True)
                servers.append(server)
                urls.append((label, url))
            for _ in range(repeats):
                loads.append(os.getloadavg()[0])
                with launched_chromium(UNPACED_ARGS) as browser:
                    for label, url in urls:
                        for case in ("poke", "orbit"):
                            r = vf.run_page(browser, url, "", case, vf.CANVAS, seconds)
                            rows.setdefault((label, case), []).append(r)
            loads.append(os.getloadavg()[0])
        finally:
            for s in servers:
                s.shutdown()
                s.server_close()
    med = lambda xs: statistics.median([x for x in xs if x is not None]) if any(x is not None for x in xs) else None
    out_rows = [{"model": label, "case": case, "fps": med([r["fps"] for r in runs]),
                 "fps_all": [round(r["fps"], 1) for r in runs], "work_mean_ms": med([r["workMeanMs"] for r in runs]),
                 "cpu_ms_per_frame": med([r["cpuMsPerFrame"] for r in runs]), "triangles": runs[0]["info"]["triangles"]}
                for (label, case), runs in rows.items()]
    out = {"benchmark": "display_surface", "seconds": seconds, "repeats": repeats, "load_average_1min": loads,
           "rows": out_rows, "model_bytes": sizes, "bind": {str(k): v for k, v in binds.items()}}
    if mesh_file:
        out["from_file"] = [time_from_file(mesh_file, base)]
        with tempfile.TemporaryDirectory() as tmp:      # the same mesh subdivided twice: ~1.2 M triangles
            out["from_file"].append(time_from_file(subdivided_copy(mesh_file, Path(tmp) / "big.ply"), base))
    print(f"display surface: median of {repeats} × {seconds:g} s, 1280×720, 1-min load {min(loads):.1f}–{max(loads):.1f}")
    print(f"{'model':<28} {'case':<6} {'fps':>6} {'runs':<14} {'CPU ms/f':>8} {'JS ms':>6} {'tris':>7}")
    for r in out_rows:
        cpf = "" if r["cpu_ms_per_frame"] is None else f"{r['cpu_ms_per_frame']:8.1f}"
        print(f"{r['model']:<28} {r['case']:<6} {r['fps']:6.1f} {' '.join(f'{x:.0f}' for x in r['fps_all']):<14} "
              f"{cpf:>8} {r['work_mean_ms']:6.2f} {r['triangles']:7d}")
    print("model size: " + ", ".join(f"{k} {v / 1e6:.2f} MB" for k, v in sizes.items()))
    print("bind: " + ", ".join(f"{v['triangles']:,} triangles {v['seconds']:.1f} s" for v in binds.values()))
    for r in out.get("from_file", []):
        print(f"from file {r['file']}: {r['seconds']:.1f} s ({r['input_faces']:,} → {r['triangles']:,} triangles)")
    write_result("display_surface", out, indent=2)
    return out


def subdivided_copy(path, out: Path) -> Path:
    """``path``'s mesh split 1:4 twice (16× the triangles; positions unchanged), as PLY."""
    import trimesh
    m = trimesh.load(path, process=False, force="mesh")
    v, f = trimesh.remesh.subdivide(np.asarray(m.vertices), np.asarray(m.faces))
    v, f = trimesh.remesh.subdivide(v, f)
    trimesh.Trimesh(v, f, process=False).export(out)
    return out


def time_from_file(path, model) -> dict:
    """Read, decimate (≤ 100k), keep the look and bind a user's mesh file (scaled onto the model)."""
    import trimesh
    from physcan.geometry.appearance import display_surface_from_file
    m = trimesh.load(path, process=False, force="mesh")
    v = np.asarray(m.vertices)
    k = np.ptp(np.asarray(model.mesh.vertices), axis=0).max() / np.ptp(v, axis=0).max()
    off = np.asarray(model.mesh.vertices, np.float64).mean(axis=0) - k * v.mean(axis=0)
    t0 = time.perf_counter()
    d = display_surface_from_file(path, model.mesh, metres_per_unit=k, offset_m=off)
    return {"file": Path(path).name, "seconds": time.perf_counter() - t0, "input_faces": len(m.faces),
            "triangles": len(d.faces)}


if __name__ == "__main__":
    args = sys.argv[1:]
    main(quick="--quick" in args, mesh_file=args[args.index("--mesh") + 1] if "--mesh" in args else None)
