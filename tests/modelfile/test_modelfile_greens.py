"""Compact Green's function storage (physcan/modelfile/greens.py): zero columns never
stored, int8 per-column scaling within its stated error, exact float32 otherwise, and the
Khronos validator content with the normalized int8 accessor."""
from __future__ import annotations

import dataclasses
import json
import shutil
import struct

import numpy as np
import pytest
from modelfile_fixtures import make_model

from physcan.modelfile import read_model, write_model
from physcan.modelfile.greens import dequantize_blocks, quantize_blocks

INT8 = "int8-block-scaled"


def _extension(path):
    data = path.read_bytes()
    n = struct.unpack("<I", data[12:16])[0]
    return json.loads(data[20:20 + n])["extensions"]["PHYSCAN_behavior"]


def _with_U(model, U):
    return dataclasses.replace(model, deformation=dataclasses.replace(model.deformation, U=U))


def _smooth_U(n, seed=0):
    """A Green's-function-like (3n, 3n) float32 on a 10 cm object: the 1/r decay of an
    elastic half-space response (Boussinesq) and weaker off-diagonal components."""
    x = np.random.default_rng(seed).uniform(0, 0.1, (n, 3))
    d = np.linalg.norm(x[:, None] - x[None], axis=2)
    K = 1e-9 / (d + 0.003)
    return np.kron(K, np.eye(3) + 0.2).astype(np.float32)


def test_int8_entries_are_within_the_stated_error_of_their_block():
    U = _smooth_U(60)[:, :100]                       # 180 rows: 7.5 blocks of 24
    q, scale = quantize_blocks(U)
    assert q.shape == U.shape and scale.shape == (8, 100)
    bound = np.repeat(scale, 24, axis=0)[:180] / 254
    assert np.all(np.abs(dequantize_blocks(q, scale) - U) <= bound * (1 + 1e-5))


def test_int8_point_loads_move_the_surface_within_one_percent():
    U = _smooth_U(400)
    q, scale = quantize_blocks(U)
    Uq = dequantize_blocks(q, scale)
    for j in range(0, 400, 37):
        f = np.zeros(1200)
        f[3 * j + 2] = 1.0
        u, uq = U.astype(np.float64) @ f, Uq.astype(np.float64) @ f
        assert np.linalg.norm(uq - u) <= 0.01 * np.linalg.norm(u)


def test_int8_model_file_reads_back_within_the_bound_at_one_byte_an_entry(tmp_path):
    base = make_model()
    model = _with_U(base, _smooth_U(len(base.deformation.free_ids)))
    exact = write_model(model, tmp_path / "exact.glb")
    small = write_model(model, tmp_path / "small.glb", u_encoding=INT8)
    ext = _extension(small)["deformation"]["U"]
    U = model.deformation.U
    assert ext["encoding"] == INT8 and ext["block_rows"] == 24
    assert ext["max_abs_error"] == pytest.approx(np.abs(U).max() / 254, rel=1e-6)
    back = read_model(small).deformation.U
    assert np.abs(back - U).max() <= ext["max_abs_error"] * (1 + 1e-5)
    assert read_model(exact).deformation.U.tobytes() == U.tobytes()
    data = small.read_bytes()
    gltf = json.loads(data[20:20 + struct.unpack("<I", data[12:16])[0]])
    values = gltf["accessors"][ext["values"]["accessor"]]
    assert values["componentType"] == 5120 and values["normalized"] is True
    assert gltf["bufferViews"][values["bufferView"]]["byteLength"] == U.size   # one byte an entry


def test_an_all_zero_U_stores_no_values(tmp_path):
    model = make_model()
    zero = _with_U(model, np.zeros_like(model.deformation.U))
    for encoding in ("float32", INT8):
        p = write_model(zero, tmp_path / f"zero-{encoding}.glb", u_encoding=encoding)
        ext = _extension(p)["deformation"]["U"]
        assert ext["columns"]["shape"] == [0] and "accessor" not in ext["values"]
        back = read_model(p).deformation.U
        assert back.shape == model.deformation.U.shape and not back.any()


def test_zero_block_columns_are_left_out_and_read_back_as_zeros(tmp_path):
    model = make_model()
    U = model.deformation.U.copy()
    U[:, 3:6] = 0.0                                   # block column 1: no data
    p = write_model(_with_U(model, U), tmp_path / "m.glb")
    ext = _extension(p)["deformation"]["U"]
    n = U.shape[0] // 3
    assert ext["encoding"] == "float32" and ext["columns"]["shape"] == [n - 1]
    assert read_model(p).deformation.U.tobytes() == U.tobytes()


def test_a_full_exact_U_keeps_the_plain_layout(tmp_path):
    ext = _extension(write_model(make_model(), tmp_path / "m.glb"))["deformation"]["U"]
    assert set(ext) == {"accessor", "shape"}


def test_an_unknown_encoding_is_refused(tmp_path):
    with pytest.raises(ValueError, match="allowed: float32, int8-block-scaled"):
        write_model(make_model(), tmp_path / "m.glb", u_encoding="float16")


@pytest.mark.skipif(shutil.which("node") is None, reason="Node.js is not installed")
def test_the_khronos_validator_accepts_the_int8_layouts(tmp_path, one_edge_near_field):
    from physcan.modelfile.gltf_validator import run_gltf_validator
    model = make_model()
    U = model.deformation.U.copy()
    U[:, :3] = 0.0
    for encoding in (INT8, NEAR):
        issues = run_gltf_validator(write_model(_with_U(model, U), tmp_path / f"{encoding}.glb",
                                                u_encoding=encoding))["issues"]
        assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, (encoding, issues["messages"])


NEAR = "int8-near-refined"


def _stiff_spot_model(seed=1):
    """make_model's octahedron with a smooth U whose vertex 3 is stiff (its own response 100×
    smaller) while a far vertex in the same row block answers strongly: int8 with one scale
    per block then rounds U_33 coarsely."""
    base = make_model()
    n = len(base.deformation.free_ids)
    U = _smooth_U(n, seed).astype(np.float64)
    U[9:12, 9:12] *= 0.01
    return _with_U(base, U.astype(np.float32)), n


@pytest.fixture
def one_edge_near_field(monkeypatch):
    """The octahedron is 4.5 edges across: a near field of one mean edge leaves pairs out."""
    import physcan.modelfile.encode as encode
    monkeypatch.setattr(encode, "NEAR_RADIUS_EDGES", 1.0)


def test_near_refined_keeps_every_near_pair_within_its_stated_error(tmp_path, one_edge_near_field):
    from physcan.modelfile.encode import _near_geometry
    model, n = _stiff_spot_model()
    path = write_model(model, tmp_path / "near.glb", u_encoding=NEAR)
    ext = _extension(path)["deformation"]["U"]
    assert ext["encoding"] == NEAR and ext["block_rows"] == 96 and _extension(path)["version"] == "1.3"
    X, radius = _near_geometry(model)
    assert ext["near"]["radius_m"] == pytest.approx(radius)
    U, back = model.deformation.U.astype(np.float64), read_model(path).deformation.U.astype(np.float64)
    near = np.kron(np.linalg.norm(X[:, None] - X[None], axis=2) <= radius, np.ones((3, 3), bool))
    assert near.any() and not near.all()
    err = np.abs(back - U)
    assert err[near].max() <= ext["near_max_abs_error"] * (1 + 1e-5)
    assert err[~near].max() <= ext["max_abs_error"] * (1 + 1e-5)
    assert ext["near_max_abs_error"] < ext["max_abs_error"] / 50


def test_near_refined_keeps_a_stiff_spot_s_compliance_where_int8_does_not(tmp_path, one_edge_near_field):
    model, n = _stiff_spot_model()
    U = model.deformation.U.astype(np.float64)
    rel = {}
    for encoding in (INT8, NEAR):
        back = read_model(write_model(model, tmp_path / f"{encoding}.glb", u_encoding=encoding))
        B = back.deformation.U.astype(np.float64)
        rel[encoding] = np.abs(B[9:12, 9:12] - U[9:12, 9:12]).max() / np.abs(U[9:12, 9:12]).max()
    assert rel[INT8] > 0.01 and rel[NEAR] < 1e-3, rel


def test_near_refined_files_are_refused_when_a_pair_is_broken(tmp_path):
    from physcan.errors import ModelFileError
    model, _ = _stiff_spot_model()
    path = write_model(model, tmp_path / "near.glb", u_encoding=NEAR)
    data = bytearray(path.read_bytes())
    n = struct.unpack("<I", data[12:16])[0]
    gltf = json.loads(data[20:20 + n])
    near = gltf["extensions"]["PHYSCAN_behavior"]["deformation"]["U"]["near"]
    near["offsets"]["shape"] = [near["offsets"]["shape"][0] - 1]
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)
    body = data[20 + n:]
    out = bytearray(struct.pack("<III", 0x46546C67, 2, 20 + len(text) + len(body)))
    out += struct.pack("<II", len(text), 0x4E4F534A) + text + body
    bad = tmp_path / "bad.glb"
    bad.write_bytes(bytes(out))
    with pytest.raises(ModelFileError, match="near.offsets"):
        read_model(bad)


def test_near_refined_needs_the_geometry():
    from physcan.modelfile.encode import BinaryChunk
    from physcan.modelfile.greens import encode_greens_U
    with pytest.raises(ValueError, match="needs near="):
        encode_greens_U(_smooth_U(10), BinaryChunk(), NEAR)
