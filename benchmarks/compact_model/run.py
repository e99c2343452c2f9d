"""Compact model benchmark: file size and poke error of the int8 Green's function
(physcan.modelfile.greens) against the exact float32 one, on a scanned model.

    python benchmarks/compact_model/run.py [MODEL.glb] [--pokes N]

For the model (default models/tiger.glb) it writes the float32 and the int8 file side by
side and compares, per free vertex, the surface displacement of a 1 N point load (norm of
the error over the whole surface / norm of the displacement), and, at N vertices, the probe
force of the viewer's contact solver (physcan.deformation.contact) after pushing a probe
sphere 2 mm into the surface along the vertex normal. Prints a markdown table and writes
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

ENCODINGS = ("float32", "int8-block-scaled")


def point_load_errors(exact, compact) -> np.ndarray:
    errs = []
    for vertex in exact.free_ids:
        load = point_force_load(exact, int(vertex), np.array([0.0, 0.0, -1.0]))
        u, uq = render_deformation(exact, load), render_deformation(compact, load)
        errs.append(np.linalg.norm(uq - u) / np.linalg.norm(u))
    return np.array(errs)


def poke_force(gf, mesh, vertex: int, depth: float = 0.002) -> np.ndarray:
    st = init_contact(gf, mesh, backend="numpy")
    level_vertices = mesh.vertices[: mesh.level_vertex_counts[gf.level]].astype(np.float64)
    normal = mesh.vertex_normals(gf.level)[vertex]
    centre = level_vertices[vertex] + (st.model.radius - depth) * normal
    for _ in range(12):                         # let the active set settle
        force = step_contact(st, centre).copy()
    return force


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("model", nargs="?", default="models/tiger.glb")
    ap.add_argument("--pokes", type=int, default=40)
    args = ap.parse_args()
    model = read_model(args.model)
    rows, files = {}, {}
    with tempfile.TemporaryDirectory() as tmp:
        for enc in ENCODINGS:
            t = time.perf_counter()
            path = write_model(model, Path(tmp) / f"{enc}.glb", u_encoding=enc)
            back = read_model(path)
            files[enc] = back
            rows[enc] = {"file_bytes": path.stat().st_size, "write_read_s": round(time.perf_counter() - t, 2)}
    exact, compact = files["float32"].deformation, files["int8-block-scaled"].deformation
    errs = point_load_errors(exact, compact)
    rng = np.random.default_rng(0)
    free = np.asarray(exact.free_ids)
    poke_errs = []
    for vertex in rng.choice(free, min(args.pokes, len(free)), replace=False):
        f, fq = poke_force(exact, model.mesh, int(vertex)), poke_force(compact, model.mesh, int(vertex))
        if np.linalg.norm(f) > 0:
            poke_errs.append(float(np.linalg.norm(fq - f) / np.linalg.norm(f)))
    poke_errs = np.array(poke_errs)
    n = len(free)
    result = {
        "model": str(args.model), "free_vertices": int(n), "U_float32_bytes": int(36 * n * n),
        "files": rows,
        "point_load_rel_error": {"median": float(np.median(errs)), "p95": float(np.quantile(errs, 0.95)),
                                 "max": float(errs.max()), "loads": int(len(errs))},
        "poke_force_rel_error": {"median": float(np.median(poke_errs)), "p95": float(np.quantile(poke_errs, 0.95)),
                                 "max": float(poke_errs.max()), "over_1_percent": int((poke_errs > 0.01).sum()),
                                 "pokes": int(len(poke_errs)), "depth_m": 0.002},
        "goal": {"file_bytes_max": 5_000_000, "poke_rel_error_max": 0.01},
    }
    print("| U storage | file | point load error (median / p95 / max) | poke force error (median / p95 / max) |")
    print("|---|---|---|---|")
    print(f"| float32 (exact) | {rows['float32']['file_bytes'] / 1e6:.2f} MB | 0 | 0 |")
    pe, pk = result["point_load_rel_error"], result["poke_force_rel_error"]
    print(f"| int8, scale per 24 rows | {rows['int8-block-scaled']['file_bytes'] / 1e6:.2f} MB | "
          f"{100 * pe['median']:.2f} / {100 * pe['p95']:.2f} / {100 * pe['max']:.2f} % | "
          f"{100 * pk['median']:.2f} / {100 * pk['p95']:.2f} / {100 * pk['max']:.2f} % "
          f"({pk['over_1_percent']} of {pk['pokes']} pokes over 1 %) |")
    print(f"\nwrote {write_result('compact_model', result)}")


if __name__ == "__main__":
    main()
