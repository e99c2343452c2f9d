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
    from physcan.facility.instruments.probe import acquire_probes, plan_probes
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
    from physcan.deformation.topology import support_vertices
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
        for o in range(Y.shape[1]):
            r = obs[:, o]
            if r.sum() >= 3:
                X[o] = np.linalg.lstsq(P[r], Y[r, o], rcond=None)[0]
        out[pos[j]] = X
    return out


def local_errors(U, T, cols, xyz, radius=0.015) -> dict:
    """Median relative errors over block columns ``cols`` of U against the truth T (both
    (3n, 3n)): self block, near field (rows within ``radius`` m of the probe, self
    included), whole column, and the floor "exact near field, zero beyond" (whole column)."""
    out = {"self": [], "near": [], "column": [], "floor": []}
    for c in cols:
        s = slice(3 * c, 3 * c + 3)
        near = np.repeat(np.linalg.norm(xyz - xyz[c], axis=1) <= radius, 3)
        e, t = U[:, s], T[:, s]
        nt = np.linalg.norm(t)
        out["self"].append(np.linalg.norm(e[s] - t[s]) / np.linalg.norm(t[s]))
        out["near"].append(np.linalg.norm(e[near] - t[near]) / np.linalg.norm(t[near]))
        out["column"].append(np.linalg.norm(e - t) / nt)
        out["floor"].append(np.linalg.norm(t[~near]) / nt)
    return {k: float(np.median(v)) for k, v in out.items()}
