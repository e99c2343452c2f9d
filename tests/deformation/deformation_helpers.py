"""Helpers for the deformation tests (a uniquely named module, so it never clashes with
another folder's conftest). Tolerances live here, in one place."""
from __future__ import annotations

import numpy as np

from physcan.bundle.records import ScanBundle
from physcan.facility.objects.block import make_block
from physcan.geometry.model import MultiresMesh
from physcan.geometry.subdivide import subdivide_midpoint

TOL = {
    "reciprocity": 1e-9,            # max |AU − (AU)ᵀ| / max |AU| of the FEM truth
    "measured_column": 0.15,        # median relative error of measured block columns (noisy flow)
    "measured_self": 0.05,          # median relative error of measured self blocks (probe tip)
    "lts_vs_oracle": 1.2,           # robust error within this factor of the oracle's
    "laplace_30": 0.15,             # Laplace-filled entries, 30 % unobserved, load one-ring observed
    "contact_vs_fem": 1e-6,         # contact solver vs direct FEM constrained solve (relative)
    "incremental": 1e-9,            # incremental C⁻¹ vs refactored (relative)
    "local_vs_oracle": 1.2,         # self / near-field error within this factor of the oracle's
    "spoiled_recall": 0.9,          # share of spoiled probes trimmed, at least
    "good_trimmed": 0.02,           # share of good probes trimmed, at most
    "clean_vs_plain": 1.05,         # robust fit on clean data within this factor of plain LS
    "poke_probed": 0.10,            # 2 mm poke force at a probed vertex vs the truth's
    "poke_unprobed": 0.5,           # ... at an unprobed (inferred) vertex
}


def box_mesh(divisions=(4, 3, 2), levels=2) -> MultiresMesh:
    """Level 0: the surface of a coarse box grid; finer levels: midpoint subdivision."""
    coarse = make_block(divisions=divisions)
    v, f = coarse.surface_vertices, coarse.surface_faces
    faces = [np.asarray(f, dtype=np.uint32)]
    for _ in range(levels - 1):
        v, f = subdivide_midpoint(v, f)
        faces.append(np.asarray(f, dtype=np.uint32))
    return MultiresMesh(vertices=np.asarray(v, dtype=np.float32), level_faces=tuple(faces),
                        source="simplified-truth")


def make_bundle(plan, records, instruments) -> ScanBundle:
    return ScanBundle(manifest={"object": {"name": "block"}, "units": "SI", "instruments": instruments,
                                "plan": {"deformation": plan}}, geometry=None, deformation=records)




def column_errors(est, truth, cols):
    """Relative errors (k,) of block columns and (k,) of self blocks, free-vertex indices ``cols``."""
    E, T = np.asarray(est.U, dtype=np.float64), np.asarray(truth.U, dtype=np.float64)
    ce, se = [], []
    for i in cols:
        s = slice(3 * i, 3 * i + 3)
        ce.append(np.linalg.norm(E[:, s] - T[:, s]) / np.linalg.norm(T[:, s]))
        se.append(np.linalg.norm(E[s, s] - T[s, s]) / np.linalg.norm(T[s, s]))
    return np.array(ce), np.array(se)


def spoil_per_vertex(plan, per_vertex: int, seed: int = 0) -> list:
    """Probe ids: ``per_vertex`` of each probed vertex's non-holdout probes, chosen at random."""
    rng = np.random.default_rng(seed)
    by_vertex: dict = {}
    for p in plan["probes"]:
        if not p["holdout"]:
            by_vertex.setdefault(p["vertex"], []).append(p["id"])
    return sorted(int(i) for ids in by_vertex.values()
                  for i in rng.choice(ids, min(per_vertex, len(ids)), replace=False))


def local_scan(obj, mesh, *, probe_fraction=0.15, spoiled_per_vertex=2, flow_noise=2e-4,
               patches_per_view=1.0, seed=0, repeats=8):
    """The issue-11 scan of a local-response object: a subset of the free vertices probed
    ``repeats`` times, ``spoiled_per_vertex`` of each vertex's probes spoiled, one camera,
    outlier patches. Returns (plan, records, instruments, bundle, spoiled ids)."""
    from physcan.facility.instruments.probe import acquire_probes
    from physcan.plan.probes import plan_probes
    plan = plan_probes(mesh, seed=seed, level=0, probe_level=0, repeats=repeats, depth=2e-3,
                       n_views=1, flow_density=8, probe_fraction=probe_fraction,
                       holdout_fraction=0.05)
    plan["spoil_ids"] = spoil_per_vertex(plan, spoiled_per_vertex, seed)
    log: dict = {}
    rec, ins = acquire_probes(obj, mesh, plan, seed=seed + 1, flow_noise_std=flow_noise,
                              patches_per_view=patches_per_view, truth_log=log)
    return plan, rec, ins, make_bundle(plan, rec, ins), log["spoiled"]


def oracle_columns(bundle, mesh, level, clean_ids) -> dict:
    """The oracle: plain least squares at full rank per probed vertex and output, on only the
    clean (unspoiled) probes; {free position: X (3n, 3)} with NaN for unobserved outputs."""
    from physcan.deformation.measurements import read_probes
    v, f = mesh.level(level)
    fixed = np.asarray(bundle.deformation.fixed_vertices, dtype=np.int64)
    free = np.setdiff1d(np.arange(len(v)), fixed)
    areas = mesh.vertex_areas(level)
    skip = set(bundle.manifest["plan"]["deformation"].get("holdout", ()))
    samples = [s for s in read_probes(bundle, v.astype(np.float64), f, skip=skip)
               if s.probe_id in set(clean_ids)]
    by: dict = {}
    for s in samples:
        by.setdefault(s.vertex, []).append(s)
    pos = {int(j): k for k, j in enumerate(free)}
    out = {}
    for j, ss in by.items():
        P = np.array([s.force for s in ss]) / areas[j]
        Y = np.stack([s.u[free].reshape(-1) for s in ss])
        X = np.full((3 * len(free), 3), np.nan)
        obs = np.isfinite(Y)
        _, grp = np.unique(np.packbits(obs, axis=0).T, axis=0, return_inverse=True)
        for g in np.unique(grp):
            cols = np.flatnonzero(grp.ravel() == g)
            r = obs[:, cols[0]]
            if r.sum() >= 3:
                X[cols] = np.linalg.lstsq(P[r], Y[np.ix_(r, cols)], rcond=None)[0].T
        out[pos[j]] = X
    return out


def local_errors(U, T, cols, xyz, radius=0.015, observed=None) -> dict:
    """Median relative errors over block columns ``cols`` of U against the truth T (both
    (3n, 3n)): self block, near field (rows within ``radius`` m of the probe, self
    included; only rows ``observed[c]`` (3n,) bool if given), whole column, and the floor
    "exact near field, zero beyond" (whole column)."""
    out = {"self": [], "near": [], "column": [], "floor": []}
    for c in cols:
        s = slice(3 * c, 3 * c + 3)
        near = np.repeat(np.linalg.norm(xyz - xyz[c], axis=1) <= radius, 3)
        out["floor"].append(np.linalg.norm(T[~near, s]) / np.linalg.norm(T[:, s]))
        if observed is not None:
            near = near & observed[c]
        e, t = U[:, s], T[:, s]
        nt = np.linalg.norm(t)
        out["self"].append(np.linalg.norm(e[s] - t[s]) / np.linalg.norm(t[s]))
        out["near"].append(np.linalg.norm(e[near] - t[near]) / np.linalg.norm(t[near]))
        out["column"].append(np.linalg.norm(e - t) / nt)
    return {k: float(np.median(v)) for k, v in out.items()}


def poke_force(gf, mesh, cols, radius=0.008, depth=0.002) -> np.ndarray:
    """|force| (k,) N of a ``radius`` m sphere pressed ``depth`` m along the normal into
    free vertex positions ``cols`` of ``gf`` (the contact solver, one step from rest)."""
    from physcan.deformation.contact import init_contact, step_contact
    free = np.asarray(gf.free_ids, dtype=np.int64)
    x = mesh.level(gf.level)[0][free].astype(np.float64)
    nrm = mesh.vertex_normals(gf.level)[free].astype(np.float64)
    out = []
    for c in cols:
        st = init_contact(gf, mesh, radius=radius, backend="numpy")
        out.append(np.linalg.norm(step_contact(st, x[c] + (radius - depth) * nrm[c], displacement=False)))
    return np.array(out)


def graded_local(bundle, mesh, fitted, truth, spoiled) -> dict:
    """The fit against the oracle on the probed columns: ``fit`` and ``oracle`` error dicts
    (``local_errors``; near field over the oracle's observed entries), ``cols`` (probed
    free positions), ``E``, ``O`` and ``T`` (3n, 3n) and ``xyz`` (n, 3) m."""
    T = truth.U.astype(np.float64)
    xyz = mesh.vertices[truth.free_ids.astype(np.int64)].astype(np.float64)
    clean = [p.probe_id for p in bundle.deformation.probes if p.probe_id not in set(spoiled)]
    orc = oracle_columns(bundle, mesh, int(truth.level), clean)
    cols = sorted(orc)
    O = np.zeros_like(T)
    for c, X in orc.items():
        O[:, 3 * c:3 * c + 3] = np.nan_to_num(X)
    seen = {c: np.isfinite(X[:, 0]) for c, X in orc.items()}
    E = fitted.U.astype(np.float64)
    return {"fit": local_errors(E, T, cols, xyz, observed=seen),
            "oracle": local_errors(O, T, cols, xyz, observed=seen), "cols": cols, "E": E, "O": O,
            "T": T, "xyz": xyz}
