"""Rendering for validation (paper §5): predict held-out probes from the model alone.

Each holdout probe (``manifest["plan"]["deformation"]["holdout"]``) is a new direction at a
probed vertex or a probe at a vertex whose column was inferred or filled (a new vertex);
its measured force is turned into a traction, u = U p is predicted, and compared with the
measured tip displacement and the flow-derived vertex displacements.
"""
from __future__ import annotations

import numpy as np

from ..bundle.keys import manifest_key
from .measurements import read_probes


def validate_deformation(model, bundle) -> dict:
    """JSON-serialisable error figures for the held-out probes.

    Returns
    -------
    dict with ``n``, and for ``all``, ``new_directions``, ``new_vertices``: ``tip_rel_median``
    (|u_tip,pred − u_tip| / |u_tip|), ``field_rel_median`` (over observed vertices, norm
    relative to the measured field's norm), and ``tip_abs_median_m``.

    Raises
    ------
    ValueError
        If the model has no deformation part or the bundle no deformation records/holdout.
    """
    gf = model.deformation
    if gf is None or bundle.deformation is None:
        raise ValueError("validate_deformation needs model.deformation and bundle.deformation")
    hold = manifest_key(bundle.manifest, "plan.deformation.holdout")
    mesh = model.mesh
    v, f = mesh.level(gf.level)
    free = np.asarray(gf.free_ids, dtype=np.int64)
    pos = np.full(len(v), -1, dtype=np.int64)
    pos[free] = np.arange(len(free))
    U = np.asarray(gf.U, dtype=np.float64)
    rows = {"new_directions": [], "new_vertices": []}
    for s in read_probes(bundle, v.astype(np.float64), f, only=hold):
        c = pos[s.vertex]
        if c < 0:
            continue
        p = s.force / float(gf.vertex_areas[c])
        pred = (U[:, 3 * c:3 * c + 3] @ p).reshape(-1, 3)
        meas = s.u[free]
        ok = np.all(np.isfinite(meas), axis=1)
        tip_err = np.linalg.norm(pred[c] - s.tip)
        field = np.linalg.norm(pred[ok] - meas[ok]) / max(np.linalg.norm(meas[ok]), 1e-300)
        key = "new_directions" if gf.measured[c] == 2 else "new_vertices"
        rows[key].append((tip_err / max(np.linalg.norm(s.tip), 1e-300), field, tip_err))
    out = {"n": int(sum(len(r) for r in rows.values()))}
    rows["all"] = rows["new_directions"] + rows["new_vertices"]
    for key, r in rows.items():
        a = np.array(r).reshape(-1, 3)
        out[key] = {"n": len(a),
                    "tip_rel_median": float(np.median(a[:, 0])) if len(a) else None,
                    "field_rel_median": float(np.median(a[:, 1])) if len(a) else None,
                    "tip_abs_median_m": float(np.median(a[:, 2])) if len(a) else None}
    return out
