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
    s = st.s
    if s >= st.smax:
        st.saturated = True
        return
    w, y = st.w[:s], st.y[:s]
    if s:
        bcol = st.GnR[i, :s]                      # C[S_k, i]
        crow = st.Gn[i, :s]                       # C[i, S_k]
        np.dot(st.Cinv[:s, :s], bcol, out=w)
        np.dot(crow, st.Cinv[:s, :s], out=y)
        sch = st.Cn[i, i] - float(np.dot(crow, w))
    else:
        sch = st.Cn[i, i]
    if not sch > 0:
        return                                    # dependent constraint: skip, never throw
    if s:
        o = st.outer[:s, :s]
        np.outer(w, y, out=o)
        o /= sch
        st.Cinv[:s, :s] += o
        np.multiply(w, -1.0 / sch, out=st.Cinv[:s, s])
        np.multiply(y, -1.0 / sch, out=st.Cinv[s, :s])
    st.Cinv[s, s] = 1.0 / sch
    st.S[s] = i
    st.Gn[:, s] = st.Cn[:, i]
    st.GnR[:, s] = st.CnR[:, i]
    st.Gu[:, s] = st.W[:, i]
    np.multiply(st.N[i], -st.A[i], out=st.NAS[s])
    st.in_S[i] = True
    st.s = s + 1


def remove_contact(st, k: int) -> None:
    """Drop the k-th active vertex: C⁻¹ ← C⁻¹ − e fᵀ / g with e, f, g the k-th column, row
    and diagonal of C⁻¹ (this zeroes row and column k), then move the last slot into k."""
    last = st.s - 1
    s = st.s
    g = st.Cinv[k, k]
    if last:
        o = st.outer[:s, :s]
        np.outer(st.Cinv[:s, k], st.Cinv[k, :s], out=o)
        o /= g
        st.Cinv[:s, :s] -= o
    st.in_S[st.S[k]] = False
    if k != last:
        st.S[k] = st.S[last]
        st.Cinv[k, :s] = st.Cinv[last, :s]
        st.Cinv[:s, k] = st.Cinv[:s, last]
        st.Gn[:, k] = st.Gn[:, last]
        st.GnR[:, k] = st.GnR[:, last]
        st.Gu[:, k] = st.Gu[:, last]
        st.NAS[k] = st.NAS[last]
    st.s = last
