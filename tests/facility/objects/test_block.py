import numpy as np
import pytest
import trimesh

from physcan.facility.objects.block import make_block
from physcan.facility.truth.tetmesh import tet_volumes


def test_block_surface_is_closed_box_with_positive_tets():
    o = make_block()
    m = trimesh.Trimesh(o.surface_vertices, o.surface_faces, process=False)
    assert m.is_watertight and m.is_winding_consistent
    assert m.volume == pytest.approx(0.08 * 0.05 * 0.04, rel=1e-9)
    v = tet_volumes(o.tet_nodes, o.tets)
    assert v.min() > 0 and v.sum() == pytest.approx(m.volume, rel=1e-9)
    np.testing.assert_array_equal(o.tet_nodes[o.surface_node], o.surface_vertices)
    assert o.surface_vertices[:, 2].min() == 0.0


def test_block_fixed_nodes_are_the_bottom_face():
    o = make_block(divisions=(4, 3, 2))
    assert o.fixed_nodes.sum() == 5 * 4
    assert np.all(o.tet_nodes[o.fixed_nodes, 2] == 0.0)
    assert o.young.shape == (len(o.tets),) and np.all(o.young == 2e6)
    assert o.maps.mu(o.surface_vertices).shape == (len(o.surface_vertices),)
    assert o.maps.roughness(o.surface_vertices[:3]).shape == (3, 4)


def test_block_rejects_bad_size_and_material():
    with pytest.raises(ValueError, match="size"):
        make_block(size=(0.1, -0.1, 0.1))
    with pytest.raises(ValueError, match="known materials"):
        make_block(material="unobtainium")
