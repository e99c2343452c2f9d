"""Shared fixtures: a block with two friction regions and a registration mesh of its surface."""
import dataclasses

import numpy as np
import pytest

from physcan.facility.objects.block import make_block
from physcan.facility.objects.virtual_object import SurfaceMaps
from physcan.geometry.model import MultiresMesh

GLAZED = dict(mu=0.09, rough=(0.5, 0.1, 0.002, 0.0))
ROUGH = dict(mu=0.142, rough=(0.783, 0.116, 0.0148, 0.0))   # the paper's Fig. 7 band


def _region(p):
    return (np.asarray(p, float).reshape(-1, 3)[:, 0] >= 0).astype(np.int64)


def two_region_maps() -> SurfaceMaps:
    return SurfaceMaps(
        mu=lambda p: np.where(_region(p) == 1, ROUGH["mu"], GLAZED["mu"]),
        roughness=lambda p: np.where(_region(p)[:, None] == 1, [ROUGH["rough"]], [GLAZED["rough"]]),
        albedo=lambda p: np.full((len(_region(p)), 3), 0.5),
        region=_region, region_names=("glazed", "rough"))


def rotation(deg, axis=(0.3, 1.0, 0.0)):
    ax = np.asarray(axis, float) / np.linalg.norm(axis)
    t = np.radians(deg)
    K = np.array([[0, -ax[2], ax[1]], [ax[2], 0, -ax[0]], [-ax[1], ax[0], 0]])
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


@pytest.fixture(scope="session")
def block():
    return dataclasses.replace(make_block(divisions=(16, 10, 4)), maps=two_region_maps())


def surface_mesh(obj, tilt_deg=0.0) -> MultiresMesh:
    """One-level mesh of the block surface, rotated by ``tilt_deg`` about the top centre
    (so its normals are wrong by that angle, as on a badly registered scan)."""
    v = np.asarray(obj.surface_vertices, float)
    c = np.array([0.0, 0.0, v[:, 2].max()])
    v = (v - c) @ rotation(tilt_deg).T + c
    return MultiresMesh(vertices=v.astype(np.float32),
                        level_faces=(np.asarray(obj.surface_faces).astype(np.uint32),),
                        source="simplified-truth")


def top_vertices(obj, margin=0.014):
    v = np.asarray(obj.surface_vertices)
    sx, sy, sz = v.max(axis=0) - v.min(axis=0)
    return np.flatnonzero((v[:, 2] > sz - 1e-6) & (np.abs(v[:, 0]) <= sx / 2 - margin)
                          & (np.abs(v[:, 1]) <= sy / 2 - margin))
