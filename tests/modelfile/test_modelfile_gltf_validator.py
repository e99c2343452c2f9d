"""The Khronos glTF-Validator accepts written models: zero errors, zero warnings."""
from __future__ import annotations

import dataclasses
import shutil

import pytest
from modelfile_fixtures import make_model, rewrite_json

from physcan.modelfile import write_model
from physcan.modelfile.gltf_validator import run_gltf_validator

pytestmark = pytest.mark.skipif(shutil.which("node") is None, reason="Node.js is not installed")


def _issues(path):
    report = run_gltf_validator(path)
    return report["issues"]


@pytest.mark.parametrize("texture", [True, False], ids=["textured", "untextured"])
def test_written_model_has_no_errors_or_warnings(tmp_path, texture):
    issues = _issues(write_model(make_model(texture=texture), tmp_path / "m.glb"))
    bad = [m for m in issues["messages"] if m["severity"] <= 1]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, bad


def test_geometry_only_model_passes(tmp_path):
    m = make_model(texture=False, deformation=False, contact=False, sound=False)
    m = dataclasses.replace(m, mesh=dataclasses.replace(m.mesh, vertex_colors=None))
    issues = _issues(write_model(m, tmp_path / "m.glb"))
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0


def test_validator_catches_a_broken_file(tmp_path, model):
    """The check can fail: a wrong POSITION bound is a validator error."""
    path = write_model(model, tmp_path / "m.glb")
    rewrite_json(path, lambda g: g["accessors"][0].update(max=[9.0, 9.0, 9.0]))
    issues = _issues(path)
    assert issues["numErrors"] > 0
    assert any(m["code"] == "ACCESSOR_MAX_MISMATCH" for m in issues["messages"])


def test_undeclared_extension_is_an_error(tmp_path, model):
    path = write_model(model, tmp_path / "m.glb")
    rewrite_json(path, lambda g: g.pop("extensionsUsed"))
    assert _issues(path)["numErrors"] > 0


def test_validate_script_exit_code_flags_errors(tmp_path, model):
    import subprocess

    from physcan.modelfile.gltf_validator import TOOL_DIR

    good = write_model(model, tmp_path / "good.glb")
    bad = write_model(model, tmp_path / "bad.glb")
    rewrite_json(bad, lambda g: g["accessors"][0].update(max=[9.0, 9.0, 9.0]))
    run = lambda *p: subprocess.run(["node", str(TOOL_DIR / "validate.mjs"), *map(str, p)], capture_output=True)
    assert run(good).returncode == 0
    assert run(good, bad).returncode == 1
    assert run(tmp_path / "missing.glb").returncode == 2
