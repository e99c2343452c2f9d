"""Assemble a VirtualObject from a surface, its tet mesh and per-tet material fields."""
from __future__ import annotations

import numpy as np

from physcan.facility.objects.freeze import freeze
from physcan.facility.objects.materials import Material
from physcan.facility.objects.virtual_object import SurfaceMaps, VirtualObject
from physcan.facility.truth.tetmesh import tetrahedralize_with_quality


def assemble_object(name, v, f, mat: Material, maps: SurfaceMaps, stiffness_scale=None,
                    support_tol=1e-3, max_edge=None):
    """Tetrahedralize (v (V, 3) m, f (F, 3)) and fill the VirtualObject.

    ``stiffness_scale``: optional callable, tet centroids (Nt, 3) m → (Nt,) factor on E.
    Fixed nodes are those with z ≤ ``support_tol`` m. Returns (VirtualObject, TetQuality).
    """
    v = np.asarray(v, dtype=np.float64)
    v[:, 2] -= v[:, 2].min()
    nodes, tets, surface_node, q = tetrahedralize_with_quality(v, f, max_edge)
    nt = len(tets)
    scale = np.ones(nt) if stiffness_scale is None else stiffness_scale(nodes[tets].mean(1))
    obj = VirtualObject(
        name=name, surface_vertices=v, surface_faces=np.asarray(f, dtype=np.int64),
        tet_nodes=nodes, tets=tets, surface_node=surface_node,
        young=mat.young * np.asarray(scale, dtype=np.float64),
        poisson=np.full(nt, mat.poisson), density=np.full(nt, mat.density),
        rayleigh=tuple(mat.rayleigh), fixed_nodes=nodes[:, 2] <= support_tol,
        maps=maps, material=mat.name)
    return freeze(obj), q
