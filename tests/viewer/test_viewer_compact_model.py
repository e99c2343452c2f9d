"""The viewer reads the compact Green's function of model formats 1.2 and 1.3
(BehaviorPlugin.greensU) exactly as Python does, and a poke of the int8 model matches the
float32 model's within 1 %, of the near-refined model (what scan and fit write) within 0.1 %."""
from __future__ import annotations

import dataclasses

import numpy as np
import make_viewer_golden as mg
import pytest

from physcan.modelfile import read_model, write_model


def _compact_copy(src, dst, drop_column: int | None = None, encoding: str = "int8-block-scaled"):
    model = read_model(src)
    if drop_column is not None:
        U = model.deformation.U.copy()
        U[:, 3 * drop_column:3 * drop_column + 3] = 0.0
        model = dataclasses.replace(model, deformation=dataclasses.replace(model.deformation, U=U))
    return write_model(model, dst, u_encoding=encoding)


@pytest.mark.parametrize("encoding", ["int8-block-scaled", "int8-near-refined"])
def test_the_viewer_decodes_an_int8_U_with_a_dropped_column_as_python_does(open_viewer, models, tmp_path, encoding):
    path = _compact_copy(models["full"], tmp_path / "compact.glb", drop_column=2, encoding=encoding)
    want = read_model(path).deformation.U.astype(np.float64)
    v = open_viewer(path)
    got = np.array(v.page.evaluate("Array.from(physcan.viewer.model.deformation.U)")).reshape(want.shape)
    assert not want[:, 6:9].any() and want.any()
    assert np.abs(got - want).max() <= 1e-6 * np.abs(want).max()
    assert v.errors == []


@pytest.mark.parametrize("encoding, tolerance", [("int8-block-scaled", 0.01), ("int8-near-refined", 0.001)])
def test_an_int8_poke_is_within_its_tolerance_of_the_float32_poke(open_viewer, models, tmp_path, encoding, tolerance):
    g = np.load(mg.GOLDEN / "viewer_poke.npz")                     # the float32 model's poke
    v = open_viewer(_compact_copy(models["full"], tmp_path / "compact.glb", encoding=encoding))
    out = v.page.evaluate("([c, r]) => physcan.poke(c, r, 64)", [g["centres"].ravel().tolist(), float(g["radius"])])
    force = np.array(out["force"]).reshape(-1, 3)
    assert np.abs(force - g["force"]).max() <= tolerance * np.abs(g["force"]).max()
