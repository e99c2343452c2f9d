"""Geometry benchmark (paper §4): range scans → reconstructed multiresolution mesh vs the truth.

For tiger and pot at range noise 1, 2.5 and 4 mm: RMS and Hausdorff distance of every level
(and of the raw Poisson mesh) to the true surface — over the whole surface and over the part
some scan observed (``observed.py``) — where the largest error lies, watertight / manifold /
genus checks, the carved volume, the measured support plane and seconds per stage. Prints a
markdown table, writes benchmarks/results/geometry.json and, at 2.5 mm, a per-point error
picture of level 3 per object (benchmarks/results/geometry_error_<object>.png).
Goal at 2.5 mm: level-3 RMS ≤ 1 mm, Hausdorff ≤ 5 mm, the whole stage < 120 s per object.
"""
from __future__ import annotations

import pathlib
import sys
import time

from threadpoolctl import threadpool_limits

import numpy as np
import trimesh

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
from record import write_result  # noqa: E402
from error_figure import figure_error  # noqa: E402
from observed import split_distance  # noqa: E402

from physcan.facility.objects.registry import get_object  # noqa: E402
from physcan.facility.acquire_geometry import acquire_and_reconstruct  # noqa: E402
from physcan.geometry.simplify import is_closed_manifold  # noqa: E402

OBJECTS = ("tiger", "pot")
NOISES_M = (0.001, 0.0025, 0.004)
LEVELS = 3
RESULTS = pathlib.Path(__file__).resolve().parents[1] / "results"


def _mm(d: dict) -> dict:
    return {"rms_mm": d["rms_m"] * 1e3, "hausdorff_mm": d["hausdorff_m"] * 1e3,
            "observed_rms_mm": d["observed_rms_m"] * 1e3, "observed_hausdorff_mm": d["observed_hausdorff_m"] * 1e3,
            "max_at_m": [round(x, 4) for x in d["max_at"]], "max_observed": d["max_observed"]}


def run(objects=OBJECTS, noises=NOISES_M, levels=LEVELS) -> list:
    rows = []
    for name in objects:
        obj = get_object(name)
        tv, tf = obj.surface_vertices, obj.surface_faces
        for noise in noises:
            tm = {}
            t0 = time.perf_counter()
            try:
                mesh, scans, _, raw = acquire_and_reconstruct(obj, seed=0, levels=levels, noise_m=noise, timings=tm)
            except ValueError as exc:  # recorded, not hidden: e.g. a raw mesh with handles
                rows.append({"object": name, "noise_mm": noise * 1e3, "error": str(exc)[:300]})
                print(f"| {name} | {noise * 1e3:.1f} | failed: {str(exc)[:120]} |", flush=True)
                continue
            total = time.perf_counter() - t0
            raw_d = split_distance(*raw, tv, tf, scans)
            for lv in range(mesh.levels):
                v, f = mesh.level(lv)
                v, f = v.astype(np.float64), f.astype(np.int64)
                d = split_distance(v, f, tv, tf, scans)
                rows.append({
                    "object": name, "noise_mm": noise * 1e3, "level": lv, "vertices": len(v), **_mm(d),
                    "observed_fraction": d["observed_fraction"],
                    "watertight_manifold": bool(is_closed_manifold(v, f)),
                    "genus": int((2 - trimesh.Trimesh(v, f, process=False).euler_number) // 2),
                    "raw": {"vertices": len(raw[0]), **_mm(raw_d),
                            "genus": int((2 - trimesh.Trimesh(*raw, process=False).euler_number) // 2)},
                    "raw_rms_mm": raw_d["rms_m"] * 1e3, "raw_hausdorff_mm": raw_d["hausdorff_m"] * 1e3,
                    "views": len(scans), "carved_cm3": round(float(tm.get("carved_m3", 0.0)) * 1e6, 2),
                    "support_plane": tm.get("support_plane"),
                    "seconds": {k: round(float(x), 2) for k, x in tm.items()
                                if k not in ("samples", "poisson_depth", "carved_m3", "support_plane", "carve_opening")},
                    "poisson_depth": tm.get("poisson_depth"), "carve_opening_cells": tm.get("carve_opening"),
                    "total_s": round(total, 1),
                })
                print(_line(rows[-1]), flush=True)
                if lv == mesh.levels - 1 and abs(noise - 0.0025) < 1e-9:
                    figure_error(f"{name}, level {lv} ({len(v)} vertices), 2.5 mm range noise",
                                 d["_truth_samples"], d["_truth_normals"], d["_truth_error"], d["_truth_seen"],
                                 RESULTS / f"geometry_error_{name}.png")
    return rows


def _line(r) -> str:
    s = r["seconds"]
    return (f"| {r['object']} | {r['noise_mm']:.1f} | {r['level']} | {r['vertices']} | {r['rms_mm']:.2f} | "
            f"{r['hausdorff_mm']:.1f} | {r['observed_rms_mm']:.2f} | {r['observed_hausdorff_mm']:.1f} | "
            f"{'seen' if r['max_observed'] else 'unseen'} z={r['max_at_m'][2]:.3f} | "
            f"{r['watertight_manifold']} | {r['genus']} | {r['raw_rms_mm']:.2f} | "
            f"{s.get('acquire', 0):.1f} / {s.get('reconstruct', 0):.1f} / {s.get('multires', 0):.1f} / "
            f"{s.get('texture', 0):.1f} | {r['total_s']:.1f} |")


HEADER = ("| object | noise mm | level | V | RMS mm | Hausdorff mm | observed RMS mm | observed Hausdorff mm | "
          "max at | watertight+manifold | genus | raw RMS mm | s: acquire / reconstruct / multires / texture | "
          "total s |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")

if __name__ == "__main__":
    print(HEADER)
    RESULTS.mkdir(parents=True, exist_ok=True)
    with threadpool_limits(1):
        rows = run(objects=tuple(sys.argv[1:]) or OBJECTS)
    write_result("geometry", {
        "goal": "2.5 mm: level-3 RMS <= 1 mm, Hausdorff <= 5 mm, < 120 s per object",
        "observed": "observed_* columns: only the part of the true surface some scan saw (cos >= 0.1, "
                    "unoccluded), and the reconstruction nearest to it; max_at_m / max_observed: where "
                    "the whole-surface maximum lies",
        "rows": rows})
