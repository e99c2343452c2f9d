"""Offline contact sounds of a behavior model as WAV files: impacts and scrapes (paper §7).

Impact. A striker of mass m (kg) and tip radius R (m) hits the surface at speed v (m/s).
The force pulse is a raised cosine whose area is the impulse J = (1 + e)·m·v (e the
coefficient of restitution) and whose duration is Hertz's contact time of a sphere on an
elastic half-space (Johnson, *Contact Mechanics*, 1985, §11.4):

    τ = 2.87 · (m² / (R · E*² · v))^(1/5),

E* (Pa) the effective contact modulus — the ``hardness``: harder contacts are shorter and
excite higher modes (steel on steel 1e11 Pa: τ ≈ 60 µs; a felt mallet 1e7 Pa: τ ≈ 2 ms).

Scrape. A contact path (T, 4) [t s, x y z m] is resampled at the audio rate, projected on
the finest mesh block by block (``BLOCK`` samples), and drives the contact texture's AR
roughness process by the distance travelled (``scrape_block``): the force fluctuation
|f_n|(μ_e − μ) advances with arc length, so its pitch follows the sliding speed. Gains are
interpolated barycentrically over the triangle under the contact and change only what is
injected from then on (no clicks).

Wave-table scrape (``render_wavetable_scrape``): the same path drives a recorded
excitation pitch-shifted to the sliding speed and scaled by the frictional power
(``wavetable.py``, FoleyAutomatic [39]).

Where: a vertex id of the finest mesh level, or a 3-D point (m) snapped to the closest
point of the finest mesh (triangle + barycentric weights). Any vertex sounds with its own
gain column or the nearest pinged vertex's (``synth.gain_columns``).
"""
from __future__ import annotations

import numpy as np

from ..contact_texture.render import texture_rows
from .synth import contact_gains, gain_columns, init_synth, render_impact, synth_block
from .wav import write_rendered_wav

#: Effective contact modulus E* (Pa) of named hardnesses.
HARDNESS = {"metal": 1e11, "hard": 1e10, "wood": 3e9, "plastic": 1e9, "rubber": 1e7, "felt": 3e6}
#: A point farther than this fraction of the mesh's bounding-box diagonal is "off the mesh".
MAX_POINT_DISTANCE = 0.05
BLOCK = 256


def hertz_contact(speed_m_s: float, hardness, *, striker_mass_kg: float = 0.01,
                  striker_radius_m: float = 0.005, restitution: float = 0.5) -> tuple[float, float]:
    """(impulse J N·s, contact time τ s) of a Hertz impact (module docstring).

    Raises
    ------
    ValueError
        Non-positive speed, mass, radius or modulus; an unknown hardness name; e ∉ [0, 1].
    """
    E = HARDNESS.get(hardness) if isinstance(hardness, str) else hardness
    if E is None:
        raise ValueError(f"hardness={hardness!r}; allowed: a modulus in Pa or one of {sorted(HARDNESS)}")
    for name, v in (("speed_m_s", speed_m_s), ("hardness", E), ("striker_mass_kg", striker_mass_kg),
                    ("striker_radius_m", striker_radius_m)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{name}={v!r}; must be finite and > 0 (SI units)")
    if not 0 <= restitution <= 1:
        raise ValueError(f"restitution={restitution!r}; allowed: 0 … 1")
    tau = 2.87 * (striker_mass_kg ** 2 / (striker_radius_m * float(E) ** 2 * speed_m_s)) ** 0.2
    return (1.0 + restitution) * striker_mass_kg * speed_m_s, tau


def _sound(model):
    if getattr(model, "sound", None) is None:
        raise ValueError(f"model {getattr(model, 'name', '?')!r} has no sound part; "
                         "scan or fit it with sound to render contact sounds")
    return model.sound


def locate_contacts(mesh, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closest points of the finest level to ``points`` (P, 3) m: face vertex ids (P, 3),
    barycentric weights (P, 3) and distances (P,) m."""
    import trimesh
    v, f = mesh.level(-1)
    tm = trimesh.Trimesh(np.asarray(v, np.float64), np.asarray(f, np.int64), process=False)
    closest, dist, tri = trimesh.proximity.closest_point(tm, np.asarray(points, np.float64))
    fv = tm.faces[tri]
    bary = trimesh.triangles.points_to_barycentric(tm.triangles[tri], closest)
    bary = np.clip(bary, 0.0, None)
    return fv, bary / bary.sum(axis=1, keepdims=True), np.asarray(dist)


def resolve_where(mesh, where):
    """A vertex id or a point (3,) m → ``contact_gains`` argument (int, or (ids, bary)).

    Raises
    ------
    ValueError
        A vertex id out of range, or a point farther than ``MAX_POINT_DISTANCE`` × the
        bounding-box diagonal from the mesh.
    """
    v, _ = mesh.level(-1)
    if np.ndim(where) == 0:
        i = int(where)
        if i != where or not 0 <= i < len(v):
            raise ValueError(f"vertex {where!r} out of range; the finest mesh has vertices 0…{len(v) - 1}")
        return i
    p = np.asarray(where, dtype=np.float64).reshape(-1)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise ValueError(f"where={where!r}; allowed: a vertex id or a point (x, y, z) in m")
    fv, bary, dist = locate_contacts(mesh, p[None])
    diag = float(np.linalg.norm(np.ptp(np.asarray(v, np.float64), axis=0)))
    if dist[0] > MAX_POINT_DISTANCE * diag:
        raise ValueError(f"point {p.tolist()} is {dist[0]:.4g} m from the mesh (more than "
                         f"{MAX_POINT_DISTANCE:g} × its {diag:.4g} m diagonal); coordinates are in metres")
    return fv[0], bary[0]


def render_impact_wav(model, where, path, *, speed_m_s: float = 1.0, hardness="hard",
                      fs: float = 44100.0, duration_s: float = 1.5, striker_mass_kg: float = 0.01,
                      striker_radius_m: float = 0.005, fmt: str = "pcm16",
                      residual: bool = True) -> np.ndarray:
    """Strike ``model`` (a BehaviorModel with sound) at ``where`` and write a WAV.

    Parameters
    ----------
    where : int vertex id of the finest level, or (3,) point in m (snapped to the mesh)
    path : output WAV; written atomically, peak at −1 dBFS, the gain Pa/full-scale recorded
        in the file (``wav.py``)
    speed_m_s, hardness, striker_mass_kg, striker_radius_m : the impact (``hertz_contact``)
    residual : also play the model's residual (noise) model when it has one (``residual.py``);
        False plays the modes alone

    Returns
    -------
    (T,) float32 sound pressure, Pa, T = round(duration_s · fs).

    Raises
    ------
    ValueError
        No sound part, a bad vertex/point, bad impact parameters or fs ≤ 2 f_max.
    """
    snd = _sound(model)
    J, tau = hertz_contact(speed_m_s, hardness, striker_mass_kg=striker_mass_kg,
                           striker_radius_m=striker_radius_m)
    at = resolve_where(model.mesh, where)
    y = render_impact(snd, at, impulse_n_s=J, duration_s=duration_s, fs=fs, contact_time_s=tau,
                      columns=gain_columns(snd, model.mesh), residual=residual)
    write_rendered_wav(path, y, fs, fmt=fmt)
    return y


def read_contact_path(path_csv_or_array) -> np.ndarray:
    """(T, 4) [t s, x y z m] from an array or a CSV (comma-separated, optional header line).

    Raises
    ------
    ValueError
        Not (T ≥ 2, 4), non-finite values, or times not strictly increasing.
    """
    if isinstance(path_csv_or_array, (str, bytes)) or hasattr(path_csv_or_array, "__fspath__"):
        try:
            a = np.loadtxt(path_csv_or_array, delimiter=",", ndmin=2)
        except ValueError:
            a = np.loadtxt(path_csv_or_array, delimiter=",", ndmin=2, skiprows=1)
    else:
        a = np.asarray(path_csv_or_array, dtype=np.float64)
    if a.ndim != 2 or a.shape[1] != 4 or len(a) < 2:
        raise ValueError(f"contact path has shape {a.shape}; need (T ≥ 2, 4) columns t, x, y, z (s, m)")
    if not np.all(np.isfinite(a)):
        raise ValueError("contact path contains NaN or inf")
    if np.any(np.diff(a[:, 0]) <= 0):
        raise ValueError("contact path times (column 0, s) must be strictly increasing")
    return a


def _contact_track(model, path_csv_or_array, fs, tail_s):
    """A contact path at the audio rate: (n_contact, T total samples, speed (n_contact,) m/s,
    block starts (nb,), face vertex ids (nb, 3) and barycentric weights (nb, 3) per block)."""
    a = read_contact_path(path_csv_or_array)
    if not (np.isfinite(tail_s) and tail_s >= 0):
        raise ValueError(f"tail_s={tail_s!r} s; must be ≥ 0")
    n_contact = int(np.floor((a[-1, 0] - a[0, 0]) * fs)) + 1
    T = n_contact + int(round(tail_s * fs))
    t = a[0, 0] + np.arange(n_contact) / fs
    pos = np.stack([np.interp(t, a[:, 0], a[:, k]) for k in (1, 2, 3)], axis=1)
    step = np.linalg.norm(np.diff(pos, axis=0, prepend=pos[:1]), axis=1)
    speed = step * fs                                          # m/s per audio sample
    starts = np.arange(0, n_contact, BLOCK)
    centres = pos[np.minimum(starts + BLOCK // 2, n_contact - 1)]
    fv, bary, dist = locate_contacts(model.mesh, centres)
    v, _ = model.mesh.level(-1)
    diag = float(np.linalg.norm(np.ptp(np.asarray(v, np.float64), axis=0)))
    if np.any(dist > MAX_POINT_DISTANCE * diag):
        k = int(np.argmax(dist))
        raise ValueError(f"contact path point {centres[k].tolist()} is {dist[k]:.4g} m from the mesh "
                         f"(> {MAX_POINT_DISTANCE:g} × diagonal {diag:.4g} m); coordinates are in metres")
    return n_contact, T, speed, starts, fv, bary


def _scrape(model, track, fs: float, excite) -> np.ndarray:
    """The one scrape loop: per contact block of ``track`` (``_contact_track``) the gains
    interpolated over the triangle under the contact and ``excite(b, s, e, force)`` writing
    the tangential force (e − s,) N into ``force``; then the ringing tail. (T,) float32 Pa."""
    snd = _sound(model)
    n_contact, T, speed, starts, fv, bary = track
    cols = gain_columns(snd, model.mesh)
    state = init_synth(snd, fs, max_block=BLOCK)
    out = np.zeros(T, np.float32)
    force = np.zeros(BLOCK, np.float64)
    x = np.zeros(BLOCK, np.float32)
    for b, s in enumerate(starts):
        e = min(s + BLOCK, n_contact)
        g = contact_gains(snd, (fv[b], bary[b]), columns=cols)
        excite(b, s, e, force[:e - s])
        np.divide(force[:e - s], fs, out=x[:e - s], casting="unsafe")          # N → N·s per sample
        synth_block(state, x[:e - s], out[s:e], gains=g)
    if T > n_contact:
        synth_block(state, None, out[n_contact:])
    return out


def render_scrape_wav(model, path_csv_or_array, path, *, normal_force: float = 1.0,
                      fs: float = 44100.0, tail_s: float = 0.5, seed: int = 0,
                      fmt: str = "pcm16") -> np.ndarray:
    """Scrape ``model`` along a contact path and write a WAV (module docstring).

    Parameters
    ----------
    path_csv_or_array : (T, 4) [t, x, y, z] (s, m), or a CSV of those columns; points are
        snapped to the mesh, so a path slightly above or inside the surface works
    normal_force : N, the contact's normal force
    tail_s : s of ringing rendered after the contact ends
    seed : the roughness process's seed (same seed ⇒ identical output)

    Returns
    -------
    (T_a,) float32 sound pressure, Pa: the path's duration plus ``tail_s`` at ``fs``.

    Raises
    ------
    ValueError
        No sound or contact-texture part, a bad path, a path point off the mesh, or
        normal_force ≤ 0.
    """
    from ..contact_texture.render import init_texture, scrape_block
    _sound(model)
    if getattr(model, "contact_texture", None) is None:
        raise ValueError(f"model {model.name!r} has no contact texture; a scrape needs its roughness")
    if not (np.isfinite(normal_force) and normal_force > 0):
        raise ValueError(f"normal_force={normal_force!r} N; must be > 0")
    track = _contact_track(model, path_csv_or_array, fs, tail_s)
    speed, fv, bary = track[2], track[4], track[5]
    tex = model.contact_texture
    tex_vid = np.asarray(tex.vertex_ids, np.int64)[texture_rows(tex, model.mesh)]   # finest vertex → its model's id
    ts = init_texture(tex, seed)

    def excite(b, s, e, force):
        scrape_block(ts, tex_vid[fv[b]], bary[b], speed[s:e], force, sample_rate=fs, normal_force=normal_force)
    out = _scrape(model, track, fs, excite)
    write_rendered_wav(path, out, fs, fmt=fmt)
    return out


def render_wavetable_scrape(model, path_csv_or_array, path, table, *, normal_force: float = 1.0,
                            fs: float = 44100.0, tail_s: float = 0.5, fmt: str = "pcm16") -> np.ndarray:
    """Scrape ``model`` along a contact path with a recorded wave-table excitation, write a WAV.

    The table (``wavetable.py``, FoleyAutomatic [39]) is pitch-shifted by linear
    interpolation to the contact speed and scaled by the frictional power μ F v relative to
    its reference; μ is the contact texture's, interpolated over the triangle under the
    contact (the table's reference μ when the model has no contact texture). Gains are
    interpolated barycentrically per ``BLOCK`` samples, as for ``render_scrape_wav`` (the
    same loop, another exciter).

    ``table`` is a ``WaveTable`` (``make_wavetable`` / ``read_wavetable``); the path, the WAV
    written, ``normal_force`` (N), ``tail_s`` and the returned (T_a,) float32 pressure (Pa) are
    as for ``render_scrape_wav``. Raises ValueError as that does (a contact texture is optional
    here), and for a table that is not a ``WaveTable`` or fs ≤ 2 f_max.
    """
    from .wavetable import WaveTable, init_wavetable, wavetable_block
    _sound(model)
    if not isinstance(table, WaveTable):
        raise ValueError(f"table={type(table).__name__}; need a WaveTable (make_wavetable or read_wavetable)")
    if not (np.isfinite(normal_force) and normal_force > 0):
        raise ValueError(f"normal_force={normal_force!r} N; must be > 0")
    track = _contact_track(model, path_csv_or_array, fs, tail_s)
    speed, fv, bary = track[2], track[4], track[5]
    tex = getattr(model, "contact_texture", None)
    mu_at = None
    if tex is not None:
        mu_v = np.asarray(tex.mu, np.float64)[texture_rows(tex, model.mesh)]   # finest vertex → μ
        mu_at = np.sum(mu_v[fv] * bary, axis=1)
    player = init_wavetable(table, fs, max_block=BLOCK)

    def excite(b, s, e, force):
        wavetable_block(player, speed[s:e], force, normal_force=normal_force,
                        friction=None if mu_at is None else float(mu_at[b]))
    out = _scrape(model, track, fs, excite)
    write_rendered_wav(path, out, fs, fmt=fmt)
    return out
