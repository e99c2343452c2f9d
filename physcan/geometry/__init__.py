"""Geometric model (paper §4): the multiresolution mesh every behavior is registered to.

reconstruct_surface (range scans → raw mesh: filter, support plane, screened Poisson,
free-space carving) → simplify (reference → watertight base mesh) → subdivide (1:4, old vertices first) →
pierce (new vertices onto the reference along their normals) = build_multires;
fit_geometry reads the levels stored in a scan bundle; surface_distance and
figure_geometry measure and show the result; repair_surface makes any user's triangle mesh
one closed manifold (holes, sheets, duplicates, orientation, or a winding-number solid).
"""
from physcan.geometry.carve import carve_free_space
from physcan.geometry.figure import figure_geometry
from physcan.geometry.fit import fit_geometry
from physcan.geometry.measure import surface_distance
from physcan.geometry.model import MultiresMesh
from physcan.geometry.multires import build_multires
from physcan.geometry.pierce import pierce_surface
from physcan.geometry.reconstruct import reconstruct_surface
from physcan.geometry.repair import RepairReport, repair_surface
from physcan.geometry.simplify import is_closed_manifold, simplify_surface
from physcan.geometry.subdivide import subdivide_midpoint, unique_edges
from physcan.geometry.support import estimate_support_plane

__all__ = [
    "MultiresMesh",
    "RepairReport",
    "build_multires",
    "carve_free_space",
    "estimate_support_plane",
    "figure_geometry",
    "fit_geometry",
    "is_closed_manifold",
    "pierce_surface",
    "reconstruct_surface",
    "repair_surface",
    "simplify_surface",
    "subdivide_midpoint",
    "surface_distance",
    "unique_edges",
]
