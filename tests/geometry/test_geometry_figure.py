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
