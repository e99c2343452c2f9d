"""summarize_model reports figures computed from the arrays, and null for what is absent."""
from __future__ import annotations

import json

import numpy as np
import pytest
from modelfile_fixtures import make_model

from physcan.modelfile import format_summary, read_model, summarize_model, write_model


def test_summary_figures_match_the_arrays(model):
    s = summarize_model(model)
    json.dumps(s, allow_nan=False)
    assert s["name"] == "octa" and s["levels"] == [6, 18] and s["faces"] == [8, 32]
    assert s["geometry_source"] == "reconstructed"
    g = model.deformation
    d = s["deformation"]
    assert (d["level"], d["free_vertices"], d["fixed_vertices"], d["measured_columns"]) == (0, 5, 1, 3)
    normals = model.mesh.vertex_normals(0)
    comp = []
    for j, vid in enumerate(g.free_ids):  # independent, block by block
        block = g.U[3 * j:3 * j + 3, 3 * j:3 * j + 3].astype(np.float64)
        nrm = normals[vid]
        comp.append(nrm @ block @ nrm / float(g.vertex_areas[j]))
    assert d["compliance_range_m_per_n"] == pytest.approx([min(comp), max(comp)], rel=1e-12)
    c = model.contact_texture
    ct = s["contact_texture"]
    assert ct["vertices"] == 12 and ct["measured_vertices"] == int(c.measured.sum())
    assert ct["mu_range"] == [float(c.mu.min()), float(c.mu.max())]
    assert ct["max_ar_order"] == int(c.order.max()) and ct["step_m"] == 1e-4
    assert ct["sigma_range"] == [float(c.sigma.min()), float(c.sigma.max())]
    so = s["sound"]
    assert so["modes"] == 9 and so["vertices"] == 4 and so["sample_rate_hz"] == 44100.0
    assert so["frequency_range_hz"] == [float(model.sound.frequencies.min()), float(model.sound.frequencies.max())]
    assert so["decay_range_per_s"] == [float(model.sound.decay_rates.min()), float(model.sound.decay_rates.max())]
    assert s["residuals"] == {"sound": 0.01, "deformation": 0.05}
    assert s["provenance"]["bundle"]["name"] == "octa"


def test_absent_behaviors_are_null_not_faked(tmp_path):
    m = make_model(deformation=False, contact=False, sound=False)
    m = type(m)(name=m.name, mesh=m.mesh)
    s = summarize_model(read_model(write_model(m, tmp_path / "m.glb")))
    assert s["deformation"] is None and s["contact_texture"] is None and s["sound"] is None
    assert s["residuals"] is None and s["provenance"] == {}
    text = format_summary(s)
    assert "deformation  none" in text and "sound      none" in text and "contact texture  none" in text


def test_summary_of_read_model_equals_summary_of_written(model, tmp_path):
    assert summarize_model(read_model(write_model(model, tmp_path / "m.glb"))) == summarize_model(model)


def test_format_summary_shows_the_figures(model):
    text = format_summary(summarize_model(model))
    assert "octa" in text and "6 → 18" in text and "9 modes" in text and "44100 Hz" in text and "m/N" in text
