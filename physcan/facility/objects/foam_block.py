"""A stiff, heterogeneous foam pad on a table: the deformation estimator's second truth.

The tiger is soft and its response to a push is global; this object is its opposite. A low
slab of firm foam (default 8 × 6 × 2 cm, 5 mm cells) is held on its whole bottom face by the
table, so a push at the top only moves a neighbourhood of a few centimetres: the far field
of a 1 N push lies below the range-flow noise (0.2 mm). Its Young's modulus varies by a
factor of 6 over the body (a smooth random log-modulus field with one stiff inclusion),
so no vertex's response is a shifted copy of another's. Built from scikit-fem's structured
tet grid like ``block.py`` (no tetrahedralizer), it has a few hundred free surface
vertices (389 free at the default size) and its FEM truth takes ~10 s on one core.
At the default size a 1 N normal push at the top sinks the vertex ~1.4 mm while nothing
beyond 1.5 cm moves more than ~0.13 mm.
"""
from __future__ import annotations

import dataclasses
from functools import lru_cache

import numpy as np

from physcan.facility.objects.block import make_block
from physcan.facility.objects.freeze import freeze
from physcan.facility.objects.materials import Material
from physcan.facility.objects.virtual_object import VirtualObject

# firm polyurethane foam, literature-typical (E 20–200 kPa); ν low, as foams' is
FOAM = Material("foam", 5e4, 0.25, 60.0, (30.0, 1e-4), 0.7,
                "firm polyurethane foam", (0.5, 0.1, 0.02, 0.0), (0.3, 0.5, 0.8))


def make_foam_block(size=(0.08, 0.06, 0.02), divisions=(16, 12, 4), contrast: float = 6.0,
                    seed: int = 0) -> VirtualObject:
    """The foam pad of ``size`` (sx, sy, sz) m, fixed on z = 0, ``divisions`` cells per axis.

    Parameters
    ----------
    size : (3,) float, m
    divisions : (3,) int ≥ 1
    contrast : float ≥ 1, ratio of the stiffest to the softest tet's Young's modulus
        (the log-modulus field is scaled to span it exactly), 1 = homogeneous
    seed : int, the random field's seed

    Returns
    -------
    VirtualObject
        ``young`` (n_tets,) Pa heterogeneous around 50 kPa; ``fixed_nodes`` the bottom face.

    Raises
    ------
    ValueError
        On a non-positive size, a division below 1 or ``contrast`` < 1.
    """
    if not float(contrast) >= 1.0:
        raise ValueError(f"contrast={contrast!r}; allowed: a float ≥ 1 (1 = homogeneous)")
    base = make_block(size=size, divisions=divisions, material=FOAM)
    return _heterogeneous(base, float(contrast), int(seed))


@lru_cache(maxsize=8)
def _heterogeneous(base: VirtualObject, contrast: float, seed: int) -> VirtualObject:
    c = base.tet_nodes[base.tets].mean(1)                              # (nt, 3) tet centroids
    lo, hi = base.tet_nodes.min(0), base.tet_nodes.max(0)
    s = (c - lo) / np.maximum(hi - lo, 1e-12)                          # in [0, 1]³
    rng = np.random.default_rng(seed)
    field = np.zeros(len(c))
    for _ in range(6):                                                 # a few smooth random waves
        k = rng.uniform(1.0, 3.0, 3) * np.pi * rng.choice([-1, 1], 3)
        field += np.cos(s @ k + rng.uniform(0, 2 * np.pi))
    field /= max(np.abs(field).max(), 1e-12)
    centre = rng.uniform(0.25, 0.75, 3)
    inclusion = np.exp(-np.sum(((s - centre) / 0.15) ** 2, axis=1))   # one stiff knot
    raw = 0.6 * field + 0.8 * inclusion
    z = 2.0 * (raw - raw.min()) / max(np.ptp(raw), 1e-12) - 1.0        # in [−1, 1]
    young = FOAM.young * np.exp(0.5 * np.log(contrast) * z)            # max/min = contrast
    return freeze(dataclasses.replace(base, name="foam_block", young=young, material="foam"))


def make_foam_block_mesh(obj: VirtualObject | None = None):
    """A one-level MultiresMesh on the foam pad's true surface (the model lives on the
    FEM's own surface grid, so probe level = model level = 0)."""
    from physcan.geometry.model import MultiresMesh
    obj = make_foam_block() if obj is None else obj
    return MultiresMesh(vertices=obj.surface_vertices.astype(np.float32),
                        level_faces=(obj.surface_faces.astype(np.uint32),), source="simplified-truth")
