"""A small synthetic ScanBundle: an octahedron and its 1:4 subdivision (6 → 18 vertices),
two probes (one seen from two views), two rubs, three pings. Audio values are multiples
of 1/32768 and colors of 1/255, the grids the files store, so round trips are bit-exact."""
from __future__ import annotations

import numpy as np
import pytest

from bundle_scan_fixtures import png_bytes, small_scan_ply
from physcan.bundle.template import octahedron
from physcan.bundle import (ContactTextureRecords, DeformationRecords, FlowView,
                            GeometryRecords, PingRecord, ProbeRecord, RubRecord, ScanBundle,
                            SoundRecords)

RATE_HZ = 8000  # a low audio rate keeps the test WAVs small


def octahedron_levels(radius=0.05):
    v, faces, _ = octahedron(radius)
    return v, faces


def make_manifest():
    return {
        "schema": "physcan-bundle", "schema_version": "1.0",
        "object": {"name": "octa", "description": "synthetic test object"},
        "units": {"length": "m", "force": "N", "torque": "N*m", "time": "s", "frequency": "Hz",
                  "pressure": "Pa", "mass": "kg", "angle": "rad"},
        "frame": {"handedness": "right", "up": "+z", "support_plane_z": 0.0},
        "created_by": {"software": "physcan 0.1.0", "facility": "virtual", "seed": 7},
        "instruments": {
            "force_sensor": {"rate_hz": 1000.0, "gain": [1.01, 0.99, 1.0, 1.0, 1.02, 0.98],
                             "bias": [0.01, -0.02, 0.03, 1e-3, -1e-3, 0.0],
                             "noise_std": [0.005, 0.005, 0.01, 2e-4, 2e-4, 2e-4]},
            "probe_position": {"rate_hz": 100.0, "noise_std_m": 0.0002},
            "microphone": {"sample_rate_hz": RATE_HZ, "bits": 16, "gain_pa_per_full_scale": 2.0},
            "pinger": {"pulse_s": 0.0005},
            "range_flow": {"views": [0], "noise_std_m": 0.0005},
            "range_scanner": {"width": 16, "height": 12, "noise_m": 0.0025, "reference_distance_m": 0.8,
                              "intrinsics": [[20.0, 0, 7.5], [0, 20.0, 5.5], [0, 0, 1]]},
            "cameras": [{"id": 0, "intrinsics": [[500.0, 0, 320], [0, 500.0, 240], [0, 0, 1]],
                         "extrinsics": [[1.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.5], [0, 0, 0, 1]],
                         "width": 640, "height": 480}],
        },
        "plan": {"deformation": {"holdout": [1]}, "contact_texture": {}, "sound": {"repeats": 2}},
        "geometry": {"source": "simplified-truth",
                     "range_scans": [{"file": "geometry/scan_0.ply",
                                      "pose": [[1.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}],
                     "images": [{"file": "geometry/image_0.png", "camera": 0}]},
    }


def make_bundle(seed=0):
    rng = np.random.default_rng(seed)
    vertices, faces = octahedron_levels()
    colors = rng.integers(0, 256, (len(vertices), 3)) / 255.0
    probes = []
    for probe_id, vertex, views in ((0, 4, (0, 1)), (1, 2, (1,))):
        t = np.arange(50) / 1000.0
        s = np.arange(5) / 100.0
        flows = tuple(FlowView(view=v, start=rng.standard_normal((7, 3)) * 0.05,
                               displacement=rng.standard_normal((7, 3)) * 1e-3) for v in views)
        d = rng.standard_normal(3)
        probes.append(ProbeRecord(probe_id=probe_id, vertex=vertex, direction=d / np.linalg.norm(d),
                                  force_t=t, force_raw=rng.standard_normal((50, 6)),
                                  position_t=s, position=rng.standard_normal((5, 3)) * 0.05,
                                  flows=flows))
    rubs = []
    for rub_id, vertex in ((0, 6), (1, 17)):
        n = 40
        stroke = np.where(np.arange(n) < n // 2, 1, -1).astype(np.int8)
        rubs.append(RubRecord(rub_id=rub_id, vertex=vertex, path=rng.standard_normal((4, 3)) * 0.05,
                              speed=0.02 + 0.001 * rub_id, normal_force=0.5, t=np.arange(n) / 1000.0,
                              position=rng.standard_normal((n, 3)) * 0.05,
                              force_raw=rng.standard_normal((n, 6)), stroke=stroke))
    pings = tuple(PingRecord(ping_id=i, vertex=v, repeat=r,
                             audio=rng.integers(-3000, 3000, 400) / 32768.0, impulse=1e-3)
                  for i, (v, r) in enumerate(((0, 0), (0, 1), (9, 0))))
    return ScanBundle(
        manifest=make_manifest(),
        geometry=GeometryRecords(level_vertices=vertices, level_faces=faces,
                                 source="simplified-truth", vertex_colors=colors),
        deformation=DeformationRecords(level=1, probe_level=0,
                                       fixed_vertices=np.array([5, 10], dtype=np.int64),
                                       probes=tuple(probes)),
        contact_texture=ContactTextureRecords(rubs=tuple(rubs)),
        sound=SoundRecords(sample_rate=float(RATE_HZ), pings=pings,
                           background=rng.integers(-200, 200, 800) / 32768.0),
        extra={"geometry/scan_0.ply": small_scan_ply(),
               "geometry/image_0.png": png_bytes(640, 480)},
    )


@pytest.fixture
def bundle():
    return make_bundle()


@pytest.fixture
def bundle_dir(tmp_path, bundle):
    from physcan.bundle import write_bundle
    return write_bundle(bundle, tmp_path / "octa.bundle")
