"""Green's function estimation against the FEM truth (issue 4, paper §5).

On the virtual tiger (or ``--quick``: the small block), for several flow-noise / outlier /
spoiled-probe levels: scan (probe + range-flow) → fit → compare with the true U at level 1:
reciprocity (asymmetry), relative error of measured columns, of Laplace-filled entries and
of inferred odd-vertex columns (self, one-ring and far-field blocks apart, shifted vs
plain interpolation), prediction error for held-out probes and combined loads; then the
robust estimator against an oracle told which probes are spoiled, with (M − 4)/2 spoiled
per vertex, and plain least squares. Prints tables; JSON to
benchmarks/results/deformation_fit.json. ``--sweep``: issue 11's foam-pad sweep (``sweep.py``:
local response, partial probing, oracle and "exact near field, zero beyond" floor).

Not measured: the model's limits at large displacement — the FEM truth here is linear, so
the linear model has no such error against it (a nonlinear truth would be needed).
"""
from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))
from record import write_result  # noqa: E402  (commit, dirty flag, one machine record)
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from physcan.bundle.records import ScanBundle  # noqa: E402
from physcan.deformation.fit import fit_deformation  # noqa: E402
from physcan.deformation.multires import infer_odd_columns  # noqa: E402
from physcan.deformation.topology import adjacency  # noqa: E402
from physcan.deformation.validate import validate_deformation  # noqa: E402
from physcan.facility.instruments.probe import acquire_probes  # noqa: E402
from physcan.plan.probes import plan_probes  # noqa: E402
from physcan.facility.truth.elasticity import true_greens_function  # noqa: E402
from physcan.modelfile.behavior import BehaviorModel  # noqa: E402

CONFIGS = [  # name, flow noise (m), outlier patches per view, spoil rate
    ("clean-ish", 1e-4, 0.0, 0.0),
    ("default", 2e-4, 0.1, 0.05),
    ("noisy", 4e-4, 0.3, 0.15),
]


def load(quick: bool):
    if quick:
        sys.path.insert(0, str(ROOT / "tests" / "deformation"))
        from deformation_helpers import box_mesh
        from physcan.facility.objects.block import make_block
        return make_block(divisions=(8, 6, 4), material="soft-toy"), box_mesh(), {"depth": 2e-3, "flow_density": 8}
    from physcan.facility.objects.registry import get_object
    from physcan.geometry.multires import build_multires
    obj = get_object("tiger")
    return obj, build_multires(obj.surface_vertices, obj.surface_faces, base_vertices=150, levels=2), {}


def bundle_of(plan, rec, ins, name):
    return ScanBundle(manifest={"object": {"name": name}, "units": "SI", "instruments": ins,
                                "plan": {"deformation": plan}}, geometry=None, deformation=rec)


def rel(a, b):
    return float(np.linalg.norm(a - b) / max(np.linalg.norm(b), 1e-300))


def block_errors(E, T, cols, rings):
    """Median relative errors of columns, self blocks, one-ring blocks and far field."""
    out = {"column": [], "self": [], "one_ring": [], "far": []}
    n = len(T) // 3
    for i in cols:
        c = slice(3 * i, 3 * i + 3)
        local = np.zeros(n, dtype=bool)
        local[rings[i]] = True
        lr = np.repeat(local, 3)
        sr = np.zeros(3 * n, dtype=bool)
        sr[c] = True
        out["column"].append(rel(E[:, c], T[:, c]))
        out["self"].append(rel(E[c, c], T[c, c]))
        out["one_ring"].append(rel(E[lr, c], T[lr, c]))
        far = ~lr & ~sr
        out["far"].append(rel(E[far, c], T[far, c]))
    return {k: float(np.median(v)) if v else None for k, v in out.items()}


def free_rings(mesh, free):
    v, f = mesh.level(1)
    A = adjacency(f, len(v))
    pos = np.full(len(v), -1)
    pos[free] = np.arange(len(free))
    return [pos[[j for j in A.indices[A.indptr[k]:A.indptr[k + 1]] if pos[j] >= 0]] for k in free]


def combined_load_error(E, T, rng, k=50):
    n = len(T) // 3
    errs = []
    for _ in range(k):
        p = np.zeros(3 * n)
        for i in rng.choice(n, 2, replace=False):
            p[3 * i:3 * i + 3] = rng.standard_normal(3) * 100.0
        errs.append(rel(E @ p, T @ p))
    return float(np.median(errs))


def run_config(obj, mesh, T, name, noise, patches, spoil, extra, rings, seed=0):
    plan = plan_probes(mesh, seed=seed, spoil_rate=spoil, **extra)
    t0 = time.perf_counter()
    rec, ins = acquire_probes(obj, mesh, plan, seed=seed + 1, flow_noise_std=noise, patches_per_view=patches)
    t_acq = time.perf_counter() - t0
    b = bundle_of(plan, rec, ins, obj.name)
    t0 = time.perf_counter()
    g = fit_deformation(b, mesh)
    t_fit = time.perf_counter() - t0
    E, TU = g.U.astype(np.float64), T.U.astype(np.float64)
    meas = np.flatnonzero(g.measured == 2)
    raw = fit_deformation(b, mesh, fill=False, infer="none")
    dof = (3 * meas[:, None] + np.arange(3)).ravel()
    holes = np.isnan(raw.U[:, dof])
    filled = rel(E[:, dof][holes], TU[:, dof][holes]) if holes.any() else None
    observed = rel(E[:, dof][~holes], TU[:, dof][~holes])
    gs = fit_deformation(b, mesh, symmetrize=True)
    inferred = {}
    for method in ("shifted", "plain"):
        W = E.copy()
        have = g.measured == 2
        W[:, np.repeat(~have, 3)] = np.nan
        cols = np.flatnonzero(infer_odd_columns(W, g.free_ids, have, mesh, 1, method))
        inferred[method] = block_errors(W, TU, cols, rings)
    val = validate_deformation(BehaviorModel(name=obj.name, mesh=mesh, deformation=g), b)
    return {"config": name, "flow_noise_m": noise, "patches_per_view": patches, "spoil_rate": spoil,
            "acquire_s": t_acq, "fit_s": t_fit, "probes": len(rec.probes),
            "trimmed": g.diagnostics["probes_trimmed"], "asymmetry": g.diagnostics["asymmetry"],
            "measured": block_errors(E, TU, meas, rings), "observed_entries": observed,
            "filled_entries": filled, "unobserved_fraction": g.diagnostics["unobserved_fraction"],
            "symmetrized_measured": block_errors(gs.U.astype(np.float64), TU, meas, rings),
            "inferred": inferred, "holdout": val,
            "combined_loads": combined_load_error(E, TU, np.random.default_rng(seed))}


def run_breakdown(obj, mesh, T, extra, rings, seed=0):
    """(M − 4)/2 spoiled probes at every vertex, no flow patches: LTS vs oracle vs plain LS."""
    plan = plan_probes(mesh, seed=seed, **extra)
    rng = np.random.default_rng(seed + 7)
    M = plan["repeats"]
    by_vertex = {}
    for p in plan["probes"]:
        if not p["holdout"]:
            by_vertex.setdefault(p["vertex"], []).append(p["id"])
    plan["spoil_ids"] = [int(i) for ids in by_vertex.values() for i in rng.choice(ids, (M - 4) // 2, replace=False)]
    log = {}
    rec, ins = acquire_probes(obj, mesh, plan, seed=seed + 1, patches_per_view=0.0, truth_log=log)
    b = bundle_of(plan, rec, ins, obj.name)
    spoiled = set(log["spoiled"])
    clean = dataclasses.replace(rec, probes=tuple(p for p in rec.probes if p.probe_id not in spoiled))
    TU = T.U.astype(np.float64)
    out = {"spoiled_per_vertex": (M - 4) // 2, "M": M}
    for key, bb, robust in (("lts", b, True), ("oracle", bundle_of(plan, clean, ins, obj.name), False),
                            ("plain_ls", b, False)):
        g = fit_deformation(bb, mesh, robust=robust, infer="none")
        meas = np.flatnonzero(g.measured == 2)
        out[key] = block_errors(g.U.astype(np.float64), TU, meas, rings)
    out["lts_over_oracle"] = out["lts"]["column"] / out["oracle"]["column"]
    return out


def write_sweep(reduced: bool) -> dict:
    from sweep import run_sweep
    result = run_sweep(reduced)
    write_result("deformation_fit_sweep", result)
    return result


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="the small block instead of the tiger")
    ap.add_argument("--sweep", choices=("reduced", "full"), help="issue 11's foam-pad sweep "
                    "(sweep.py) instead; writes benchmarks/results/deformation_fit_sweep.json")
    args = ap.parse_args(argv)
    if args.sweep:
        return write_sweep(args.sweep == "reduced")
    obj, mesh, extra = load(args.quick)
    t0 = time.perf_counter()
    T = true_greens_function(obj, mesh, 1)
    t_truth = time.perf_counter() - t0
    rings = free_rings(mesh, T.free_ids.astype(np.int64))
    rows = [run_config(obj, mesh, T, *c, extra, rings) for c in CONFIGS]
    brk = run_breakdown(obj, mesh, T, extra, rings)
    f = lambda x: "   -  " if x is None else f"{x:6.3f}"
    print(f"\n{obj.name}: level 1, {len(T.free_ids)} free vertices; FEM truth {t_truth:.1f} s, "
          f"truth asymmetry {T.diagnostics['max_asymmetry']:.1e}")
    print("config     acq s  fit s  trim  asym   meas col  self   1-ring  far    observed filled  "
          "inf self sh/plain   inf col  hold tip/field  combined")
    for r in rows:
        m, s, p = r["measured"], r["inferred"]["shifted"], r["inferred"]["plain"]
        h = r["holdout"]["all"]
        print(f"{r['config']:10s} {r['acquire_s']:5.1f} {r['fit_s']:6.1f} {r['trimmed']:5d} {f(r['asymmetry'])} "
              f"{f(m['column'])} {f(m['self'])} {f(m['one_ring'])} {f(m['far'])} {f(r['observed_entries'])} "
              f"{f(r['filled_entries'])}  {f(s['self'])}/{f(p['self'])}   {f(s['column'])}  "
              f"{f(h['tip_rel_median'])}/{f(h['field_rel_median'])}  {f(r['combined_loads'])}")
    print(f"\nrobustness, {brk['spoiled_per_vertex']} of M = {brk['M']} probes spoiled at every vertex "
          "(median relative error of measured columns / self blocks):")
    for k in ("lts", "oracle", "plain_ls"):
        print(f"  {k:9s} {f(brk[k]['column'])} / {f(brk[k]['self'])}")
    print(f"  LTS / oracle = {brk['lts_over_oracle']:.2f} (goal ≤ 1.2)")
    result = {"object": obj.name, "truth_s": t_truth,
              "free_vertices": int(len(T.free_ids)), "configs": rows, "breakdown": brk}
    write_result("deformation_fit_quick" if args.quick else "deformation_fit", result)
    return result


if __name__ == "__main__":
    main()
