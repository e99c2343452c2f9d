"""The real-time renderer contract, honoured by every renderer in Python and in TypeScript.

Every renderer is three functions over an explicit state object:

``init_<r>(model, …) → state``
    Validates the model once (errors name the field, the value and what is allowed) and
    returns a fresh state with every buffer the renderer will ever use allocated.
``<r>_block(state, input, out) → out``
    Renders ``len(out)`` samples: ``input`` is one block of the renderer's input (an
    excitation, probe positions, a contact path), ``out`` a caller-supplied array that is
    **overwritten** (never added into). It never allocates arrays and never raises: bad
    inputs are clamped and warned once. Rendering a signal in blocks of any size (1, 37,
    128, …) gives the same output as one block over the whole signal.
``clear_<r>(state)``
    Returns the state to the one ``init_<r>`` gave (silence, no contact, the seed's first
    draw), without allocating: afterwards the renderer repeats its first output exactly.

The state is split in three parts, so a run can be replayed, batched and ported:

- **model** — read-only arrays derived from the model at ``init`` (poles, compliances, AR
  reflection coefficients …); never written after ``init``.
- **live** — the minimal replayable state: what the next output depends on beyond the model
  and the input (resonator states, the active contact set and its capacitance inverse, the
  roughness ring and its position). Copying it (``snapshot``) and writing it back
  (``restore``) replays a run from that point.
- **scratch** — work buffers with no meaning between calls.

The renderers (paper section → Python module → TypeScript class):

| renderer | Python | TypeScript |
|---|---|---|
| modal sound §7 | ``sound.synth``: ``init_synth``, ``synth_block``, ``clear_synth`` | ``audio/ModalBank.ts`` |
| sound residual (noise beside the modes; Serra & Smith 1990) | ``sound.residual``: ``init_residual``, ``residual_block``, ``clear_residual`` | — (not played by the viewer yet) |
| wave-table excitation §7 | ``sound.wavetable``: ``init_wavetable``, ``wavetable_block``, ``clear_wavetable`` | — |
| contact force §5 | ``deformation.contact``: ``init_contact``, ``contact_block``, ``clear_contact`` | ``physics/ContactSolver.ts`` |
| contact texture μ_e §6 | ``contact_texture.render``: ``init_texture``, ``texture_block``, ``clear_texture`` | ``physics/TextureRenderer.ts`` |
| scraping excitation §7 | ``contact_texture.render``: ``init_texture``, ``scrape_block``, ``clear_texture`` | ``audio/ScrapeExciter.ts`` |

The one autoregressive roughness process of the contact texture (paper §6, "Rendering"),
shared by the μ_e renderer and the scraping excitation, lives here (``ArRoughness``), as
``viewer/src/physics/ArRoughness.ts`` does for TypeScript.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass, field, fields, is_dataclass

import numpy as np

from physcan.portable_rng import PortableRng

#: AR values generated at the first contact, so the process starts near stationarity.
BURN_IN = 64
#: A jump longer than this many spatial steps Δ restarts the sequence from there.
MAX_VALUES_PER_STEP = 4096


def snapshot(live):
    """A deep copy of a renderer's ``live`` part (arrays copied): pass to ``restore``."""
    return copy.deepcopy(live)


def restore(live, saved) -> None:
    """Write ``saved`` (from ``snapshot``) back into ``live`` in place, keeping its arrays
    (the compiled kernels hold their addresses)."""
    for f in fields(live):
        cur, val = getattr(live, f.name), getattr(saved, f.name)
        if isinstance(cur, np.ndarray):
            np.copyto(cur, val)
        elif is_dataclass(cur):
            restore(cur, val)
        elif isinstance(cur, PortableRng):
            cur.s = list(val.s)
        else:
            setattr(live, f.name, copy.copy(val))


@dataclass(eq=False)
class ArRoughness:
    """The AR roughness μ̃ on the spatial step Δ, advanced by distance (paper §6 "Rendering").

    x(j) = Σ_i a_i x(j−i) + σ ε_j, ε from ``PortableRng(seed)`` (the stream the viewer draws);
    one value per Δ travelled. ``position`` is the contact's position in units of Δ; the value
    at it is the linear interpolation of the two newest values. Live state: ``ring`` (R,)
    past values (R ≥ max(P, 2)), ``head`` its newest slot, ``newest`` the index of the newest
    value, ``position``, ``started`` and the generator's words.
    """

    seed: int
    ring: np.ndarray
    rng: PortableRng = field(default=None)
    head: int = 0
    newest: int = 0
    position: float = 0.0
    started: bool = False

    def __post_init__(self):
        if self.rng is None:
            self.rng = PortableRng(self.seed)

    @classmethod
    def for_order(cls, order: int, seed: int) -> "ArRoughness":
        """A fresh process for AR order ``order`` drawing from ``PortableRng(seed)``."""
        return cls(seed=int(seed), ring=np.zeros(max(int(order), 2)))

    def clear(self) -> None:
        """Back to the fresh process (no values, the seed's first draw next)."""
        self.ring[:] = 0.0
        self.rng = PortableRng(self.seed)
        self.head, self.newest, self.position, self.started = 0, 0, 0.0, False

    def _generate(self, a: np.ndarray, order: int, sigma: float, count: int) -> None:
        ring = self.ring
        R = len(ring)
        for _ in range(count):
            v = sigma * self.rng.normal()
            h = self.head
            for i in range(order):
                v += a[i] * ring[(h - i) % R]
            self.head = (h + 1) % R
            ring[self.head] = v
        self.newest += count

    def advance(self, a: np.ndarray, order: int, sigma: float, steps: float) -> float:
        """Move ``steps`` Δ (≥ 0) with AR coefficients ``a`` (order,) and innovation std
        ``sigma``; return μ̃ at the new position. The first call generates ``BURN_IN`` values."""
        if not self.started:
            self._generate(a, order, sigma, BURN_IN)
            self.newest = 1
            self.started = True
        self.position += steps
        fl = np.floor(self.position)
        need = int(fl) + 1 - self.newest
        if need > MAX_VALUES_PER_STEP:
            self.newest += need - MAX_VALUES_PER_STEP
            need = MAX_VALUES_PER_STEP
        if need > 0:
            self._generate(a, order, sigma, need)
        frac = self.position - fl
        R = len(self.ring)
        return (1.0 - frac) * self.ring[(self.head - 1) % R] + frac * self.ring[self.head]

