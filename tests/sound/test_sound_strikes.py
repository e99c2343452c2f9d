"""Per-strike pulse widths from modal phases, gains over strikes, and the no-mode error."""
from dataclasses import replace

import numpy as np
import pytest
from sound_fixtures import WIDTH_REL

from physcan.bundle.records import PingRecord
from physcan.sound.fit import fit_sound
from physcan.sound.pulse import pulse_transfer
from physcan.sound.strikes import estimate_pulse_widths, strike_gains


def test_pulse_widths_recovered_from_modal_phases():
    rng = np.random.default_rng(4)
    N, R, w0 = 40, 6, 1e-4
    poles = -rng.uniform(5, 80, N) + 2j * np.pi * np.sort(rng.uniform(200, 19000, N))
    a = rng.normal(size=N)
    widths = w0 * (1 + 0.1 * rng.uniform(-1, 1, R))
    c = np.stack([a * pulse_transfer(poles, w, 1e-3) for w in widths])
    c += 1e-3 * np.abs(c).max() * (rng.normal(size=c.shape) + 1j * rng.normal(size=c.shape))
    est, edge = estimate_pulse_widths(c, poles, w0, 0.1, lambda f: np.ones_like(f))
    assert not edge.any()
    assert np.max(np.abs(est / widths - 1)) < WIDTH_REL
    g = strike_gains(c, poles, est, np.zeros(R, int), 1, 1e-3)[:, 0]
    assert np.median(np.abs(20 * np.log10(np.abs(g / a)))) < 0.05


def test_no_mode_above_the_noise_floor_is_a_clear_error(plate_scan):
    _, mesh, _, bundle = plate_scan
    rng = np.random.default_rng(0)
    quiet = tuple(PingRecord(p.ping_id, p.vertex, p.repeat, np.round(1e-3 * rng.normal(size=len(p.audio)) * 32767)
                             / 32767, p.impulse) for p in bundle.sound.pings)
    bg = np.round(1e-3 * rng.normal(size=len(bundle.sound.background)) * 32767) / 32767
    noisy = replace(bundle, sound=replace(bundle.sound, pings=quiet, background=bg))
    with pytest.raises(ValueError, match="noise floor"):
        fit_sound(noisy, mesh)
