"""The two comparison solvers of the contact benchmark.

``RefactorSolver``: the same active-set search as ``step_contact`` (same tests, same order)
but the capacitance system C_SS λ = t is gathered and LU-solved afresh at every change —
what the incremental (bordered Sherman–Morrison–Woodbury) inverse avoids.

``FemContact``: the full FEM with the same contact constraints, K factorised once
(SuperLU/COLAMD, physcan.facility.truth.fem): per step, Y = K⁻¹ Q_S (|S| back-solves),
the Schur complement Q_Sᵀ Y μ = −t of the KKT system [[K, Q], [Qᵀ, 0]] [u; μ] = [0; t],
Q_S the hat-averaged normal readouts of the contact vertices.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from physcan.facility.truth.elasticity import _expand, fem_system, hat_load_matrix


class RefactorSolver:
    def __init__(self, st):
        self.st = st
        self.S: list[int] = []

    def step(self, q, max_changes: int = 8) -> np.ndarray:
        st = self.st
        D = st.model.positions - q
        r2 = np.einsum("ij,ij->i", D, D)
        b = np.einsum("ij,ij->i", D, st.model.normals)
        disc = b * b - r2 + st.model.radius ** 2
        sq = np.sqrt(np.maximum(disc, 0.0))
        tlo, thi = -b - sq, sq - b
        eps = 1e-9 * st.model.radius
        S = self.S
        for _ in range(max_changes):
            if S:
                idx = np.asarray(S)
                k = int(np.argmin(disc[idx]))
                if disc[idx[k]] <= 0.0:          # normal line misses the sphere: released
                    S[k] = S[-1]
                    S.pop()
                    continue
                lam = np.linalg.solve(st.model.compliance[np.ix_(idx, idx)], tlo[idx])
                k = int(np.argmax(lam))
                if lam[k] > 0.0:
                    S[k] = S[-1]
                    S.pop()
                    continue
                z = st.model.compliance[:, idx] @ lam
            else:
                z = np.zeros(len(st.model.positions))
            pen = z - tlo
            pen[(disc <= 0.0) | (z >= thi)] = 0.0
            if S:
                pen[idx] = 0.0
            i = int(np.argmax(pen))
            if pen[i] <= eps or len(S) >= st.model.max_contacts:
                break
            S.append(i)
        if not S:
            return np.zeros(3)
        idx = np.asarray(S)
        self.lam = np.linalg.solve(st.model.compliance[np.ix_(idx, idx)], tlo[idx])
        return -((st.model.areas[idx] * self.lam) @ st.model.normals[idx])


class FemContact:
    def __init__(self, obj, mesh, gf):
        self.system = fem_system(obj)
        self.lu = self.system.factor()
        free = gf.free_ids.astype(np.int64)
        A = gf.vertex_areas.astype(np.float64)
        N = mesh.vertex_normals(gf.level)[free].astype(np.float64)
        Bv = _expand(hat_load_matrix(obj, mesh, gf.level)[:, free]).tocsc()    # (3Nn, 3n)
        Nd = sp.csr_matrix((N.ravel(), (np.arange(3 * len(free)), np.repeat(np.arange(len(free)), 3))),
                           shape=(3 * len(free), len(free)))
        self.Q = (Bv @ Nd @ sp.diags(1.0 / A)).tocsr()[self.system.free_dofs].tocsc()   # (free dofs, n)
        self.N = N

    def step(self, S: np.ndarray, t: np.ndarray) -> np.ndarray:
        """Force (3,) N on the probe for active vertices S and normal targets t (m)."""
        QS = self.Q[:, S]
        Y = self.lu.solve(np.asfortranarray(QS.toarray()))
        mu = np.linalg.solve(QS.T @ Y, -t)
        return mu @ self.N[S]
