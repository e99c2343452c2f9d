"""Haptic contact-step speed (issue 4, "Rendering"; James & Pai's capacitance matrix).

Side by side in one run, BLAS pinned to one thread (threadpoolctl) and the garbage
collector paused inside timed loops: the incremental solver (``step_contact``, force only;
numpy backend, and the compiled ``backend="c"`` step of _contact_kernel.c as "C") vs refactoring the capacitance matrix at every active-set change (``RefactorSolver``) vs
the full FEM with the same contact constraints (scikit-fem, K factorised once; on the
model that has an FEM, ``--fem-steps`` steps per |S| since one step takes 0.1–1 s).
Force-step latency median / p99 over ``--steps`` steps of a probe sliding 4 cm over the
tiger's back while pressing (5 press cycles), |S| controlled by the probe radius: the fixed
``--radii`` plus, for each ``--targets`` value, the radius whose median |S| hits it
(bisection); and the global deformation u = U_:S p_S. Models: see models.py. Goals (one core): p99 ≤ 50 µs for |S| ≤ 16, ≤ 0.2 ms at |S| = 32; u of 2,000
free vertices at |S| = 32 within 2 ms; ≥ 1,000× faster than the FEM per step.
Prints a markdown table; JSON to benchmarks/results/deformation_contact.json.
"""
from __future__ import annotations

import argparse
import gc
import sys
import time
from pathlib import Path
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from record import write_result  # noqa: E402

import numpy as np
from threadpoolctl import threadpool_limits

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from models import (load_tiger, mean_edge, probe_centres, self_normal_compliance,  # noqa: E402
                    surface_path, synthetic_gf, true_gf_cached)
from reference import FemContact, RefactorSolver  # noqa: E402

if "--contact-file" in sys.argv:            # time another version of contact.py (before/after)
    import importlib.util
    _spec = importlib.util.spec_from_file_location(
        "physcan.deformation._contact_alt", sys.argv[sys.argv.index("--contact-file") + 1])
    _mod = importlib.util.module_from_spec(_spec)
    sys.modules[_spec.name] = _mod
    _spec.loader.exec_module(_mod)
    # a contact.py with the state split of physcan.realtime (model / live / scratch) and clear_contact
    init_contact, step_contact, clear_contact = _mod.init_contact, _mod.step_contact, _mod.clear_contact
else:
    from physcan.deformation.contact import clear_contact, init_contact, step_contact  # noqa: E402

TARGETS = (1, 2, 4, 8, 16, 32, 64)
NS = 1e-9
DEPTH = 0.25         # the sphere presses 0.75…1.25 × this fraction of its radius into the surface


def _pct(t):
    return float(np.median(t)), float(np.percentile(t, 99))


def reset(st, radius):
    """Nothing in contact, a new probe radius (m): reuse one state's model arrays."""
    st.model.radius = float(radius)
    clear_contact(st)
    return st


def _median_s(st, path, radius, depth):
    """Median |S| over the whole timed path (the same steps ``time_case`` takes)."""
    reset(st, radius)
    P = probe_centres(*path, radius, depth * radius)
    s = np.empty(len(P))
    for t in range(len(P)):
        step_contact(st, P[t], displacement=False)
        s[t] = st.live.n_active
    return float(np.median(s))


def calibrate_radius(st, path, depth, target, lo=1e-3, hi=0.1):
    """Probe radius (m) whose median |S| along the path is closest to ``target`` (log
    bisection, depth ∝ radius; |S| can jump when the sphere reaches the back's flanks)."""
    best = (np.inf, hi)
    for _ in range(12):
        mid = np.sqrt(lo * hi)
        m = _median_s(st, path, mid, depth)
        best = min(best, (abs(m - target), mid))
        if m < target:
            lo = mid
        else:
            hi = mid
    return float(best[1])


def init_state(gf, mesh, backend):
    """A state with ``max_contacts=160`` on ``backend``; None for "c" if that contact.py (or
    this machine) has no compiled step."""
    try:
        st = init_contact(gf, mesh, max_contacts=160, backend=backend)
    except TypeError:                       # an older contact.py (--contact-file): numpy only
        return None if backend == "c" else init_contact(gf, mesh, max_contacts=160)
    return st if st.model.backend == backend else None


def time_case(st, path, radius, depth, fem=None, fem_steps=0, stc=None):
    reset(st, radius)
    ref = RefactorSolver(st)
    P = probe_centres(*path, radius, depth * radius)
    T = len(P)
    t_inc = np.empty(T)
    t_ref = np.empty(T)
    F = np.empty((T, 3))
    sizes = np.empty(T, dtype=int)
    dF = dFc = 0.0
    t_c = np.full(T, np.nan)
    same_S = True
    clock = time.perf_counter_ns
    gc.disable()
    try:
        for t in range(T):
            a = clock()
            step_contact(st, P[t], displacement=False)
            t_inc[t] = clock() - a
            F[t] = st.live.force
            sizes[t] = st.live.n_active
        if stc is not None:
            reset(stc, radius)
            for t in range(T):
                a = clock()
                step_contact(stc, P[t], displacement=False)
                t_c[t] = clock() - a
                dFc = max(dFc, float(np.abs(stc.live.force - F[t]).max()))
                same_S &= stc.live.n_active == sizes[t]
        for t in range(T):
            a = clock()
            f = ref.step(P[t])  # reads the model arrays of st only
            t_ref[t] = clock() - a
            dF = max(dF, float(np.abs(f - F[t]).max()))
        # global deformation at display rate: u = U_:S p_S with the final |S| of each probe
        reps = min(T, 2000)
        t_u = np.empty(reps)
        picks = np.linspace(0, T - 1, reps).astype(int)
        for k, t in enumerate(picks):
            step_contact(st, P[t], displacement=False)
            s = st.live.n_active
            a = clock()
            np.dot(st.live.active_response[:, :s], st.live.traction[:s], out=st.live.displacement)
            t_u[k] = clock() - a
    finally:
        gc.enable()
    row = {"radius_m": radius, "S_median": float(np.median(sizes)), "S_min": int(sizes.min()),
           "S_max": int(sizes.max()), "steps": T,
           "inc_us": [x * NS * 1e6 for x in _pct(t_inc)], "ref_us": [x * NS * 1e6 for x in _pct(t_ref)],
           "u_us": [x * NS * 1e6 for x in _pct(t_u)], "max_force_N": float(np.abs(F).max()),
           "refactor_vs_incremental_max_dF_N": dF, "_S": sizes, "_ti": t_inc * NS * 1e6,
           "_tr": t_ref * NS * 1e6, "_fs": None, "_tc": t_c * NS * 1e6}
    if stc is not None:
        row["c_us"] = [x * NS * 1e6 for x in _pct(t_c)]
        row["c_vs_numpy_max_dF_N"] = dFc
        row["c_same_S_sizes"] = bool(same_S)
    if fem is not None and fem_steps:
        picks = np.linspace(T // 10, T - 1, fem_steps).astype(int)
        t_fem, err, fs = [], 0.0, []
        for t in picks:
            step_contact(st, P[t], displacement=False)
            S = st.live.active[:st.live.n_active].copy()
            tg = st.scratch.target[:st.live.n_active].copy()
            if not len(S):
                continue
            a = clock()
            f = fem.step(S, tg)
            t_fem.append(clock() - a)
            fs.append(len(S))
            err = max(err, float(np.linalg.norm(f - st.live.force) / max(np.linalg.norm(st.live.force), 1e-30)))
        row["fem_ms"] = [x * NS * 1e3 for x in _pct(np.array(t_fem))]
        row["fem_steps"] = len(t_fem)
        row["_fs"], row["_ft"] = np.array(fs), np.array(t_fem) * NS * 1e6
        row["fem_vs_incremental_rel_dF"] = err
        row["speedup_vs_fem_median"] = row["fem_ms"][0] * 1e3 / row["inc_us"][0]
    return row


BINS = ((0, 0), (1, 1), (2, 2), (3, 4), (5, 8), (9, 16), (17, 32), (33, 64), (65, 160))
RADII = (0.5, 0.9, 1.5, 2.5, 4.0, 6.0)   # × the level's mean edge length


def binned(rows):
    """Latency per actual |S| bin over all steps of all radii."""
    S = np.concatenate([r.pop("_S") for r in rows])
    ti = np.concatenate([r.pop("_ti") for r in rows])
    tr = np.concatenate([r.pop("_tr") for r in rows])
    tc = np.concatenate([r.pop("_tc") for r in rows])
    fs = np.concatenate([r.pop("_fs") for r in rows]) if rows[0].get("_fs") is not None else None
    ft = np.concatenate([r.pop("_ft") for r in rows]) if fs is not None else None
    out = []
    for lo, hi in BINS:
        m = (S >= lo) & (S <= hi)
        if not m.any():
            continue
        b = {"S": [lo, hi], "steps": int(m.sum()), "inc_us": list(_pct(ti[m])), "ref_us": list(_pct(tr[m]))}
        if not np.isnan(tc[m]).any():
            b["c_us"] = list(_pct(tc[m]))
        if fs is not None:
            mf = (fs >= lo) & (fs <= hi)
            if mf.any():
                b["fem_ms"] = list(_pct(ft[mf] * 1e-3))
                b["fem_steps"] = int(mf.sum())
                b["speedup_vs_fem_median"] = b["fem_ms"][0] * 1e3 / b["inc_us"][0]
        out.append(b)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=10_000, help="steps per probe radius")
    ap.add_argument("--fem-steps", type=int, default=8, help="FEM steps per probe radius")
    ap.add_argument("--radii", type=float, nargs="*", default=list(RADII))
    ap.add_argument("--targets", type=int, nargs="*", default=[16, 32, 64],
                    help="also time the probe radius whose median |S| hits each target (bisection)")
    ap.add_argument("--models", nargs="*", default=["tiger-L1", "tiger-L2-synth", "tiger-L3-synth"])
    ap.add_argument("--contact-file", default=None, help="time this contact.py instead")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "deformation_contact.json"))
    args = ap.parse_args()
    t0 = time.time()
    obj, mesh = load_tiger(levels=3)
    gf1 = true_gf_cached(obj, mesh, 1)
    print(f"tiger: levels {mesh.level_vertex_counts}; level-1 FEM truth ready at {time.time() - t0:.0f} s", flush=True)
    k1 = self_normal_compliance(gf1, mesh)
    h1 = mean_edge(mesh, 1)
    path = surface_path(mesh, 2, args.steps, 0.04)
    mid = path[0][len(path[0]) // 2]
    results = {"contact_file": args.contact_file or "physcan/deformation/contact.py",
               "steps_per_radius": args.steps, "blas_threads": 1,
               "depth_over_radius": DEPTH, "models": {}}
    with threadpool_limits(limits=1, user_api="blas"):
        for name in args.models:
            if name == "tiger-L1":
                gf, fem = gf1, FemContact(obj, mesh, gf1)
            elif name == "tiger-L2-synth":
                gf, fem = synthetic_gf(mesh, 2, k1 * mean_edge(mesh, 2) / h1), None
            else:
                gf, fem = synthetic_gf(mesh, 3, k1 * mean_edge(mesh, 3) / h1, keep=5000, near=mid), None
            n = len(gf.free_ids)
            h = mean_edge(mesh, gf.level)
            st = init_state(gf, mesh, "numpy")
            stc = init_state(gf, mesh, "c")
            rows = []
            radii = [(rel * h, None) for rel in args.radii]
            radii += [(calibrate_radius(stc or st, path, DEPTH, t), t) for t in args.targets]
            for radius, target in radii:
                rel = round(radius / h, 2)
                row = time_case(st, path, radius, DEPTH, fem, args.fem_steps, stc)
                row["radius_over_edge"] = rel
                row["target_S"] = target
                rows.append(row)
                print(f"  {name} n={n} R={rel}h: |S| median {row['S_median']:.0f}, "
                      f"{row['inc_us'][0]:.1f}/{row['inc_us'][1]:.1f} µs"
                      + (f", C {row['c_us'][0]:.1f}/{row['c_us'][1]:.1f} µs" if "c_us" in row else "")
                      + f" [{time.time() - t0:.0f} s]", flush=True)
            results["models"][name] = {"free_vertices": n, "level": gf.level, "source": gf.diagnostics["source"],
                                       "mean_edge_m": h, "bins": binned(rows), "radii": rows}
    results["wall_s"] = time.time() - t0
    print_table(results)
    out = write_result("deformation_contact", results, out=Path(args.out))
    print(f"\nwrote {out} ({results['wall_s']:.0f} s)")


def _c(row):
    return f"{row['c_us'][0]:.1f} / {row['c_us'][1]:.1f}" if "c_us" in row else "—"


def print_table(res):
    print("\nForce step latency by actual |S| (all steps of all probe radii pooled):\n")
    print("| model | n free | \\|S\\| | steps | incremental µs med / p99 | C µs med / p99 | refactor µs med / p99 | "
          "FEM ms med / p99 (steps) | FEM / incr. (median) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, m in res["models"].items():
        for b in m["bins"]:
            fem = f"{b['fem_ms'][0]:.1f} / {b['fem_ms'][1]:.1f} ({b['fem_steps']})" if "fem_ms" in b else "—"
            sp_ = f"{b['speedup_vs_fem_median']:.0f}×" if "fem_ms" in b else "—"
            lo, hi = b["S"]
            print(f"| {name} | {m['free_vertices']} | {lo if lo == hi else f'{lo}–{hi}'} | {b['steps']} | "
                  f"{b['inc_us'][0]:.1f} / {b['inc_us'][1]:.1f} | {_c(b)} | {b['ref_us'][0]:.1f} / {b['ref_us'][1]:.1f} | {fem} | {sp_} |")
    print("\nPer probe radius (global deformation u = U_:S p_S timed at the step's final S):\n")
    print("| model | R / edge | target \\|S\\| | \\|S\\| median (min–max) | incr. µs med / p99 | C µs med / p99 | u µs med / p99 | "
          "max \\|F\\| (N) | max ΔF refactor (N) | max ΔF C (N) | FEM rel ΔF |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, m in res["models"].items():
        for r in m["radii"]:
            fe = f"{r['fem_vs_incremental_rel_dF']:.1e}" if "fem_vs_incremental_rel_dF" in r else "—"
            print(f"| {name} | {r['radius_over_edge']} | {r.get('target_S') or '—'} | {r['S_median']:.0f} ({r['S_min']}–{r['S_max']}) | "
                  f"{r['inc_us'][0]:.1f} / {r['inc_us'][1]:.1f} | {_c(r)} | {r['u_us'][0]:.1f} / {r['u_us'][1]:.1f} | "
                  f"{r['max_force_N']:.2e} | {r['refactor_vs_incremental_max_dF_N']:.1e} | "
                  f"{r.get('c_vs_numpy_max_dF_N', float('nan')):.1e} | {fe} |")


if __name__ == "__main__":
    main()
