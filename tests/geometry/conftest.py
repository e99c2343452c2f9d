"""Shared reference surfaces for the geometry tests (small, built once per session)."""
import numpy as np
import pytest
import trimesh


def bumpy_sphere(subdivisions: int = 4, amplitude: float = 0.15, radius: float = 0.1):
    """A non-convex genus-0 surface: a unit icosphere with a smooth radial bump field, scaled."""
    s = trimesh.creation.icosphere(subdivisions)
    d = s.vertices
    r = 1 + amplitude * np.sin(4 * d[:, 0]) * np.sin(3 * d[:, 1]) * np.sin(5 * d[:, 2])
    return radius * d * r[:, None], np.asarray(s.faces)


def messy_scan(seed: int = 1):
    """A raw-scan-like mesh of the bumpy sphere: unmerged triangle soup, a few missing
    triangles (holes), and stray polygons outside the object."""
    rng = np.random.default_rng(seed)
    v, f = bumpy_sphere(4)
    keep = np.ones(len(f), bool)
    keep[rng.choice(len(f), 6, replace=False)] = False
    soup = v[f[keep]].reshape(-1, 3)
    stray = 0.16 + 0.01 * rng.normal(size=(60, 3))
    mv = np.vstack([soup, stray])
    mf = np.arange(len(mv)).reshape(-1, 3)
    return mv, mf


@pytest.fixture(scope="session")
def icosphere():
    s = trimesh.creation.icosphere(4, radius=0.1)
    return np.asarray(s.vertices), np.asarray(s.faces)


@pytest.fixture(scope="session")
def torus():
    t = trimesh.creation.torus(0.1, 0.035, major_sections=64, minor_sections=32)
    return np.asarray(t.vertices), np.asarray(t.faces)


@pytest.fixture(scope="session")
def bumpy():
    return bumpy_sphere()


@pytest.fixture(scope="session")
def messy():
    return messy_scan()
