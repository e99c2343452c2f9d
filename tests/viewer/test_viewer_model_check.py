"""The viewer in a browser: its model check on load (viewer/src/model/ModelCheck.ts), its test
hooks loaded only with ``?test=1``, and ``?gains=real`` (the paper's real-gain Eq. 3).

A model physcan's writer refuses (decay ≤ 0, |k| ≥ 1, an unknown version) is written here by
patching a good file's bytes, as another tool might write it; the page must say what it found
and still play what can be played.
"""
from __future__ import annotations

import json
import struct
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
import make_viewer_golden as mg  # noqa: E402
from test_viewer_browser import TAP_REL_TOL  # noqa: E402

from physcan.modelfile.glb import CHUNK_BIN, CHUNK_JSON, MAGIC, align4  # noqa: E402


def patched_model(src: Path, dst: Path, *, version=None, values=()) -> Path:
    """Copy the GLB ``src`` to ``dst`` with the extension's ``version`` replaced and float32
    entries overwritten: ``values`` = [(part, field, index, value)], e.g. ("sound", "decay_rates", 0, -2.0)."""
    data = bytearray(src.read_bytes())
    json_len = struct.unpack_from("<I", data, 12)[0]
    gltf = json.loads(data[20:20 + json_len])
    bin_start = 20 + json_len + 8
    ext = gltf["extensions"]["PHYSCAN_behavior"]
    for part, field, index, value in values:
        acc = gltf["accessors"][ext[part][field]["accessor"]]
        view = gltf["bufferViews"][acc["bufferView"]]
        struct.pack_into("<f", data, bin_start + view.get("byteOffset", 0) + acc.get("byteOffset", 0) + 4 * index, value)
    if version is not None:
        ext["version"] = version
    text = json.dumps(gltf, separators=(",", ":")).encode()
    text += b" " * (align4(len(text)) - len(text))
    binary = bytes(data[bin_start:])
    out = struct.pack("<4sII", MAGIC, 2, 12 + 8 + len(text) + 8 + len(binary))
    out += struct.pack("<II", len(text), CHUNK_JSON) + text + struct.pack("<II", len(binary), CHUNK_BIN) + binary
    dst.write_bytes(out)
    return dst


def test_the_viewer_reads_the_versions_the_python_reader_reads():
    """ModelCheck.ts's SUPPORTED_VERSIONS is physcan.modelfile.fields.SUPPORTED_VERSIONS: a new
    format version added on one side only fails here (no browser needed)."""
    import re

    from physcan.modelfile.fields import SUPPORTED_VERSIONS
    ts = (Path(__file__).resolve().parents[2] / "viewer" / "src" / "model" / "ModelCheck.ts").read_text()
    listed = re.search(r"SUPPORTED_VERSIONS = \[([^\]]*)\]", ts).group(1)
    assert tuple(re.findall(r"'([^']+)'", listed)) == tuple(SUPPORTED_VERSIONS)


def test_a_broken_model_shows_what_the_check_found_and_still_plays(open_viewer, models, tmp_path):
    bad = patched_model(models["full"], tmp_path / "broken.glb", version="9.9",
                        values=[("sound", "decay_rates", 0, -2.0), ("contact_texture", "reflection", 0, 1.5)])
    v = open_viewer(bad)
    page = v.page
    assert page.evaluate("document.body.dataset.state") == "ready"
    assert page.evaluate("document.body.dataset.modelFindings") == "3"
    fields = page.evaluate("[...document.querySelectorAll('#model-check .lack')].map(e => e.dataset.field)")
    assert sorted(fields) == ["contact_texture.reflection", "sound.decay_rates", "version"]
    text = page.inner_text("#model-check")
    assert "-2 at index 0" in text and "clamped to 1 1/s" in text and "9.9" in text and "clamped to ±0.999" in text
    assert "model check found 3" in page.inner_text("#status")
    assert page.evaluate("physcan.viewer.model.sound.decayRates[0]") == 1.0
    assert abs(page.evaluate("physcan.viewer.model.contactTexture.reflection[0]")) < 1
    y = v.tap_offline(np.load(mg.GOLDEN / "viewer_tap.npz"), mg.TAP)       # the clamped model still sounds
    assert np.isfinite(y).all() and np.abs(y).max() > 0
    assert [e for e in v.errors if "model check" not in e] == []


def test_a_good_model_shows_no_findings(full_viewer):
    page = full_viewer.page
    assert page.evaluate("document.body.dataset.modelFindings") == "0"
    assert page.inner_text("#model-check").strip() == ""


def test_models_of_other_makers_show_no_findings(open_viewer, models, tmp_path):
    """Files the check must pass: the sparse-sound test model (sound at some vertices only) and
    the full model rewritten by glTF-Transform (dedup: accessors and buffer views laid out by
    another tool). The demo scans (tiger, pot) are checked in test_viewer_demo_models.py."""
    import shutil
    import subprocess

    root = Path(__file__).resolve().parents[2] / "tools" / "gltf-transform-physcan"
    cli = root / "node_modules" / ".bin" / "gltf-transform"
    paths = [models["sparse_sound"]]
    if cli.exists() and shutil.which("node"):
        out = tmp_path / "dedup.glb"
        subprocess.run([str(cli), "dedup", str(models["full"]), str(out), "--config", str(root / "gltf-transform.config.mjs")],
                       cwd=root, check=True, capture_output=True, timeout=300)
        paths.append(out)
    for p in paths:
        v = open_viewer(p)
        assert v.page.evaluate("document.body.dataset.state") == "ready", p.name
        assert v.page.evaluate("document.body.dataset.modelFindings") == "0", (p.name, v.page.inner_text("#model-check"))


def test_a_users_page_has_no_test_hooks(browser, models, full_viewer):
    """Without ``?test=1`` the page neither fetches test-api.js nor the scripted worklet, and
    ``window.physcan`` is undefined; with it (every other browser test) the API is there."""
    from physcan.viewer import serve_viewer

    url, server = serve_viewer(models["full"], open_browser=False, quiet=True)
    context = browser.new_context()
    try:
        page = context.new_page()
        fetched: list[str] = []
        page.on("request", lambda r: fetched.append(r.url))
        page.goto(url)
        page.wait_for_function("document.body.dataset.state === 'ready'", timeout=30_000)
        assert page.evaluate("typeof window.physcan") == "undefined"
        assert not [u for u in fetched if "test-" in u], fetched
        assert any(u.endswith("viewer.js") for u in fetched)
    finally:
        context.close()
        server.shutdown()
        server.server_close()
    assert full_viewer.page.evaluate("typeof physcan.tapOffline") == "function"


def test_gains_real_plays_the_papers_real_gain_tap(open_viewer, models):
    """``?gains=real`` drops the phases (Eq. 3): the offline tap equals the golden's ``y_real``
    to the tap tolerance, and not the complex-gain ``y`` (they differ by > 100× that)."""
    g = np.load(mg.GOLDEN / "viewer_tap.npz")
    v = open_viewer(models["full"], query="gains=real")
    assert v.page.evaluate("physcan.viewer.usePhases") is False
    y = v.tap_offline(g, mg.TAP)
    real, cplx = g["y_real"].astype(np.float64), g["y"].astype(np.float64)
    peak = np.abs(real).max()
    assert np.abs(y - real).max() / peak <= TAP_REL_TOL
    assert np.abs(y - cplx).max() / peak > 100 * TAP_REL_TOL
    assert v.errors == []
