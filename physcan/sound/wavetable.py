"""Wave-table contact excitation, as in FoleyAutomatic (paper §7 "Rendering", [39]).

A wave-table holds a recorded contact force (N) — e.g. from a contact microphone while
a probe slides at a reference speed v_ref under a reference normal force F_ref with
friction μ_ref (paper §7: "recordings made with a contact microphone at a reference
speed and force ... stored in wave-tables"). At run time it is

- pitch-shifted by linear sample interpolation to the contact speed: the read position
  advances by (v / v_ref)·(fs_table / fs) table samples per output sample, so a feature
  of the surface keeps its spatial period and its pitch follows the speed;
- scaled in volume proportionally to the power lost to friction, P = μ F v, relative to
  the reference power P_ref = μ_ref F_ref v_ref (van den Doel, Kry & Pai, SIGGRAPH 2001).

The table loops. The contract of ``physcan.realtime``: ``state = init_wavetable(table, fs)``,
``wavetable_block(state, speed, out, normal_force=…, friction=…)``, ``clear_wavetable``.
The read position is accumulated sample by sample in float64, unwrapped (exact integer
part up to 2^53 table samples: centuries of audio), so block output equals one-shot output
bit for bit for any block size. Blocks reuse the state's scratch arrays (no allocation) and
never raise: non-finite or negative speeds count as 0 (the contact is at rest).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Table sample rates accepted (Hz): anything a recorder writes.
RATE_RANGE = (1000.0, 384000.0)


@dataclass(frozen=True, eq=False)
class WaveTable:
    """samples (L,) float32, N, the force recorded at the reference; sample_rate Hz;
    reference_speed_m_s m/s; reference_normal_force_n N; reference_friction μ_ref (–)."""

    samples: np.ndarray
    sample_rate: float
    reference_speed_m_s: float = 0.1
    reference_normal_force_n: float = 1.0
    reference_friction: float = 0.3


def make_wavetable(samples, sample_rate: float, *, reference_speed_m_s: float = 0.1,
                   reference_normal_force_n: float = 1.0, reference_friction: float = 0.3) -> WaveTable:
    """A validated ``WaveTable`` from a recording (T,) (force in N, or any unit: the output scales with it).

    Raises
    ------
    ValueError
        An empty or multi-dimensional table, NaN/inf samples, a sample rate outside
        ``RATE_RANGE``, or a non-positive reference speed, force or friction.
    """
    x = np.asarray(samples, dtype=np.float64)
    if x.ndim != 1 or x.size < 2:
        raise ValueError(f"wave-table samples have shape {x.shape}; need a mono recording (L ≥ 2,)")
    if not np.all(np.isfinite(x)):
        raise ValueError("wave-table samples contain NaN or inf")
    if not (np.isfinite(sample_rate) and RATE_RANGE[0] <= sample_rate <= RATE_RANGE[1]):
        raise ValueError(f"wave-table sample_rate={sample_rate!r} Hz; allowed: {RATE_RANGE[0]:g}–"
                         f"{RATE_RANGE[1]:g} Hz (e.g. 44100 or 48000)")
    for name, v in (("reference_speed_m_s", reference_speed_m_s), ("reference_normal_force_n",
                    reference_normal_force_n), ("reference_friction", reference_friction)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{name}={v!r}; must be finite and > 0 (SI units)")
    return WaveTable(x.astype(np.float32), float(sample_rate), float(reference_speed_m_s),
                     float(reference_normal_force_n), float(reference_friction))


def read_wavetable(path, **reference) -> WaveTable:
    """A wave-table from a mono audio file (any that libsndfile reads: WAV PCM or float, FLAC,
    OGG; full scale = 1 N unless the file carries physcan's Pa-per-full-scale tag);
    ``reference`` as in ``make_wavetable``."""
    from .wav import read_rendered_wav
    x, fs, G = read_rendered_wav(path)
    return make_wavetable(x * (G or 1.0), fs, **reference)


@dataclass(frozen=True, eq=False)
class WaveTableArrays:
    """Read-only: table (L+1,) float64 with the first sample repeated at the end; step_per_m_s
    table samples per output sample per m/s; inv_ref_power 1/W; reference_friction μ_ref;
    max_block samples."""

    table: np.ndarray
    step_per_m_s: float
    inv_ref_power: float
    reference_friction: float
    max_block: int


@dataclass(eq=False)
class WaveTableLive:
    """The replayable state: position float64 (table samples, unwrapped)."""

    position: float = 0.0


@dataclass(eq=False)
class WaveTableScratch:
    """Work buffers of ``max_block`` samples: positions (B+1,), index (B,) int64, frac, left,
    right, amplitude (B,) float64."""

    positions: np.ndarray
    index: np.ndarray
    frac: np.ndarray
    left: np.ndarray
    right: np.ndarray
    amplitude: np.ndarray


@dataclass(eq=False)
class WaveTableState:
    """A wave-table player (``physcan.realtime``): model, live and scratch parts."""

    model: WaveTableArrays
    live: WaveTableLive
    scratch: WaveTableScratch


def init_wavetable(table: WaveTable, fs: float = 44100.0, *, max_block: int = 512) -> WaveTableState:
    """A player of ``table`` at output rate ``fs`` (Hz), at the table's start.

    Raises
    ------
    ValueError
        fs not finite and > 0, or max_block < 1.
    """
    if not (np.isfinite(fs) and fs > 0):
        raise ValueError(f"fs={fs!r} Hz; must be finite and > 0")
    if int(max_block) < 1:
        raise ValueError(f"max_block={max_block!r}; must be an integer ≥ 1")
    x = np.asarray(table.samples, np.float64)               # one dtype per ufunc: no cast buffers
    B = int(max_block)
    model = WaveTableArrays(table=np.concatenate([x, x[:1]]),
                            step_per_m_s=table.sample_rate / (fs * table.reference_speed_m_s),
                            inv_ref_power=1.0 / (table.reference_friction * table.reference_normal_force_n
                                                 * table.reference_speed_m_s),
                            reference_friction=table.reference_friction, max_block=B)
    scratch = WaveTableScratch(positions=np.zeros(B + 1), index=np.zeros(B, np.int64), frac=np.zeros(B),
                               left=np.zeros(B), right=np.zeros(B), amplitude=np.zeros(B))
    return WaveTableState(model=model, live=WaveTableLive(), scratch=scratch)


def clear_wavetable(state: WaveTableState) -> None:
    """Rewind the player to the table's start."""
    state.live.position = 0.0


def _chunk(state, speed, out, normal_force, friction):
    m, sc = state.model, state.scratch
    B = len(out)
    L = len(m.table) - 1
    acc, amp = sc.positions[:B + 1], sc.amplitude[:B]
    np.multiply(speed, m.step_per_m_s, out=acc[1:])
    np.fmax(acc[1:], 0.0, out=acc[1:])                      # NaN and negative speeds → at rest
    np.minimum(acc[1:], 1e12, out=acc[1:])                  # inf → a huge but finite step
    np.fmax(acc[1:], 0.0, out=amp)                          # amp ∝ speed (read before accumulating)
    acc[0] = state.live.position
    np.add.accumulate(acc, out=acc)                         # sequential: blocks == one-shot
    pos = acc[1:]
    idx, frac = sc.index[:B], sc.frac[:B]
    np.floor(pos, out=frac)
    np.copyto(idx, frac, casting="unsafe")
    np.subtract(pos, frac, out=frac)
    np.remainder(idx, L, out=idx)
    a, b = sc.left[:B], sc.right[:B]
    np.take(m.table, idx, out=a, mode="clip")   # "raise" would buffer
    idx += 1
    np.take(m.table, idx, out=b, mode="clip")
    np.subtract(b, a, out=b)
    np.multiply(b, frac, out=b)
    np.add(a, b, out=a)
    # P / P_ref = μ F v / (μ_ref F_ref v_ref), v = step / step_per_m_s
    np.multiply(amp, normal_force * friction * m.inv_ref_power / m.step_per_m_s, out=amp)
    np.multiply(a, amp, out=a)
    np.copyto(out, a, casting="unsafe")
    state.live.position = float(acc[B])


def wavetable_block(state: WaveTableState, speed: np.ndarray, out: np.ndarray, *,
                    normal_force: float = 1.0, friction: float | None = None) -> np.ndarray:
    """Advance the player by ``len(out)`` samples, writing the contact force (N) into ``out``.

    Parameters
    ----------
    speed : (B,) float, m/s, sliding speed at each output sample
    out : (B,) float32, N, caller-supplied; overwritten
    normal_force : N, the contact's normal force for this block
    friction : μ at the contact for this block; None: the table's reference μ

    Returns ``out``. Blocks longer than ``max_block`` are processed in chunks; never allocates
    arrays of its own and never raises (see the module docstring).
    """
    fr = state.model.reference_friction if friction is None else friction
    Bm = state.model.max_block
    for s in range(0, len(out), Bm):
        e = min(s + Bm, len(out))
        _chunk(state, speed[s:e], out[s:e], float(normal_force), float(fr))
    return out
