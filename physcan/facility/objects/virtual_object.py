"""A ground-truth object of the virtual measurement facility.

The truth is what the instruments measure and what estimates are graded against; no
``fit`` function may read it.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np


@dataclass(frozen=True, eq=False)
class SurfaceMaps:
    """Truth fields on the surface, as functions of position so they are mesh-independent.

    Each callable takes points (P, 3) float64 in m (on or near the surface) and returns:
    - ``mu``: (P,) Coulomb friction coefficient;
    - ``roughness``: (P, 4) float64 rows ``(a1, a2, sigma, period_m)``: AR(2) coefficients
      and innovation σ of μ̃ on the spatial step ``roughness_step``, and the period (m) of an
      added periodic groove component (0 for none);
    - ``albedo``: (P, 3) linear RGB in [0, 1];
    - ``region``: (P,) int region label (e.g. 0 glazed, 1 unglazed, 2 rough band).
    """

    mu: Callable[[np.ndarray], np.ndarray]
    roughness: Callable[[np.ndarray], np.ndarray]
    albedo: Callable[[np.ndarray], np.ndarray]
    region: Callable[[np.ndarray], np.ndarray]
    region_names: tuple
    roughness_step: float = 1e-4

    @classmethod
    def by_region(cls, region, region_names: tuple, mu, roughness, albedo,
                  roughness_step: float = 1e-4) -> "SurfaceMaps":
        """Piecewise-constant maps from a ``region`` labeller and one table row per region:
        ``mu`` (R,), ``roughness`` (R, 4) rows (a1, a2, sigma, period_m), ``albedo`` (R, 3)."""
        mu, roughness, albedo = (np.asarray(t, dtype=np.float64) for t in (mu, roughness, albedo))
        return cls(mu=lambda p: mu[region(p)], roughness=lambda p: roughness[region(p)],
                   albedo=lambda p: albedo[region(p)], region=region, region_names=region_names,
                   roughness_step=roughness_step)


@dataclass(frozen=True, eq=False)
class VirtualObject:
    """Attributes
    ----------
    name : str
    surface_vertices : (V, 3) float64, m; surface_faces : (F, 3) int64 — the watertight
        true surface, z up, resting on the support plane z = 0
    tet_nodes : (Nn, 3) float64, m; tets : (Nt, 4) int64 — the volume mesh for FEM truth;
        every surface vertex is also a tet node: ``surface_node[i]`` is its node index
    surface_node : (V,) int64
    young : (Nt,) float64, Pa; poisson : (Nt,) float64; density : (Nt,) float64, kg/m³
    rayleigh : (alpha 1/s, beta s): modal decay d = alpha/2 + beta ω²/2 (material damping)
    fixed_nodes : (Nn,) bool, nodes held by the fixture (on the support)
    maps : SurfaceMaps
    material : str, the material's name
    recipe : dict or None, how to rebuild this object (``{"object": name, "params": {...}}``
        for a built-in, set by ``get_object``); recorded in a virtual scan's manifest so a
        report can grade the model against the truth. Estimators never read it.
    preparation : dict or None, what was done to a user's mesh to make it this truth (scale,
        repair counts and Hausdorff distances, truth and FEM sizes; ``user_mesh``); recorded
        in a scan's manifest and the model's provenance
    scan_modalities : tuple or None, what a scan of this object measures when the caller does
        not choose (``physcan.scan.default_modalities``); None: every modality
    scan_geometry : where a scan's geometric model comes from when the caller does not choose:
        "simplified-truth" (a simplified copy of the true surface) or "reconstructed" (from
        range scans and colour images, paper §4)
    """

    name: str
    surface_vertices: np.ndarray
    surface_faces: np.ndarray
    tet_nodes: np.ndarray
    tets: np.ndarray
    surface_node: np.ndarray
    young: np.ndarray
    poisson: np.ndarray
    density: np.ndarray
    rayleigh: tuple
    fixed_nodes: np.ndarray
    maps: SurfaceMaps
    material: str
    recipe: dict | None = None
    preparation: dict | None = None
    scan_modalities: tuple | None = None
    scan_geometry: str = "simplified-truth"
