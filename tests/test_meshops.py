"""Mesh-graph helpers shared by the modalities."""
import numpy as np

from physcan.meshops import nearest_source


def _strip(n):
    """A triangle strip over vertices 0…n−1 in a row: vertex i is i hops from vertex 0."""
    top = np.arange(0, n, 2)
    faces = [[i, i + 1, i + 2] for i in range(n - 2)]
    return np.array(faces), top


def test_nearest_source_is_nearest_in_hops():
    faces, _ = _strip(9)
    near = nearest_source(faces, 9, np.array([0, 8]))
    assert near[0] == 0 and near[8] == 1
    assert near[1] == 0 and near[7] == 1


def test_unreachable_vertices_are_minus_one():
    faces = np.array([[0, 1, 2], [3, 4, 5]])
    near = nearest_source(faces, 6, np.array([1]))
    assert list(near) == [0, 0, 0, -1, -1, -1]


def test_sound_any_vertex_with_gain_columns():
    from physcan.geometry.model import MultiresMesh
    from physcan.geometry.subdivide import subdivide_midpoint, unique_edges
    from physcan.sound.model import ModalModel
    from physcan.sound.synth import contact_gains, gain_columns
    v = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    f = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    v1, f1 = subdivide_midpoint(v, f)
    mesh = MultiresMesh(vertices=v1.astype(np.float32), source="user-mesh",
                        level_faces=(f.astype(np.uint32), f1.astype(np.uint32)))
    gains = np.arange(12, dtype=np.float32).reshape(2, 6)
    sound = ModalModel(frequencies=np.array([100, 200], np.float32), decay_rates=np.array([1, 2], np.float32),
                       gains=gains, vertex_ids=np.arange(6, dtype=np.uint32), sample_rate=44100.0)
    cols = gain_columns(sound, mesh)
    assert len(cols) == len(v1)
    edges, _ = unique_edges(f)
    for k, (a, b) in enumerate(edges):   # midpoint 6 + k sounds like one of its parents
        assert cols[6 + k] in (int(a), int(b))
    g = contact_gains(sound, (f1[0], np.array([0.2, 0.3, 0.5])), columns=cols)
    assert g.shape == (2,) and np.all(np.isfinite(g))
