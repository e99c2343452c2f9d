"""Which rounding step of a rub's samples moves the contact-texture fit: force or position.

For each bundle given (its rubs on finer grids than format 1.1 writes, e.g. a scan made
before the 1.1 rub steps: positions 0.1 µm, forces 1e-5), every rub is re-rounded on a
(force step, position step) pair, one varied at a time, and fitted per rubbed vertex
(``analyze_rub`` + ``fit_vertex``, no mesh needed); μ and σ are compared with the fit of
the records as stored. Also the compact samples' size in bytes for each pair.

    python benchmarks/bundle_size/rub_rounding.py /tmp/e1314/pot.bundle /tmp/demo_check2/tiger.bundle

Prints one line per pair and writes benchmarks/results/bundle_rub_rounding.json.
"""
from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from record import write_result  # noqa: E402

from physcan.bundle import read_bundle  # noqa: E402
from physcan.bundle.compact import RUB_SAMPLES, encode_compact  # noqa: E402
from physcan.contact_texture.fit import analyze_rub, fit_vertex, holdout_ids  # noqa: E402

PAIRS = [(1e-4, None), (1e-4, 2e-7), (1e-4, 5e-7), (1e-4, 1e-6), (1e-5, 1e-6)]   # (force, position); None: as stored


def _round(x, step):
    return x if step is None else np.rint(np.asarray(x) / step) * step


def fit_on_grid(rubs, manifest, fstep, pstep):
    """({vertex: (mu, sigma)}, compact bytes of the samples) with forces on ``fstep`` and
    positions on ``pstep`` (None: as stored)."""
    steps, delta = RUB_SAMPLES
    by, size = {}, 0
    for r in rubs:
        force = np.concatenate([_round(r.force_raw[:, :3], fstep), r.force_raw[:, 3:]], axis=1)
        rr = dataclasses.replace(r, position=_round(r.position, pstep), force_raw=force)
        st = list(steps)
        st[1:4], st[4:7] = [pstep or 1e-7] * 3, [fstep or 1e-5] * 3
        size += len(encode_compact(np.column_stack([r.t, r.position, r.force_raw, r.stroke]), st, delta))
        try:
            e = analyze_rub(rr, manifest, mesh_normal=None)
        except ValueError:
            continue
        by.setdefault(e.vertex, []).append(e)
    return {v: (f.mu, f.sigma) for v in sorted(by) for f in [fit_vertex(by[v])]}, size


def main() -> None:
    result = {"pairs": [list(p) for p in PAIRS], "bundles": {}}
    for path in sys.argv[1:]:
        b = read_bundle(path)
        hold = holdout_ids(b.manifest)
        rubs = [r for r in b.contact_texture.rubs if int(r.rub_id) not in hold]
        ref, _ = fit_on_grid(rubs, b.manifest, None, None)
        ids = sorted(ref)
        mu0, s0 = (np.array([ref[v][k] for v in ids]) for k in (0, 1))
        rows = {}
        for fstep, pstep in PAIRS:
            got, size = fit_on_grid(rubs, b.manifest, fstep, pstep)
            mu, s = (np.array([got[v][k] for v in ids]) for k in (0, 1))
            d = np.abs(s - s0)
            key = f"force {fstep:g} position {pstep or 1e-7:g}"
            rows[key] = {"samples_bytes": size, "sigma_max_abs": float(d.max()),
                         "sigma_vertices_moved_over_1e-4": int(np.sum(d > 1e-4)),
                         "sigma_max_abs_where_at_floor": float(d[s0 < 1e-6].max()) if np.any(s0 < 1e-6) else 0.0,
                         "mu_max_rel": float(np.max(np.abs(mu - mu0) / np.abs(mu0)))}
            print(Path(path).name, key, rows[key], flush=True)
        result["bundles"][str(path)] = {"rubs": len(rubs), "vertices": len(ids), "sigma_max": float(s0.max()),
                                        "sigma_at_floor": int(np.sum(s0 < 1e-6)), "rows": rows}
    write_result("bundle_rub_rounding", result)


if __name__ == "__main__":
    main()
