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
