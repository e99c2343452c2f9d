"""Before/after screenshots of a scanned user mesh in the viewer (issue 17, items 4–5).

Given a model written by ``physcan scan MESH`` (with its display surface), writes
``<out>/<name>-before.png`` (the display surface removed: the finest simulation level drawn,
as before) and ``<name>-after.png`` (the display surface), both on the same camera, and with
``--textured FILE`` a third, ``<name>-textured.png``: the same model with the display surface
taken from FILE (e.g. the input re-exported with a texture by make_textured_copy) — what
``physcan scan FILE`` attaches.

Run: .venv/bin/python benchmarks/display_surface/screenshot.py MODEL.glb OUT_DIR [--textured FILE] [--overlay NAME]
"""
from __future__ import annotations

import dataclasses
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "viewer"))
from viewer_pages import OpenViewer  # noqa: E402

from physcan.modelfile import read_model, write_model  # noqa: E402
from physcan.viewer.browser import launched_chromium  # noqa: E402


def make_textured_copy(mesh_file, out_obj: Path, size: int = 512) -> Path:
    """``mesh_file`` re-exported by trimesh as OBJ + MTL + PNG with a planar (x, z) uv and a
    checker-and-gradient image: a textured input written by another tool than physcan."""
    import numpy as np
    import trimesh
    from PIL import Image
    m = trimesh.load(mesh_file, process=False, force="mesh")
    v = np.asarray(m.vertices)
    lo, span = v.min(axis=0), np.ptp(v, axis=0)
    uv = np.stack([(v[:, 0] - lo[0]) / span[0], (v[:, 1] - lo[1]) / span[1]], axis=1)
    y, x = np.mgrid[0:size, 0:size] / size
    checker = ((np.floor(x * 12) + np.floor(y * 12)) % 2)[..., None]
    img = np.concatenate([0.35 + 0.5 * x[..., None], 0.3 + 0.4 * y[..., None], 0.25 + 0.4 * checker], axis=2)
    visual = trimesh.visual.TextureVisuals(uv=uv, image=Image.fromarray(np.uint8(255 * np.clip(img, 0, 1))))
    trimesh.Trimesh(v, np.asarray(m.faces), visual=visual, process=False).export(out_obj)
    return out_obj


def shoot(browser, model_path: Path, png: Path, overlay: str = "surface") -> None:
    v = OpenViewer(browser, model_path, viewport=(1000, 700))
    try:
        if overlay != "surface":
            v.page.evaluate(f"physcan.setOverlay('{overlay}')")
        v.page.wait_for_timeout(800)
        v.page.screenshot(path=str(png))
    finally:
        v.close()


def main(model_path: str, out_dir: str, textured: str | None = None, overlay: str = "surface") -> None:
    model = read_model(model_path)
    if model.display is None:
        raise SystemExit(f"{model_path}: no display surface (scan a mesh file with this physcan)")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp, launched_chromium() as browser:
        before = write_model(dataclasses.replace(model, display=None), Path(tmp) / f"{model.name}.glb")
        suffix = "" if overlay == "surface" else f"-{overlay}"
        shoot(browser, before, out / f"{model.name}-before{suffix}.png", overlay)
        shoot(browser, Path(model_path), out / f"{model.name}-after{suffix}.png", overlay)
        if textured:
            from physcan.geometry.appearance import attach_display
            prep = model.provenance.get("preparation", {})
            tex = attach_display(dataclasses.replace(model, display=None), textured, prep)
            (Path(tmp) / "t").mkdir()
            shoot(browser, write_model(tex, Path(tmp) / "t" / f"{model.name}.glb"), out / f"{model.name}-textured.png")
    print(f"wrote {out}/{model.name}-before{suffix}.png, -after{suffix}.png" + (", -textured.png" if textured else ""))


if __name__ == "__main__":
    a = sys.argv[1:]
    opt = lambda k: a[a.index(k) + 1] if k in a else None
    main(a[0], a[1], textured=opt("--textured"), overlay=opt("--overlay") or "surface")
