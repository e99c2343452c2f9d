"""A small fixtured box: a fast ground-truth object for other modalities' tests.

Built from scikit-fem's structured tet grid (``MeshTet.init_tensor``), so it needs no
tetrahedralizer. The box spans x ∈ [−sx/2, sx/2], y ∈ [−sy/2, sy/2], z ∈ [0, sz] and is
held on its bottom face z = 0.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from skfem import MeshTet

from physcan.facility.objects.materials import Material, as_material
from physcan.facility.objects.uniform_maps import make_uniform_maps
from physcan.facility.objects.virtual_object import VirtualObject
from physcan.facility.objects.freeze import freeze
from physcan.facility.truth.tetmesh import boundary_faces, orient_tets


def make_block(size=(0.08, 0.05, 0.04), divisions=(8, 5, 4), material="rubber") -> VirtualObject:
    """A box of ``size`` (sx, sy, sz) m with ``divisions`` (nx, ny, nz) cells per axis.

    Parameters
    ----------
    size : (3,) float, m
    divisions : (3,) int ≥ 1, cells along x, y, z (each cell is split into tets)
    material : str, Material or dict (see ``as_material``)

    Returns
    -------
    VirtualObject
        Homogeneous material, uniform surface maps, ``fixed_nodes`` = nodes with z = 0.

    Raises
    ------
    ValueError
        On a non-positive size, a division below 1, or an unknown material.
    """
    size = tuple(float(s) for s in np.asarray(size, dtype=np.float64).reshape(3))
    divisions = tuple(int(d) for d in np.asarray(divisions).reshape(3))
    if min(size) <= 0:
        raise ValueError(f"size={size!r} m; each side must be > 0")
    if min(divisions) < 1:
        raise ValueError(f"divisions={divisions!r}; each must be an integer ≥ 1")
    mat = as_material(material)
    return _build(size, divisions, mat)


@lru_cache(maxsize=16)
def _build(size: tuple, divisions: tuple, mat: Material) -> VirtualObject:
    (sx, sy, sz), (nx, ny, nz) = size, divisions
    mesh = MeshTet.init_tensor(np.linspace(-sx / 2, sx / 2, nx + 1),
                               np.linspace(-sy / 2, sy / 2, ny + 1),
                               np.linspace(0.0, sz, nz + 1))
    nodes = np.ascontiguousarray(mesh.p.T, dtype=np.float64)
    nodes[:, 2] = np.maximum(nodes[:, 2], 0.0)
    tets = orient_tets(nodes, mesh.t.T)
    faces_n = boundary_faces(tets)
    surf = np.unique(faces_n)
    local = np.full(len(nodes), -1, dtype=np.int64)
    local[surf] = np.arange(len(surf))
    nt = len(tets)
    return freeze(VirtualObject(
        name="block",
        surface_vertices=nodes[surf],
        surface_faces=local[faces_n],
        tet_nodes=nodes,
        tets=tets,
        surface_node=surf.astype(np.int64),
        young=np.full(nt, mat.young),
        poisson=np.full(nt, mat.poisson),
        density=np.full(nt, mat.density),
        rayleigh=tuple(mat.rayleigh),
        fixed_nodes=nodes[:, 2] <= 1e-9 * sz,
        maps=make_uniform_maps(mat, "surface"),
        material=mat.name,
    ))


def make_block_mesh(divisions=(4, 3, 2), size=(0.08, 0.05, 0.04)):
    """A two-level MultiresMesh of the block's surface, for tests and quick experiments:
    level 0 is the surface of ``make_block(size, divisions)``, level 1 its 1:4 midpoint
    subdivision (the block is flat-faced, so no piercing is needed)."""
    from physcan.geometry.model import MultiresMesh
    from physcan.geometry.subdivide import subdivide_midpoint
    c = make_block(size=size, divisions=divisions)
    v, f = subdivide_midpoint(c.surface_vertices, c.surface_faces)
    return MultiresMesh(vertices=v.astype(np.float32), source="simplified-truth",
                        level_faces=(c.surface_faces.astype(np.uint32), f.astype(np.uint32)))


def top_face_mesh(obj: VirtualObject):
    """The top face of a block-like object (its vertices at the largest z, within 1 nm) alone,
    as a one-level MultiresMesh: an open, flat sheet with no edges or creases to rub across,
    for tests and quick experiments of the contact texture."""
    from physcan.geometry.model import MultiresMesh
    v = np.asarray(obj.surface_vertices, float)
    f = np.asarray(obj.surface_faces)
    keep = f[np.all(v[f][:, :, 2] > v[:, 2].max() - 1e-9, axis=1)]
    used, inv = np.unique(keep, return_inverse=True)
    return MultiresMesh(vertices=v[used].astype(np.float32),
                        level_faces=(inv.reshape(-1, 3).astype(np.uint32),), source="simplified-truth")
