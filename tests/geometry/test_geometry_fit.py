import numpy as np
import pytest

from physcan.bundle.records import GeometryRecords
from physcan.geometry.fit import fit_geometry
from physcan.geometry.multires import build_multires
from physcan.geometry.subdivide import subdivide_midpoint


@pytest.fixture(scope="module")
def records(icosphere):
    m = build_multires(*icosphere, base_vertices=60, levels=2, vertex_color_fn=lambda p: 0.5 + 0 * p)
    return GeometryRecords(
        level_vertices=m.vertices.astype(np.float64),
        level_faces=tuple(f.astype(np.int64) for f in m.level_faces),
        source="simplified-truth",
        vertex_colors=m.vertex_colors.astype(np.float64),
    ), m


def _with(rec, **kw):
    d = dict(level_vertices=rec.level_vertices, level_faces=rec.level_faces, source=rec.source,
             vertex_colors=rec.vertex_colors)
    d.update(kw)
    return GeometryRecords(**d)


def test_round_trip(records):
    rec, m = records
    out = fit_geometry(rec)
    assert out.vertices.dtype == np.float32 and all(f.dtype == np.uint32 for f in out.level_faces)
    assert np.array_equal(out.vertices, m.vertices)
    assert all(np.array_equal(a, b) for a, b in zip(out.level_faces, m.level_faces))
    assert out.level_vertex_counts == m.level_vertex_counts
    assert out.vertex_colors.dtype == np.float32


def test_rejects_faces_past_their_level(records):
    rec, m = records
    f0 = rec.level_faces[0].copy()
    f0[0, 0] = m.level_vertex_counts[0] + 5  # level 0 reaches into level-1 vertices
    with pytest.raises(ValueError, match="level 0: faces use"):
        fit_geometry(_with(rec, level_faces=(f0,) + rec.level_faces[1:]))


def test_rejects_vertex_count_not_subdivision(records):
    rec, _ = records
    with pytest.raises(ValueError, match=r"level 2: .*V_2 = V_1 \+ E_1"):
        fit_geometry(_with(rec, level_faces=rec.level_faces[:2] + (rec.level_faces[1],)))


def test_rejects_retriangulated_level(records):
    rec, m = records
    v1, f1 = subdivide_midpoint(*m.level(0))
    bad = f1.copy()
    # same counts, but a child triangle joining three old vertices replaces a centre one
    bad[3] = rec.level_faces[0][0]
    with pytest.raises(ValueError, match="level 1"):
        fit_geometry(_with(rec, level_faces=(rec.level_faces[0], bad)))


def test_rejects_finest_not_using_all_vertices(records):
    rec, _ = records
    with pytest.raises(ValueError, match="finest"):
        fit_geometry(_with(rec, level_faces=rec.level_faces[:2]))


def test_rejects_bad_source_and_shapes(records):
    rec, _ = records
    with pytest.raises(ValueError, match="source"):
        fit_geometry(_with(rec, source="laser"))
    with pytest.raises(ValueError, match="level_vertices"):
        fit_geometry(_with(rec, level_vertices=rec.level_vertices[:, :2]))
    with pytest.raises(ValueError, match="vertex_colors"):
        fit_geometry(_with(rec, vertex_colors=rec.vertex_colors[:10]))
