"""Repair of broken surfaces: each defect a raw scan has, on a sphere whose truth is known."""
import numpy as np
import pytest
import trimesh

from physcan.geometry.measure import enclosed_volume
from physcan.geometry.repair import repair_surface, split_non_manifold_vertices
from physcan.geometry.simplify import is_closed_manifold

R = 0.05
#: A repaired closed-input surface must stay within this fraction of the bounding-box
#: diagonal of the input (the issue's goal: 1 %).
HAUSDORFF_GOAL = 0.01


@pytest.fixture(scope="module")
def sphere():
    s = trimesh.creation.icosphere(3, radius=R)
    return np.array(s.vertices), np.array(s.faces)


def _ok(v, f, rel=0.01):
    """A closed manifold enclosing the icosphere's volume (to ``rel``)."""
    assert is_closed_manifold(v, f)
    s = trimesh.creation.icosphere(3, radius=R)
    assert enclosed_volume(v, f) == pytest.approx(s.volume, rel=rel)


def test_closed_manifold_is_left_alone(sphere):
    v, f, r = repair_surface(*sphere)
    assert r.method == "none" and r.changes() == [] and len(f) == len(sphere[1])


def test_holes_are_filled(sphere):
    v, f = sphere
    # two holes: the fans of faces around the top and the bottom vertex
    poles = [int(np.argmax(v[:, 2])), int(np.argmin(v[:, 2]))]
    fan = np.isin(f, poles).any(axis=1)
    rv, rf, r = repair_surface(v, f[~fan])
    _ok(rv, rf)
    assert r.holes_filled == 2 and r.method == "patched"
    # the cap's points are at most the hole's radius from the input's rim
    ring = v[np.setdiff1d(np.unique(f[fan & np.isin(f, poles[0]).any(axis=1)]), poles)]
    radius = np.linalg.norm(ring[:, :2], axis=1).max()
    assert 0.5 * radius < r.hausdorff_m <= radius


def test_flipped_faces_are_reoriented_outward(sphere):
    v, f = sphere
    g = f.copy()
    g[::5] = g[::5, ::-1]
    rv, rf, r = repair_surface(v, g)
    _ok(rv, rf, rel=1e-9)
    assert r.flipped_faces == len(g[::5])
    rv, rf, r = repair_surface(v, f[:, ::-1])        # all inside out
    assert enclosed_volume(rv, rf) > 0 and r.flipped_faces == len(f)


def test_duplicate_faces_and_vertices_are_dropped(sphere):
    v, f = sphere
    # a second copy of every vertex used by the last 100 faces, and 40 repeated faces
    vv = np.vstack([v, v])
    ff = np.vstack([f[:-100], f[-100:] + len(v), f[:30], f[40:50, ::-1]])
    rv, rf, r = repair_surface(vv, ff)
    _ok(rv, rf, rel=1e-9)
    assert r.duplicate_faces == 40 and r.merged_vertices >= 1
    assert r.hausdorff_fraction < 1e-9


def test_stray_sheet_is_dropped_even_when_wider(sphere):
    v, f = sphere
    sheet = trimesh.creation.box((0.3, 0.3, 1e-4))        # wider than the sphere
    sheet.apply_translation((0, 0, 0.2))
    top = sheet.triangles_center[:, 2] > 0.2
    sf = np.asarray(sheet.faces)[top] + len(v)
    rv, rf, r = repair_surface(np.vstack([v, sheet.vertices]), np.vstack([f, sf]))
    _ok(rv, rf, rel=1e-9)
    assert r.dropped_parts == 1 and r.dropped_faces == len(sf)
    # what was left out is far; nothing was added
    assert r.input_to_repaired_m > 0.1 and r.repaired_to_input_m < 1e-9


def test_sheet_glued_along_an_edge_is_cut_off(sphere):
    v, f = sphere
    a, b = f[0, 0], f[0, 1]
    fin = np.array([[a, b, len(v)]])                    # a fin: a third face on edge a–b
    tip = (v[a] + v[b]) / 2 * 1.5
    rv, rf, r = repair_surface(np.vstack([v, tip]), np.vstack([f, fin]))
    _ok(rv, rf, rel=1e-9)
    assert r.non_manifold_faces == 1


def test_one_non_manifold_vertex_is_split(sphere):
    # two spheres touching at one shared vertex pass trimesh's watertight check
    v, f = sphere
    top = int(np.argmax(v[:, 2]))
    w = v.copy()
    w[:, 2] = 2 * v[top, 2] - v[:, 2]
    m = trimesh.Trimesh(np.vstack([v, w]), np.vstack([f, f[:, ::-1] + len(v)]))   # merges
    assert m.is_watertight and not is_closed_manifold(m.vertices, m.faces)
    rv, rf, r = repair_surface(m.vertices, m.faces)
    _ok(rv, rf, rel=1e-9)
    assert r.split_vertices == 1 and r.dropped_parts == 1


def test_split_non_manifold_vertices_keeps_a_manifold(sphere):
    v, f = sphere
    nv, nf, n = split_non_manifold_vertices(v, f)
    assert n == 0 and len(nv) == len(v) and np.array_equal(nv[nf], v[f])


def test_overlapping_solids_become_their_union(sphere):
    v, f = sphere
    w = v + (0.05, 0, 0)
    rv, rf, r = repair_surface(np.vstack([v, w]), np.vstack([f, f + len(v)]))
    assert r.method == "winding-number" and is_closed_manifold(rv, rf)
    # union of two spheres of radius R at distance R: 2·V − lens; lens = 5πR³/12
    union = 2 * 4 / 3 * np.pi * R ** 3 - 5 * np.pi * R ** 3 / 12
    assert enclosed_volume(rv, rf) == pytest.approx(union, rel=0.05)


def test_single_open_sheet_is_refused():
    g = trimesh.creation.box((0.1, 0.1, 0.0))
    flat = trimesh.Trimesh(*trimesh.remesh.subdivide(g.vertices, g.faces[g.face_normals[:, 2] > 0.5]))
    with pytest.raises(ValueError, match="sheet.*encloses no volume|encloses no volume"):
        repair_surface(flat.vertices, flat.faces, name="sheet.ply")


def test_point_cloud_gets_its_own_message():
    with pytest.raises(ValueError, match="cloud.ply: no faces.*point cloud"):
        repair_surface(np.random.default_rng(0).normal(size=(50, 3)), np.zeros((0, 3), int),
                       name="cloud.ply")


def test_summary_names_changes_and_hausdorff(sphere):
    v, f = sphere
    _, _, r = repair_surface(v, f[3:])
    text = r.summary()
    assert "holes filled" in text and "Hausdorff" in text and "mm" in text
    assert r.as_dict()["input_faces"] == len(f) - 3


def test_a_big_input_is_decimated_before_repair():
    s = trimesh.creation.icosphere(4, radius=R)              # 5,120 faces
    f = np.asarray(s.faces)[1:]                               # and a hole
    rv, rf, r = repair_surface(s.vertices, f, max_faces=1000)
    assert is_closed_manifold(rv, rf) and r.method == "patched"   # the hole may collapse first
    assert r.decimated_faces >= len(f) - 1000 and len(rf) <= 1000 + r.hole_faces
    assert r.hausdorff_fraction < HAUSDORFF_GOAL


def test_a_curved_open_sheet_gets_a_flat_back_and_a_bowl_scan_is_closed(sphere):
    v, f = sphere
    c = trimesh.Trimesh(v, f).triangles_center[:, 2]
    rv, rf, r = repair_surface(v, f[c > 0.6 * R], name="cap.ply")   # a small cap: 55 % missing
    assert r.method == "relief-back" and is_closed_manifold(rv, rf) and r.open_share > 0.4
    assert r.input_to_repaired_m < 1e-9                             # the front is the input
    assert "the back is invented" in r.summary()
    rv, rf, r = repair_surface(v, f[c > -0.3 * R])                   # the underside missing
    assert is_closed_manifold(rv, rf) and r.holes_filled == 1 and r.method == "patched"


def _relief_sheet(n=41, side=0.1, amplitude=0.03):
    """The top of a relief plaque, z = A cos(πx/L) cos(πy/L) on [−L/2, L/2]², as a grid sheet."""
    x = np.linspace(-side / 2, side / 2, n)
    xx, yy = np.meshgrid(x, x, indexing="ij")
    zz = amplitude * np.cos(np.pi * xx / side) * np.cos(np.pi * yy / side)
    v = np.stack([xx, yy, zz], -1).reshape(-1, 3)
    i = np.arange(n * n).reshape(n, n)
    a, b, c, d = i[:-1, :-1].ravel(), i[1:, :-1].ravel(), i[1:, 1:].ravel(), i[:-1, 1:].ravel()
    return v, np.vstack([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])


def test_a_relief_scanned_from_the_front_is_extruded_to_a_flat_back():
    # truth: the solid under the relief down to a plane a tenth of its depth below its
    # lowest point (the rim, z = 0): V = A L² (2/π)² + 0.1 A L²
    from physcan.geometry.repair_relief import BACK_MARGIN
    side, amp = 0.1, 0.03
    v, f = _relief_sheet(side=side, amplitude=amp)
    rv, rf, r = repair_surface(v, f[:, ::-1], name="relief.ply")     # either orientation
    assert r.method == "relief-back" and is_closed_manifold(rv, rf)
    truth = amp * side ** 2 * (2 / np.pi) ** 2 + BACK_MARGIN * amp * side ** 2
    assert enclosed_volume(rv, rf) == pytest.approx(truth, rel=0.01)
    assert r.back_offset_m == pytest.approx(BACK_MARGIN * amp)
    assert rv[:, 2].max() == pytest.approx(amp) and rv[:, 2].min() == pytest.approx(-BACK_MARGIN * amp)
    with pytest.raises(ValueError, match="flat.ply: a flat open sheet.*encloses no volume"):
        repair_surface(*_relief_sheet(side=side, amplitude=0.02 * side), name="flat.ply")


def test_open_pieces_that_bound_a_solid_together_are_rebuilt_whole(sphere):
    # the sphere as four open pieces, each with vertices of its own (a CAD export or a
    # scan in patches, like CGAL's pig.stl): keeping the largest piece and capping it would
    # keep a quarter; the winding number of all of them is the solid
    v, f = sphere
    c = trimesh.Trimesh(v, f).triangles_center
    quadrant = (c[:, 0] > 0).astype(int) * 2 + (c[:, 1] > 0)
    vs, fs = [], []
    for k in range(4):
        used, sub = np.unique(f[quadrant == k], return_inverse=True)
        fs.append(sub.reshape(-1, 3) + sum(len(x) for x in vs))
        vs.append(v[used] * (1 + 1e-3 * k))          # not merged back into one surface
    rv, rf, r = repair_surface(np.vstack(vs), np.vstack(fs))
    assert r.method == "winding-number"
    _ok(rv, rf, rel=0.05)                             # grid 64: about 1.5 % of the volume
    assert r.hausdorff_fraction < HAUSDORFF_GOAL


def test_degenerate_faces_are_dropped_by_topology_so_a_zero_area_sliver_keeps_it_closed(sphere):
    from physcan.geometry.repair import drop_degenerate_faces
    v, f = sphere
    a, b, c = f[0]
    m = len(v)                                        # a T-junction on edge a-b, closed by a sliver
    f2 = np.vstack([f[1:], [[a, m, c], [m, b, c], [m, a, b]]])
    v2 = np.vstack([v, (v[a] + v[b]) / 2])
    assert is_closed_manifold(v2, f2)
    kept, degenerate, duplicate = drop_degenerate_faces(np.vstack([f2, f2[:2, ::-1], [[a, a, b]]]))
    assert (degenerate, duplicate) == (1, 2) and len(kept) == len(f2)
    assert is_closed_manifold(v2, kept)               # the zero-area sliver stays
    by_area = trimesh.Trimesh(v2, f2, process=False)
    assert not by_area.nondegenerate_faces().all()    # what area would have dropped (opening it)
