"""What the contact-texture fit needs of a bundle, stated once (paper §6).

``check_contact_texture(bundle)`` returns the findings (``physcan.bundle.findings``) that
``fit_contact_texture`` acts on (errors raise, warnings go into the model's diagnostics)
and ``physcan bundle validate`` prints. Rules (docs/bundle.md, "Contact texture"):

- forces are the force the probe applies to the **object**: its component along the
  rubbed vertex's outward normal is negative (pressing in); the reaction on the probe
  gives μ_e ≈ −μ and is an error;
- the median normal force is within a factor ``FORCE_RATIO_MAX`` of ``normal_force_n``
  (else the channels cannot be newtons, or gain/bias are wrong);
- tip positions lie within ``PATH_TOL_M`` of the planned path polyline (else a unit or
  frame mismatch), and the path passes within ``VERTEX_TOL_M`` of the rubbed vertex;
- each stroke holds at least one sample per Δ = ``DEFAULT_STEP_M`` bin: the median
  advance between samples ≤ Δ (speed_m_s / rate ≤ 0.1 mm at the default Δ);
- a rub has a forward (+1) and a reverse (−1) stroke of ≥ 4 samples each, else the fit
  rejects it (a warning; an error when no rub is left);
- a rub's samples carry their own ``t`` (force and position share the rows, so they share
  that clock); a ``t`` step that disagrees with ``force_sensor.rate_hz`` or a tip speed far
  from ``speed_m_s`` is a warning (a time unit mix-up);
- ``instruments.force_sensor.noise_std`` absent: a warning (the fit then estimates the
  noise from the within-bin scatter, which is zero when a bin holds one sample per stroke,
  so the roughness is not noise-compensated); ``instruments.probe_position.noise_std_m``
  absent: a warning (no bin-leak correction); the older ``instruments.rubber.position_noise_m``
  is still read, with a warning;
- ``plan.contact_texture.holdout`` ids must be rub ids (warning), and not all of them (error).
"""
from __future__ import annotations

import numpy as np

from physcan.bundle import layout
from physcan.bundle.calibration import calibrate_force
from physcan.bundle.findings import Finding
from physcan.bundle.keys import manifest_key
from physcan.contact_texture.strokes import polyline_project

DEFAULT_STEP_M = 1e-4          # the fit's default Δ (``fit.DEFAULT_STEP_M``)
FORCE_RATIO_MAX = 10.0         # |median normal force| / normal_force_n outside [1/x, x]: not newtons
PATH_TOL_M = 0.02              # median tip distance from the planned path: a unit or frame slip, not
                               # registration (a coarse base mesh lies up to ~6 mm off the true surface)
VERTEX_TOL_M = 5e-3            # distance of the planned path from the rubbed vertex
RATE_TOL = 0.05                # relative disagreement of t's step with force_sensor.rate_hz
SPEED_RATIO_MAX = 2.0          # measured tip speed / speed_m_s outside [1/x, x]
MIN_STROKE_SAMPLES = 4
FRICTION_COS_MIN = 0.5         # |cos| of the friction (strokes' force difference) with the motion: below, a frame slip
FRICTION_SIGNAL = 0.02         # ... judged only when the friction is ≥ this × the normal force (μ ≳ 0.02)
FRICTION_SLIP_SHARE = 0.5      # a frame slip turns every rub: an error only when more than this share of
                               # the judged rubs is across; fewer are single rubs over an edge (warnings)


def _g(x: float) -> float:
    return float(f"{float(x):.4g}")


def _rub_findings(rub, line, name, normal, vertex_pos, manifest) -> tuple[list[Finding], float | None]:
    """Findings of one rub and its friction cosine (None when it cannot be judged);
    ``normal`` (3,) and ``vertex_pos`` (3,) m of its vertex, or None."""
    out = []
    at = f"line {line} (rub_id {int(rub.rub_id)})"

    def add(level, field, value, allowed, hint, code):
        out.append(Finding(level, name, f"{at}, {field}", value, allowed, hint, f"contact_texture.{code}"))

    stroke = np.asarray(rub.stroke)
    n_fwd, n_rev = int(np.sum(stroke == 1)), int(np.sum(stroke == -1))
    if min(n_fwd, n_rev) < MIN_STROKE_SAMPLES:
        add("warning", "samples_file column stroke", [n_fwd, n_rev],
            f"≥ {MIN_STROKE_SAMPLES} forward (+1) and ≥ {MIN_STROKE_SAMPLES} reverse (−1) samples",
            "the fit matches the two strokes point by point and rejects this rub", "missing_stroke")
    f = calibrate_force(rub.force_raw, manifest)[:, :3]
    fn = float(np.median(f @ normal)) if normal is not None else -float(np.median(np.linalg.norm(f, axis=1)))
    if fn > 0:
        add("error", "samples_file columns Fx..Fz", _g(fn),
            "a force pressing into the surface: along the vertex's outward normal < 0 N",
            "write the force the probe applies to the object, not the reaction on the probe "
            "(negate Fx..Tz)", "force_sign")
    elif abs(fn) * FORCE_RATIO_MAX < rub.normal_force or abs(fn) > FORCE_RATIO_MAX * rub.normal_force:
        add("error", "samples_file columns Fx..Fz (median normal force, N)", _g(abs(fn)),
            f"within ×{FORCE_RATIO_MAX:g} of normal_force_n = {_g(rub.normal_force)} N",
            "forces are in newtons (and gain/bias as documented); ~0 N means no contact", "force_magnitude")
    path = np.asarray(rub.path, dtype=np.float64)
    try:
        s, dist = polyline_project(path, rub.position)
    except ValueError:
        add("error", "path_file", 0.0, "a planned path of positive length", "", "zero_path")
        return out, None
    off = float(np.median(dist))
    if off > PATH_TOL_M:
        add("error", "samples_file columns x..z (median distance from the planned path, m)", _g(off),
            f"≤ {PATH_TOL_M:g} m", "positions are in metres, in the world frame of the path file",
            "off_path")
    to_vertex = polyline_project(path, vertex_pos[None], extend=False)[1] if vertex_pos is not None else [0.0]
    if float(to_vertex[0]) > VERTEX_TOL_M:
        add("warning", "path_file (distance from the rubbed vertex, m)", _g(to_vertex[0]),
            f"≤ {VERTEX_TOL_M:g} m", "the rub is attributed to this vertex: centre the path on it",
            "path_far_from_vertex")
    cos = _friction_cos(f, np.asarray(rub.position, dtype=np.float64), stroke, normal, fn)
    if cos is not None and abs(cos) < FRICTION_COS_MIN:
        add("error", "samples_file columns Fx, Fy, Fz (cosine of the friction with the motion)", _g(cos),
            f"|cos| ≥ {FRICTION_COS_MIN:g} (friction along the motion)",
            "write the force in the world frame of the positions (a sensor frame left unrotated "
            "puts the friction across the stroke and the roughness is lost)", "friction_direction")
    t = np.asarray(rub.t, dtype=np.float64)
    for sgn, label in ((1, "forward"), (-1, "reverse")):
        m = stroke == sgn
        if np.sum(m) < 2:
            continue
        ds = float(np.median(np.abs(np.diff(s[m]))))
        if ds > DEFAULT_STEP_M:
            add("error", f"samples_file ({label} stroke: median advance between samples, m)", _g(ds),
                f"≤ {DEFAULT_STEP_M:g} m (≥ 1 sample per Δ = 0.1 mm bin per stroke)",
                "sample faster or rub slower: speed_m_s / rate ≤ 1e-4 m", "sparse_bins")
        dt = float(np.median(np.diff(t[m])))
        speed = ds / dt if dt > 0 else float("inf")
        if not rub.speed / SPEED_RATIO_MAX <= speed <= rub.speed * SPEED_RATIO_MAX:
            add("warning", f"samples_file ({label} stroke: tip speed, m/s)", _g(speed),
                f"within ×{SPEED_RATIO_MAX:g} of speed_m_s = {_g(rub.speed)} m/s",
                "t is in seconds and positions in metres", "speed_mismatch")
            break
    rate = manifest_key(manifest, "instruments.force_sensor.rate_hz")
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    if rate and dt > 0 and abs(dt * float(rate) - 1) > RATE_TOL:
        add("warning", "samples_file column t (sample rate, Hz)", _g(1 / dt),
            f"{_g(rate)} Hz (instruments.force_sensor.rate_hz) within {RATE_TOL:.0%}",
            "a rub's samples keep their own t (force and position share the rows): "
            "t in seconds?", "rate_mismatch")
    return out, cos


def _as_edge_warning(f: Finding) -> Finding:
    """A friction_direction error of one rub among many that are along their motion: a rub over an
    edge or a sharp rim (where the vertex normal is not the contact's), not a frame slip."""
    if f.code != "contact_texture.friction_direction" or f.level != "error":
        return f
    return Finding("warning", f.file, f.field, f.value, f.allowed,
                   "most rubs have their friction along the motion, so this is no frame slip: the rub "
                   "probably crosses an edge, where the vertex normal is not the contact's; its roughness "
                   "is less certain", f.code)


def _friction_cos(f, x, stroke, normal, fn) -> float | None:
    """Cosine between the friction — half the difference of the forward and reverse strokes'
    mean forces f (T, 3) N, in the tangent plane of ``normal`` (the normal force and any error
    of the normal cancel in the difference) — and the forward stroke's chord (its first to
    last tip position, x (T, 3) m). None when it cannot tell: no normal, a missing stroke,
    a chord under 1 mm, or friction under FRICTION_SIGNAL × |fn|."""
    fwd, rev = stroke == 1, stroke == -1
    if normal is None or fwd.sum() < 2 or rev.sum() < 2:
        return None
    n = np.asarray(normal, dtype=np.float64)
    d = 0.5 * (f[fwd].mean(axis=0) - f[rev].mean(axis=0))
    chord = x[fwd][-1] - x[fwd][0]
    d, chord = d - (d @ n) * n, chord - (chord @ n) * n
    if np.linalg.norm(chord) < 1e-3 or np.linalg.norm(d) < FRICTION_SIGNAL * abs(fn):
        return None
    return float(d @ chord / (np.linalg.norm(d) * np.linalg.norm(chord)))


def check_contact_texture(bundle, mesh=None) -> list[Finding]:
    """Findings about ``bundle``'s contact-texture part (empty when it has none or all is well).

    Parameters
    ----------
    bundle : ScanBundle
    mesh : MultiresMesh, optional
        The registration mesh (default: built from ``bundle.geometry``; with neither, the
        checks that need vertex normals and positions are skipped).

    Returns
    -------
    list of Finding, codes ``contact_texture.*`` (see the module docstring).
    """
    ct = bundle.contact_texture
    if ct is None:
        return []
    from physcan.geometry.fit import fit_geometry
    man = bundle.manifest
    name = manifest_key(man, "contact_texture.rubs", layout.RUBS)
    out = []
    if manifest_key(man, "instruments.force_sensor.noise_std") is None:
        out.append(Finding("warning", layout.MANIFEST, "instruments.force_sensor.noise_std", None,
                           "6 standard deviations (N, N*m)",
                           "without it the fit estimates the force noise from the scatter within each "
                           "0.1 mm bin, which is zero at one sample per bin per stroke: the roughness "
                           "is then not noise-compensated (σ and a1 biased)",
                           "contact_texture.no_force_noise"))
    if manifest_key(man, "instruments.probe_position.noise_std_m", None) is None:
        old = manifest_key(man, "instruments.rubber.position_noise_m", None)
        out.append(Finding("warning", layout.MANIFEST, "instruments.probe_position.noise_std_m", None,
                           "the tip position noise σ, m",
                           f"read from the older instruments.rubber.position_noise_m = {old!r}: rename it"
                           if old is not None else
                           "taken as 0: the fit does not undo the bin leak position noise causes",
                           "contact_texture.deprecated_key" if old is not None
                           else "contact_texture.no_position_noise"))
    ids = [int(r.rub_id) for r in ct.rubs]
    hold = [int(h) for h in manifest_key(man, "plan.contact_texture.holdout")]
    unknown = sorted(set(hold) - set(ids))
    if unknown:
        out.append(Finding("warning", layout.MANIFEST, "plan.contact_texture.holdout", unknown,
                           "rub_ids of the rubs table", "these ids hold nothing out",
                           "contact_texture.unknown_holdout"))
    fitted = [r for r in ct.rubs if int(r.rub_id) not in set(hold)]
    if not fitted:
        out.append(Finding("error", layout.MANIFEST, "plan.contact_texture.holdout", hold,
                           "a list that leaves at least one rub to fit", "", "contact_texture.all_held_out"))
    if mesh is None and bundle.geometry is not None:
        mesh = fit_geometry(bundle.geometry)
    normals = mesh.vertex_normals(-1) if mesh is not None else None
    verts = np.asarray(mesh.vertices, dtype=np.float64) if mesh is not None else None
    per_rub = [_rub_findings(r, i + 2, name, None if normals is None else normals[int(r.vertex)],
                             None if verts is None else verts[int(r.vertex)], man)
               for i, r in enumerate(ct.rubs)]
    judged = [c for _, c in per_rub if c is not None]
    across = sum(abs(c) < FRICTION_COS_MIN for c in judged)
    if across <= FRICTION_SLIP_SHARE * len(judged):
        per_rub = [([_as_edge_warning(f) for f in found], c) for found, c in per_rub]
    unusable = 0
    for r, (found, _) in zip(ct.rubs, per_rub):
        out.extend(found)
        if int(r.rub_id) not in set(hold) and any(f.level == "error" or f.code.endswith("missing_stroke")
                                                  for f in found):
            unusable += 1
    if fitted and unusable == len(fitted):
        out.append(Finding("error", name, "(every rub)", unusable,
                           "at least one rub the fit can use", "see the findings of each rub",
                           "contact_texture.no_usable_rub"))
    return out
