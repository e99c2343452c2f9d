"""glTF-Transform pipelines keep the behavior (tools/gltf-transform-physcan): copy, prune,
dedup, weld and draco through the gltf-transform CLI with the PHYSCAN_behavior extension,
then `physcan info` and read_model on the result. Without the extension, prune drops it."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from modelfile_fixtures import make_model

from physcan.modelfile import read_model, write_model

TOOL = Path(__file__).resolve().parents[2] / "tools" / "gltf-transform-physcan"
CLI = TOOL / "node_modules" / ".bin" / "gltf-transform"
CONFIG = TOOL / "gltf-transform.config.mjs"

pytestmark = pytest.mark.skipif(
    not (CLI.exists() and (TOOL / "dist" / "index.js").exists()) or shutil.which("node") is None,
    reason="the glTF-Transform tool is not installed: run `make gltf-transform`")

COMMANDS = ("copy", "prune", "dedup", "weld", "draco")


def _gltf_transform(command, src, dst, config=True):
    args = [str(CLI), command, str(src), str(dst)] + (["--config", str(CONFIG)] if config else [])
    proc = subprocess.run(args, capture_output=True, text=True, timeout=300, cwd=TOOL)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return dst


def _behavior_arrays(model):
    out = {"mesh.vertices": model.mesh.vertices, **{f"mesh.faces{l}": f for l, f in enumerate(model.mesh.level_faces)}}
    for part in ("deformation", "contact_texture", "sound"):
        obj = getattr(model, part)
        for name, value in vars(obj).items():
            if isinstance(value, np.ndarray):
                out[f"{part}.{name}"] = value
    return out


def test_five_gltf_transform_commands_keep_the_behavior(tmp_path):
    model = make_model(texture=True)
    src = write_model(model, tmp_path / "m.glb")
    _near_refined_survives(model, tmp_path)
    path = src
    for command in COMMANDS:
        path = _gltf_transform(command, path, tmp_path / f"{command}.glb")
        back = read_model(path)                         # every step readable by physcan
        want, got = _behavior_arrays(model), _behavior_arrays(back)
        assert want.keys() == got.keys(), command
        for key in want:
            assert np.array_equal(want[key], got[key]), (command, key)
    info = subprocess.run([sys.executable, "-m", "physcan.cli", "info", str(path), "--json"], capture_output=True,
                          text=True, timeout=120, env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})
    assert info.returncode == 0, info.stderr
    summary = json.loads(info.stdout)
    assert all(summary[b] is not None for b in ("deformation", "contact_texture", "sound"))
    gltf = json.loads(path.read_bytes()[20:20 + int.from_bytes(path.read_bytes()[12:16], "little")])
    assert "KHR_draco_mesh_compression" in gltf["extensionsUsed"] and "PHYSCAN_behavior" in gltf["extensionsUsed"]


def test_prune_without_the_extension_drops_the_behavior(tmp_path):
    """Why the extension exists: a plain gltf-transform prune loses the physics silently."""
    src = write_model(make_model(texture=True), tmp_path / "m.glb")
    out = _gltf_transform("prune", src, tmp_path / "pruned.glb", config=False)
    run = subprocess.run([sys.executable, "-m", "physcan.cli", "info", str(out)], capture_output=True, text=True,
                         timeout=120)
    assert run.returncode == 2 and "PHYSCAN_behavior" in run.stderr


def _near_refined_survives(model, tmp_path):
    """The compact U of format 1.3 (int8 blocks plus the near field, what scan and fit write)
    keeps every accessor through prune and dedup, the two that drop or merge accessors."""
    src = write_model(model, tmp_path / "near.glb", u_encoding="int8-near-refined")
    want = read_model(src).deformation.U
    path = _gltf_transform("dedup", _gltf_transform("prune", src, tmp_path / "near-prune.glb"), tmp_path / "near-dedup.glb")
    assert read_model(path).deformation.U.tobytes() == want.tobytes()
