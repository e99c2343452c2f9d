"""Contact-texture estimation on the virtual pot against the truth (issue 5, paper §6).

Prints Markdown tables and writes benchmarks/results/contact_texture_fit.json:

1. μ absolute error per region, the paper's tan(θ/2) estimate next to the naive estimate
   that trusts a mesh normal tilted by a random angle up to ``TILT_MAX_DEG`` (rubs of the
   dense uniform scan, mesh level 1; "interior" rubs: no crease or step found and the truth
   region constant along the rub). Next to it the floor no per-rub estimator can beat: the
   standard deviation of the path mean of the true μ̃ (an AR process) over the bins each rub
   used, as the median |Δμ| it implies (0.674 σ_mean; the AR part only, grooves add < 2e-4),
   and with the sensor noise of the mean added (var / K per rub, from the calibration).
   The normal error is the angle between the (tilted) mesh normal handed to the naive
   estimate and the true normal at the contact point on the side the probe faces.
2. AR(2) coefficients and σ per region (pooled interior rubs about the region's pooled μ,
   noise-compensated covariance method ``fit_ar_noisy`` with the sensor noise from the
   calibration; the plain covariance method next to it) with the estimator's own 95 %
   intervals, whether the truth lies inside, and the intervals' coverage over
   ``COVERAGE_SEEDS`` independent rescans; the per-vertex models' log-spectral distance (dB)
   to the true AR spectrum. The grooved band's truth is AR(2) plus a 1 mm sinusoid, which no
   AR(2) reproduces: its "in CI" is not a test.
3. Friction-map error (mean |μ − μ_true| over all finest-level vertices, area-weighted)
   against the number of rubs: uniform sampling (every vertex of mesh level 0, 1, 2) vs
   active exploration (``explore_contact_texture``) at several budgets, median over the
   held-out seeds ``HELD_OUT_SEEDS`` (its spacing settings were chosen on seeds 7 and 8).

Run: ``.venv/bin/python benchmarks/contact_texture_fit/run.py [--quick]`` (~8 min full).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from record import write_result  # noqa: E402

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from physcan.bundle.records import ScanBundle  # noqa: E402
from scipy.linalg import solve_discrete_lyapunov, toeplitz  # noqa: E402

from physcan.contact_texture.ar import ar_spectrum, fit_ar_covariance, reflection_to_ar  # noqa: E402
from physcan.contact_texture.ar_noise import fit_ar_noisy  # noqa: E402
from physcan.contact_texture.explore import explore_contact_texture  # noqa: E402
from physcan.contact_texture.fit import analyze_rub, fit_contact_texture, roughness_segments  # noqa: E402
from physcan.facility.instruments.rubber import VirtualRubbingProbe, acquire_rubs  # noqa: E402
from physcan.plan.rubs import plan_rubs_at  # noqa: E402
from physcan.facility.objects.registry import get_object  # noqa: E402
from physcan.facility.truth.texture import true_contact_texture, true_surface_frame  # noqa: E402
from physcan.scan import build_geometric_model  # noqa: E402

TILT_MAX_DEG = 10.0
MU_TARGET = 0.005
FREQS = np.linspace(0.01, 0.5, 128)
COVERAGE_SEEDS = 10
COVERAGE_REGIONS = ("glazed", "unglazed", "rough band", "smooth")
HELD_OUT_SEEDS = (21, 22, 23, 24, 25)   # exploration seeds not used to choose its settings
COVERAGE_MAX_VERTICES = 60     # per region and seed (level-1 vertices, interior rubs only)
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


def ar_autocovariance(a, sigma, n):
    """γ(0 … n−1) of the stationary AR process (a (p,), innovation σ)."""
    a = np.asarray(a, float)
    p = len(a)
    F = np.zeros((p, p))
    F[0] = a
    F[1:, :-1] = np.eye(p - 1)
    Q = np.zeros((p, p))
    Q[0, 0] = sigma ** 2
    g = list(solve_discrete_lyapunov(F, Q)[0, :p])
    while len(g) < n:
        g.append(float(a @ np.asarray(g[-p:][::-1])))
    return np.asarray(g[:n])


def mean_floor(a, sigma, bins, noise_var=None):
    """Median |Δμ| implied by the std of the path mean of the true μ̃ over each rub's bins
    (plus, with ``noise_var`` per rub, the sensor noise of that mean: white, var / K)."""
    noise_var = np.zeros(len(bins)) if noise_var is None else np.asarray(noise_var, float)
    var = [toeplitz(ar_autocovariance(a, sigma, int(k))).sum() / k ** 2 + v / k
           for k, v in zip(bins, noise_var) if k > 0]
    return float(0.6745 * np.sqrt(np.mean(var))) if var else float("nan")


def interior(obj, r, man, mesh_normal=None):
    """The rub's estimate and truth region when it is an interior rub, else None."""
    try:
        e = analyze_rub(r, man, mesh_normal=mesh_normal)
    except ValueError:
        return None
    reg = np.unique(obj.maps.region(np.asarray(r.position)[::10]))
    return None if e.changes or len(reg) != 1 else (e, int(reg[0]))


def region_ar(estimates):
    """Noise-compensated and plain AR(2) of a region's pooled interior rubs about its pooled μ."""
    mu = float(np.mean([e.mu for e in estimates]))
    segs, nvar = roughness_segments(estimates, mu)
    return fit_ar_noisy(segs, nvar, 2), fit_ar_covariance(segs, 2)


def in_ci(fit, a_true, sigma_true):
    return ([bool(lo <= t <= hi) for t, (lo, hi) in zip(a_true, fit.ci)]
            + [bool(fit.sigma_ci[0] <= sigma_true <= fit.sigma_ci[1])])


def region_tables(obj, mesh, recs, man, truth, rng):
    names = obj.maps.region_names
    nrm = mesh.vertex_normals(-1)
    per = {g: {"err": [], "naive": [], "tilt": [], "est": []} for g in range(len(names))}
    for r in recs.rubs:
        n_t = tilt(nrm[r.vertex], TILT_MAX_DEG, rng)
        got = interior(obj, r, man, n_t)
        if got is None:
            continue
        e, g = got
        P = np.asarray(r.position)[::10]
        mid = np.asarray(r.position)[np.flatnonzero(r.stroke == 1)[np.sum(r.stroke == 1) // 2]]
        # grading only: the true normal at the contact point, on the side facing the probe
        _, n_true = true_surface_frame(obj, mid[None], facing=nrm[r.vertex])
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
            "normal_err_deg_median": float(np.median(d["tilt"])),
            "normal_err_deg_max": float(np.max(d["tilt"]))}
        row["mu_err_region"] = float(abs(np.mean([e.mu for e in d["est"]]) - row["mu_true"]))
        rough = obj.maps.roughness(np.asarray(mesh.vertices[d["est"][0].vertex], float)[None])
        a1, a2, sig, period = (float(x) for x in np.asarray(rough).reshape(4))
        bins = [len(e.mu_e) for e in d["est"]]
        row["mu_floor_median"] = mean_floor([a1, a2], sig, bins)
        row["mu_floor_noise_median"] = mean_floor([a1, a2], sig, bins, [float(np.mean(e.noise_var))
                                                                       for e in d["est"]])
        ar, plain = region_ar(d["est"])
        row.update(a_true=[a1, a2], sigma_true=sig, period_m=period, a=ar.a.tolist(), a_ci=ar.ci.tolist(),
                   sigma=ar.sigma, sigma_ci=ar.sigma_ci.tolist(), noise_std=float(np.sqrt(ar.noise_var)),
                   noise_limited=ar.noise_limited, plain_a=plain.a.tolist(), plain_sigma=plain.sigma,
                   plain_in_ci=in_ci(plain, [a1, a2], sig))
        hit = in_ci(ar, [a1, a2], sig)
        row.update(a_in_ci=hit[:2], sigma_in_ci=hit[2])
        rows.append(row)
    return rows


def ar_coverage(obj, mesh, seeds=COVERAGE_SEEDS):
    """Share of ``seeds`` independent rescans (level-1 vertices of each region in
    ``COVERAGE_REGIONS``) whose 95 % intervals hold the true a1, a2, σ."""
    names = list(obj.maps.region_names)
    n1 = mesh.level_vertex_counts[1]
    reg = np.asarray(obj.maps.region(np.asarray(mesh.vertices[:n1], float)))
    pick = []
    for name in COVERAGE_REGIONS:
        ids = np.flatnonzero(reg == names.index(name))
        pick.append(ids[np.linspace(0, len(ids) - 1, min(len(ids), COVERAGE_MAX_VERTICES)).astype(int)])
    verts = np.concatenate(pick)
    hits = {n: [] for n in COVERAGE_REGIONS}
    for k in range(seeds):
        recs, man = scan(obj, mesh, verts, seed=1000 + 17 * k)
        per = {}
        for r in recs.rubs:
            got = interior(obj, r, man)
            if got is not None:
                per.setdefault(got[1], []).append(got[0])
        for name in COVERAGE_REGIONS:
            est = per.get(names.index(name), [])
            if len(est) < 2:
                continue
            rough = np.asarray(obj.maps.roughness(np.asarray(mesh.vertices[est[0].vertex], float)[None])).reshape(4)
            ar, plain = region_ar(est)
            hits[name].append(in_ci(ar, rough[:2], rough[2]) + in_ci(plain, rough[:2], rough[2]))
    out = {}
    for name, h in hits.items():
        if h:
            h = np.asarray(h, float)
            out[name] = {"n_scans": len(h), "a1": h[:, 0].mean(), "a2": h[:, 1].mean(), "sigma": h[:, 2].mean(),
                         "plain_a1": h[:, 3].mean(), "plain_a2": h[:, 4].mean(), "plain_sigma": h[:, 5].mean()}
    return {k: {kk: float(vv) if kk != "n_scans" else vv for kk, vv in v.items()} for k, v in out.items()}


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
    ap.add_argument("--explore-seeds", type=int, nargs="*", default=list(HELD_OUT_SEEDS),
                    help="exploration seeds graded (held out: the exploration's spacing was chosen on seeds 7 and 8)")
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
    ts = time.perf_counter()
    res["ar_coverage"] = ar_coverage(obj, mesh, 3 if args.quick else COVERAGE_SEEDS)
    print(f"AR coverage ({time.perf_counter() - ts:.0f} s): {res['ar_coverage']}", file=sys.stderr)
    budgets = (counts[0], counts[1] // 2) if args.quick else (counts[0], counts[1] // 2, counts[1],
                                                              counts[2] // 2)
    man = {"instruments": acquire_rubs(obj, mesh, plan_rubs_at(mesh, [0]), seed=0)[1],
           "plan": {"contact_texture": {"holdout": []}}}
    seeds = args.explore_seeds[:1] if args.quick else args.explore_seeds
    for bud in budgets:
        ts = time.perf_counter()
        errs, usable = [], []
        for sd in seeds:
            recs = explore_contact_texture(mesh, VirtualRubbingProbe(obj, mesh, seed=sd), seed=sd, budget=int(bud))
            errs.append(map_error(obj, mesh, fit_of(recs, man, mesh), truth))
            usable.append(len(recs.rubs))
        res["active"].append({"budget": int(bud), "seeds": list(seeds), "rubs_usable": min(usable),
                              "map_err_per_seed": errs, "map_err": float(np.median(errs)),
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
    write_result("contact_texture_fit", res, out=OUT)
    print_tables(res)


def print_tables(res):
    print("### μ per region (dense uniform scan, mesh level 1; interior rubs; mesh normal tilted ≤ "
          f"{res['tilt_max_deg']:.0f}°)\n")
    print("| region | μ true | rubs | |Δμ| median | floor median (roughness / + sensor noise) | |Δμ| p90 | "
          "|Δμ| region mean | naive |Δμ| median | normal error median / max (°) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in res["regions"]:
        print(f"| {r['region']} | {r['mu_true']:.3f} | {r['n_rubs']} | {r['mu_err_median']:.4f} | "
              f"{r['mu_floor_median']:.5f} / {r['mu_floor_noise_median']:.5f} | {r['mu_err_p90']:.4f} | {r['mu_err_region']:.4f} | "
              f"{r['naive_err_median']:.4f} | {r['normal_err_deg_median']:.1f} / {r['normal_err_deg_max']:.1f} |")
    over = [r["region"] for r in res["regions"] if r["mu_floor_median"] > MU_TARGET]
    if over:
        print(f"\nfloor > target {MU_TARGET} per rub in: {', '.join(over)} — one {1e3 * 0.01:.0f} mm rub "
              "cannot reach it there (the path mean of the roughness itself varies that much); "
              "the region mean (column 7) is the figure to hold to the target.")
    print("\n### AR(2) per region (pooled interior rubs about the pooled μ, noise-compensated) vs own 95 % CI; "
          "per-vertex LSD to the true spectrum\n")
    print("| region | a1 true | a1 [CI] | a2 true | a2 [CI] | σ true | σ [CI] | in CI (a1, a2, σ) | "
          "plain a1, a2, σ (in CI) | LSD median (dB) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in res["regions"]:
        ci = r["a_ci"]
        lsd = res["vertex_lsd"].get(r["region"], {}).get("lsd_db_median", float("nan"))
        groove = " (+groove)" if r["period_m"] > 0 else ""
        yn = "/".join("y" if x else "n" for x in r["plain_in_ci"])
        print(f"| {r['region']}{groove} | {r['a_true'][0]:.3f} | {r['a'][0]:.3f} [{ci[0][0]:.3f}, {ci[0][1]:.3f}] | "
              f"{r['a_true'][1]:.3f} | {r['a'][1]:.3f} [{ci[1][0]:.3f}, {ci[1][1]:.3f}] | {r['sigma_true']:.4f} | "
              f"{r['sigma']:.4f} [{r['sigma_ci'][0]:.4f}, {r['sigma_ci'][1]:.4f}] | "
              f"{'/'.join('y' if x else 'n' for x in r['a_in_ci'] + [r['sigma_in_ci']])} | "
              f"{r['plain_a'][0]:.3f}, {r['plain_a'][1]:.3f}, {r['plain_sigma']:.4f} ({yn}) | {lsd:.1f} |")
    cov = res.get("ar_coverage", {})
    if cov:
        print("\n### Coverage of the 95 % intervals over independent rescans (share holding the truth)\n")
        print("| region | rescans | a1 | a2 | σ | plain a1 | plain a2 | plain σ |")
        print("|---|---|---|---|---|---|---|---|")
        for name, c in cov.items():
            print(f"| {name} | {c['n_scans']} | {c['a1']:.2f} | {c['a2']:.2f} | {c['sigma']:.2f} | "
                  f"{c['plain_a1']:.2f} | {c['plain_a2']:.2f} | {c['plain_sigma']:.2f} |")
    print("\n### Friction-map error (area-weighted mean |μ − μ_true|, all finest-level vertices) vs rubs\n")
    print("| sampling | rubs | map error (median over seeds) | per seed | seconds |")
    print("|---|---|---|---|---|")
    for u in res["uniform"]:
        print(f"| uniform, every vertex of level {u['level']} | {u['rubs']} | {u['map_err']:.4f} | — | {u['seconds']} |")
    for a in res["active"]:
        per = ", ".join(f"{e:.4f}" for e in a.get("map_err_per_seed", [a["map_err"]]))
        print(f"| active exploration, seeds {a.get('seeds', [7])} | {a['budget']} ({a['rubs_usable']} usable) | "
              f"{a['map_err']:.4f} | {per} | {a['seconds']} |")
    print(f"\nactive exploration reaches the level-1 uniform error with: "
          f"{res['active_reaches_dense_level1_with']} rubs (level 2: "
          f"{res.get('active_reaches_dense_level2_with', 'not run')}); total {res['seconds']} s")


if __name__ == "__main__":
    main()
