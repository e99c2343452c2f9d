"""Behaviors at the display surface's vertices (issue 17, item 4): the Python side of what
the viewer shows there.

Each function evaluates a field at the finest simulation level by the rule every renderer
uses (displacement: the multiresolution prolongation of paper §4–5, ``displacement_at_level``;
friction: the texture row of ``texture_rows``; gains: the column of ``gain_columns``, §7) and
carries it to display vertex d by its barycentric binding, f(d) = Σ_k w_dk f(corner_k)
(``DisplaySurface.interpolate``). The viewer's ``DisplayMap`` does the same arithmetic;
``tests/golden/viewer_display.json`` holds both sides' numbers.
"""
from __future__ import annotations

import numpy as np

from .display import DisplaySurface


def _display(model) -> DisplaySurface:
    if getattr(model, "display", None) is None:
        raise ValueError(f"model {model.name!r} has no display surface (model.display is None); "
                         "user meshes scanned with `physcan scan MESH` have one")
    return model.display


def display_displacement(model, u_free: np.ndarray) -> np.ndarray:
    """Displacements (D, 3) m of the display vertices for free-vertex displacements ``u_free``
    ((n, 3) or (3n,) m, e.g. ``ContactState.live.displacement`` after a poke).

    Raises
    ------
    ValueError
        If the model has no deformation or no display surface, or ``u_free`` has another size.
    """
    from ..deformation.render import displacement_at_level
    display = _display(model)
    if model.deformation is None:
        raise ValueError(f"model {model.name!r} has no deformation")
    n = len(model.deformation.free_ids)
    u = np.asarray(u_free, dtype=np.float64)
    if u.size != 3 * n:
        raise ValueError(f"u_free has {u.size} values; allowed: 3n = {3 * n} (n free vertices), m")
    return display.interpolate(model.mesh, displacement_at_level(model.deformation, model.mesh, u.reshape(n, 3)))


def display_friction(model) -> np.ndarray:
    """Coulomb μ (D,) at the display vertices (paper §6), from each finest vertex's texture row."""
    from ..contact_texture.render import texture_rows
    display = _display(model)
    if model.contact_texture is None:
        raise ValueError(f"model {model.name!r} has no contact texture")
    mu = np.asarray(model.contact_texture.mu, dtype=np.float64)[texture_rows(model.contact_texture, model.mesh)]
    return display.interpolate(model.mesh, mu)


def display_gains(model) -> np.ndarray:
    """Contact gains (D, N) at the display vertices, Pa/(N·s): complex residues a·e^{iφ} when the
    model has phases, else the real gains (Eq. 3); a finest vertex with no reachable pinged
    vertex contributes 0, as in the viewer's ``GainField``."""
    from ..meshops import nearest_source
    display = _display(model)
    s = model.sound
    if s is None:
        raise ValueError(f"model {model.name!r} has no sound")
    v, f = model.mesh.level(-1)
    col = nearest_source(f, len(v), s.vertex_ids)
    g = np.asarray(s.gains, dtype=np.float64)
    if s.phases is not None:
        g = g * np.exp(1j * np.asarray(s.phases, dtype=np.float64))
    per_vertex = np.where((col >= 0)[:, None], g[:, np.maximum(col, 0)].T, 0.0)     # (V_L, N)
    return display.interpolate(model.mesh, per_vertex)
