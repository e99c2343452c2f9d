"""Small synthetic behavior models for the viewer's browser tests (fast: a 642-vertex sphere).

An icosphere of radius 0.1 m resting on the support (z = 0), subdivided to 4 levels
(12 → 42 → 162 → 642 vertices) with subdivision connectivity; behaviors are synthetic but
physically shaped: a Gaussian-kernel Green's function (symmetric positive definite) on
level 1, a friction map glazed on top (μ ≈ 0.2) and unglazed below (μ ≈ 0.6) with an AR(2)
roughness, and 8 damped modes with smooth gain patterns. Everything is seeded.
"""
from __future__ import annotations

import dataclasses
import io
from pathlib import Path

import numpy as np
from PIL import Image

from physcan.contact_texture.model import ContactTexture
from physcan.deformation.model import GreensFunction
from physcan.geometry.model import MultiresMesh
from physcan.geometry.subdivide import subdivide_midpoint
from physcan.modelfile import BehaviorModel, write_model
from physcan.sound.model import ModalModel

RADIUS = 0.1
DEFORMATION_LEVEL = 1


def icosahedron():
    t = (1 + 5 ** 0.5) / 2
    v = np.array([[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t],
                  [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]], dtype=np.float64)
    f = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4],
                  [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8],
                  [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]], dtype=np.int64)
    return v / np.linalg.norm(v, axis=1, keepdims=True), f


def fibonacci_sphere(count: int = 127):
    """A closed unit sphere of ``count`` Fibonacci-lattice vertices (their convex hull, faces
    outward): with a 127-vertex base, 3 subdivisions give the paper-scale 8,002 vertices."""
    from scipy.spatial import ConvexHull

    k = np.arange(count) + 0.5
    z = 1 - 2 * k / count
    phi = np.pi * (1 + 5 ** 0.5) * k
    r = np.sqrt(1 - z * z)
    v = np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)
    f = ConvexHull(v).simplices.astype(np.int64)
    n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    flip = np.einsum("ij,ij->i", n, v[f].mean(axis=1)) < 0
    f[flip] = f[flip][:, ::-1]
    return v, f


def icosphere_levels(levels: int = 4, base: str = "icosahedron"):
    """Vertices (V_L, 3) float32 m and faces per level; ``base`` "icosahedron" (12 → 42 →
    162 → 642 → 2,562 → 10,242) or "fibonacci127" (127 → 502 → 2,002 → 8,002)."""
    v, f = icosahedron() if base == "icosahedron" else fibonacci_sphere(127)
    faces = [f]
    for _ in range(levels - 1):
        v, f = subdivide_midpoint(v, f)
        v /= np.linalg.norm(v, axis=1, keepdims=True)
        faces.append(f)
    verts = (v * RADIUS + np.array([0, 0, RADIUS])).astype(np.float32)
    return verts, tuple(fc.astype(np.uint32) for fc in faces)


def make_mesh(levels: int = 4, base: str = "icosahedron") -> MultiresMesh:
    verts, faces = icosphere_levels(levels, base)
    colors = np.clip(0.55 + 0.35 * (verts - verts.mean(0)) / RADIUS, 0, 1).astype(np.float32)
    return MultiresMesh(vertices=verts, level_faces=faces, source="user-mesh", vertex_colors=colors)


def make_deformation(mesh: MultiresMesh, level: int = DEFORMATION_LEVEL, reciprocal: bool = False,
                     width: float = 0.8 * RADIUS) -> GreensFunction:
    """A Gaussian-kernel Green's function of ``width`` m (smaller: a more local response).
    ``reciprocal``: U_ij = K_ij / A_j, so that U_ij A_j (a force response) is symmetric and
    U itself is not — as in a fitted model (Maxwell–Betti reciprocity holds for forces, not
    for tractions on vertices of unequal area); else U = K ⊗ I (symmetric)."""
    v, _ = mesh.level(level)
    fixed = np.flatnonzero(v[:, 2] < 0.25 * RADIUS).astype(np.uint32)
    free = np.setdiff1d(np.arange(len(v)), fixed).astype(np.uint32)
    x = v[free].astype(np.float64)
    d2 = ((x[:, None] - x[None]) ** 2).sum(-1)
    K = np.exp(-d2 / width ** 2)
    height = (x[:, 2] / (2 * RADIUS))[:, None] * (x[:, 2] / (2 * RADIUS))[None]   # stiffer near the fixture
    K = K * (0.3 + height)
    areas = mesh.vertex_areas(level)[free].astype(np.float32)
    if reciprocal:
        K = K * (areas.mean() / areas.astype(np.float64))[None, :]
    U = np.kron(K, np.eye(3)) * 4e-6                                     # m/Pa
    measured = np.where(np.arange(len(free)) % 3 == 0, 2, 1).astype(np.uint8)
    return GreensFunction(level=level, free_ids=free, fixed_ids=fixed, vertex_areas=areas,
                          U=U.astype(np.float32), measured=measured, diagnostics={"synthetic": True})


def make_texture(mesh: MultiresMesh, rng) -> ContactTexture:
    v = mesh.vertices
    K = len(v)
    top = v[:, 2] > RADIUS
    mu = np.where(top, 0.2, 0.6) + 0.02 * rng.standard_normal(K)
    refl = np.stack([np.where(top, -0.5, -0.9), np.where(top, 0.2, 0.4)], axis=1) + 0.01 * rng.standard_normal((K, 2))
    sigma = np.where(top, 0.005, 0.03)
    return ContactTexture(vertex_ids=np.arange(K, dtype=np.uint32), mu=mu.astype(np.float32),
                          reflection=refl.astype(np.float32), order=np.full(K, 2, np.uint8),
                          sigma=sigma.astype(np.float32), step=5e-4,
                          measured=(np.arange(K) % 5 == 0).astype(np.uint8), diagnostics={"synthetic": True})


def make_sound(mesh: MultiresMesh, rng) -> ModalModel:
    v = mesh.vertices.astype(np.float64)
    N = 8
    f = np.sort(rng.uniform(300, 4000, N))
    d = rng.uniform(8, 40, N)
    phase = rng.uniform(0, 2 * np.pi, (N, 3))
    k = np.arange(1, N + 1)[:, None] * 12.0
    gains = np.cos(k * v[None, :, 0] + phase[:, :1]) * np.cos(k * v[None, :, 1] + phase[:, 1:2]) \
        * (0.5 + v[None, :, 2] / (2 * RADIUS))
    # complex residues a·e^{iφ} (format 1.1): φ smooth over the surface, in (−π/2, π/2] as a fit folds it
    phases = 0.8 * np.sin(k * v[None, :, 2] + phase[:, 2:3])
    return ModalModel(frequencies=f.astype(np.float32), decay_rates=d.astype(np.float32),
                      gains=(50.0 * gains).astype(np.float32), phases=phases.astype(np.float32),
                      vertex_ids=np.arange(len(v), dtype=np.uint32), sample_rate=44100.0,
                      diagnostics={"synthetic": True})


def make_model(name: str = "testball", *, deformation=True, texture=True, sound=True, seed: int = 3,
               levels: int = 4, deformation_level: int = DEFORMATION_LEVEL, base: str = "icosahedron",
               reciprocal: bool = False, width: float = 0.8 * RADIUS) -> BehaviorModel:
    rng = np.random.default_rng(seed)
    mesh = make_mesh(levels, base)
    return BehaviorModel(name=name, mesh=mesh,
                         deformation=make_deformation(mesh, deformation_level, reciprocal, width) if deformation else None,
                         contact_texture=make_texture(mesh, rng) if texture else None,
                         sound=make_sound(mesh, np.random.default_rng(seed + 1)) if sound else None,
                         provenance={"created_by": "tests/viewer/viewer_models.py", "seed": seed})


def sparse_sound_model() -> BehaviorModel:
    """Sound pinged at the level-1 vertices only (as a real scan pings a coarse level), listed
    in a shuffled order so the tie-breaking of the gain-column rule is exercised."""
    full = make_model("sparse", deformation=False, texture=False)
    k = full.mesh.level_vertex_counts[1]
    ids = np.random.default_rng(5).permutation(k)
    s = full.sound
    sound = ModalModel(frequencies=s.frequencies, decay_rates=s.decay_rates,
                       gains=np.ascontiguousarray(s.gains[:, ids]), phases=np.ascontiguousarray(s.phases[:, ids]),
                       vertex_ids=ids.astype(np.uint32),
                       sample_rate=s.sample_rate, diagnostics=s.diagnostics)
    return BehaviorModel(name="sparse", mesh=full.mesh, sound=sound, provenance=full.provenance)


def sparse_texture_model() -> BehaviorModel:
    """Contact texture on the level-1 vertices only (42 of 642, shuffled order), as a model whose
    rubs were not interpolated to every vertex: a rub over finest faces looks up the nearest
    textured vertex for the others (physcan.sound.render's rule, ported to the viewer)."""
    full = make_model("sparsetex", deformation=False, sound=False)
    k = full.mesh.level_vertex_counts[1]
    ids = np.random.default_rng(9).permutation(k)
    t = full.contact_texture
    tex = dataclasses.replace(t, vertex_ids=ids.astype(np.uint32), mu=t.mu[ids], reflection=t.reflection[ids],
                              order=t.order[ids], sigma=t.sigma[ids], measured=t.measured[ids])
    return dataclasses.replace(full, contact_texture=tex)


def atlas(faces: np.ndarray, size: int = 64) -> tuple[np.ndarray, bytes]:
    """A per-corner atlas as physcan.geometry.texture_map lays it out: every triangle its own
    cell (so every vertex is split at every triangle, the hardest case for the viewer's map),
    and a small RGB gradient PNG. Returns corner_uv (F, 3, 2) float32 and the PNG bytes."""
    F = len(faces)
    cols = int(np.ceil(np.sqrt(F)))
    cell = np.stack([np.arange(F) % cols, np.arange(F) // cols], 1).astype(np.float64)
    corners = np.array([[0.15, 0.15], [0.85, 0.15], [0.15, 0.85]])
    corner_uv = ((cell[:, None, :] + corners[None]) / cols).astype(np.float32)
    y, x = np.mgrid[0:size, 0:size]
    rgb = np.stack([x * 255 // (size - 1), y * 255 // (size - 1), np.full_like(x, 128)], -1).astype(np.uint8)
    buf = io.BytesIO()
    Image.fromarray(rgb, "RGB").save(buf, format="PNG")
    return corner_uv, buf.getvalue()


def textured_model() -> BehaviorModel:
    """The full test model with a per-corner texture atlas: its .glb's render primitive has
    split vertices and a ``mesh.render.to_mesh_vertex`` map (docs/format.md); behaviors equal."""
    full = make_model("textured")
    corner_uv, png = atlas(full.mesh.level_faces[-1])
    mesh = dataclasses.replace(full.mesh, corner_uv=corner_uv, texture_png=png)
    return dataclasses.replace(full, mesh=mesh)


def write_test_models(folder: Path) -> dict[str, Path]:
    """Write the test models into ``folder``; returns name → path."""
    folder.mkdir(parents=True, exist_ok=True)
    out = {
        "full": write_model(make_model(), folder / "testball.glb"),
        "nosound": write_model(make_model("nosound", sound=False), folder / "nosound.glb"),
        "geometry": write_model(make_model("bare", deformation=False, texture=False, sound=False), folder / "bare.glb"),
        "sparse_sound": write_model(sparse_sound_model(), folder / "sparse_sound.glb"),
        "textured": write_model(textured_model(), folder / "textured.glb"),
        "sparse_texture": write_model(sparse_texture_model(), folder / "sparsetex.glb"),
    }
    import make_viewer_golden   # the release-path poke's model is defined beside its golden file
    out["fine"] = write_model(make_viewer_golden.fine_model(), folder / "fineball.glb")
    return out
