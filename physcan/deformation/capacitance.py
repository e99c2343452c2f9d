"""The capacitance inverse C⁻¹ over the active contact set S, grown and shrunk one vertex at
a time (James & Pai 2001, "A unified treatment of elastostatic contact simulation for real
time haptics": Sherman–Morrison–Woodbury updates instead of refactoring, O(|S|²) each).

Both functions act on a ``contact.ContactState`` in place, write only its preallocated
buffers and never raise (the real-time contract of ``step_contact``).
"""
from __future__ import annotations

import numpy as np


def add_contact(st, i: int) -> None:
    """Bordered growth of C⁻¹ by vertex i (Schur complement of the new diagonal).

    C is not symmetric in general (C_ij A_i is: reciprocity), so row and column differ:
    C' = [[C, b], [cᵀ, d]], w = C⁻¹ b, yᵀ = cᵀ C⁻¹, σ = d − cᵀ w,
    C'⁻¹ = [[C⁻¹ + w yᵀ/σ, −w/σ], [−yᵀ/σ, 1/σ]].
    """
    m, lv, sc = st.model, st.live, st.scratch
    s = lv.n_active
    if s >= m.max_contacts:
        lv.saturated = True
        return
    Ci = lv.inverse
    w, y = sc.w[:s], sc.y[:s]
    if s:
        bcol = lv.active_compliance_rows[i, :s]   # C[S_k, i]
        crow = lv.active_compliance[i, :s]        # C[i, S_k]
        np.dot(Ci[:s, :s], bcol, out=w)
        np.dot(crow, Ci[:s, :s], out=y)
        sch = m.compliance[i, i] - float(np.dot(crow, w))
    else:
        sch = m.compliance[i, i]
    if not sch > 0:
        return                                    # dependent constraint: skip, never throw
    if s:
        o = sc.outer[:s, :s]
        np.outer(w, y, out=o)
        o /= sch
        Ci[:s, :s] += o
        np.multiply(w, -1.0 / sch, out=Ci[:s, s])
        np.multiply(y, -1.0 / sch, out=Ci[s, :s])
    Ci[s, s] = 1.0 / sch
    lv.active[s] = i
    lv.active_compliance[:, s] = m.compliance[:, i]
    lv.active_compliance_rows[:, s] = m.compliance_rows[:, i]
    lv.active_response[:, s] = m.response[:, i]
    np.multiply(m.normals[i], -m.areas[i], out=lv.active_force[s])
    lv.in_active[i] = True
    lv.n_active = s + 1


def remove_contact(st, k: int) -> None:
    """Drop the k-th active vertex: C⁻¹ ← C⁻¹ − e fᵀ / g with e, f, g the k-th column, row
    and diagonal of C⁻¹ (this zeroes row and column k), then move the last slot into k."""
    lv, sc = st.live, st.scratch
    s = lv.n_active
    last = s - 1
    Ci = lv.inverse
    g = Ci[k, k]
    if last:
        o = sc.outer[:s, :s]
        np.outer(Ci[:s, k], Ci[k, :s], out=o)
        o /= g
        Ci[:s, :s] -= o
    lv.in_active[lv.active[k]] = False
    if k != last:
        lv.active[k] = lv.active[last]
        Ci[k, :s] = Ci[last, :s]
        Ci[:s, k] = Ci[:s, last]
        for a in (lv.active_compliance, lv.active_compliance_rows, lv.active_response):
            a[:, k] = a[:, last]
        lv.active_force[k] = lv.active_force[last]
    lv.n_active = last
