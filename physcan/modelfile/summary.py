"""What a behavior model holds, in figures computed from its arrays (``physcan info``).

A behavior that was not scanned is ``None`` (JSON null) — never a made-up figure.
Ranges are ``[min, max]`` over the arrays, or ``None`` when the array is empty.
"""
from __future__ import annotations

import json

import numpy as np

from .behavior import BehaviorModel


def _range(a) -> list[float] | None:
    a = np.asarray(a)
    return None if a.size == 0 else [float(a.min()), float(a.max())]


def normal_compliance(model: BehaviorModel) -> np.ndarray:
    """Normal self-compliance n_j·U_jj·n_j / a_j (m/N) of every free vertex, (n,) float64.

    U maps traction (Pa) to displacement (m) (paper §5, Eq. 1); a force f on vertex j is a
    traction f / a_j, so the displacement along the outward normal per newton of normal
    force is n·U_jj·n / a_j.
    """
    g = model.deformation
    normals = model.mesh.vertex_normals(g.level)[g.free_ids]
    n = len(g.free_ids)
    idx = np.arange(n)
    blocks = g.U.reshape(n, 3, n, 3)[idx, :, idx, :].astype(np.float64)  # (n, 3, 3), no copy of U
    return np.einsum("ji,jik,jk->j", normals, blocks, normals) / g.vertex_areas.astype(np.float64)


def _deformation(model):
    g = model.deformation
    if g is None:
        return None
    return {
        "level": int(g.level),
        "free_vertices": int(len(g.free_ids)),
        "fixed_vertices": int(len(g.fixed_ids)),
        "measured_columns": int(np.count_nonzero(g.measured == 2)),
        "inferred_columns": int(np.count_nonzero(g.measured == 1)),
        "filled_columns": int(np.count_nonzero(g.measured == 0)),
        "compliance_range_m_per_n": _range(normal_compliance(model)) if len(g.free_ids) else None,
        "U_megabytes": g.U.nbytes / 1e6,
    }


def _contact_texture(c):
    if c is None:
        return None
    return {
        "vertices": int(len(c.vertex_ids)),
        "measured_vertices": int(np.count_nonzero(c.measured == 1)),
        "mu_range": _range(c.mu),
        "max_ar_order": int(c.order.max()) if len(c.order) else 0,
        "sigma_range": _range(c.sigma),
        "step_m": float(c.step),
    }


def _sound(s):
    if s is None:
        return None
    return {
        "modes": int(len(s.frequencies)),
        "vertices": int(len(s.vertex_ids)),
        "frequency_range_hz": _range(s.frequencies),
        "decay_range_per_s": _range(s.decay_rates),
        "sample_rate_hz": float(s.sample_rate),
        "gains": "real (Eq. 3)" if s.phases is None else "complex (amplitude and phase)",
        "mode_list": _mode_list(s),
    }


def _mode_list(s) -> list:
    """Every mode: f Hz, d 1/s, and its gains' RMS and largest |a| over the K vertices (Pa/(N·s))."""
    g = np.abs(np.asarray(s.gains, dtype=np.float64)).reshape(len(s.frequencies), -1)
    rms = np.sqrt(np.mean(g ** 2, axis=1)) if g.shape[1] else np.zeros(len(g))
    peak = g.max(axis=1) if g.shape[1] else np.zeros(len(g))
    return [{"f_hz": float(f), "d_per_s": float(d), "gain_rms": float(r), "gain_max_abs": float(p)}
            for f, d, r, p in zip(s.frequencies, s.decay_rates, rms, peak)]


def summarize_model(model: BehaviorModel) -> dict:
    """A JSON-serialisable summary of ``model`` (the body of ``physcan info --json``).

    Returns
    -------
    dict with ``name``, ``levels`` (vertex counts, coarsest first), ``faces`` (per level),
    ``geometry_source``, ``vertex_colors``/``texture`` (bool), ``deformation``,
    ``contact_texture``, ``sound`` (each None when absent), ``provenance`` and
    ``residuals`` (``provenance["residuals"]`` or None).
    """
    mesh = model.mesh
    return {
        "name": model.name,
        "levels": [int(n) for n in mesh.level_vertex_counts],
        "faces": [int(len(f)) for f in mesh.level_faces],
        "geometry_source": mesh.source,
        "vertex_colors": mesh.vertex_colors is not None,
        "texture": mesh.texture_png is not None,
        "display": _display(model.display),
        "deformation": _deformation(model),
        "contact_texture": _contact_texture(model.contact_texture),
        "sound": _sound(model.sound),
        "provenance": model.provenance,
        "residuals": model.provenance.get("residuals"),
    }


def _display(d):
    if d is None:
        return None
    look = "texture" if d.texture_png is not None else "vertex colors" if d.vertex_colors is not None else "none"
    return {"vertices": int(len(d.vertices)), "triangles": int(len(d.faces)), "appearance": look}


def _fmt_range(r, unit: str = "") -> str:
    if r is None:
        return "—"
    return f"{r[0]:.4g} … {r[1]:.4g}{' ' + unit if unit else ''}"


def format_summary(summary: dict) -> str:
    """A readable text block for ``physcan info`` from :func:`summarize_model`'s dict."""
    s = summary
    lines = [f"model      {s['name']}",
             f"geometry   {s['geometry_source']}; levels (vertices) {' → '.join(map(str, s['levels']))}"
             + ("; texture" if s.get("texture") else "") + ("; vertex colors" if s.get("vertex_colors") else "")]
    if s.get("display"):
        dd = s["display"]
        lines.append(f"display    {dd['triangles']:,} triangles, {dd['vertices']:,} vertices (the input's detail; "
                     f"appearance: {dd['appearance']})")
    d = s["deformation"]
    lines.append("deformation  none" if d is None else
                 f"deformation  level {d['level']}: {d['free_vertices']} free, {d['fixed_vertices']} fixed; "
                 f"columns measured {d['measured_columns']}, inferred {d.get('inferred_columns', '?')}, "
                 f"filled {d.get('filled_columns', '?')}; normal compliance "
                 f"{_fmt_range(d['compliance_range_m_per_n'], 'm/N')}")
    c = s["contact_texture"]
    lines.append("contact texture  none" if c is None else
                 f"contact texture  {c['vertices']} vertices ({c['measured_vertices']} rubbed); "
                 f"μ {_fmt_range(c['mu_range'])}; AR order ≤ {c['max_ar_order']}; "
                 f"σ {_fmt_range(c['sigma_range'])}; step {c['step_m']:.4g} m")
    so = s["sound"]
    lines.append("sound      none" if so is None else
                 f"sound      {so['modes']} modes at {so['vertices']} vertices; "
                 f"f {_fmt_range(so['frequency_range_hz'], 'Hz')}; d {_fmt_range(so['decay_range_per_s'], '1/s')}; "
                 f"recorded at {so['sample_rate_hz']:g} Hz")
    prov = s.get("provenance") or {}
    other = {k: v for k, v in prov.items() if k != "residuals"}
    lines.append("provenance " + (json.dumps(other, ensure_ascii=False) if other else "—"))
    if s.get("residuals") is not None:
        # scalars only: per-vertex arrays belong in --json, not in a terminal summary
        for part, figures in s["residuals"].items():
            if not isinstance(figures, dict):
                figures = {"value": figures}
            flat = {k: v for k, v in figures.items() if isinstance(v, (int, float, str, bool))}
            lines.append(f"residuals  {part}: " + (json.dumps(flat, ensure_ascii=False) if flat else "—"))
    return "\n".join(lines)
