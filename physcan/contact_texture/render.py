"""Real-time contact texture rendering: μ_e at a moving contact point (paper §6, "Rendering").

The real-time contract of ``physcan.realtime``: ``init_texture(model, seed)`` validates the
model once and returns a ``TextureState``; ``texture_block(state, face_vertex_ids, bary,
distance_m, out)`` writes μ_e for a block of contact samples (``step_texture`` is one sample);
``scrape_block(state, face_vertex_ids, bary, speed, out)`` writes the scraping force at the
audio rate from the same process; ``clear_texture(state)`` returns to the fresh state. The
vertex models of the contact triangle are mixed with the barycentric weights in the
reflection-coefficient domain (any convex combination of |k| < 1 is a stable filter), then
converted to AR coefficients by the step-up recursion; the one AR process
(``realtime.ArRoughness``) runs on the spatial step Δ, advanced by the distance travelled,
and μ_e = μ + μ̃ with μ̃ interpolated at the exact position.

After ``init_texture`` nothing throws: bad barycentric weights are clamped, unknown vertex ids
use vertex row 0, negative or NaN distances count as 0 — each warned once. Innovations are
drawn from ``PortableRng(seed)``, so output depends only on the seed and the sequence of
positions, never on how the calls were blocked.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from physcan.meshops import nearest_source
from physcan.realtime import ArRoughness


@dataclass(frozen=True, eq=False)
class TextureArrays:
    """Read-only model arrays (float64): mu (K,), reflection (K, P), sigma (K,); row
    (max id + 1,) vertex id → row (−1: none); step Δ m."""

    mu: np.ndarray
    reflection: np.ndarray
    sigma: np.ndarray
    row: np.ndarray
    step: float


@dataclass(eq=False)
class TextureScratch:
    """Per-contact work: the mixed reflection coefficients (P,), AR coefficients (P,) and the
    step-up recursion's temporary (P,); the warnings already given."""

    reflection: np.ndarray
    ar: np.ndarray
    tmp: np.ndarray
    warned: set = field(default_factory=set)


@dataclass(eq=False)
class TextureState:
    """model: ``TextureArrays``; live: the ``ArRoughness`` process (the replayable state);
    scratch: ``TextureScratch``."""

    model: TextureArrays
    live: ArRoughness
    scratch: TextureScratch


def texture_rows(texture, mesh) -> np.ndarray:
    """(V,) int64: the row of ``texture`` (a ContactTextureModel) each finest-level vertex of
    ``mesh`` uses — its own when it has a model, else the nearest vertex that has one along
    the mesh's edges (``meshops.nearest_source``), row 0 where none is reachable. The rule of
    every renderer that looks texture up per mesh vertex (sound scrapes, the viewer)."""
    v, f = mesh.level(-1)
    near = nearest_source(np.asarray(f), len(v), np.asarray(texture.vertex_ids, np.int64))
    return np.maximum(near, 0)


def init_texture(model, seed: int) -> TextureState:
    """Validate ``model`` (a ContactTexture) and return a fresh state seeded by ``seed``.

    Raises
    ------
    ValueError
        Mismatched shapes, non-finite values, |reflection| ≥ 1, μ < 0, σ < 0 or Δ ≤ 0.
    """
    ids = np.asarray(model.vertex_ids, dtype=np.int64).ravel()
    mu = np.asarray(model.mu, dtype=np.float64).ravel()
    refl = np.asarray(model.reflection, dtype=np.float64)
    sigma = np.asarray(model.sigma, dtype=np.float64).ravel()
    K = len(ids)
    if K == 0:
        raise ValueError("contact texture model has no vertices")
    if refl.ndim != 2 or refl.shape[0] != K or len(mu) != K or len(sigma) != K:
        raise ValueError(f"contact texture arrays disagree: vertex_ids ({K},), mu {mu.shape}, "
                         f"reflection {refl.shape}, sigma {sigma.shape}; need (K,), (K,), (K, P), (K,)")
    for name, arr in (("mu", mu), ("reflection", refl), ("sigma", sigma)):
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"contact texture {name} contains NaN or inf")
    if np.any(np.abs(refl) >= 1):
        raise ValueError(f"reflection coefficients must stay in (−1, 1); max |k| = "
                         f"{np.abs(refl).max():.6g} (an unstable AR filter)")
    if np.any(mu < 0) or np.any(sigma < 0):
        raise ValueError("contact texture mu and sigma must be ≥ 0")
    if not (np.isfinite(model.step) and model.step > 0):
        raise ValueError(f"contact texture step={model.step!r} m; must be > 0")
    if ids.min() < 0:
        raise ValueError("contact texture vertex_ids must be ≥ 0")
    row = np.full(ids.max() + 1, -1, dtype=np.int64)
    row[ids] = np.arange(K)
    P = refl.shape[1]
    # PortableRng, not numpy's Generator: the TypeScript viewer draws the identical stream
    return TextureState(model=TextureArrays(mu=mu, reflection=refl, sigma=sigma, row=row, step=float(model.step)),
                        live=ArRoughness.for_order(P, seed),
                        scratch=TextureScratch(reflection=np.zeros(P), ar=np.zeros(P), tmp=np.zeros(P)))


def clear_texture(state: TextureState) -> None:
    """Back to the state ``init_texture`` gave: no contact yet, the seed's first draw next."""
    state.live.clear()


def _warn(state, key, msg):
    if key not in state.scratch.warned:
        state.scratch.warned.add(key)
        warnings.warn(msg, RuntimeWarning, stacklevel=3)


def _contact(state, face_vertex_ids, bary) -> tuple[float, float, int]:
    """Mix the three vertex models into state.scratch.ar (AR form); returns (mu, sigma, order P)."""
    m, sc = state.model, state.scratch
    w0, w1, w2 = float(bary[0]), float(bary[1]), float(bary[2])
    if not (w0 >= 0 and w1 >= 0 and w2 >= 0) or not (w0 + w1 + w2 > 0):
        _warn(state, "bary", "barycentric weights outside the triangle: clamped")
        w0 = w0 if w0 > 0 else 0.0
        w1 = w1 if w1 > 0 else 0.0
        w2 = w2 if w2 > 0 else 0.0
        if not w0 + w1 + w2 > 0:
            w0 = w1 = w2 = 1.0
    tot = w0 + w1 + w2
    rows = []
    for vid in (face_vertex_ids[0], face_vertex_ids[1], face_vertex_ids[2]):
        vid = int(vid)
        r = m.row[vid] if 0 <= vid < len(m.row) else -1
        if r < 0:
            _warn(state, "vid", f"vertex id {vid} not in the contact texture model: using row 0")
            r = 0
        rows.append(r)
    k, a, tmp, refl = sc.reflection, sc.ar, sc.tmp, m.reflection
    P = len(k)
    for i in range(P):
        k[i] = (w0 * refl[rows[0], i] + w1 * refl[rows[1], i] + w2 * refl[rows[2], i]) / tot
    # step-up recursion into a (α form, A(z) = 1 + Σ α_i z^-i), then a_i = −α_i
    for j in range(P):
        kj = k[j]
        for i in range(j):
            tmp[i] = a[i] + kj * a[j - 1 - i]
        for i in range(j):
            a[i] = tmp[i]
        a[j] = kj
    for i in range(P):
        a[i] = -a[i]
    mu = (w0 * m.mu[rows[0]] + w1 * m.mu[rows[1]] + w2 * m.mu[rows[2]]) / tot
    sg = (w0 * m.sigma[rows[0]] + w1 * m.sigma[rows[1]] + w2 * m.sigma[rows[2]]) / tot
    return mu, sg, P


def _steps(state, distance_m) -> float:
    """Distance (m) → spatial steps Δ; negative or NaN counts as 0 (warned once)."""
    d = float(distance_m)
    if not d >= 0:
        _warn(state, "dist", "negative or NaN distance: counted as 0")
        d = 0.0
    return d / state.model.step


def step_texture(state: TextureState, face_vertex_ids, bary, distance_m: float) -> float:
    """Advance by ``distance_m`` (m, ≥ 0) along the surface at the contact point given by
    ``face_vertex_ids`` (3,) and ``bary`` (3,); return μ_e (dimensionless, ≥ 0)."""
    mu, sigma, P = _contact(state, face_vertex_ids, bary)
    mu_e = mu + state.live.advance(state.scratch.ar, P, sigma, _steps(state, distance_m))
    return mu_e if mu_e > 0.0 else 0.0


def texture_block(state: TextureState, face_vertex_ids, bary, distance_m, out: np.ndarray) -> np.ndarray:
    """μ_e for T contact samples into ``out`` (T,) (overwritten; returned): face_vertex_ids
    (T, 3), bary (T, 3), distance_m (T,) m travelled before each sample. Equal to T calls of
    ``step_texture``, however the samples are blocked."""
    for t in range(len(out)):
        out[t] = step_texture(state, face_vertex_ids[t], bary[t], distance_m[t])
    return out


def friction_force(mu_e: float, normal_force_vec, velocity, out=None) -> np.ndarray:
    """Coulomb friction force (3,) N = −μ_e |f_n| û, û the unit tangential velocity (velocity
    (3,) m/s minus its part along the normal force (3,) N); zero when not sliding."""
    out = np.zeros(3) if out is None else out
    fn = np.asarray(normal_force_vec, dtype=np.float64)
    v = np.asarray(velocity, dtype=np.float64)
    fmag = float(np.sqrt(fn @ fn))
    if not fmag > 0:
        out[:] = 0.0
        return out
    vt = v - (v @ fn) / (fmag * fmag) * fn
    vmag = float(np.sqrt(vt @ vt))
    if not vmag > 1e-9:
        out[:] = 0.0
        return out
    out[:] = (-max(float(mu_e), 0.0) * fmag / vmag) * vt
    return out


def scrape_block(state: TextureState, face_vertex_ids, bary, speed, out: np.ndarray, *,
                 sample_rate: float = 44100.0, normal_force: float = 1.0) -> np.ndarray:
    """Tangential force fluctuation for the scraping sound (paper §7) into ``out`` (B,) N
    (overwritten; returned): f(t) = |f_n| (μ_e(t) − μ) at the audio rate, the contact
    (``face_vertex_ids`` (3,), ``bary`` (3,)) fixed for the block, ``speed`` (B,) m/s. Advances
    the one roughness process exactly as B calls of ``step_texture`` with distance
    speed / sample_rate would."""
    mu, sigma, P = _contact(state, face_vertex_ids, bary)
    ar, live, step = state.scratch.ar, state.live, state.model.step
    for t in range(len(out)):
        v = float(speed[t])
        mu_e = mu + live.advance(ar, P, sigma, (v if v >= 0 else 0.0) / sample_rate / step)
        out[t] = normal_force * ((mu_e if mu_e > 0.0 else 0.0) - mu)
    return out
