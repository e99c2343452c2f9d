"""write_model is atomic: a failed write leaves the old file intact and no temporary file."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from modelfile_fixtures import assert_models_equal, make_model

from physcan.errors import ModelFileError
from physcan.modelfile import read_model, write_model
from physcan.modelfile import write as write_module


def test_failing_write_keeps_existing_file_and_leaves_no_temp(tmp_path, monkeypatch, model):
    path = write_model(model, tmp_path / "m.glb")
    before = path.read_bytes()

    def broken(f, *args, **kw):
        f.write(b"glTF half a model")
        raise OSError("disk full")

    monkeypatch.setattr(write_module, "write_glb", broken)
    with pytest.raises(OSError, match="disk full"):
        write_model(make_model(seed=99), path)
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.glb"]


def test_rejected_model_leaves_existing_file_intact(tmp_path, model):
    path = write_model(model, tmp_path / "m.glb")
    before = path.read_bytes()
    bad = dataclasses.replace(model, sound=dataclasses.replace(model.sound, gains=model.sound.gains.astype(np.float64)))
    with pytest.raises(ModelFileError):
        write_model(bad, path)
    assert path.read_bytes() == before and len(list(tmp_path.iterdir())) == 1


def test_overwrite_replaces_content_and_keeps_permissions(tmp_path, model):
    path = write_model(model, tmp_path / "m.glb")
    path.chmod(0o640)
    other = make_model(seed=5, sound=False)
    write_model(other, path)
    assert_models_equal(other, read_model(path))
    assert path.stat().st_mode & 0o777 == 0o640
