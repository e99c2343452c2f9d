import numpy as np
import pytest

from physcan.facility.instruments.range_flow import observe_flow, prepare_flow
from physcan.plan.probes import plan_views
from physcan.facility.objects.block import make_block


@pytest.fixture(scope="module")
def setup():
    obj = make_block(divisions=(8, 6, 4), material="soft-toy")
    views = [{"position": [0.0, -0.4, 0.2], "target": [0.0, 0.0, 0.02]}]
    return obj, views, prepare_flow(obj, views, n_features=3000, patch_radius=0.01, seed=0)


def test_flow_only_where_visible(setup):
    obj, views, fs = setup
    s = fs.starts[0]
    assert 0 < len(s) < 3000
    # the camera is in front (−y) and above: it sees the front face and the top, nothing else
    front = np.isclose(s[:, 1], -0.025)
    top = np.isclose(s[:, 2], 0.04)
    assert np.all(front | top)
    assert front.sum() > 100 and top.sum() > 100


def test_flow_noise_and_consistent_outlier_patches(setup):
    obj, _, fs = setup
    u = np.tile([0.0, 0.0, -1e-3], len(obj.tet_nodes)).astype(float)
    rng = np.random.default_rng(0)
    (clean,) = observe_flow(fs, u, rng, noise_std=1e-5, patches_per_view=0.0)
    assert np.abs(clean.displacement - [0, 0, -1e-3]).max() < 1e-4
    assert clean.displacement.dtype == np.float32
    (patched,) = observe_flow(fs, u, np.random.default_rng(5), noise_std=0.0, patches_per_view=3.0)
    wrong = np.any(np.abs(patched.displacement - [0, 0, -1e-3]) > 1e-6, axis=1)
    assert wrong.sum() > 5
    vals = np.unique(np.round(patched.displacement[wrong], 9), axis=0)
    assert len(vals) <= 10                                           # a few patches, one vector each


def test_plan_views_rejects_bad_count():
    from physcan.geometry.model import MultiresMesh
    o = make_block(divisions=(2, 2, 2))
    m = MultiresMesh(vertices=o.surface_vertices.astype(np.float32),
                     level_faces=(o.surface_faces.astype(np.uint32),), source="user-mesh")
    assert len(plan_views(m, 3)) == 3
    with pytest.raises(ValueError, match="n_views"):
        plan_views(m, 0)
