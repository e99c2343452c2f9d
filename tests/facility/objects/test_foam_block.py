import numpy as np
import pytest
import trimesh

from physcan.facility.objects.foam_block import make_foam_block, make_foam_block_mesh
from physcan.facility.objects.registry import get_object
from physcan.facility.truth.tetmesh import tet_volumes


def test_foam_block_is_a_closed_heterogeneous_pad_on_the_table():
    o = make_foam_block()
    m = trimesh.Trimesh(o.surface_vertices, o.surface_faces, process=False)
    assert m.is_watertight and m.volume == pytest.approx(0.08 * 0.06 * 0.02, rel=1e-9)
    assert tet_volumes(o.tet_nodes, o.tets).min() > 0
    assert o.young.max() / o.young.min() == pytest.approx(6.0, rel=1e-9)
    assert np.all(o.tet_nodes[o.fixed_nodes, 2] == 0.0) and o.fixed_nodes.sum() == 17 * 13
    mesh = make_foam_block_mesh(o)
    assert mesh.levels == 1 and mesh.level_vertex_counts[0] == len(o.surface_vertices)


def test_foam_block_is_deterministic_and_homogeneous_at_contrast_one():
    np.testing.assert_array_equal(make_foam_block(seed=3).young, make_foam_block(seed=3).young)
    assert not np.array_equal(make_foam_block(seed=3).young, make_foam_block(seed=4).young)
    assert np.ptp(make_foam_block(divisions=(4, 3, 2), contrast=1.0).young) == 0.0


def test_foam_block_by_name():
    assert get_object("foam_block", divisions=(4, 3, 2)).name == "foam_block"


def test_foam_block_rejects_contrast_below_one():
    with pytest.raises(ValueError, match="contrast"):
        make_foam_block(contrast=0.5)
