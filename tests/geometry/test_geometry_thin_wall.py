"""Regression: piercing a thin wall must land on the front-facing side (the pot's 5 mm wall)."""
import numpy as np
import trimesh

from physcan.facility.objects.registry import get_object
from physcan.geometry.multires import build_multires

MAX_FLIPPED_FRACTION = 0.01   # vertices whose normal opposes the true surface's there
VOLUME_RTOL = 0.03            # a fold inside out shrinks the enclosed volume


def test_pot_levels_do_not_fold_onto_the_inner_wall():
    obj = get_object("pot")
    truth = trimesh.Trimesh(obj.surface_vertices, obj.surface_faces, process=False)
    mesh = build_multires(obj.surface_vertices, obj.surface_faces, base_vertices=150, levels=2)
    v, f = mesh.level(-1)
    _, _, tri = trimesh.proximity.closest_point(truth, v.astype(np.float64))
    agree = np.sum(mesh.vertex_normals(-1) * truth.face_normals[tri], axis=1)
    assert np.mean(agree < 0) <= MAX_FLIPPED_FRACTION
    volume = trimesh.Trimesh(v.astype(np.float64), f.astype(np.int64), process=False).volume
    assert abs(volume - truth.volume) <= VOLUME_RTOL * truth.volume
