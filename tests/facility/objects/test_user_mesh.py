import numpy as np
import pytest
import trimesh

from physcan.facility.objects.materials import Material, get_material
from physcan.facility.objects.registry import get_object
from physcan.facility.objects.user_mesh import load_user_object


@pytest.mark.parametrize("suffix", [".ply", ".stl", ".obj", ".glb"])
def test_user_mesh_round_trip(tmp_path, suffix):
    s = trimesh.creation.icosphere(2, radius=0.03)
    s.apply_translation((0.01, 0.0, 0.05))
    path = tmp_path / f"ball{suffix}"
    s.export(path)
    o = load_user_object(path, material="steel")
    assert o.material == "steel" and o.surface_vertices[:, 2].min() == 0.0
    assert len(o.surface_vertices) == len(s.vertices)
    vol = trimesh.Trimesh(o.surface_vertices, o.surface_faces, process=False).volume
    assert vol == pytest.approx(s.volume, rel=1e-6)
    assert o.young.min() == 200e9 and o.fixed_nodes.sum() >= 1
    assert np.all(o.maps.mu(o.surface_vertices) == 0.5)


def test_user_mesh_accepts_explicit_parameters(tmp_path):
    path = tmp_path / "b.ply"
    trimesh.creation.icosphere(1, radius=0.02).export(path)
    o = load_user_object(path, material={"young": 1e6, "poisson": 0.3, "density": 900.0})
    assert o.material == "custom" and o.young[0] == 1e6


def test_non_watertight_mesh_is_rejected(tmp_path):
    s = trimesh.creation.icosphere(2, radius=0.03)
    s.update_faces(np.arange(len(s.faces)) != 0)
    path = tmp_path / "holey.stl"
    s.export(path)
    with pytest.raises(ValueError, match="holey.stl.*not watertight"):
        load_user_object(path)


def test_bad_suffix_and_missing_file(tmp_path):
    with pytest.raises(ValueError, match="allowed"):
        load_user_object(tmp_path / "x.txt")
    with pytest.raises(ValueError, match="no such file"):
        load_user_object(tmp_path / "x.ply")


def test_registry_names_and_errors(tmp_path):
    assert get_object("block").name == "block"
    assert get_object("block", material="steel").material == "steel"
    with pytest.raises(ValueError, match="tiger, pot, block"):
        get_object("teapot")
    with pytest.raises(ValueError, match="cannot be set"):
        get_object("pot", material="steel")


def test_material_lookup_lists_known_names():
    assert get_material("clay").young == pytest.approx(20e9)
    with pytest.raises(ValueError, match="clay.*soft-toy|soft-toy"):
        get_material("glass")
    with pytest.raises(ValueError, match="poisson"):
        Material("x", 1e6, 0.5, 1000.0, (0.0, 0.0), 0.5)
    soft, clay = get_material("soft-toy"), get_material("clay")
    assert soft.young < 1e5 and clay.young > 1e10
    # clay rings: decay at 1 kHz gives T60 between 0.5 and 5 s; the toy is dull
    w = 2 * np.pi * 1000
    d = clay.rayleigh[0] / 2 + clay.rayleigh[1] * w ** 2 / 2
    assert 0.5 < 6.91 / d < 5
    assert soft.rayleigh[0] / 2 + soft.rayleigh[1] * (2 * np.pi * 100) ** 2 / 2 > 100
