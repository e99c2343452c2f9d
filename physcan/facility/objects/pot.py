"""The clay pot: a hard, ringing, hollow pot with glazed and unglazed regions (paper §6, Figs. 7–8).

Regions on the outer wall, by height z (m): an unglazed foot, glazed body, the rough band of
Fig. 7 (μ = 0.142, AR a1 = 0.783, a2 = 0.116, σ = 0.0148 on Δ = 0.1 mm), a grooved band with a
1 mm period, a glazed shoulder and a smooth unglazed neck and rim; the inside is glazed.
Boundaries are crisp (step changes) so the friction map shows them clearly.
Gap: the paper's "unsampled ornament" knob is not modelled.
"""
from __future__ import annotations

import dataclasses
from functools import lru_cache

import numpy as np

from physcan.facility.objects.assemble import assemble_object
from physcan.facility.objects.materials import get_material
from physcan.facility.objects.pot_shape import HEIGHT, FLOOR, inner_radius, outer_radius, pot_profile
from physcan.facility.objects.revolve import revolve_profile
from physcan.facility.objects.virtual_object import SurfaceMaps, VirtualObject

REGION_NAMES = ("glazed", "unglazed", "rough band", "grooved band", "smooth")
# per region: mu, (a1, a2, sigma, period_m), albedo (linear RGB)
_MU = np.array([0.09, 0.5, 0.142, 0.3, 0.25])
_ROUGH = np.array([[0.3, 0.0, 0.0005, 0.0],
                   [0.6, 0.1, 0.02, 0.0],
                   [0.783, 0.116, 0.0148, 0.0],
                   [0.5, 0.1, 0.005, 0.001],
                   [0.4, 0.0, 0.002, 0.0]])
_ALBEDO = np.array([[0.05, 0.22, 0.30],      # blue-green glaze
                    [0.62, 0.27, 0.13],      # terracotta
                    [0.45, 0.19, 0.09],
                    [0.55, 0.24, 0.11],
                    [0.72, 0.36, 0.20]])
# outer-wall bands: (z_top m, region)
_BANDS = ((0.012, 1), (0.050, 0), (0.070, 2), (0.085, 3), (0.115, 0), (np.inf, 4))


def pot_region(points: np.ndarray) -> np.ndarray:
    """(P,) int region label of points (P, 3) m on or near the pot's surface."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    z, r = p[:, 2], np.hypot(p[:, 0], p[:, 1])
    zc = np.clip(z, 0.0, HEIGHT)
    inner = (r < 0.5 * (outer_radius(zc) + inner_radius(zc))) & (z > 0.5 * FLOOR) & (z < HEIGHT)
    tops = np.array([b[0] for b in _BANDS])
    reg = np.array([b[1] for b in _BANDS])[np.searchsorted(tops, z, side="right").clip(0, len(tops) - 1)]
    return np.where(inner, 0, reg).astype(np.int64)


POT_MAPS = SurfaceMaps.by_region(pot_region, REGION_NAMES, _MU, _ROUGH, _ALBEDO, roughness_step=1e-4)


#: What a scan of the pot measures by default (paper §6–7; ``--only`` overrides): the clay pot
#: rings but is too stiff for the probe to deform measurably (nm under a few N). Its geometry
#: is reconstructed from range scans and colour images (§4; at 2.5 mm range noise, level 3:
#: RMS 0.36 mm, Hausdorff 3.6 mm, free-space carving opening the cavity; benchmarks/geometry).
SCAN_DEFAULTS = {"scan_modalities": ("contact_texture", "sound"), "scan_geometry": "reconstructed"}


def make_pot(resolution: float = 0.004) -> VirtualObject:
    """The clay pot, ~15 cm high, surface edges of ~``resolution`` m (0.002–0.01).

    Material "clay" (uniform); fixed nodes: the foot, z ≤ 1 mm. ~7.4k surface vertices at the
    default, built in ~4 s and cached.

    Raises
    ------
    ValueError
        If ``resolution`` is outside [0.002, 0.01] m (finer than the wall needs to stay
        tetrahedralizable; coarser would not resolve the 5.5 mm wall).
    """
    if not 0.002 <= float(resolution) <= 0.01:
        raise ValueError(f"resolution={resolution!r} m; allowed: 0.002–0.01 m")
    return build_pot(float(resolution))[0]


@lru_cache(maxsize=4)
def build_pot(resolution: float):
    """(VirtualObject, TetQuality) of the pot; cached."""
    r, z = pot_profile(resolution)
    v, f = revolve_profile(r, z, resolution)
    obj, quality = assemble_object("pot", v, f, get_material("clay"), POT_MAPS)
    return dataclasses.replace(obj, **SCAN_DEFAULTS), quality
