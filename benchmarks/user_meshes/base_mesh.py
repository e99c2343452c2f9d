"""Base-mesh check over the user-mesh corpus (issue 17): is every model's level-0 mesh a
closed manifold of the truth surface's genus near the 150-vertex target?

For every corpus mesh that prepares (``corpus.py``; the 1 M input left out with
``--no-big``), the surface is read, sized, repaired and decimated to the truth resolution
as ``load_user_object`` does (no FEM), and its base mesh is made two ways side by side:

- **peer** — the state before this change: fast-simplification's attempts alone, the first
  closed manifold of the right genus taken whatever its vertex count;
- **ours** — ``geometry.simplify.simplify_surface``: the same attempts, a result over
  ``MAX_COUNT_RATIO`` × target refused, then libigl's QSlim (link condition kept).

Per mesh and method: vertices, closed manifold, genus equal to the truth's, Hausdorff
base↔truth (% of the diagonal), seconds. Prints a table, writes
benchmarks/results/user_meshes_base.json.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))
from corpus import make_corpus  # noqa: E402
from record import write_result  # noqa: E402

TARGET = 150


def _peer(v, f, target):
    """fast-simplification's attempts as before the change (no count check, no QSlim)."""
    import fast_simplification
    from physcan.geometry.simplify import _ATTEMPTS, _drop_unused, _edge_count, clean_surface, is_closed_manifold
    mesh = clean_surface(v, f)
    euler = int(mesh.euler_number)
    centre = 0.5 * (mesh.vertices.min(0) + mesh.vertices.max(0))
    size = float(np.linalg.norm(np.ptp(mesh.vertices, axis=0)))
    for agg, scale in _ATTEMPTS:
        tf = int(round(2 * scale * target - 2 * euler))
        if tf >= len(mesh.faces):
            continue
        sv, sf = fast_simplification.simplify((mesh.vertices - centre) / size, mesh.faces,
                                              target_count=max(tf, 8), agg=agg)
        sv, sf = _drop_unused(sv, sf)
        if is_closed_manifold(sv, sf) and len(sv) - _edge_count(sf) + len(sf) == euler:
            return sv * size + centre, sf
    raise ValueError("no valid attempt")


def _grade(name, method, fn, tv, tf, euler, diag):
    from physcan.geometry.measure import surface_distance
    from physcan.geometry.simplify import _edge_count, is_closed_manifold
    t = time.process_time()
    try:
        bv, bf = fn(tv, tf, TARGET)
    except ValueError as err:
        return {"mesh": name, "method": method, "valid": False, "error": str(err)[:120],
                "cpu_s": round(time.process_time() - t, 2)}
    cpu = time.process_time() - t
    h = surface_distance(bv, bf, tv, tf, samples=5000)["hausdorff_m"]
    return {"mesh": name, "method": method, "vertices": int(len(bv)),
            "closed_manifold": bool(is_closed_manifold(bv, bf)),
            "genus_kept": bool(len(bv) - _edge_count(bf) + len(bf) == euler),
            "hausdorff_pct_diag": round(100 * h / diag, 2), "cpu_s": round(cpu, 2),
            "valid": True}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-big", action="store_true", help="leave the 1 M-triangle mesh out")
    args = ap.parse_args()
    from physcan.facility.objects.mesh_units import scale_factor
    from physcan.facility.objects.user_mesh import read_mesh_file, truth_surface, TRUTH_VERTICES
    from physcan.geometry.repair import repair_surface
    from physcan.geometry.simplify import simplify_surface, clean_surface
    entries = [e for e in make_corpus(Path(tempfile.mkdtemp(prefix="physcan-base-")), big=not args.no_big)
               if e["expect"] == "scan"]
    rows = []
    print("| mesh | truth V | genus | method | base V | closed manifold | genus kept | Hausdorff % diag | CPU s |")
    print("|---|---|---|---|---|---|---|---|---|")
    for e in entries:
        o = e["options"]
        opts = {k: o[o.index(flag) + 1] for flag, k in (("--size", "size"), ("--units", "units")) if flag in o}
        v, f = read_mesh_file(e["path"])
        v = v * scale_factor(v[np.unique(f)], name=e["name"], **opts)
        try:
            rv, rf, _ = repair_surface(v, f, name=e["name"])
        except ValueError as err:
            print(f"| {e['name']} | refused: {str(err)[:80]} |")
            continue
        tv, tf = truth_surface(rv, rf, TRUTH_VERTICES)
        euler = int(clean_surface(tv, tf).euler_number)
        diag = float(np.linalg.norm(np.ptp(tv, axis=0)))
        for method, fn in (("peer: fast-simplification", _peer), ("ours: + count check + QSlim", simplify_surface)):
            r = _grade(e["name"], method, fn, tv, tf, euler, diag)
            r.update(truth_vertices=int(len(tv)), genus=(2 - euler) // 2)
            rows.append(r)
            print(f"| {e['name']} | {len(tv):,} | {(2 - euler) // 2} | {method} | {r.get('vertices', '–')} | "
                  f"{r.get('closed_manifold', False)} | {r.get('genus_kept', False)} | "
                  f"{r.get('hausdorff_pct_diag', '–')} | {r['cpu_s']} |", flush=True)
    ours = [r for r in rows if r["method"].startswith("ours")]
    ok = [r for r in ours if r["valid"] and r["closed_manifold"] and r["genus_kept"]
          and r["vertices"] <= 1.7 * TARGET]
    summary = {"ours_valid_near_target": f"{len(ok)}/{len(ours)}",
               "peer_valid_near_target": "{}/{}".format(
                   sum(r["valid"] and r["closed_manifold"] and r["genus_kept"] and r["vertices"] <= 1.7 * TARGET
                       for r in rows if r["method"].startswith("peer")), len(ours)),
               "loadavg_1m": round(os.getloadavg()[0], 2)}
    print(f"\nbase meshes closed, genus kept, ≤ 1.7× target: ours {summary['ours_valid_near_target']}, "
          f"peer {summary['peer_valid_near_target']}")
    write_result("user_meshes_base", {"config": {"target_vertices": TARGET, "big": not args.no_big},
                                      "summary": summary, "rows": rows})


if __name__ == "__main__":
    main()
