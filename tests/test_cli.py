"""The physcan command: --help everywhere, info --json truthful, bad input exits 2 and writes nothing."""
import json

import numpy as np
import pytest
from typer.testing import CliRunner

from physcan.cli import app
from physcan.geometry.model import MultiresMesh
from physcan.geometry.subdivide import subdivide_midpoint
from physcan.modelfile import write_model
from physcan.modelfile.behavior import BehaviorModel
from physcan.sound.model import ModalModel

runner = CliRunner()


def _octahedron():
    v = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float) * 0.05
    f = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    v1, f1 = subdivide_midpoint(v, f)
    return MultiresMesh(vertices=v1.astype(np.float32), source="user-mesh",
                        level_faces=(f.astype(np.uint32), f1.astype(np.uint32)))


@pytest.fixture
def sound_only_model(tmp_path):
    mesh = _octahedron()
    sound = ModalModel(frequencies=np.array([440.0, 1250.0], np.float32),
                       decay_rates=np.array([3.0, 9.0], np.float32),
                       gains=np.array([[1.0, 0.5, 0.2], [0.1, 0.7, 0.3]], np.float32),
                       vertex_ids=np.array([0, 2, 4], np.uint32), sample_rate=44100.0)
    path = tmp_path / "sound_only.glb"
    write_model(BehaviorModel(name="octa", mesh=mesh, sound=sound), path)
    return path


@pytest.mark.parametrize("command", [[], ["scan"], ["fit"], ["info"], ["validate"], ["report"],
                                     ["bundle"], ["bundle", "validate"], ["bundle", "import-sound"], ["view"], ["render"]])
def test_every_command_has_help(command):
    result = runner.invoke(app, command + ["--help"])
    assert result.exit_code == 0, result.output
    assert "Usage" in result.output


def test_info_json_reports_present_behaviors_and_nulls_absent_ones(sound_only_model):
    result = runner.invoke(app, ["info", str(sound_only_model), "--json"])
    assert result.exit_code == 0, result.output
    info = json.loads(result.output)
    assert info["levels"] == [6, 18]
    assert info["geometry_source"] == "user-mesh"
    assert info["deformation"] is None and info["contact_texture"] is None
    assert info["sound"]["modes"] == 2 and info["sound"]["vertices"] == 3
    assert info["sound"]["frequency_range_hz"] == pytest.approx([440.0, 1250.0])


def test_info_on_a_non_glb_file_exits_2_with_the_file_named(tmp_path):
    bad = tmp_path / "notes.glb"
    bad.write_text("hello")
    result = runner.invoke(app, ["info", str(bad)])
    assert result.exit_code == 2
    assert "notes.glb" in result.output


def test_fit_of_a_missing_bundle_exits_2_and_writes_nothing(tmp_path):
    out = tmp_path / "m.glb"
    result = runner.invoke(app, ["fit", str(tmp_path / "nope.bundle"), "--out", str(out)])
    assert result.exit_code == 2
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_fit_rejects_an_output_that_is_not_glb(tmp_path):
    result = runner.invoke(app, ["fit", str(tmp_path), "--out", str(tmp_path / "m.gltf")])
    assert result.exit_code == 2 and ".glb" in result.output


def test_scan_of_an_unknown_object_lists_the_allowed_names(tmp_path):
    result = runner.invoke(app, ["scan", "teapot", "--out", str(tmp_path / "o")])
    assert result.exit_code == 2
    assert "tiger" in result.output and "pot" in result.output
    assert not (tmp_path / "o").exists()


def test_render_impact_writes_a_wav_that_rings_at_the_model_frequencies(sound_only_model, tmp_path):
    from physcan.sound.wav import read_rendered_wav
    out = tmp_path / "tap.wav"
    result = runner.invoke(app, ["render", str(sound_only_model), "--impact", "2", "--out", str(out)])
    assert result.exit_code == 0, result.output
    x, fs, gain = read_rendered_wav(out)
    assert "normalised" in result.output and f"full scale = {gain:.4g} Pa" in result.output
    spectrum = np.abs(np.fft.rfft(x * gain))
    peak_hz = np.fft.rfftfreq(len(x), 1 / fs)[np.argmax(spectrum)]
    assert min(abs(peak_hz - 440.0), abs(peak_hz - 1250.0)) < 2.0


def test_render_needs_exactly_one_excitation(sound_only_model, tmp_path):
    result = runner.invoke(app, ["render", str(sound_only_model), "--out", str(tmp_path / "x.wav")])
    assert result.exit_code == 2 and "--impact" in result.output
    assert not (tmp_path / "x.wav").exists()


def test_import_sound_rejects_a_tap_without_a_vertex(tmp_path):
    result = runner.invoke(app, ["bundle", "import-sound", str(tmp_path / "m.ply"), "--tap", "a.wav",
                                 "--background", str(tmp_path / "bg.wav"), "--out", str(tmp_path / "b")])
    assert result.exit_code == 2 and "WAV=VERTEX" in result.output
    assert not (tmp_path / "b").exists()


def test_render_wavetable_scrape_and_play_without_a_device(sound_only_model, tmp_path, monkeypatch):
    from physcan.sound.wav import read_rendered_wav, write_rendered_wav
    fs = 44100
    table = tmp_path / "table.wav"
    write_rendered_wav(table, 0.5 * np.sin(2 * np.pi * 300.0 * np.arange(fs // 2) / fs), fs, fmt="float32")
    t = np.linspace(0.0, 0.5, 26)                                      # 0.5 s along one face
    a, b = np.array([0.05, 0, 0]), np.array([0, 0.05, 0])
    pts = a + np.outer(np.linspace(0.2, 0.8, len(t)), b - a) + np.array([0, 0, 0.01])
    path = tmp_path / "path.csv"
    np.savetxt(path, np.column_stack([t, pts]), delimiter=",", header="t,x,y,z", comments="")
    monkeypatch.setitem(__import__("sys").modules, "sounddevice", None)     # no audio stack here
    out = tmp_path / "scrape.wav"
    result = runner.invoke(app, ["render", str(sound_only_model), "--scrape", str(path), "--wavetable", str(table),
                                 "--out", str(out), "--play"])
    assert result.exit_code == 0, result.output
    assert "not played: no audio output device" in result.output
    x, rate, gain = read_rendered_wav(out)
    assert rate == fs and np.abs(x).max() > 0
    bad = runner.invoke(app, ["render", str(sound_only_model), "--impact", "2", "--wavetable", str(table),
                              "--out", str(tmp_path / "y.wav")])
    assert bad.exit_code == 2 and "--scrape" in bad.output and not (tmp_path / "y.wav").exists()


def test_scan_of_a_millimetre_mesh_asks_for_units_or_size(tmp_path):
    import trimesh
    path = tmp_path / "cup.stl"
    trimesh.creation.icosphere(2, radius=60.0).export(path)        # 12 cm, in mm
    result = runner.invoke(app, ["scan", str(path), "--out", str(tmp_path / "o")])
    assert result.exit_code == 2
    assert "longest side 120" in result.output and "--units" in result.output and "--size" in result.output
    result = runner.invoke(app, ["scan", "tiger", "--units", "mm", "--out", str(tmp_path / "o")])
    assert result.exit_code == 2 and "apply to a mesh file" in result.output
    assert "--units" in runner.invoke(app, ["scan", "--help"]).output
