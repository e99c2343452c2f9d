import time

import numpy as np

from physcan.geometry.figure import figure_geometry
from physcan.geometry.multires import build_multires

FIGURE_S = 5.0  # seconds, for a ~10k-face model plus its reference


def test_writes_png_with_reference_and_colours(bumpy, tmp_path):
    m = build_multires(*bumpy, levels=2, vertex_color_fn=lambda p: 0.5 + 4 * p)
    path = tmp_path / "fig3.png"
    t0 = time.perf_counter()
    out = figure_geometry(m, path, reference=bumpy)
    assert time.perf_counter() - t0 < FIGURE_S
    data = path.read_bytes()
    assert out == path and data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
    assert [p.name for p in tmp_path.iterdir()] == ["fig3.png"]  # no temporary left behind


def test_single_level_without_reference(icosphere, tmp_path):
    m = build_multires(*icosphere, levels=0)
    figure_geometry(m, tmp_path / "base.png")
    assert (tmp_path / "base.png").stat().st_size > 1000


def test_textured_model_gets_a_fourth_panel(bumpy, tmp_path):
    import dataclasses
    import io

    from PIL import Image
    m = build_multires(*bumpy, levels=1)
    f = m.level_faces[-1]
    rng = np.random.default_rng(0)
    buf = io.BytesIO()
    Image.fromarray(rng.integers(0, 256, (16, 16, 3), dtype=np.uint8)).save(buf, format="PNG")
    tex = dataclasses.replace(m, corner_uv=rng.uniform(0, 1, (len(f), 3, 2)).astype(np.float32),
                              texture_png=buf.getvalue())
    figure_geometry(m, tmp_path / "three.png", reference=bumpy)
    figure_geometry(tex, tmp_path / "four.png", reference=bumpy)
    w3 = Image.open(tmp_path / "three.png").size[0]
    w4 = Image.open(tmp_path / "four.png").size[0]
    assert w4 == round(w3 * 4 / 3)


def test_raw_scan_mesh_panel_is_labelled_and_decimated(bumpy, tmp_path):
    m = build_multires(*bumpy, levels=1)
    t0 = time.perf_counter()
    figure_geometry(m, tmp_path / "raw.png", reference=bumpy, reference_label="raw scan mesh",
                    max_reference_faces=500)  # forces the decimation path
    assert time.perf_counter() - t0 < FIGURE_S
    assert (tmp_path / "raw.png").stat().st_size > 10_000
