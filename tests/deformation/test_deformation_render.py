import numpy as np
import pytest

from physcan.deformation.figure import figure_deformation
from physcan.deformation.render import displacement_at_level, point_force_load, render_deformation
from physcan.deformation.validate import validate_deformation
from physcan.modelfile.behavior import BehaviorModel


def test_render_is_linear_and_checks_shapes(truth):
    n = len(truth.free_ids)
    rng = np.random.default_rng(0)
    p1, p2 = rng.standard_normal((n, 3)), rng.standard_normal((n, 3))
    u = render_deformation(truth, p1 + 2 * p2)
    np.testing.assert_allclose(u, render_deformation(truth, p1) + 2 * render_deformation(truth, p2),
                               rtol=1e-9, atol=1e-15)
    stacked = render_deformation(truth, np.stack([p1.ravel(), p2.ravel()], 1))
    np.testing.assert_allclose(stacked[:, 0], render_deformation(truth, p1).ravel())
    with pytest.raises(ValueError, match="loads must be"):
        render_deformation(truth, np.zeros((n + 1, 3)))
    with pytest.raises(ValueError, match="finite"):
        render_deformation(truth, np.full((n, 3), np.nan))


def test_point_force_rejects_fixed_vertex(truth):
    with pytest.raises(ValueError, match="not a free vertex"):
        point_force_load(truth, int(truth.fixed_ids[0]), [0, 0, -1.0])


def test_finest_level_display_is_zero_at_fixture(truth, mesh):
    v = int(truth.free_ids[np.argmax(mesh.vertices[truth.free_ids, 2])])
    u = render_deformation(truth, point_force_load(truth, v, [0, 0, -1.0]))
    uf = displacement_at_level(truth, mesh, u, 1)
    assert uf.shape == (mesh.level_vertex_counts[1], 3)
    assert np.all(uf[truth.fixed_ids.astype(np.int64)] == 0)
    assert uf[v, 2] < 0                                       # pushed down, moves down


def test_validate_predicts_holdout_probes(fitted, scan, mesh):
    model = BehaviorModel(name="block", mesh=mesh, deformation=fitted)
    out = validate_deformation(model, scan[3])
    assert out["n"] == len(scan[0]["holdout"])
    assert out["new_directions"]["tip_rel_median"] < 0.1
    assert out["new_vertices"]["tip_rel_median"] < 0.4
    assert out["all"]["field_rel_median"] < 0.3


def test_figure_writes_png(fitted, scan, mesh, tmp_path):
    model = BehaviorModel(name="block", mesh=mesh, deformation=fitted)
    p = figure_deformation(model, scan[3], tmp_path / "fig5.png")
    assert p.exists() and p.read_bytes()[:4] == b"\x89PNG"
    with pytest.raises(ValueError, match="deformation"):
        figure_deformation(BehaviorModel(name="x", mesh=mesh), None, tmp_path / "x.png")


def test_figure_shows_the_fem_truth_of_the_poke_when_given(fitted, scan, mesh, block, tmp_path):
    import matplotlib.image as mpimg
    model = BehaviorModel(name="block", mesh=mesh, deformation=fitted)
    plain = mpimg.imread(figure_deformation(model, scan[3], tmp_path / "a.png"))
    from physcan.facility.truth.elasticity import true_poke_displacement

    def true_poke(vertex, direction):
        return true_poke_displacement(block, mesh, fitted.level, vertex, direction)
    graded = mpimg.imread(figure_deformation(model, scan[3], tmp_path / "b.png", true_poke=true_poke))
    assert graded.shape[1] > 1.2 * plain.shape[1]           # a fifth panel
