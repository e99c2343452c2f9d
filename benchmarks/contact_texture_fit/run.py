"""Contact-texture estimation on the virtual pot against the truth (issue 5, paper §6).

Prints Markdown tables and writes benchmarks/results/contact_texture_fit.json:

1. μ absolute error per region, the paper's tan(θ/2) estimate next to the naive estimate
   that trusts a mesh normal tilted by a random angle up to ``TILT_MAX_DEG`` (rubs of the
   dense uniform scan, mesh level 1; "interior" rubs: no crease or step found and the truth
   region constant along the rub).
2. AR(2) coefficients and σ per region (pooled interior rubs, covariance method) with the
   estimator's own 95 % intervals, and whether the truth lies inside; the per-vertex
   models' log-spectral distance (dB) to the true AR spectrum.
3. Friction-map error (mean |μ − μ_true| over all finest-level vertices, area-weighted)
   against the number of rubs: uniform sampling (every vertex of mesh level 0, 1, 2) vs
   active exploration (``explore_contact_texture``) at several budgets.

Run: ``.venv/bin/python benchmarks/contact_texture_fit/run.py [--quick]`` (~3–5 min full).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from physcan.bundle.records import ScanBundle  # noqa: E402
from physcan.contact_texture.ar import ar_spectrum, fit_ar_covariance, reflection_to_ar  # noqa: E402
from physcan.contact_texture.explore import explore_contact_texture  # noqa: E402
from physcan.contact_texture.fit import analyze_rub, fit_contact_texture  # noqa: E402
from physcan.facility.instruments.rubber import acquire_rubs, plan_rubs_at  # noqa: E402
from physcan.facility.objects.registry import get_object  # noqa: E402
from physcan.facility.truth.texture import true_contact_texture, true_surface_frame  # noqa: E402
from physcan.scan import build_geometric_model  # noqa: E402

TILT_MAX_DEG = 10.0
MU_TARGET = 0.005
FREQS = np.linspace(0.01, 0.5, 128)
OUT = Path(__file__).resolve().parents[1] / "results" / "contact_texture_fit.json"


def tilt(n, max_deg, rng):
    """n (3,) rotated by an angle uniform in [0, max_deg] about a random axis ⊥ n."""
    a = rng.standard_normal(3)
    a -= (a @ n) * n
    a /= np.linalg.norm(a)
    t = np.radians(rng.uniform(0, max_deg))
    return np.cos(t) * n + np.sin(t) * np.cross(a, n)


def scan(obj, mesh, vertices, seed):
    plan = plan_rubs_at(mesh, vertices, seed=seed)
    recs, inst = acquire_rubs(obj, mesh, plan, seed=seed + 1)
    return recs, {"instruments": inst, "plan": {"contact_texture": plan}, "object": {"name": "pot"}}


def map_error(obj, mesh, model, truth):
    w = mesh.vertex_areas(-1)
    return float(np.sum(w * np.abs(model.mu.astype(float) - truth.mu)) / np.sum(w))


def lsd_db(a, sigma, a_true, sigma_true):
    s1 = ar_spectrum(a, max(sigma, 1e-12), FREQS)
    s0 = ar_spectrum(a_true, sigma_true, FREQS)
    return float(np.sqrt(np.mean((10 * np.log10(s1) - 10 * np.log10(s0)) ** 2)))


def region_tables(obj, mesh, recs, man, truth, rng):
    names = obj.maps.region_names
    nrm = mesh.vertex_normals(-1)
    per = {g: {"err": [], "naive": [], "tilt": [], "est": []} for g in range(len(names))}
    for r in recs.rubs:
        n_t = tilt(nrm[r.vertex], TILT_MAX_DEG, rng)
        try:
            e = analyze_rub(r, man, mesh_normal=n_t)
        except ValueError:
            continue
        P = np.asarray(r.position)[::10]
        reg = np.unique(obj.maps.region(P))
        if e.changes or len(reg) != 1:
            continue
        mid = np.asarray(r.position)[np.flatnonzero(r.stroke == 1)[np.sum(r.stroke == 1) // 2]]
        _, n_true = true_surface_frame(obj, mid[None])   # grading only: the contact point's true normal
        g = int(reg[0])
        mu_t = float(obj.maps.mu(P[:1])[0])
        per[g]["err"].append(abs(e.mu - mu_t))
        per[g]["naive"].append(abs(e.mu_naive - mu_t))
        per[g]["tilt"].append(float(np.degrees(np.arccos(np.clip(n_t @ n_true[0], -1, 1)))))
        per[g]["est"].append(e)
    rows = []
    for g, d in per.items():
        if not d["err"]:
            continue
        row = {"region": names[g], "mu_true": float(obj.maps.mu(np.asarray(mesh.vertices, float))[
            np.asarray(truth.diagnostics["region"]) == g][0]), "n_rubs": len(d["err"]),
            "mu_err_median": float(np.median(d["err"])), "mu_err_p90": float(np.percentile(d["err"], 90)),
            "naive_err_median": float(np.median(d["naive"])),
            "normal_err_deg_max": float(np.max(d["tilt"]))}
        row["mu_err_region"] = float(abs(np.mean([e.mu for e in d["est"]]) - row["mu_true"]))
        rough = obj.maps.roughness(np.asarray(mesh.vertices[d["est"][0].vertex], float)[None])
        a1, a2, sig, period = (float(x) for x in np.asarray(rough).reshape(4))
        segs = [p - e.mu for e in d["est"] for p in e.pieces if len(p) >= 12]
        ar = fit_ar_covariance(segs, 2)
        row.update(a_true=[a1, a2], sigma_true=sig, period_m=period, a=ar.a.tolist(), a_ci=ar.ci.tolist(),
                   sigma=ar.sigma, sigma_ci=ar.sigma_ci.tolist(),
                   a_in_ci=[bool(lo <= t <= hi) for t, (lo, hi) in zip([a1, a2], ar.ci)],
                   sigma_in_ci=bool(ar.sigma_ci[0] <= sig <= ar.sigma_ci[1]))
        rows.append(row)
    return rows


def vertex_lsd(obj, model, truth):
    reg = np.asarray(truth.diagnostics["region"])
    out = {}
    for g in np.unique(reg):
        ids = np.flatnonzero((reg == g) & (model.measured == 1))
        ta = np.asarray(truth.diagnostics["a"])
        d = [lsd_db(reflection_to_ar(model.reflection[v, :model.order[v]]), float(model.sigma[v]),
                    ta[v], float(truth.sigma[v])) for v in ids]
        if d:
            out[obj.maps.region_names[g]] = {"n": len(d), "lsd_db_median": float(np.median(d))}
    return out


def fit_of(recs, man, mesh):
    return fit_contact_texture(ScanBundle(manifest=man, geometry=None, contact_texture=recs), mesh)


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="levels 0–1 and two budgets only")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    obj = get_object("pot")
    mesh = build_geometric_model(obj)
    truth = true_contact_texture(obj, mesh)
    counts = mesh.level_vertex_counts
    res = {"object": "pot", "mesh_levels": list(counts), "tilt_max_deg": TILT_MAX_DEG, "uniform": [],
           "active": []}
    levels = (0, 1) if args.quick else (0, 1, 2)
    dense_recs = None
    for lev in levels:
        ts = time.perf_counter()
        recs, man = scan(obj, mesh, np.arange(counts[lev]), seed=100 + lev)
        model = fit_of(recs, man, mesh)
        res["uniform"].append({"level": lev, "rubs": counts[lev], "map_err": map_error(obj, mesh, model, truth),
                               "seconds": round(time.perf_counter() - ts, 1)})
        if lev == 1:
            dense_recs, dense_man, dense_model = recs, man, model
        print(f"uniform level {lev}: {res['uniform'][-1]}", file=sys.stderr)
    res["regions"] = region_tables(obj, mesh, dense_recs, dense_man, truth, np.random.default_rng(5))
    res["vertex_lsd"] = vertex_lsd(obj, dense_model, truth)
    budgets = (counts[0], counts[1] // 2) if args.quick else (counts[0], counts[1] // 2, counts[1],
                                                              counts[2] // 2)
    for bud in budgets:
        ts = time.perf_counter()
        recs = explore_contact_texture(obj, mesh, seed=7, budget=int(bud))
        man = {"instruments": acquire_rubs(obj, mesh, plan_rubs_at(mesh, [0]), seed=0)[1],
               "plan": {"contact_texture": {"holdout": []}}}
        model = fit_of(recs, man, mesh)
        res["active"].append({"budget": int(bud), "rubs_usable": len(recs.rubs),
                              "map_err": map_error(obj, mesh, model, truth),
                              "seconds": round(time.perf_counter() - ts, 1)})
        print(f"active {bud}: {res['active'][-1]}", file=sys.stderr)
    dense = next(u for u in res["uniform"] if u["level"] == 1)
    hit = [a for a in res["active"] if a["map_err"] <= dense["map_err"]]
    res["active_reaches_dense_level1_with"] = min(a["budget"] for a in hit) if hit else None
    if len(res["uniform"]) > 2:
        d2 = res["uniform"][2]
        hit2 = [a for a in res["active"] if a["map_err"] <= d2["map_err"]]
        res["active_reaches_dense_level2_with"] = min(a["budget"] for a in hit2) if hit2 else None
    res["seconds"] = round(time.perf_counter() - t0, 1)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    tmp = OUT.with_suffix(".tmp")
    tmp.write_text(json.dumps(res, indent=1))
    os.replace(tmp, OUT)
    print_tables(res)


def print_tables(res):
    print("### μ per region (dense uniform scan, mesh level 1; interior rubs; mesh normal tilted ≤ "
          f"{res['tilt_max_deg']:.0f}°)\n")
    print("| region | μ true | rubs | |Δμ| median | |Δμ| p90 | |Δμ| region mean | naive |Δμ| median | normal error max (°) |")
    print("|---|---|---|---|---|---|---|---|")
    for r in res["regions"]:
        print(f"| {r['region']} | {r['mu_true']:.3f} | {r['n_rubs']} | {r['mu_err_median']:.4f} | "
              f"{r['mu_err_p90']:.4f} | {r['mu_err_region']:.4f} | {r['naive_err_median']:.4f} | "
              f"{r['normal_err_deg_max']:.1f} |")
    print("\n### AR(2) per region (pooled interior rubs) vs own 95 % CI; per-vertex LSD to the true spectrum\n")
    print("| region | a1 true | a1 [CI] | a2 true | a2 [CI] | σ true | σ [CI] | in CI (a1, a2, σ) | LSD median (dB) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in res["regions"]:
        ci = r["a_ci"]
        lsd = res["vertex_lsd"].get(r["region"], {}).get("lsd_db_median", float("nan"))
        groove = " (+groove)" if r["period_m"] > 0 else ""
        print(f"| {r['region']}{groove} | {r['a_true'][0]:.3f} | {r['a'][0]:.3f} [{ci[0][0]:.3f}, {ci[0][1]:.3f}] | "
              f"{r['a_true'][1]:.3f} | {r['a'][1]:.3f} [{ci[1][0]:.3f}, {ci[1][1]:.3f}] | {r['sigma_true']:.4f} | "
              f"{r['sigma']:.4f} [{r['sigma_ci'][0]:.4f}, {r['sigma_ci'][1]:.4f}] | "
              f"{'/'.join('y' if x else 'n' for x in r['a_in_ci'] + [r['sigma_in_ci']])} | {lsd:.1f} |")
    print("\n### Friction-map error (area-weighted mean |μ − μ_true|, all finest-level vertices) vs rubs\n")
    print("| sampling | rubs | map error | seconds |")
    print("|---|---|---|---|")
    for u in res["uniform"]:
        print(f"| uniform, every vertex of level {u['level']} | {u['rubs']} | {u['map_err']:.4f} | {u['seconds']} |")
    for a in res["active"]:
        print(f"| active exploration | {a['budget']} ({a['rubs_usable']} usable) | {a['map_err']:.4f} | {a['seconds']} |")
    print(f"\nactive exploration reaches the level-1 uniform error with: "
          f"{res['active_reaches_dense_level1_with']} rubs (level 2: "
          f"{res.get('active_reaches_dense_level2_with', 'not run')}); total {res['seconds']} s")


if __name__ == "__main__":
    main()
