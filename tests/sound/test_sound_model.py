"""physcan/sound/model.py: complex gains (amplitude + phase) in the model file and the renderer."""
import dataclasses
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "modelfile"))
from modelfile_fixtures import assert_models_equal, make_model, rewrite_json  # noqa: E402

from physcan.errors import ModelFileError  # noqa: E402
from physcan.modelfile import read_model, write_model  # noqa: E402
from physcan.sound.synth import render_impact  # noqa: E402

FS = 44100.0
RENDER_REL = 2e-5        # float32 resonator bank vs float64 analytic Eq. 3 with phases


def _with_phases(m, seed=0):
    s = m.sound
    ph = np.random.default_rng(seed).uniform(-np.pi / 2, np.pi / 2, s.gains.shape).astype(np.float32)
    return dataclasses.replace(m, sound=dataclasses.replace(s, phases=ph))


def test_phases_round_trip_bit_exact_as_version_1_1(tmp_path):
    m = _with_phases(make_model())
    p = write_model(m, tmp_path / "m.glb")
    assert_models_equal(m, read_model(p))


def test_a_version_1_0_file_reads_as_the_real_gain_model(tmp_path):
    m = make_model()
    p = write_model(m, tmp_path / "m.glb")
    rewrite_json(p, lambda g: g["extensions"]["PHYSCAN_behavior"].update(version="1.0"))
    back = read_model(p)
    assert back.sound.phases is None
    assert np.array_equal(back.sound.complex_gains(), back.sound.gains.astype(np.complex128))


def test_phases_of_the_wrong_shape_are_refused(tmp_path):
    m = make_model()
    bad = dataclasses.replace(m, sound=dataclasses.replace(m.sound, phases=np.zeros((2, 2), np.float32)))
    with pytest.raises(ModelFileError, match="sound.phases"):
        write_model(bad, tmp_path / "m.glb")


def test_rendering_with_phases_is_eq3_with_a_phase():
    s = _with_phases(make_model()).sound
    k = 1
    y = render_impact(s, int(s.vertex_ids[k]), impulse_n_s=1.0, duration_s=0.05, fs=FS, backend="numpy")
    t = np.arange(len(y)) / FS
    f, d = s.frequencies.astype(float), s.decay_rates.astype(float)
    a, ph = s.gains[:, k].astype(float), s.phases[:, k].astype(float)
    want = np.sum(a[:, None] * np.exp(-d[:, None] * t) * np.sin(2 * np.pi * f[:, None] * t + ph[:, None]), axis=0)
    assert np.max(np.abs(y - want)) < RENDER_REL * np.max(np.abs(want)) * len(f)


def test_info_json_lists_every_mode_and_the_gain_kind():
    from physcan.modelfile.summary import summarize_model
    m = _with_phases(make_model())
    so = summarize_model(m)["sound"]
    assert so["gains"].startswith("complex") and len(so["mode_list"]) == len(m.sound.frequencies)
    first = so["mode_list"][0]
    g = np.abs(m.sound.gains[0].astype(float))
    assert first["f_hz"] == float(m.sound.frequencies[0]) and first["d_per_s"] == float(m.sound.decay_rates[0])
    assert np.isclose(first["gain_rms"], np.sqrt(np.mean(g ** 2))) and first["gain_max_abs"] == g.max()
    assert summarize_model(make_model())["sound"]["gains"].startswith("real")
