"""Any mesh a user brings (PLY, OBJ, STL, OFF, glTF) with a material, as a ground-truth object.

The file is read as it is, brought to metres (``mesh_units``), repaired into one closed
manifold (``geometry.repair``: holes, stray sheets, duplicates, orientation, or a solid
rebuilt from the winding number), then decimated to the facility's truth resolution before
the FEM mesh is built, so time and memory follow what the modalities need — the paper's
meshes are a few thousand vertices — never the input's triangle count:

- the true surface: at most ``TRUTH_VERTICES`` vertices (quadric decimation, ``simplify``);
- the FEM truth: about ``FEM_NODES`` tet nodes (the interior lattice spacing grows with
  the volume; never finer than the truth surface's mean edge).

What was done is recorded in the object's ``preparation`` (scale, repair counts, the
Hausdorff distances input↔repaired and repaired↔truth surface), which a scan copies into
the bundle's manifest and the model's provenance.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import trimesh

from physcan.facility.objects.assemble import assemble_object
from physcan.facility.objects.delaunay_flip import flip_to_delaunay
from physcan.facility.objects.materials import as_material
from physcan.facility.objects.mesh_units import scale_factor
from physcan.facility.objects.uniform_maps import make_uniform_maps
from physcan.facility.objects.virtual_object import VirtualObject
from physcan.geometry.measure import enclosed_volume, surface_distance
from physcan.geometry.repair import repair_surface
from physcan.progress import null_progress

SUFFIXES = (".ply", ".obj", ".stl", ".off", ".glb", ".gltf")

#: Surface vertices of a user mesh's truth (the tiger's is 2,717); up to 1.25× more are kept.
TRUTH_VERTICES = 3000

#: Tet nodes of a user mesh's FEM truth (the tiger's is 9,327; 30k DOF factor in seconds).
FEM_NODES = 9000


def read_mesh_file(path) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (V, 3) float64 (file units) and faces (F, 3) int64 of a mesh file, unprocessed.

    A scene (glTF, OBJ with several objects) is flattened into one mesh with its transforms.

    Raises
    ------
    ValueError
        If the file is missing, has another suffix, cannot be read, or holds points only.
    """
    p = Path(path)
    if p.suffix.lower() not in SUFFIXES:
        raise ValueError(f"{p}: suffix {p.suffix!r}; allowed: {', '.join(SUFFIXES)}")
    if not p.is_file():
        raise ValueError(f"{p}: no such file")
    try:
        loaded = trimesh.load(p, process=False)
    except Exception as err:       # trimesh raises many types for broken files
        raise ValueError(f"{p}: cannot be read as a mesh ({type(err).__name__}: {err})") from None
    if isinstance(loaded, trimesh.Scene):
        geoms = [g for g in loaded.dump() if isinstance(g, trimesh.Trimesh)]
        loaded = trimesh.util.concatenate(geoms) if geoms else trimesh.PointCloud(
            np.vstack([np.asarray(g.vertices) for g in loaded.dump()]) if loaded.geometry else np.zeros((0, 3)))
    v = np.asarray(loaded.vertices, dtype=np.float64)
    f = np.asarray(getattr(loaded, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
    if len(f) == 0:
        raise ValueError(f"{p}: a point cloud ({len(v)} points, no faces), not a surface mesh; "
                         "reconstruct a surface first (e.g. screened Poisson), or scan the object "
                         "with `physcan scan` on the facility's range scanner")
    return v, f


def load_user_object(path, material="plastic", *, units: str | None = None, size=None,
                     truth_vertices: int = TRUTH_VERTICES, fem_nodes: int = FEM_NODES,
                     progress=null_progress, **overrides) -> VirtualObject:
    """Read, scale, repair and decimate the mesh at ``path`` and make it a fixtured VirtualObject.

    Parameters
    ----------
    path : str or Path, a .ply, .obj, .stl, .off, .glb or .gltf file
    material : str, Material or dict of explicit parameters (see ``as_material``)
    units : "mm", "cm", "m", "in" or None — the file's length unit
    size : wanted longest side (m, or a string such as "15cm"), or None
    truth_vertices : int, surface vertices of the truth (a larger input is decimated)
    fem_nodes : int, about how many tet nodes the FEM truth gets
    progress : callable ``(fraction, message)``, one call per step
    overrides : ``young`` (Pa), ``poisson``, ``density`` (kg/m³) replacing the material's

    The mesh is moved so its lowest point is at z = 0 (z is up); nodes up to
    ``fixture_height`` above it are fixed; surface maps are uniform from the material.
    ``preparation`` records what was done.

    Raises
    ------
    ValueError
        For a missing or unreadable file, another suffix, a point cloud, an implausible size
        with neither ``units`` nor ``size`` (see ``mesh_units.scale_factor``), or a surface
        that encloses no volume (a single open sheet).
    """
    p = Path(path)
    unknown = sorted(set(overrides) - {"young", "poisson", "density"})
    if unknown:
        raise ValueError(f"{unknown}: unknown parameters; allowed: young, poisson, density")
    mat = as_material(material)
    if overrides:
        mat = dataclasses.replace(mat, name=f"{mat.name} (modified)", **overrides)
    v, f = read_mesh_file(p)
    progress(0.1, f"read {len(v):,} vertices, {len(f):,} faces")
    k = scale_factor(v[np.unique(f)], units=units, size=size, name=p.name)
    v = v * k
    rv, rf, report = repair_surface(v, f, name=p.name)
    progress(0.4, report.summary())
    tv, tf = truth_surface(rv, rf, truth_vertices)
    decimation = surface_distance(tv, tf, rv, rf, samples=5000)["hausdorff_m"] if len(tv) < len(rv) else 0.0
    progress(0.6, f"truth surface {len(tv):,} vertices (Hausdorff to repaired {decimation * 1e3:.3g} mm)")
    h = fem_spacing(tv, tf, fem_nodes)
    tv = tv.copy()
    z_shift = -float(tv[:, 2].min())
    tv[:, 2] += z_shift
    tol = fixture_height(tv)
    obj, q = assemble_object(p.stem, tv, tf, mat, make_uniform_maps(mat), max_edge=h, support_tol=tol)
    obj, orphans = hold_orphan_nodes(obj)
    progress(1.0, f"FEM truth {len(obj.tet_nodes):,} nodes, {len(obj.tets):,} tets "
                  f"(lattice {h * 1e3:.3g} mm, boundary match {100 * q.boundary_match:.1f} %"
                  + (f"; {orphans} surface nodes in no tet, held" if orphans else "") + ")")
    extent = np.ptp(tv, axis=0)
    preparation = {"source": p.name, "metres_per_unit": k, "extent_m": [float(x) for x in extent],
                   "offset_m": [0.0, 0.0, z_shift],   # file units · k + offset = the truth's frame
                   "repair": report.as_dict(), "repair_summary": report.summary(),
                   "truth_vertices": int(len(tv)), "truth_hausdorff_m": float(decimation),
                   "fem_nodes": int(len(obj.tet_nodes)), "fem_tets": int(len(obj.tets)),
                   "fem_lattice_m": float(h), "fixture_height_m": float(tol),
                   "fixed_nodes": int(obj.fixed_nodes.sum()), "orphan_nodes": orphans,
                   "modalities": list(measurable_modalities(mat, float(extent.max())))}
    if "deformation" not in preparation["modalities"]:
        progress(1.0, f"deformation left out by default: {mat.name} (E = {mat.young:.3g} Pa) moves "
                      "less than the probe's 50 µm noise under 20 N (--only to force it)")
    return dataclasses.replace(obj, preparation=preparation,
                               scan_modalities=tuple(preparation["modalities"]))


def hold_orphan_nodes(obj: VirtualObject) -> tuple[VirtualObject, int]:
    """``obj`` with its orphan nodes held, and their count.

    The tetrahedralizer keeps every surface vertex as a node, even one that no tet touches
    (where the surface is locally thinner than the lattice; 3 of 7,898 nodes on CGAL's
    mannequin scan). Such a node has neither stiffness nor mass, so free it makes the FEM
    matrices singular ("Factor is exactly singular" in the modal analysis); held, it only
    removes zero rows and columns — the other nodes' solution is unchanged, and the orphan
    surface vertex does not move."""
    from physcan.facility.objects.freeze import freeze
    used = np.zeros(len(obj.tet_nodes), dtype=bool)
    used[np.asarray(obj.tets).ravel()] = True
    orphans = int((~used).sum())
    if not orphans:
        return obj, 0
    return freeze(dataclasses.replace(obj, fixed_nodes=np.asarray(obj.fixed_nodes) | ~used)), orphans


def truth_surface(v: np.ndarray, f: np.ndarray, target: int) -> tuple[np.ndarray, np.ndarray]:
    """The repaired surface at the truth resolution, its triangles flipped towards Delaunay for
    the tetrahedralizer.

    Above 1.25 ``target`` vertices: quadric decimation (``geometry.simplify``; where it finds no
    manifold of the input's genus, of the winding-number solid instead). Below a sixth of it
    (a low-poly model: a 12-triangle box would give a 10-node FEM): isotropic remeshing
    (Botsch & Kobbelt 2004, ``gpytoolbox.remesh_botsch``) to about ``target / 2`` vertices,
    kept only if it stays a closed manifold.
    """
    from physcan.geometry.simplify import is_closed_manifold, simplify_surface
    if len(v) > 1.25 * target:        # a few more than asked for is not worth a decimation
        try:
            v, f = simplify_surface(v, f, target_vertices=target, keep_largest=True)
        except ValueError:
            # edge collapse found no manifold of this genus: decimate the winding-number
            # solid instead (closed by construction; thin handles may close up)
            from physcan.geometry.repair import solid_from_winding_number
            wv, wf, _ = solid_from_winding_number(v, f, grid=96)
            v, f = simplify_surface(wv, wf, target_vertices=target, keep_largest=True)
    elif len(v) < target // 6:
        v, f = _remeshed(v, f, target // 2, is_closed_manifold)
    return np.asarray(v, dtype=np.float64), flip_to_delaunay(v, f)


def _remeshed(v, f, vertices, check):
    import gpytoolbox
    area = float(trimesh.Trimesh(v, f, process=False).area)
    h = np.sqrt(4.0 * area / (np.sqrt(3.0) * 2 * vertices))   # F ≈ 2V equilateral triangles
    sv, sf = trimesh.remesh.subdivide_to_size(v, f, 2 * h)     # botsch wants no huge faces
    rv, rf = gpytoolbox.remesh_botsch(np.asarray(sv, dtype=np.float64), np.asarray(sf, dtype=np.int32),
                                      i=10, h=h)
    rf = np.asarray(rf, dtype=np.int64)
    if check(rv, rf) and enclosed_volume(rv, rf) > 0:
        return rv, rf
    return (np.asarray(sv), np.asarray(sf, dtype=np.int64)) if check(sv, sf) else (v, f)


def measurable_modalities(mat, size: float) -> tuple:
    """The modalities a virtual scan of an object of ``mat`` and longest side ``size`` (m)
    can measure, for the scan's default: deformation only where the probe's largest push
    moves the surface more than the arm's position noise. The displacement under force F
    is of the order F / (E · size) (a linear-elastic body of that size); the probe pushes at
    most 20 N against 50 µm of noise, so plastic, wood, clay and steel objects (E ≥ 1 GPa)
    give a Green's function below the noise — the paper, too, probed only the soft tiger."""
    from physcan.facility.instruments.probe import POSITION_NOISE_M
    displacement = 20.0 / (mat.young * size)
    keep = ("deformation",) if displacement >= POSITION_NOISE_M else ()
    return keep + ("contact_texture", "sound")


def fixture_height(v: np.ndarray, min_share: float = 0.05) -> float:
    """Height (m) of the band above z = 0 whose vertices the fixture holds: 1 mm, raised (up
    to a fifth of the object's height) until those vertices span at least ``min_share`` of
    the object's footprint (x–y bounding box). A mesh resting on a rounded side touches the
    support at one or two vertices; held there alone it would turn almost freely, and the
    probe would measure a compliance of the fixture, not of the object."""
    from scipy.spatial import ConvexHull, QhullError
    z = v[:, 2] - v[:, 2].min()
    foot = float(np.prod(np.maximum(np.ptp(v[:, :2], axis=0), 1e-12)))
    tol = 1e-3
    while tol < 0.2 * z.max():
        base = v[z <= tol, :2]
        if len(base) >= 3:
            try:
                if ConvexHull(base).volume >= min_share * foot:     # 2-D hull: volume = area
                    return tol
            except QhullError:
                pass
        tol *= 1.25
    return min(tol, 0.2 * float(z.max()))


def fem_spacing(v: np.ndarray, f: np.ndarray, nodes: int) -> float:
    """Interior lattice spacing (m) that gives about ``nodes`` tet nodes: a body-centred cubic
    lattice has 2 points per h³, so h = (2 · volume / interior nodes)^(1/3); never below the
    surface's mean edge (``tetmesh`` needs the lattice no finer than the surface)."""
    edge = float(np.linalg.norm(v[f] - v[np.roll(f, 1, axis=1)], axis=2).mean())
    interior = max(nodes - len(v), nodes // 4)
    return max(edge, (2.0 * enclosed_volume(v, f) / interior) ** (1.0 / 3.0))


def mesh_options(obj: str, units=None, size=None, stage=None) -> dict:
    """Keyword arguments of ``get_object`` for the CLI's ``--units``/``--size`` and a progress
    stage: empty for a built-in object (which has a fixed size).

    Raises
    ------
    ValueError
        If ``units`` or ``size`` is given for a built-in object.
    """
    if Path(str(obj)).suffix.lower() not in SUFFIXES:
        if units is not None or size is not None:
            raise ValueError(f"--units/--size apply to a mesh file; {obj!r} is a built-in object "
                             "of fixed size")
        return {}
    progress = stage("mesh: repair + FEM truth") if stage is not None else null_progress
    return {"units": units, "size": size, "progress": progress}
