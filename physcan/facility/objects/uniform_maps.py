"""Surface maps that are the same everywhere: one region with the material's defaults."""
from __future__ import annotations

import numpy as np

from physcan.facility.objects.materials import Material
from physcan.facility.objects.virtual_object import SurfaceMaps


def make_uniform_maps(material: Material, region_name: str = "surface") -> SurfaceMaps:
    """SurfaceMaps with μ, roughness (a1, a2, σ, period_m) and albedo from ``material``."""
    mu = float(material.mu)
    rough = np.asarray(material.roughness, dtype=np.float64).reshape(4)
    albedo = np.asarray(material.albedo, dtype=np.float64).reshape(3)

    def _n(p):
        return np.asarray(p, dtype=np.float64).reshape(-1, 3).shape[0]

    return SurfaceMaps(
        mu=lambda p: np.full(_n(p), mu),
        roughness=lambda p: np.tile(rough, (_n(p), 1)),
        albedo=lambda p: np.tile(albedo, (_n(p), 1)),
        region=lambda p: np.zeros(_n(p), dtype=np.int64),
        region_names=(region_name,),
    )
