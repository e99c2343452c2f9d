"""Probe records → (traction, displacement) pairs, calibrated (paper §5, "Measurement").

Rest and hold are found from each probe's force series (``windows.py``). The steady force
is the mean of the calibrated wrench over the hold; the contacted vertex's
displacement is the tip position over the hold minus at rest; every other vertex's
displacement comes from the range-flow vectors (``flow.py``). Traction p = force / A_j.
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass

import numpy as np

from ..bundle.calibration import calibrate_force
from .flow import FlowMap, build_flow_map, flow_to_vertices
from .windows import probe_windows


@dataclass(frozen=True, eq=False)
class ProbeSample:
    """One probe: vertex id, force (3,) N, tip displacement (3,) m, vertex displacements
    (V_l, 3) m (NaN = unobserved), rest-force noise std (N), hold sample count, and the tip
    displacement's own noise std per component (m, from the position samples' scatter)."""

    probe_id: int
    vertex: int
    force: np.ndarray
    tip: np.ndarray
    u: np.ndarray
    force_noise: float
    n_hold: int
    tip_noise: float = 0.0


def read_probes(bundle, vertices: np.ndarray, faces: np.ndarray, *, skip=(), only=None) -> list:
    """ProbeSamples of every probe not in ``skip`` (ids) and, if given, in ``only`` (ids).

    A probe whose force series shows no rest, push and hold (``windows.probe_windows``) is
    left out; ``preconditions.check_deformation`` names it.

    Raises
    ------
    ValueError
        If a probe's force or position has NaN/inf, or its position log misses the rest or
        the hold found in its force log.
    """
    skip = set(int(s) for s in skip)
    only = None if only is None else set(int(s) for s in only)
    maps: dict[str, FlowMap] = {}
    out = []
    for pr in bundle.deformation.probes:
        if int(pr.probe_id) in skip or (only is not None and int(pr.probe_id) not in only):
            continue
        F = calibrate_force(pr.force_raw, bundle.manifest)
        if not (np.all(np.isfinite(F)) and np.all(np.isfinite(pr.position))):
            raise ValueError(f"probe {pr.probe_id} (vertex {pr.vertex}): force or position has "
                             "NaN/inf; allowed: finite samples (drop the probe from the bundle)")
        ft, pt = np.asarray(pr.force_t), np.asarray(pr.position_t)
        try:
            rest_end, hold_start = probe_windows(ft, F)
        except ValueError:   # left out: check_deformation reported it (a warning, or an error when most are)
            continue
        hold, rest = ft >= hold_start, ft < rest_end
        phold, prest = pt >= hold_start, pt < rest_end
        if hold.sum() < 1 or rest.sum() < 2 or phold.sum() < 1 or prest.sum() < 1:
            raise ValueError(f"probe {pr.probe_id}: series must cover rest (< {rest_end} s) and "
                             f"hold (≥ {hold_start} s)")
        force = F[hold, :3].mean(0)
        noise = float(np.mean(F[rest, :3].std(0)))
        tip = pr.position[phold].mean(0) - pr.position[prest].mean(0)
        tip_noise = float(np.sqrt(np.mean(pr.position[phold].var(0)) / phold.sum()
                                  + np.mean(pr.position[prest].var(0)) / prest.sum()))
        u = np.full((len(vertices), 3), np.nan)
        if pr.flows:
            starts = np.concatenate([np.asarray(f.start, dtype=np.float64) for f in pr.flows])
            disp = np.concatenate([np.asarray(f.displacement, dtype=np.float64) for f in pr.flows])
            key = hashlib.sha1(starts.tobytes()).hexdigest()
            if key not in maps:
                maps[key] = build_flow_map(vertices, faces, starts)
            u = flow_to_vertices(maps[key], disp)
        u[int(pr.vertex)] = tip
        out.append(ProbeSample(int(pr.probe_id), int(pr.vertex), force, tip, u, noise, int(hold.sum()),
                               tip_noise))
    return out
