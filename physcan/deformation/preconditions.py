"""What the deformation fit needs of a bundle, stated once (paper §5).

``check_deformation(bundle, mesh=None)`` returns the findings (``physcan.bundle.findings``)
that ``fit_deformation`` acts on (errors raise, warnings go into the model's diagnostics)
and ``physcan bundle validate`` prints. Rules (docs/bundle.md, "Deformation"):

- ``deformation.level`` and ``probe_level`` are levels of the mesh, probe_level ≤ level;
- every probe's vertex is a vertex of the level and not a fixed vertex (E);
- fixed vertex ids are vertices of the level (E); a level vertex on the support plane
  (z ≤ 1 % of the height, as the virtual rig's fixture) that is not listed as fixed is a W
  (it would be modelled as free);
- each probe's force series has a rest, a push and a hold (``windows.py``): a probe whose
  log has none is left out of the fit (W; a real rig's missed contact, or a push too weak
  for the sensor), more than ``UNUSABLE_LOGS_MAX`` of all logs is an E (hold-only or
  ramp-only logs: a logging mistake, not a bad probe);
- probed vertices have ≥ ``MIN_PROBES`` probes (E: the 3 × 3 block is not determined) and
  ≥ 4 for the robust probe selection (W);
- range-flow start points lie on the surface: more than ``OFF_SURFACE_ERROR`` of them
  farther than a mean edge length is an E (a frame or unit slip), more than
  ``OFF_SURFACE_WARN`` a W;
- flow displacements are metres (``_millimetre_flow``): flow beside the tip, where it
  carries signal, more than ``FLOW_RATIO_MAX`` × the tip displacement, or a median flow
  vector longer than the object, is an E (mm written as m);
- a free vertex needs ≥ 3 flow vectors on its triangles to be observed: vertices that no
  view observes are a W with their share (their rows are filled by reciprocity/Laplace).
"""
from __future__ import annotations

import numpy as np

from physcan.bundle import layout
from physcan.bundle.calibration import calibrate_force
from physcan.bundle.findings import Finding
from physcan.bundle.keys import manifest_key

from .topology import support_vertices
from .windows import probe_windows

MIN_PROBES = 3            # probes per vertex for a determined 3 × 3 block
OFF_SURFACE_ERROR = 0.5   # share of flow start points off the surface that is an error
OFF_SURFACE_WARN = 0.1    # ... a warning
FLOW_RATIO_MAX = 20.0     # flow beside the tip / tip displacement beyond which it is not metres
NEAR_FLOWS = 8            # flow vectors nearest the tip's rest position: "beside the tip"
NEAR_SIGNAL = 3.0         # ... carry signal when their median is this × the median of all flow
UNUSABLE_LOGS_MAX = 0.5   # share of probes whose force log shows no rest/push/hold that is an error


def _mesh_of(bundle, mesh):
    if mesh is None and getattr(bundle, "geometry", None) is not None:
        from physcan.geometry.fit import fit_geometry
        mesh = fit_geometry(bundle.geometry)
    return mesh


def _millimetre_flow(flows, rest, tip):
    """(value, allowed) when a probe's flow cannot be metres, else None.

    Flow written in mm is 1000× too large, signal and noise alike, so it shows in one of two
    ways. Where the flow carries signal (the ``NEAR_FLOWS`` start points nearest the tip's
    rest position move more than ``NEAR_SIGNAL`` × the median flow), the surface under the
    tip would move more than ``FLOW_RATIO_MAX`` × the tip itself, which a surface pushed by
    the tip cannot. Where it is noise (a small stiff object, whose response to the probe is
    far below the camera's resolution), the typical (median) flow vector would be longer
    than the object (the diagonal of the start points' box). The median and the near
    field are both robust to the outlier patches a range-flow camera writes. (The earlier
    rule, 99th percentile > 20 × the tip, fired on a 4 mm steel block in metres: its
    tip moves 2.5e-5 m, its flow is 2e-4 m noise.)
    """
    if not flows:
        return None
    starts = np.concatenate([np.asarray(f.start, dtype=np.float64) for f in flows])
    mags = np.concatenate([np.linalg.norm(np.asarray(f.displacement, dtype=np.float64), axis=1)
                           for f in flows])
    if not len(mags):
        return None
    bulk = float(np.median(mags))
    size = float(np.linalg.norm(np.ptp(starts, axis=0)))
    if bulk > size:
        return bulk, f"median flow ≤ the object's size ({size:.3g} m, the start points' box): metres"
    near = np.argsort(np.linalg.norm(starts - rest, axis=1))[:NEAR_FLOWS]
    m_near = float(np.median(mags[near]))
    if m_near > NEAR_SIGNAL * bulk and m_near > FLOW_RATIO_MAX * tip:
        return m_near, (f"flow beside the tip ≤ {FLOW_RATIO_MAX:g} × the tip displacement "
                        f"({tip:.3g} m): metres")
    return None


def _probe_findings(pr, k, manifest, name) -> list[Finding]:
    """Force-log and flow-unit findings of one probe (k: its row in the probes table)."""
    out = []
    at = f"line {k + 2} (probe_id {int(pr.probe_id)})"
    F = calibrate_force(pr.force_raw, manifest)
    if not (np.all(np.isfinite(F)) and np.all(np.isfinite(pr.position))):
        out.append(Finding("error", name, f"{at}, force_file / position_file", "NaN/inf",
                           "finite samples", "drop the probe from the bundle", "deformation.non_finite"))
        return out
    try:
        rest_end, hold_start = probe_windows(pr.force_t, F)
    except ValueError as err:   # one bad log: that probe is left out (an error when most are bad)
        out.append(Finding("warning", name, f"{at}, force_file", str(err).split(";")[0],
                           "a rest at ~0 N, a push and a steady hold in the force series",
                           "the probe is left out of the fit", "deformation.probe_log_windows"))
        return out
    pt, pos = np.asarray(pr.position_t), np.asarray(pr.position)
    if not ((pt < rest_end).any() and (pt >= hold_start).any()):
        out.append(Finding("error", name, f"{at}, position_file", [float(pt.min()), float(pt.max())],
                           f"tip samples before {rest_end:.3g} s (rest) and after {hold_start:.3g} s "
                           "(hold), on the force log's clock", "", "deformation.position_windows"))
        return out
    rest = pos[pt < rest_end].mean(0)
    tip = float(np.linalg.norm(pos[pt >= hold_start].mean(0) - rest))
    bad = _millimetre_flow(pr.flows, rest, tip)
    if bad is not None:
        out.append(Finding("error", name, f"{at}, flow_files (dx, dy, dz)", float(f"{bad[0]:.4g}"),
                           bad[1], "flow displacements written in mm? they must be in m",
                           "deformation.flow_units"))
    return out


def _flow_findings(rec, v, f, free, name) -> list[Finding]:
    """Start points off the surface, and free vertices no view observes."""
    from .flow import build_flow_map
    out = []
    seen = np.zeros(len(v), dtype=bool)
    done = set()
    for pr in rec.probes:
        if not pr.flows:
            continue
        starts = np.concatenate([np.asarray(fl.start, dtype=np.float64) for fl in pr.flows])
        key = starts.tobytes()
        if key in done:
            continue
        done.add(key)
        fmap = build_flow_map(v, f, starts)
        on = np.zeros(len(starts), dtype=bool)
        on[np.unique(fmap.idx[fmap.idx >= 0])] = True
        share = 1.0 - on.mean() if len(starts) else 0.0
        if share > OFF_SURFACE_WARN:
            level = "error" if share > OFF_SURFACE_ERROR else "warning"
            out.append(Finding(level, name, f"probe_id {int(pr.probe_id)}, flow_files (x0, y0, z0)",
                               round(float(share), 3), f"≤ {OFF_SURFACE_WARN:g} of the start points "
                               "farther than a mean edge length from the level's surface",
                               "start points must be on the undeformed surface, world frame, in m",
                               "deformation.flow_start_off_surface"))
        seen |= (fmap.idx >= 0).sum(1) >= 3
    if done:
        blind = free[~seen[free]]
        if len(blind):
            out.append(Finding("warning", name, "flow_files", int(len(blind)),
                               "≥ 3 flow vectors on the triangles of every free vertex",
                               f"{len(blind)} of {len(free)} free vertices are never observed "
                               f"(e.g. {blind[:5].tolist()}); their rows are filled, not measured",
                               "deformation.flow_density"))
    return out


def check_deformation(bundle, mesh=None) -> list[Finding]:
    """Findings about ``bundle``'s deformation part (empty when it has none or all is well).

    Parameters
    ----------
    bundle : ScanBundle
    mesh : MultiresMesh, optional
        The registration mesh (default: built from ``bundle.geometry``; with neither, the
        checks that need the level's vertices are skipped).

    Returns
    -------
    list of Finding, codes ``deformation.*`` (see the module docstring).
    """
    rec = getattr(bundle, "deformation", None)
    if rec is None:
        return []
    name = layout.PROBES
    man = bundle.manifest
    out = []
    fixed = np.unique(np.asarray(rec.fixed_vertices, dtype=np.int64))
    fixed_set = set(fixed.tolist())
    counts: dict[int, int] = {}
    n_unusable = 0
    holdout = set(int(i) for i in manifest_key(man, "plan.deformation.holdout"))
    for k, pr in enumerate(rec.probes):
        if int(pr.vertex) in fixed_set:
            out.append(Finding("error", name, f"line {k + 2} (probe_id {int(pr.probe_id)}), vertex",
                               int(pr.vertex), "a free vertex (not in deformation/fixed_vertices.csv)",
                               "a fixed vertex does not move: drop the probe or fix the fixture list",
                               "deformation.probe_on_fixed_vertex"))
        found = _probe_findings(pr, k, man, name)
        unusable = any(f.code == "deformation.probe_log_windows" for f in found)
        n_unusable += unusable
        if int(pr.probe_id) not in holdout:   # as planned: a vertex short of usable logs is fitted from fewer
            counts[int(pr.vertex)] = counts.get(int(pr.vertex), 0) + 1
        out += found
    if rec.probes and n_unusable > UNUSABLE_LOGS_MAX * len(rec.probes):
        out.append(Finding("error", name, "force_file (every probe)", f"{n_unusable} of {len(rec.probes)} unusable",
                           f"at most {UNUSABLE_LOGS_MAX:.0%} of the probes' force logs without a rest, a "
                           "push and a hold", "hold-only or ramp-only logs? each log must start at rest",
                           "deformation.probe_logs_unusable"))
    for j, c in sorted(counts.items()):
        if c < 4:
            out.append(Finding("error" if c < MIN_PROBES else "warning", name, f"vertex {j}: probes", c,
                               f"≥ {MIN_PROBES} probes per vertex (≥ 4 for the robust selection)",
                               "", "deformation.too_few_probes"))
    mesh = _mesh_of(bundle, mesh)
    if mesh is None:
        return out
    level, plevel = int(rec.level), int(rec.probe_level)
    if not (0 <= plevel <= level < mesh.levels):
        out.append(Finding("error", "bundle.json", "deformation.level, deformation.probe_level",
                           [level, plevel], f"0 ≤ probe_level ≤ level ≤ {mesh.levels - 1}", "",
                           "deformation.level_range"))
        return out
    v, f = mesh.level(level)
    nv = len(v)
    bad = sorted({int(p.vertex) for p in rec.probes if not 0 <= p.vertex < nv})
    if bad:
        out.append(Finding("error", name, "vertex", bad[:5], f"vertex ids of level {level} in [0, {nv})",
                           "", "deformation.probe_vertex_range"))
    if len(fixed) and (fixed.min() < 0 or fixed.max() >= nv):
        out.append(Finding("error", layout.FIXED_VERTICES, "vertex",
                           fixed[(fixed < 0) | (fixed >= nv)][:5], f"vertex ids of level {level} in [0, {nv})",
                           "", "deformation.fixed_vertex_range"))
    unlisted = np.setdiff1d(support_vertices(mesh, level), fixed)
    if len(unlisted):
        out.append(Finding("warning", layout.FIXED_VERTICES, "vertex", unlisted[:5],
                           f"every level-{level} vertex on the support plane listed as fixed",
                           f"{len(unlisted)} vertices at the support's height are modelled as free "
                           "(on a multi-level mesh, list the fixed vertices of the model level, not "
                           "only of the probe level)", "deformation.fixed_vertices_levels"))
    free = np.setdiff1d(np.arange(nv), fixed)
    return out + _flow_findings(rec, v.astype(np.float64), f, free, name)
