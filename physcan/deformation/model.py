"""The linear elastostatic Green's function model u = U p (paper §5, Eq. 1).

u: vertex displacements (m), p: vertex tractions (Pa) = force / vertex area, so U is in
m/Pa. Valid for displacements under ~15 % of the object's diameter (paper §5).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class GreensFunction:
    """Attributes
    ----------
    level : int, the mesh level the model lives on
    free_ids : (n,) uint32, free (unfixed) vertex ids at that level, in MultiresMesh numbering
    fixed_ids : (n_f,) uint32, vertex ids held by the fixture (zero displacement)
    vertex_areas : (n,) float32, m², the effective area of each free vertex
    U : (3n, 3n) float32, m/Pa: block (i, j) = U[3i:3i+3, 3j:3j+3] maps traction at
        free vertex j to displacement of free vertex i
    measured : (n,) uint8: 2 = column measured by probing (unobserved rows filled), 1 =
        inferred from measured neighbours (shifted responses or multiresolution), 0 = no
        response: neither probed nor inferred, its column is zero — the fit warns and names
        the nearest vertex with a response in ``diagnostics["stand_in"]``, whose column a
        contact there uses (``contact.stand_in_of``)
    diagnostics : dict, JSON-serialisable fit figures
    """

    level: int
    free_ids: np.ndarray
    fixed_ids: np.ndarray
    vertex_areas: np.ndarray
    U: np.ndarray
    measured: np.ndarray
    diagnostics: dict = field(default_factory=dict)
