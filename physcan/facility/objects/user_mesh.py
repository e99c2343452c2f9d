"""A user's watertight mesh (PLY, OBJ, STL, glTF) with a material, as a ground-truth object."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

from physcan.facility.objects.assemble import assemble_object
from physcan.facility.objects.materials import as_material
from physcan.facility.objects.uniform_maps import make_uniform_maps
from physcan.facility.objects.virtual_object import VirtualObject

SUFFIXES = (".ply", ".obj", ".stl", ".glb", ".gltf")


def load_user_object(path, material="plastic") -> VirtualObject:
    """Load a closed mesh from ``path`` and make it a fixtured VirtualObject.

    Parameters
    ----------
    path : str or Path, a .ply, .obj, .stl, .glb or .gltf file in metres
    material : str, Material or dict of explicit parameters (see ``as_material``)

    The mesh is moved so its lowest point is at z = 0; nodes with z ≤ 1 mm are fixed;
    surface maps are uniform from the material.

    Raises
    ------
    ValueError
        If the file is missing, has another suffix, or the mesh is not a single watertight,
        consistently oriented manifold.
    """
    p = Path(path)
    if p.suffix.lower() not in SUFFIXES:
        raise ValueError(f"{p}: suffix {p.suffix!r}; allowed: {', '.join(SUFFIXES)}")
    if not p.is_file():
        raise ValueError(f"{p}: no such file")
    mat = as_material(material)
    mesh = trimesh.load(p, force="mesh")
    mesh.merge_vertices()
    mesh.update_faces(mesh.nondegenerate_faces())
    mesh.remove_unreferenced_vertices()
    hint = ("repair it (e.g. fill holes and remove duplicate sheets in MeshLab or Blender's "
            "3D-Print toolbox) and export again")
    if not mesh.is_watertight:
        raise ValueError(f"{p}: mesh is not watertight (it has open boundary edges or edges "
                         f"shared by more than two faces); {hint}")
    if not mesh.is_winding_consistent:
        raise ValueError(f"{p}: mesh is not a consistently oriented manifold; {hint}")
    if len(mesh.split(only_watertight=False)) != 1:
        raise ValueError(f"{p}: mesh has several separate parts; keep one closed part")
    if mesh.volume < 0:
        mesh.invert()
    v = np.array(mesh.vertices, dtype=np.float64)
    v[:, 2] -= v[:, 2].min()
    obj, _ = assemble_object(p.stem, v, np.asarray(mesh.faces), mat, make_uniform_maps(mat))
    return obj
