"""The real-time contract (physcan/realtime.py), checked the same way for every Python renderer:
blocks of 1, 37 and 128 samples give the one-shot output; ``clear`` returns the live state to
the one ``init`` gave and the renderer then repeats its first run exactly; a ``snapshot`` of
the live state replays the rest of a run; the block path allocates no arrays (tracemalloc).
The TypeScript renderers are held to the same contract by viewer/test/realtime.test.ts
(tests/viewer/test_viewer_units.py runs it)."""
from __future__ import annotations

import sys
import tracemalloc
from dataclasses import dataclass, fields, replace
from pathlib import Path

import numpy as np
import pytest

from physcan.contact_texture.render import clear_texture, init_texture, scrape_block, texture_block
from physcan.deformation import kernel as contact_kernel
from physcan.deformation.contact import clear_contact, contact_block, init_contact
from physcan.realtime import restore, snapshot
from physcan.sound import kernel as modal_kernel
from physcan.sound.residual import RATES, clear_residual, init_residual, residual_bands, residual_block, set_residual
from physcan.sound.synth import clear_synth, contact_residual, init_synth, set_gains, synth_block
from physcan.sound.wavetable import clear_wavetable, init_wavetable, make_wavetable, wavetable_block

sys.path.insert(0, str(Path(__file__).parent / "viewer"))
import viewer_models  # noqa: E402

T = 1024                      # samples per run
SIZES = (1, 37, 128)
FS = 44100.0
#: numpy synth: the closed-form block keeps z in complex64, so each block boundary rounds
#: differently (measured: 1.5e-5 of the peak for blocks of 1 over 2,048 samples, 3e-7 for 37;
#: tests/sound's BLOCK_REL is 5e-5); every other renderer is exact.
SYNTH_NUMPY_REL = 5e-5
#: Python objects (slice views, floats) that a block call may create and drop (measured
#: 0.7–2.1 kB); one float64 array of the block's 512 samples would be 4 kB.
ALLOC_BYTES = 3072


@dataclass
class Case:
    name: str
    state: object
    block: object                 # block(state, *inputs, out)
    clear: object
    start: object                 # after init/clear: the contact (gains) where the renderer needs one
    inputs: tuple
    out: np.ndarray               # zeros of the output's shape and dtype
    rel: float = 0.0


def _model():
    return viewer_models.make_model()


def _cases():
    m = _model()
    rng = np.random.default_rng(1)
    snd, tex = m.sound, m.contact_texture
    x = (1e-4 * rng.standard_normal(T)).astype(np.float32)
    g = snd.gains[:, 5].astype(np.float64) * np.exp(1j * rng.uniform(-np.pi, np.pi, len(snd.frequencies)))
    cases = []
    for backend in ("numpy", "c"):
        if backend == "c" and modal_kernel.load_kernel() is None:
            continue
        cases.append(Case(f"synth-{backend}", init_synth(snd, FS, max_block=128, backend=backend), synth_block,
                          clear_synth, lambda st: set_gains(st, g), (x,), np.zeros(T, np.float32),
                          SYNTH_NUMPY_REL if backend == "numpy" else 0.0))
    edges = residual_bands(FS)
    res = replace(snd, residual_edges_hz=edges.astype(np.float32), residual_rates=np.array(RATES, np.float32),
                  residual_envelopes=rng.uniform(0, 1e-3, (len(edges) - 1, len(RATES), len(snd.vertex_ids)))
                  .astype(np.float32))
    coefficients = contact_residual(res, int(res.vertex_ids[0]))
    cases.append(Case("residual", init_residual(res, FS, max_block=128), residual_block, clear_residual,
                      lambda st: set_residual(st, coefficients), (x,), np.zeros(T, np.float32)))
    table = make_wavetable(np.sin(np.arange(2000) * 0.05), FS)
    speed = 0.1 + 0.05 * np.sin(np.linspace(0, 9, T))
    cases.append(Case("wavetable", init_wavetable(table, FS, max_block=128), wavetable_block, clear_wavetable,
                      lambda st: None, (speed,), np.zeros(T, np.float32)))
    st = init_contact(m.deformation, m.mesh, backend="numpy")
    j = 20
    X, N, R = st.model.positions[j], st.model.normals[j], st.model.radius
    tang = np.cross(N, [0.0, 0.0, 1.0])
    tang /= np.linalg.norm(tang)
    s = np.linspace(0, 1, T)[:, None]
    probe = X + (R - 0.004 * np.sin(np.pi * s)) * N + 0.03 * s * tang      # press, slide, lift off
    for backend in ("numpy", "c"):
        if backend == "c" and contact_kernel.load_kernel() is None:
            continue
        cases.append(Case(f"contact-{backend}", init_contact(m.deformation, m.mesh, backend=backend), contact_block,
                          clear_contact, lambda st: None, (probe,), np.zeros((T, 3))))
    faces = m.mesh.level_faces[-1][rng.integers(0, len(m.mesh.level_faces[-1]), T)].astype(np.int64)
    bary = rng.dirichlet([2.0, 2.0, 2.0], T)
    dist = rng.uniform(0, 2e-3, T)
    cases.append(Case("texture", init_texture(tex, 4), texture_block, clear_texture, lambda st: None,
                      (faces, bary, dist), np.zeros(T)))
    face, w = faces[0], bary[0]

    def scrape(st, sp, out):
        return scrape_block(st, face, w, sp, out, sample_rate=FS, normal_force=2.0)
    cases.append(Case("scrape", init_texture(tex, 4), scrape, clear_texture, lambda st: None,
                      (0.3 + 0.2 * np.sin(np.linspace(0, 5, T)),), np.zeros(T)))
    return cases


CASES = _cases()


def _run(c: Case, size: int, lo: int = 0, hi: int = T) -> np.ndarray:
    y = np.full_like(c.out, np.nan)                      # block must overwrite, not add
    for s in range(lo, hi, size):
        e = min(s + size, hi)
        c.block(c.state, *(a[s:e] for a in c.inputs), y[s:e])
    return y[lo:hi]


def _live_equal(a, b) -> bool:
    for f in fields(a):
        u, v = getattr(a, f.name), getattr(b, f.name)
        if isinstance(u, np.ndarray):
            if not np.array_equal(u, v):
                return False
        elif hasattr(u, "__dataclass_fields__"):
            if not _live_equal(u, v):
                return False
        elif hasattr(u, "s"):                             # PortableRng: its four words
            if u.s != v.s:
                return False
        elif u != v:
            return False
    return True


@pytest.mark.parametrize("c", CASES, ids=[c.name for c in CASES])
def test_blocks_equal_one_shot_and_clear_returns_to_init(c):
    c.clear(c.state)
    fresh = snapshot(c.state.live)
    c.start(c.state)
    one = _run(c, T)
    peak = float(np.abs(one).max())
    assert peak > 0, "the run renders something"
    for size in SIZES:
        c.clear(c.state)
        assert _live_equal(c.state.live, fresh), f"clear after a run of blocks of {size} is not the initial state"
        c.start(c.state)
        y = _run(c, size)
        err = float(np.abs(y - one).max())
        assert err <= c.rel * peak, f"blocks of {size} differ from one-shot by {err:.3g} (peak {peak:.3g})"
    c.clear(c.state)
    c.start(c.state)
    assert np.array_equal(_run(c, T), one), "after clear the renderer does not repeat its first run"


@pytest.mark.parametrize("c", CASES, ids=[c.name for c in CASES])
def test_snapshot_of_live_state_replays_the_rest(c):
    c.clear(c.state)
    c.start(c.state)
    _run(c, 64, 0, T // 2)
    saved = snapshot(c.state.live)
    rest = _run(c, 64, T // 2, T)
    restore(c.state.live, saved)
    np.testing.assert_array_equal(_run(c, 64, T // 2, T), rest)


@pytest.mark.parametrize("c", CASES, ids=[c.name for c in CASES])
def test_block_path_allocates_no_arrays(c):
    c.clear(c.state)
    c.start(c.state)
    B = T // 2
    first, second = tuple(a[:B] for a in c.inputs), tuple(a[B:] for a in c.inputs)
    out = c.out[B:]
    c.block(c.state, *first, c.out[:B])                  # warm (first-call caches)
    tracemalloc.start()
    base = tracemalloc.get_traced_memory()[0]
    c.block(c.state, *second, out)
    peak = tracemalloc.get_traced_memory()[1] - base
    tracemalloc.stop()
    assert peak < ALLOC_BYTES, f"{c.name}: {peak} bytes allocated on the block path"
