"""Geometry benchmark (paper §4): range scans → reconstructed multiresolution mesh vs the truth.

For tiger and pot at range noise 1, 2.5 and 4 mm: RMS and Hausdorff distance of every level
to the true surface, watertight / manifold / genus checks, and seconds per stage. Prints a
markdown table and writes benchmarks/results/geometry.json.
Goal at 2.5 mm: level-3 RMS ≤ 1 mm, Hausdorff ≤ 5 mm, the whole stage < 120 s per object.
"""
from __future__ import annotations

import json
import pathlib
import sys
import time

from threadpoolctl import threadpool_limits

import numpy as np
import trimesh

from physcan.facility.objects.registry import get_object
from physcan.geometry.acquire import acquire_and_reconstruct
from physcan.geometry.measure import surface_distance
from physcan.geometry.simplify import is_closed_manifold

OBJECTS = ("tiger", "pot")
NOISES_M = (0.001, 0.0025, 0.004)
LEVELS = 3


def run(objects=OBJECTS, noises=NOISES_M, levels=LEVELS) -> list:
    rows = []
    for name in objects:
        obj = get_object(name)
        for noise in noises:
            tm = {}
            t0 = time.perf_counter()
            try:
                mesh, _, _, raw = acquire_and_reconstruct(obj, seed=0, levels=levels, noise_m=noise, timings=tm)
            except ValueError as exc:  # recorded, not hidden: e.g. a raw mesh with handles
                rows.append({"object": name, "noise_mm": noise * 1e3, "error": str(exc)[:300]})
                print(f"| {name} | {noise * 1e3:.1f} | failed: {str(exc)[:120]} |", flush=True)
                continue
            total = time.perf_counter() - t0
            raw_d = surface_distance(*raw, obj.surface_vertices, obj.surface_faces, samples=20000)
            for lv in range(mesh.levels):
                v, f = mesh.level(lv)
                v, f = v.astype(np.float64), f.astype(np.int64)
                d = surface_distance(v, f, obj.surface_vertices, obj.surface_faces, samples=20000)
                rows.append({
                    "object": name, "noise_mm": noise * 1e3, "level": lv, "vertices": len(v),
                    "rms_mm": d["rms_m"] * 1e3, "hausdorff_mm": d["hausdorff_m"] * 1e3,
                    "watertight_manifold": bool(is_closed_manifold(v, f)),
                    "genus": int((2 - trimesh.Trimesh(v, f, process=False).euler_number) // 2),
                    "raw_rms_mm": raw_d["rms_m"] * 1e3, "raw_hausdorff_mm": raw_d["hausdorff_m"] * 1e3,
                    "seconds": {k: round(float(x), 2) for k, x in tm.items() if k not in ("samples", "poisson_depth")},
                    "poisson_depth": tm.get("poisson_depth"),
                    "total_s": round(total, 1),
                })
                print(_line(rows[-1]), flush=True)
    return rows


def _line(r) -> str:
    s = r["seconds"]
    return (f"| {r['object']} | {r['noise_mm']:.1f} | {r['level']} | {r['vertices']} | {r['rms_mm']:.2f} | "
            f"{r['hausdorff_mm']:.1f} | {r['watertight_manifold']} | {r['genus']} | {r['raw_rms_mm']:.2f} | "
            f"{s.get('acquire', 0):.1f} / {s.get('reconstruct', 0):.1f} / {s.get('multires', 0):.1f} / "
            f"{s.get('texture', 0):.1f} | {r['total_s']:.1f} |")


HEADER = ("| object | noise mm | level | V | RMS mm | Hausdorff mm | watertight+manifold | genus | raw RMS mm | "
          "s: acquire / reconstruct / multires / texture | total s |\n|---|---|---|---|---|---|---|---|---|---|---|")

if __name__ == "__main__":
    print(HEADER)
    with threadpool_limits(1):
        rows = run(objects=tuple(sys.argv[1:]) or OBJECTS)
    out = pathlib.Path(__file__).resolve().parents[1] / "results" / "geometry.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".json.tmp")
    tmp.write_text(json.dumps({"goal": "2.5 mm: level-3 RMS <= 1 mm, Hausdorff <= 5 mm, < 120 s per object",
                               "rows": rows}, indent=1))
    tmp.replace(out)
