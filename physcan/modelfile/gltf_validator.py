"""Run the Khronos glTF-Validator (npm ``gltf-validator``) on a .glb file.

The validator is a Node package installed under ``tools/gltf-validator`` of the
repository (``npm ci`` there; ``make test`` and ``make demo`` do it). It checks the
glTF part of a behavior model; the ``PHYSCAN_behavior`` payload is checked by its own
JSON Schema in :func:`~physcan.modelfile.read_model`.
"""
from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

TOOL_DIR = Path(__file__).resolve().parents[2] / "tools" / "gltf-validator"
_HOW = "run make test/make demo, which installs it (or `npm ci` in tools/gltf-validator)"


class GltfValidatorMissing(RuntimeError):
    """Node or the npm package ``gltf-validator`` is not installed."""


def run_gltf_validator(path, timeout: float = 300.0) -> dict:
    """The validator's JSON report for one .glb file.

    Parameters
    ----------
    path : str or os.PathLike, a .glb file
    timeout : float, s

    Returns
    -------
    dict, the Khronos report: ``issues`` has ``numErrors``, ``numWarnings``,
    ``numInfos``, ``numHints`` and ``messages`` (each with ``code``, ``message``,
    ``severity`` 0 error … 3 hint, ``pointer``); ``info`` describes the asset.

    Raises
    ------
    GltfValidatorMissing
        node, ``tools/gltf-validator/validate.mjs`` or its node_modules are missing.
    RuntimeError
        The validator could not run or parse the file.
    """
    node = shutil.which("node")
    script = TOOL_DIR / "validate.mjs"
    if node is None:
        raise GltfValidatorMissing(f"node (Node.js ≥ 18) is not on PATH; the glTF validator needs it; {_HOW}")
    if not script.is_file() or not (TOOL_DIR / "node_modules" / "gltf-validator").is_dir():
        raise GltfValidatorMissing(f"the glTF validator is not installed in {TOOL_DIR}; {_HOW}")
    proc = subprocess.run([node, str(script), str(Path(path).resolve())], cwd=TOOL_DIR,
                          capture_output=True, text=True, timeout=timeout)
    if proc.returncode not in (0, 1):
        raise RuntimeError(f"glTF validator failed on {path} (exit {proc.returncode}): {proc.stderr.strip()}")
    return json.loads(proc.stdout)[0]
