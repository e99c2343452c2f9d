"""Columns of unprobed vertices from their measured neighbours' shifted responses (§5).

The paper infers an odd vertex's local response by translating its parents' local
responses to it (``multires.py``). This generalises that to any free vertex k that was not
probed: each of its ``k_nearest`` nearest probed vertices j whose surface faces the same way
(normals within ``max_normal_angle_deg``) lends its column *translated* from j to k — the
response at row vertex i is read at the vertex i* nearest to x_j + (x_i − x_k), i.e. at the
same offset from the load — rescaled to k's area (U is per unit traction; a larger area
carries more force: A_k / A_j, as in ``multires.py``). A row whose shifted point leaves the
surface (farther than half a mean edge from any vertex) or lands on the fixture reads the
lender's own row i (far field) or zero. Lenders are averaged with inverse-distance weights.

The shifted copy has its lenders' stiffness. What was measured about k itself calibrates
it: every measured vertex j near k whose flow saw k gives U_kj, hence by reciprocity the
block U_jk of k's own column (Betti: A_j U_jk = (A_k U_kj)ᵀ). The shifted column is scaled
by the square root of its least-squares gain onto those blocks (``_amplitude``). On the
foam pad (15 % probed, 6× modulus contrast) this took 2 mm pokes at unprobed top vertices
within 50 % of the truth from 96.2 % to 98.4 % (within 10 %: 54 % → 71 %; worst 2.24× →
1.84×, a top corner whose nearest measured vertices are on its edges) and at probed
vertices, whose contact patch takes in unprobed neighbours, within 10 % from 97 % to 100 %.

Valid where the response is roughly translation invariant over the lender distance (a flat
face of a homogeneous-enough body); near edges and across stiffness changes it is an
estimate, and the model marks these columns ``inferred`` (``measured`` = 1).
"""
from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

CALIBRATION_EDGES = 3.0     # measured vertices this many mean edges from k calibrate its amplitude


def infer_unprobed_columns(U: np.ndarray, free_ids: np.ndarray, have: np.ndarray,
                           vertices: np.ndarray, faces: np.ndarray, normals: np.ndarray,
                           areas: np.ndarray, *, targets=None, k_nearest: int = 3,
                           max_normal_angle_deg: float = 30.0, observed=None) -> dict:
    """Fill the block columns of unprobed free vertices in place.

    Parameters
    ----------
    U : (3n, 3n) float, m/Pa; the columns of ``have`` are known (no NaN)
    free_ids : (n,) level vertex ids of U's block order
    have : (n,) bool, measured columns
    vertices : (V, 3) m, faces : (F, 3), normals : (V, 3) unit, areas : (V,) m², of the level
    targets : (n,) bool, which columns to infer (default: every column not in ``have``)
    k_nearest : lenders per column
    max_normal_angle_deg : lenders must face within this angle of k; if none does, the
        nearest probed vertex lends anyway and the column is listed in ``"any_normal"``
    observed : (n, n_have) bool, optional: row vertex i was seen (not filled) in the
        measured column of the s-th ``have`` vertex; enables the amplitude calibration

    Returns
    -------
    dict: ``inferred`` (n,) bool, ``lenders`` {free position: [level vertex ids]},
    ``any_normal`` [level vertex ids inferred from a differently facing lender], ``gain``
    [[level vertex id, α], …] the calibration gains (``_gain``) of the scaled columns.
    """
    free = np.asarray(free_ids, dtype=np.int64)
    n = len(free)
    x = np.asarray(vertices, dtype=np.float64)
    targets = ~have if targets is None else np.asarray(targets, dtype=bool) & ~have
    out = {"inferred": np.zeros(n, dtype=bool), "lenders": {}, "any_normal": [], "gain": []}
    src = np.flatnonzero(have)
    if not len(src) or not targets.any():
        return out
    f = np.asarray(faces, dtype=np.int64)
    edge = float(np.mean(np.linalg.norm(x[f[:, 0]] - x[f[:, 1]], axis=1)))
    pos = np.full(len(x), -1, dtype=np.int64)
    pos[free] = np.arange(n)
    tree = cKDTree(x)
    known = U[:, np.repeat(have, 3)].reshape(n, 3, len(src), 3)       # rows i, ·, lender, ·
    cos_max = np.cos(np.radians(max_normal_angle_deg))
    xs = x[free[src]]
    for c in np.flatnonzero(targets):
        k = free[c]
        d = np.linalg.norm(xs - x[k], axis=1)
        facing = normals[free[src]] @ normals[k] >= cos_max
        cand = np.flatnonzero(facing) if facing.any() else np.arange(len(src))
        if not facing.any():
            out["any_normal"].append(int(k))
        pick = cand[np.argsort(d[cand])[:k_nearest]]
        w = 1.0 / np.maximum(d[pick], 1e-3 * edge)
        col = np.zeros((n, 3, 3))
        for s, ws in zip(pick, w / w.sum()):
            j = free[src[s]]
            dist, hit = tree.query(x[j] + (x[free] - x[k]))
            row = pos[hit]                                            # −1: fixture
            off = dist > 0.5 * edge
            row = np.where(off, np.arange(n), row)                    # off the surface: own row
            blk = np.where((row >= 0)[:, None, None], known[np.maximum(row, 0), :, s, :], 0.0)
            col += ws * blk * (areas[k] / areas[j])
        if observed is not None:
            near = np.flatnonzero(d <= CALIBRATION_EDGES * edge)
            alpha = _gain(col, known, c, src[near], near, observed, areas, free)
            if alpha is not None:
                col *= float(np.sqrt(np.clip(alpha, 0.25, 4.0)))
                out["gain"].append([int(k), alpha])
        U[:, 3 * c:3 * c + 3] = col.reshape(3 * n, 3)
        out["inferred"][c] = True
        out["lenders"][int(c)] = [int(free[src[s]]) for s in pick]
    return out


def _gain(col, known, c, lenders, pick, observed, areas, free):
    """α (None where k was never seen, or the fit is not positive), the least-squares gain that maps the shifted column's blocks at the rows j of
    the measured vertices within ``CALIBRATION_EDGES`` mean edges onto what was measured there: by reciprocity U_jk = (A_k / A_j) U_kjᵀ, and U_kj is the
    lender's own measured column at row k (used only where k was seen). The column is
    scaled by √α, α clipped to [¼, 4]. The square root: on the foam pad the log ratio of the true to the shifted normal
    self-compliance regresses on log α with slope 0.50 (correlation 0.80; 0.52 from the
    noise-free truth), i.e. the cross terms carry half the log contrast of the self term's."""
    k = free[c]
    num = den = 0.0
    for j, s in zip(lenders, pick):
        if observed[c, s]:
            meas = known[c, :, s, :].T * (areas[k] / areas[free[j]])
            pred = col[j]
            num += float(np.sum(pred * meas))
            den += float(np.sum(pred * pred))
    if not den > 0 or not num > 0:
        return None
    return float(num / den)
