"""Compact model benchmark: file size and poke error of the compact Green's functions
(physcan.modelfile.greens: int8 per 24 rows, and int8 per 96 rows with the near field
refined, what ``physcan scan``/``fit`` write) against the exact float32 one, on a scanned model.

    python benchmarks/compact_model/run.py [MODEL.glb] [--pokes N]

For the model (default models/tiger.glb) it writes the float32 and both compact files side
by side and compares, per free vertex, the surface displacement of a 1 N point load (norm
of the error over the whole surface / norm of the displacement), and, at N vertices
(default: every free vertex), the probe force of the viewer's contact solver
(physcan.deformation.contact) after pushing a probe sphere (the default radius, 1.5 mean
edges) 2 mm into the surface along the vertex normal. Prints a markdown table and writes
benchmarks/results/compact_model.json.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from record import write_result  # noqa: E402

from physcan.deformation.contact import init_contact, step_contact  # noqa: E402
from physcan.deformation.render import point_force_load, render_deformation  # noqa: E402
from physcan.modelfile import read_model, write_model  # noqa: E402

ENCODINGS = ("float32", "int8-block-scaled", "int8-near-refined")
LABELS = {"float32": "float32 (exact)", "int8-block-scaled": "int8, scale per 24 rows",
          "int8-near-refined": "int8 per 96 rows + near field (scan/fit default)"}
GOAL = {"file_bytes_max": 5_000_000, "poke_rel_error_max": 0.01}


def point_load_errors(exact, compact) -> np.ndarray:
    errs = []
    for vertex in exact.free_ids:
        load = point_force_load(exact, int(vertex), np.array([0.0, 0.0, -1.0]))
        u, uq = render_deformation(exact, load), render_deformation(compact, load)
        errs.append(np.linalg.norm(uq - u) / np.linalg.norm(u))
    return np.array(errs)


def probe_radius(gf, mesh) -> float:
    """The contact solver's default probe radius: 1.5 × the level's mean edge (m)."""
    v, f = mesh.level(gf.level)
    v = v.astype(np.float64)
    return 1.5 * float(np.linalg.norm(v[f[:, 0]] - v[f[:, 1]], axis=1).mean())


def poke_force(gf, mesh, vertex: int, depth: float = 0.002) -> np.ndarray:
    radius = probe_radius(gf, mesh)
    st = init_contact(gf, mesh, radius=radius, backend="numpy")
    level_vertices = mesh.vertices[: mesh.level_vertex_counts[gf.level]].astype(np.float64)
    normal = mesh.vertex_normals(gf.level)[vertex]
    centre = level_vertices[vertex] + (radius - depth) * normal
    for _ in range(12):                         # let the active set settle
        force = step_contact(st, centre).copy()
    return force


def stats(errs: np.ndarray) -> dict:
    return {"median": float(np.median(errs)), "p95": float(np.quantile(errs, 0.95)), "max": float(errs.max())}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("model", nargs="?", default="models/tiger.glb")
    ap.add_argument("--pokes", type=int, default=0, help="pokes at this many random free vertices (0: every one)")
    args = ap.parse_args()
    model = read_model(args.model)
    rows, files = {}, {}
    with tempfile.TemporaryDirectory() as tmp:
        for enc in ENCODINGS:
            t = time.perf_counter()
            path = write_model(model, Path(tmp) / f"{enc}.glb", u_encoding=enc)
            back = read_model(path)
            files[enc] = back.deformation
            rows[enc] = {"file_bytes": path.stat().st_size, "write_read_s": round(time.perf_counter() - t, 2)}
    exact = files["float32"]
    free = np.asarray(exact.free_ids)
    chosen = free if args.pokes <= 0 else np.random.default_rng(0).choice(free, min(args.pokes, len(free)), replace=False)
    exact_force = {int(v): poke_force(exact, model.mesh, int(v)) for v in chosen}
    for enc in ENCODINGS[1:]:
        errs = point_load_errors(exact, files[enc])
        poke_errs = []
        for v, f in exact_force.items():
            if np.linalg.norm(f) > 0:
                fq = poke_force(files[enc], model.mesh, v)
                poke_errs.append(float(np.linalg.norm(fq - f) / np.linalg.norm(f)))
        poke_errs = np.array(poke_errs)
        rows[enc]["point_load_rel_error"] = {**stats(errs), "loads": int(len(errs))}
        rows[enc]["poke_force_rel_error"] = {**stats(poke_errs), "over_1_percent": int((poke_errs > 0.01).sum()),
                                             "pokes": int(len(poke_errs)), "depth_m": 0.002}
        rows[enc]["meets_goal"] = bool(rows[enc]["file_bytes"] <= GOAL["file_bytes_max"]
                                       and poke_errs.max() <= GOAL["poke_rel_error_max"])
    n = len(free)
    result = {"model": str(args.model), "free_vertices": int(n), "U_float32_bytes": int(36 * n * n),
              "files": rows, "goal": GOAL}
    print("| U storage | file | point load error (median / p95 / max) | poke force error (median / p95 / max) |")
    print("|---|---|---|---|")
    print(f"| {LABELS['float32']} | {rows['float32']['file_bytes'] / 1e6:.2f} MB | 0 | 0 |")
    for enc in ENCODINGS[1:]:
        pe, pk = rows[enc]["point_load_rel_error"], rows[enc]["poke_force_rel_error"]
        print(f"| {LABELS[enc]} | {rows[enc]['file_bytes'] / 1e6:.2f} MB | "
              f"{100 * pe['median']:.2f} / {100 * pe['p95']:.2f} / {100 * pe['max']:.2f} % | "
              f"{100 * pk['median']:.3f} / {100 * pk['p95']:.3f} / {100 * pk['max']:.3f} % "
              f"({pk['over_1_percent']} of {pk['pokes']} pokes over 1 %) |")
    print(f"\nwrote {write_result('compact_model', result)}")


if __name__ == "__main__":
    main()
