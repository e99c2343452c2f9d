"""Ping plans (paper §7 "Measurement"): which vertices the solenoid strikes and how, from the
mesh alone.

A plan is JSON-serialisable data: what a pinger executes (``physcan.rig.Pinger``; the virtual
facility's ``VirtualPinger`` or a real rig) and what the bundle's manifest records under
``plan.sound``. Nothing here reads an object's truth.
"""
from __future__ import annotations

import numpy as np

from physcan.geometry.model import MultiresMesh

#: The ping options and their defaults (SI units: Hz, s, dB, N·s); a plan carries all of them.
PING_DEFAULTS = {"sample_rate": 44100.0, "duration_s": 0.5, "snr_db": 40.0, "pulse_width_s": 1e-4,
             "impulse_n_s": 1e-3, "trigger_s": 0.01, "hum_hz": 50.0, "f_max": 20000.0,
             "max_modes": 60, "boundary": None, "width_jitter": 0.1, "impulse_jitter": 0.03}


def plan_pings(mesh: MultiresMesh, *, seed: int = 0, level: int = 0, repeats: int = 3,
               holdout_fraction: float = 0.1, **options) -> dict:
    """Which vertices to ping and how (JSON-serialisable; ``manifest["plan"]["sound"]``).

    Parameters
    ----------
    mesh : MultiresMesh; level : mesh level whose vertices are pinged
    repeats : strikes per vertex (≥ 1); holdout_fraction : in [0, 1), share of vertices the
        fit skips and ``validate_sound`` predicts
    options : any of sample_rate (Hz), duration_s, snr_db, pulse_width_s, impulse_n_s (N·s),
        trigger_s, hum_hz (50/60), f_max (Hz), max_modes, boundary, width_jitter, impulse_jitter

    Raises
    ------
    ValueError
        On a level outside the mesh, repeats < 1, a bad holdout fraction or unknown option.
    """
    if not -mesh.levels <= level < mesh.levels:
        raise ValueError(f"level={level!r}; the mesh has levels 0…{mesh.levels - 1}")
    if int(repeats) < 1:
        raise ValueError(f"repeats={repeats!r}; must be ≥ 1")
    if not 0.0 <= holdout_fraction < 1.0:
        raise ValueError(f"holdout_fraction={holdout_fraction!r}; allowed: [0, 1)")
    unknown = set(options) - set(PING_DEFAULTS)
    if unknown:
        raise ValueError(f"unknown ping option(s) {sorted(unknown)}; allowed: {sorted(PING_DEFAULTS)}")
    opts = {**PING_DEFAULTS, **options}
    if not opts["sample_rate"] >= 8000.0:
        raise ValueError(f"sample_rate={opts['sample_rate']!r} Hz; must be ≥ 8000 Hz (44100 or 48000 typical)")
    n = mesh.level_vertex_counts[level]
    rng = np.random.default_rng(seed)
    n_hold = int(round(holdout_fraction * n)) if n > 1 else 0
    hold = sorted(int(v) for v in rng.choice(n, size=n_hold, replace=False)) if n_hold else []
    return {"level": int(level % mesh.levels), "vertices": list(range(n)), "repeats": int(repeats),
            "holdout": hold, "seed": int(seed), **{k: v for k, v in opts.items()}}
