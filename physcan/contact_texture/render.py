"""Real-time contact texture rendering: μ_e at a moving contact point (paper §6, "Rendering").

Contract (init → state, step(state, …) → value, as in JAX-MD / scipy.signal streaming):
``init_texture(model, seed)`` validates the model once and returns a ``TextureState``;
``step_texture(state, face_vertex_ids, bary, distance_m)`` advances it and returns μ_e. The
vertex models of the contact triangle are mixed with the barycentric weights in the
reflection-coefficient domain (any convex combination of |k| < 1 is a stable filter), then
converted to AR coefficients by the step-up recursion. The AR process runs on the spatial
step Δ: the distance travelled over Δ says how many new values to generate, and the last two
values are interpolated linearly to give μ̃ at the exact position; μ_e = μ + μ̃.

After ``init_texture`` nothing throws: bad barycentric weights are clamped, unknown vertex ids
use vertex row 0, negative or NaN distances count as 0 — each warned once. Noise comes from a
pre-drawn buffer refilled from the seeded generator, so output depends only on the seed and
the sequence of positions, never on how the calls were blocked.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from physcan.meshops import nearest_source
from physcan.portable_rng import PortableRng

MAX_VALUES_PER_STEP = 4096   # a jump longer than this many Δ restarts the sequence from there
BURN_IN = 64                 # values generated at the first contact (stationary start)


@dataclass(eq=False)
class TextureState:
    """Mutable renderer state. Model arrays (float64): mu (K,), refl (K, P), sigma (K,),
    row (max id + 1,) vertex id → row; step Δ m. Process: ring (R,) past μ̃ values, head index,
    n_gen index of the newest value, pos position in units of Δ; rng the portable generator; scratch."""

    mu: np.ndarray
    refl: np.ndarray
    sigma: np.ndarray
    row: np.ndarray
    step: float
    rng: PortableRng
    ring: np.ndarray
    head: int = 0
    n_gen: int = 0
    pos: float = 0.0
    started: bool = False
    k: np.ndarray = field(default=None)
    a: np.ndarray = field(default=None)
    tmp: np.ndarray = field(default=None)
    warned: set = field(default_factory=set)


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
    return TextureState(mu=mu, refl=refl, sigma=sigma, row=row, step=float(model.step),
                        rng=PortableRng(seed), ring=np.zeros(max(P, 2)), k=np.zeros(P),
                        a=np.zeros(P), tmp=np.zeros(P))


def _warn(state, key, msg):
    if key not in state.warned:
        state.warned.add(key)
        warnings.warn(msg, RuntimeWarning, stacklevel=3)


def _contact(state, face_vertex_ids, bary) -> tuple[float, float, int]:
    """Mix the three vertex models into state.a (AR form); returns (mu, sigma, order P)."""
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
        r = state.row[vid] if 0 <= vid < len(state.row) else -1
        if r < 0:
            _warn(state, "vid", f"vertex id {vid} not in the contact texture model: using row 0")
            r = 0
        rows.append(r)
    k, a, tmp = state.k, state.a, state.tmp
    P = len(k)
    for i in range(P):
        k[i] = (w0 * state.refl[rows[0], i] + w1 * state.refl[rows[1], i]
                + w2 * state.refl[rows[2], i]) / tot
    # step-up recursion into a (α form, A(z) = 1 + Σ α_i z^-i), then a_i = −α_i
    for m in range(P):
        km = k[m]
        for i in range(m):
            tmp[i] = a[i] + km * a[m - 1 - i]
        for i in range(m):
            a[i] = tmp[i]
        a[m] = km
    for i in range(P):
        a[i] = -a[i]
    mu = (w0 * state.mu[rows[0]] + w1 * state.mu[rows[1]] + w2 * state.mu[rows[2]]) / tot
    sg = (w0 * state.sigma[rows[0]] + w1 * state.sigma[rows[1]] + w2 * state.sigma[rows[2]]) / tot
    return mu, sg, P


def _generate(state, sigma: float, P: int, count: int) -> None:
    """Append ``count`` AR values to the ring."""
    ring, a = state.ring, state.a
    R = len(ring)
    for _ in range(count):
        v = sigma * state.rng.normal()
        h = state.head
        for i in range(P):
            v += a[i] * ring[(h - i) % R]
        state.head = (h + 1) % R
        ring[state.head] = v
    state.n_gen += count


def step_texture(state: TextureState, face_vertex_ids, bary, distance_m: float) -> float:
    """Advance by ``distance_m`` (m, ≥ 0) along the surface at the contact point given by
    ``face_vertex_ids`` (3,) and ``bary`` (3,); return μ_e (dimensionless, ≥ 0)."""
    mu, sigma, P = _contact(state, face_vertex_ids, bary)
    if not state.started:
        _generate(state, sigma, P, BURN_IN)
        state.n_gen = 1
        state.started = True
    d = float(distance_m)
    if not d >= 0:   # NaN or negative
        _warn(state, "dist", "negative or NaN distance: counted as 0")
        d = 0.0
    state.pos += d / state.step
    need = int(np.floor(state.pos)) + 1 - state.n_gen
    if need > MAX_VALUES_PER_STEP:
        state.n_gen += need - MAX_VALUES_PER_STEP
        need = MAX_VALUES_PER_STEP
    if need > 0:
        _generate(state, sigma, P, need)
    frac = state.pos - np.floor(state.pos)
    R = len(state.ring)
    last, prev = state.ring[state.head], state.ring[(state.head - 1) % R]
    mu_e = mu + (1.0 - frac) * prev + frac * last
    return mu_e if mu_e > 0.0 else 0.0


def render_texture_path(state: TextureState, face_vertex_ids, bary, distance_m, out=None) -> np.ndarray:
    """Block form of ``step_texture`` over T contact samples: face_vertex_ids (T, 3),
    bary (T, 3), distance_m (T,) m → μ_e (T,). Equal to T single steps."""
    fv = np.asarray(face_vertex_ids)
    b = np.asarray(bary, dtype=np.float64)
    d = np.asarray(distance_m, dtype=np.float64).ravel()
    out = np.empty(len(d)) if out is None else out
    for t in range(len(d)):
        out[t] = step_texture(state, fv[t], b[t], d[t])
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


def scrape_excitation(state: TextureState, face_vertex_ids, bary, speed, n_samples: int, *,
                      sample_rate: float = 44100.0, normal_force: float = 1.0) -> np.ndarray:
    """Tangential force fluctuation (n_samples,) N for the scraping sound (paper §7):
    f(t) = |f_n| (μ_e(t) − μ) at the audio rate, the contact fixed for the block, ``speed``
    m/s scalar or (n_samples,). Advances ``state`` exactly as n_samples steps of
    ``step_texture`` with distance speed / sample_rate would."""
    n = int(n_samples)
    sp_ = np.broadcast_to(np.asarray(speed, dtype=np.float64), (n,))
    d = np.where(sp_ >= 0, sp_, 0.0) / sample_rate
    mu, sigma, P = _contact(state, face_vertex_ids, bary)
    if not state.started:
        _generate(state, sigma, P, BURN_IN)
        state.n_gen = 1
        state.started = True
    cum = np.cumsum(np.concatenate([[state.pos], d / state.step]))[1:]
    out = np.empty(n)
    R = len(state.ring)
    vals = np.empty(2)
    start = 0
    while start < n:   # chunks so the AR values needed fit in one array
        j = np.floor(cum[start:]).astype(np.int64)
        lim = np.searchsorted(j, state.n_gen - 1 + MAX_VALUES_PER_STEP, side="left")
        stop = start + max(int(lim), 1)
        jj = j[: stop - start]
        base = state.n_gen - 1
        total = int(jj[-1]) + 1 - state.n_gen
        vals = np.empty(2 + max(total, 0))
        vals[0], vals[1] = state.ring[(state.head - 1) % R], state.ring[state.head]
        for i in range(max(total, 0)):
            _generate(state, sigma, P, 1)
            vals[2 + i] = state.ring[state.head]
        c = cum[start:stop]
        frac = c - np.floor(c)
        mu_e = mu + (1.0 - frac) * vals[jj - base] + frac * vals[jj - base + 1]
        out[start:stop] = normal_force * (np.maximum(mu_e, 0.0) - mu)
        state.pos = float(c[-1])
        start = stop
    return out
