"""Free-space carving: rays that saw through a region remove it; a lone bad return carves nothing."""
import numpy as np
import pytest
import trimesh

from physcan.bundle.scan_records import RangeScan
from physcan.pinhole import intrinsics_for, look_at_pose, pixel_rays
from physcan.geometry.carve import carve_free_space, free_depth_image, free_slack

SIDE = 0.04          # m, the cube standing for a Poisson solid
NOISE = 1e-4         # m, a precise scanner: the margin is negligible
VOLUME_RTOL = 0.12   # carved volume vs the exact one (voxels of 1.5 mm on a 4 cm cube)


def _cube():
    box = trimesh.creation.box(extents=(SIDE, SIDE, SIDE))
    box.apply_translation((0, 0, SIDE / 2))
    return np.asarray(box.vertices), np.asarray(box.faces)


def _scan_down(depth_z: float, w: int = 120, h: int = 120) -> RangeScan:
    """A sensor 0.8 m above the cube looking down; every pixel returns a point at height depth_z."""
    pose = look_at_pose((0.0, 0.0, 0.8), (0.0, 0.0, 0.0))
    K = intrinsics_for(w, h, 8.0)
    d, pix = pixel_rays(K, w, h)
    cz = (pose[:3, :3] @ d.T).T[:, 2]           # world z of each unit ray
    t = (depth_z - 0.8) / cz
    pts = d * t[:, None]
    return RangeScan(points=pts, confidence=np.ones(len(pts)), pose=pose, intrinsics=K, image_shape=(h, w),
                     pixels=pix, noise_m=NOISE, reference_distance_m=0.8)


def test_rays_through_the_top_half_carve_it_away():
    v, f = _cube()
    scan = _scan_down(SIDE / 2)  # the rays claim the cube's upper half is empty
    fd = [free_depth_image(scan, np.ones(len(scan.points), bool))]
    stats = {}
    cv, cf = carve_free_space(v, f, [scan], fd, stats=stats)
    m = trimesh.Trimesh(cv, cf, process=False)
    assert m.is_watertight and m.euler_number == 2
    assert m.volume == pytest.approx(SIDE ** 2 * SIDE / 2, rel=VOLUME_RTOL)
    assert cv[:, 2].max() < SIDE / 2 + 0.003
    assert stats["carved_m3"] == pytest.approx(SIDE ** 3 / 2, rel=VOLUME_RTOL)


def test_a_lone_too_deep_return_carves_nothing():
    v, f = _cube()
    scan = _scan_down(SIDE)  # every ray ends on the top face: nothing inside is free
    pts = scan.points.copy()
    k = len(pts) // 2 + 60  # one pixel near the centre reports a return 3 cm too deep
    pts[k] *= (0.8 - SIDE + 0.03) / (0.8 - SIDE)
    bad = RangeScan(points=pts, confidence=scan.confidence, pose=scan.pose, intrinsics=scan.intrinsics,
                    image_shape=scan.image_shape, pixels=scan.pixels, noise_m=NOISE, reference_distance_m=0.8)
    fd = [free_depth_image(bad, np.ones(len(pts), bool))]
    inside = np.array([[0.0, 0.0, 0.01], [0.0, 0.0, 0.03]])
    assert np.all(free_slack(inside, [bad], fd, min_views=1) < 0)
    cv, cf = carve_free_space(v, f, [bad], fd)
    assert trimesh.Trimesh(cv, cf, process=False).volume == pytest.approx(SIDE ** 3, rel=1e-6)


def test_free_depth_stops_short_by_the_margin_and_skips_untrusted():
    scan = _scan_down(SIDE)
    trusted = np.ones(len(scan.points), bool)
    trusted[:500] = False
    D = free_depth_image(scan, trusted, margin_sigmas=3.0)
    r, c = scan.pixels[1000]
    z = scan.points[1000, 2]
    assert D[r, c] == pytest.approx(z - 3.0 * NOISE * (z / 0.8) ** 2)
    r0, c0 = scan.pixels[10]
    assert np.isnan(D[r0, c0])


def test_two_views_must_agree_when_asked():
    v, f = _cube()
    scan = _scan_down(SIDE / 2)
    fd = [free_depth_image(scan, np.ones(len(scan.points), bool))]
    top = np.array([[0.0, 0.0, 0.035]])
    assert free_slack(top, [scan], fd, min_views=1)[0] > 0
    assert free_slack(top, [scan], fd, min_views=2)[0] == -np.inf
    assert free_slack(top, [scan, scan], fd * 2, min_views=2)[0] > 0
    with pytest.raises(ValueError, match="min_views"):
        free_slack(top, [scan], fd, min_views=3)


def test_an_isolated_dropout_takes_its_neighbours_smallest_depth():
    scan = _scan_down(SIDE)
    keep = np.ones(len(scan.points), bool)
    k = len(scan.points) // 2 + 60
    keep[k] = False  # one pixel with no stereo match among trusted ones
    r, c = scan.pixels[k]
    assert np.isnan(free_depth_image(scan, keep)[r, c])
    D = free_depth_image(scan, keep, fill_dropouts=5)
    nbr = [free_depth_image(scan, keep)[r + dr, c + dc] for dr in (-1, 0, 1) for dc in (-1, 0, 1) if dr or dc]
    assert D[r, c] == pytest.approx(min(nbr))
    r0, c0 = scan.pixels[0]  # the image corner: a ray with no sample keeps no free depth
    keep[0] = False
    assert np.isnan(free_depth_image(scan, keep, fill_dropouts=5)[r0, c0])


def test_one_pixel_window_carves_next_to_a_depth_edge():
    # left half of the image ends on the cube's top, right half 2 cm deeper: points on the
    # rays of the deep pixels along the edge are free for their own pixel, not for the 2×2
    scan = _scan_down(SIDE / 2)
    deep = scan.pixels[:, 1] >= 60
    pts = scan.points.copy()
    pts[~deep] *= ((0.8 - SIDE) / (0.8 - SIDE / 2))
    edge = RangeScan(points=pts, confidence=scan.confidence, pose=scan.pose, intrinsics=scan.intrinsics,
                     image_shape=scan.image_shape, pixels=scan.pixels, noise_m=NOISE, reference_distance_m=0.8)
    fd = [free_depth_image(edge, np.ones(len(pts), bool))]
    rows = np.arange(40, 80)
    uv1 = np.column_stack([np.full(len(rows), 59.7), rows, np.ones(len(rows))])  # inside deep col 60's pixel
    ray = uv1 @ np.linalg.inv(scan.intrinsics).T
    p_sensor = ray * (0.8 - 0.75 * SIDE) / ray[:, 2:3]  # 3 cm up: below the top, above the deep end
    p = p_sensor @ scan.pose[:3, :3].T + scan.pose[:3, 3]
    assert np.all(free_slack(p, [edge], fd, window=1) > 0)
    assert np.all(free_slack(p, [edge], fd, window=2) < 0)
    with pytest.raises(ValueError, match="window"):
        free_slack(p, [edge], fd, window=3)


def test_a_lone_too_deep_return_carves_nothing_with_the_one_pixel_window_either():
    # the pixel's own ray sees 3 cm too deep, but the free column is thinner than the
    # opening: no volume is removed
    v, f = _cube()
    scan = _scan_down(SIDE)
    pts = scan.points.copy()
    k = len(pts) // 2 + 60
    pts[k] *= (0.8 - SIDE + 0.03) / (0.8 - SIDE)
    bad = RangeScan(points=pts, confidence=scan.confidence, pose=scan.pose, intrinsics=scan.intrinsics,
                    image_shape=scan.image_shape, pixels=scan.pixels, noise_m=NOISE, reference_distance_m=0.8)
    fd = [free_depth_image(bad, np.ones(len(pts), bool))]
    cv, cf = carve_free_space(v, f, [bad], fd, window=1)
    assert trimesh.Trimesh(cv, cf, process=False).volume == pytest.approx(SIDE ** 3, rel=1e-6)
