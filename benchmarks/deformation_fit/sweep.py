"""Issue 11's sweep on the foam pad (local response; ``facility/objects/foam_block.py``).

Base condition: 15 % of the free vertices probed 8 times, 2 of every 8 probes spoiled, one
camera, one flow outlier patch per probe, flow noise 0.2 mm, a 2 cm pad. Each row changes
one factor: fraction probed (15–100 %), flow noise (×0.5 … ×4), spoiled share (0 … 3/8 =
37.5 %), response locality (the pad's thickness on the table: 1, 2, 4 cm). Second truths of
another character, on which no constant was chosen: a stiffer, thicker pad (3 cm, 30×
modulus contrast, another random field) and a homogeneous soft-toy block (global response,
8 × 5 × 4 cm). Side by side:
the **oracle** (plain least squares at full rank per output, on only the clean probes) and
the **floor** "exact near field (≤ 1.5 cm), zero beyond" on whole columns. Errors are
medians of ‖est − true‖/‖true‖ over probed block columns; near-field errors count only the
entries the oracle observed. Pokes: a 2 mm push of an 8 mm sphere on the top face through
the contact solver, fitted model against the FEM truth's Green's function.
"""
from __future__ import annotations

import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "deformation"))

from deformation_helpers import graded_local, local_errors, local_scan, poke_force  # noqa: E402
from physcan.deformation.fit import fit_deformation  # noqa: E402
from physcan.facility.objects.block import make_block  # noqa: E402
from physcan.facility.objects.foam_block import make_foam_block, make_foam_block_mesh  # noqa: E402
from physcan.facility.truth.elasticity import true_greens_function  # noqa: E402

BASE = {"probe_fraction": 0.15, "flow_noise": 2e-4, "spoiled_per_vertex": 2}
PAD = ((0.08, 0.06, 0.02), (16, 12, 4))          # size m, divisions: the base pad, 2 cm thick
FULL = [("base", {}), ("probed 30 %", {"probe_fraction": 0.3}), ("probed 50 %", {"probe_fraction": 0.5}),
        ("probed 100 %", {"probe_fraction": 1.0}),
        ("noise ×0.5", {"flow_noise": 1e-4}), ("noise ×2", {"flow_noise": 4e-4}),
        ("noise ×4", {"flow_noise": 8e-4}),
        ("spoiled 0", {"spoiled_per_vertex": 0}), ("spoiled 12.5 %", {"spoiled_per_vertex": 1}),
        ("spoiled 37 %", {"spoiled_per_vertex": 3}),
        # locality: a pushed-in depth is set (2 mm), so a thinner pad on the table is more local
        ("pad 1 cm (more local)", {"pad": ((0.08, 0.06, 0.01), (16, 12, 2))}),
        ("pad 4 cm (less local)", {"pad": ((0.08, 0.06, 0.04), (16, 12, 8))})]
# second truths of another character, not used to choose any constant (see the module doc)
STIFF = ("stiff", ((0.08, 0.06, 0.03), (16, 12, 6)))      # 3 cm, 30× modulus contrast, seed 3
SOFT = ("soft", ((0.08, 0.05, 0.04), (8, 5, 4)))         # homogeneous soft-toy block: global response
OTHERS = [("stiff 30× base", {"pad": STIFF}), ("stiff 30× noise ×0.5", {"pad": STIFF, "flow_noise": 1e-4}),
          ("stiff 30× noise ×4", {"pad": STIFF, "flow_noise": 8e-4}),
          ("stiff 30× spoiled 37 %", {"pad": STIFF, "spoiled_per_vertex": 3}),
          ("soft block base", {"pad": SOFT}), ("soft block noise ×0.5", {"pad": SOFT, "flow_noise": 1e-4}),
          ("soft block spoiled 37 %", {"pad": SOFT, "spoiled_per_vertex": 3})]
FULL = FULL + OTHERS
REDUCED = [FULL[i] for i in (0, 2, 4, 6, 7, 9)] + [OTHERS[0], OTHERS[4]]


def _trim_rates(g, rec, plan, spoiled):
    trimmed, bad = set(g.diagnostics["trimmed_ids"]), set(spoiled)
    good = {p.probe_id for p in rec.probes} - set(plan["holdout"]) - bad
    return (len(trimmed & bad) / len(bad) if bad else None), len(trimmed & good) / max(len(good), 1)


def _worst_poke(g, T, mesh, xyz, c, radius=0.008):
    """Why the worst poke misses: its force with the truth's own column put in, with the
    truth's columns of the contact neighbours (within the sphere's radius) put in, and the
    vertex's distance to the top face's rim."""
    TU, E = T.U, g.U
    def with_truth(cols):
        U = E.copy()
        idx = np.concatenate([np.arange(3 * k, 3 * k + 3) for k in cols])
        U[:, idx] = TU[:, idx]
        return dataclasses.replace(g, U=U)
    near = [int(k) for k in np.flatnonzero(np.linalg.norm(xyz - xyz[c], axis=1) <= radius) if k != c]
    truth = float(poke_force(T, mesh, [c])[0])
    lo, hi = xyz[:, :2].min(0), xyz[:, :2].max(0)
    return {"vertex": int(g.free_ids[c]), "ratio": float(poke_force(g, mesh, [c])[0] / truth),
            "ratio_own_column_true": float(poke_force(with_truth([c]), mesh, [c])[0] / truth),
            "ratio_neighbours_true": float(poke_force(with_truth(near), mesh, [c])[0] / truth) if near else None,
            "neighbours_measured": [int(g.measured[k]) for k in near],
            "rim_distance_m": float(min(np.min(xyz[c, :2] - lo), np.min(hi - xyz[c, :2])))}


def _pokes(g, T, mesh, xyz, cols):
    top = [c for c in cols if xyz[c, 2] > xyz[:, 2].max() - 1e-4]
    if not top:
        return None
    ratio = poke_force(g, mesh, top) / poke_force(T, mesh, top)
    w = int(np.argmax(np.abs(ratio - 1)))
    return {"n": len(top), "median_ratio": float(np.median(ratio)),
            "within_10": float(np.mean(np.abs(ratio - 1) <= 0.1)),
            "within_50": float(np.mean(np.abs(ratio - 1) <= 0.5)), "worst": float(ratio[w]),
            "worst_why": _worst_poke(g, T, mesh, xyz, top[w])}


def _gain_slope(g, T, mesh, xyz):
    """Item 4 of issue 11: unprobed columns are scaled by α^0.5, α the calibration gain onto
    what was measured about the vertex (``unprobed._gain``; the exponent chosen on the foam
    pad). Here: the slope of log(true / shifted normal self-compliance) on log α over the
    inferred columns, and the median |log(true / scaled)| each exponent would give."""
    gains = g.diagnostics.get("unprobed_gain") or []
    if len(gains) < 5:
        return None
    pos = {int(v): k for k, v in enumerate(g.free_ids)}
    N = mesh.vertex_normals(g.level)[g.free_ids.astype(np.int64)].astype(np.float64)
    la, lr = [], []
    for v, a in gains:
        c = pos[int(v)]
        s = slice(3 * c, 3 * c + 3)
        t = N[c] @ T.U[s, s].astype(np.float64) @ N[c]
        fitted = N[c] @ g.U[s, s].astype(np.float64) @ N[c]
        ac = float(np.clip(a, 0.25, 4.0))
        if t > 0 and fitted > 0:
            la.append(np.log(ac))
            lr.append(np.log(t / (fitted / np.sqrt(ac))))
    la, lr = np.array(la), np.array(lr)
    slope, icpt = np.polyfit(la, lr, 1)
    return {"n": int(len(la)), "slope": float(slope), "intercept": float(icpt),
            "corr": float(np.corrcoef(la, lr)[0, 1]),
            "median_abs_log_error": {f"{e:g}": float(np.median(np.abs(lr - e * la))) for e in (0, 0.25, 0.5, 0.75, 1)}}


def _far_below_noise(T, xyz, cols, noise, radius=0.015):
    """Share of probed columns whose largest response beyond ``radius`` to a 1 N normal push
    lies below the flow noise (the issue's "far field below the range-flow noise")."""
    A = T.vertex_areas.astype(np.float64)
    out = []
    for c in cols:
        far = np.repeat(np.linalg.norm(xyz - xyz[c], axis=1) > radius, 3)
        u = T.U[:, 3 * c + 2].astype(np.float64) / A[c]                  # 1 N along z
        out.append(float(np.abs(u[far]).max()) if far.any() else 0.0)
    return float(np.mean(np.array(out) < noise)), float(np.median(out))


def run_condition(obj, mesh, T, name, change, seed=0):
    cfg = {**BASE, **{k: v for k, v in change.items() if k != "pad"}}
    t0 = time.perf_counter()
    plan, rec, ins, b, spoiled = local_scan(obj, mesh, seed=seed, **cfg)
    t_scan = time.perf_counter() - t0
    t0 = time.perf_counter()
    g = fit_deformation(b, mesh)
    t_fit = time.perf_counter() - t0
    gr = graded_local(b, mesh, g, T, spoiled)
    TU, xyz, cols, E = gr["T"], gr["xyz"], gr["cols"], gr["E"]
    fit_e, orc_e = gr["fit"], gr["oracle"]
    inferred = np.flatnonzero(g.measured == 1)
    recall, good_trim = _trim_rates(g, rec, plan, spoiled)
    below, far_med = _far_below_noise(T, xyz, cols, cfg["flow_noise"])
    pad = change.get("pad", PAD)
    row = {"condition": name, **cfg, "object": pad[0] if isinstance(pad[0], str) else "foam_block",
           "pad_size_m": list(pad[1][0] if isinstance(pad[0], str) else pad[0]),
           "free_vertices": int(len(xyz)), "far_below_noise": below, "far_1N_median_m": far_med,
           "probes": len(rec.probes), "scan_s": t_scan, "fit_s": t_fit,
           "fit": fit_e, "oracle": orc_e, "self_over_oracle": fit_e["self"] / orc_e["self"],
           "near_over_oracle": fit_e["near"] / orc_e["near"], "recall": recall, "good_trimmed": good_trim,
           "inferred": local_errors(E, TU, inferred, xyz) if len(inferred) else None,
           "poke_probed": _pokes(g, T, mesh, xyz, cols), "poke_inferred": _pokes(g, T, mesh, xyz, inferred),
           "gain_slope": _gain_slope(g, T, mesh, xyz)}
    if not spoiled:
        plain = fit_deformation(b, mesh, robust=False).U.astype(np.float64)
        row["plain_column"] = local_errors(plain, TU, cols, xyz)["column"]
        row["robust_over_plain"] = fit_e["column"] / row["plain_column"]
    return row


def print_table(rows) -> None:
    f = lambda x: "  -  " if x is None else f"{x:5.3f}"
    print("\nfoam pad, local response: median relative errors of probed columns (fit / oracle), "
          "floor = exact near field, zero beyond")
    print("| condition | self fit/oracle | near fit/oracle | column fit / floor / oracle | recall | good trimmed "
          "| inferred self / col | poke probed ≤10 % (worst) | poke inferred ≤50 % (worst) | far < noise | fit s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        fi, o, inf = r["fit"], r["oracle"], r["inferred"] or {}
        pp, pi = r["poke_probed"] or {}, r["poke_inferred"] or {}
        print(f"| {r['condition']} | {f(fi['self'])}/{f(o['self'])} ({r['self_over_oracle']:.2f}×) "
              f"| {f(fi['near'])}/{f(o['near'])} ({r['near_over_oracle']:.2f}×) "
              f"| {f(fi['column'])} / {f(fi['floor'])} / {f(o['column'])} | {f(r['recall'])} "
              f"| {f(r['good_trimmed'])} | {f(inf.get('self'))} / {f(inf.get('column'))} "
              f"| {f(pp.get('within_10'))} ({f(pp.get('worst'))}) | {f(pi.get('within_50'))} "
              f"({f(pi.get('worst'))}) | {f(r['far_below_noise'])} | {r['fit_s']:.0f} |")
    print("\nworst pokes: force / truth's, then with the truth's own column, with the truth's columns of "
          "the contact neighbours (≤ 8 mm), the vertex's distance to the top face's rim")
    print("| condition | probed: ratio / own true / neighbours true / rim mm | inferred: ratio / own true / neighbours true / rim mm |")
    print("|---|---|---|")
    for r in rows:
        cells = []
        for key in ("poke_probed", "poke_inferred"):
            w = (r[key] or {}).get("worst_why")
            cells.append("–" if w is None else f"{w['ratio']:.2f} / {w['ratio_own_column_true']:.2f} / "
                         f"{f(w['ratio_neighbours_true'])} / {1e3 * w['rim_distance_m']:.0f}")
        print(f"| {r['condition']} | {cells[0]} | {cells[1]} |")
    print("\nunprobed-column scale α^e (e = 0.5 chosen on the foam pad): slope of log(true/shifted) on "
          "log α, and median |log error| of the normal self-compliance for e = 0 / 0.5 / 1")
    for r in rows:
        gs = r.get("gain_slope")
        if gs:
            m = gs["median_abs_log_error"]
            print(f"  {r['condition']}: n {gs['n']}, slope {gs['slope']:.2f} (corr {gs['corr']:.2f}); "
                  f"|log err| {m['0']:.3f} / {m['0.5']:.3f} / {m['1']:.3f}")
    for r in rows:
        if "robust_over_plain" in r:
            print(f"clean data ({r['condition']}): robust column {r['fit']['column']:.3f} vs plain LS "
                  f"{r['plain_column']:.3f} = {r['robust_over_plain']:.3f}× (goal ≤ 1.05)")


def _pad(size, divisions=None):
    if size == "stiff":
        obj = make_foam_block(size=divisions[0], divisions=divisions[1], contrast=30.0, seed=3)
    elif size == "soft":
        obj = make_block(size=divisions[0], divisions=divisions[1], material="soft-toy")
    else:
        obj = make_foam_block(size=size, divisions=divisions)
    mesh = make_foam_block_mesh(obj)
    t0 = time.perf_counter()
    T = true_greens_function(obj, mesh, 0)
    return obj, mesh, T, time.perf_counter() - t0


def run_sweep(reduced: bool = True) -> dict:
    pads, rows = {}, []
    for name, change in (REDUCED if reduced else FULL):
        key = change.get("pad", PAD)
        if key not in pads:
            pads[key] = _pad(*key)
        obj, mesh, T, _ = pads[key]
        rows.append(run_condition(obj, mesh, T, name, change))
        print(f"  {name}: fit {rows[-1]['fit_s']:.0f} s", flush=True)
    print_table(rows)
    return {"object": "foam_block", "free_vertices": int(len(pads[PAD][2].free_ids)),
            "truth_s": pads[PAD][3], "reduced": bool(reduced), "base": BASE, "rows": rows,
            "locality": "pad thickness on the table (1, 2, 4 cm), flow noise ×0.5–×4; "
                        "far_below_noise: share of probed columns whose largest response beyond "
                        "1.5 cm to a 1 N push is below the flow noise"}
