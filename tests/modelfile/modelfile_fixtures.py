"""Small synthetic behavior models for the model-file tests (imported by name, not via
conftest, so other test folders' conftest modules cannot shadow it): an octahedron and its
Loop-style midpoint subdivision (6 → 18 vertices, 8 → 32 faces), random but valid arrays."""
from __future__ import annotations

import io

import numpy as np

from physcan.contact_texture.model import ContactTexture
from physcan.deformation.model import GreensFunction
from physcan.geometry.model import MultiresMesh
from physcan.modelfile import BehaviorModel
from physcan.sound.model import ModalModel

SEED = 20010812


def octahedron_levels() -> tuple[np.ndarray, tuple]:
    """Vertices (18, 3) float32 (unit sphere, m) and faces of levels 0 and 1 (uint32)."""
    v = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    f0 = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
    verts, mid = [np.array(p, float) for p in v], {}

    def midpoint(a, b):
        key = (min(a, b), max(a, b))
        if key not in mid:
            p = verts[a] + verts[b]
            verts.append(p / np.linalg.norm(p))
            mid[key] = len(verts) - 1
        return mid[key]

    f1 = []
    for a, b, c in f0:
        ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
        f1 += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return (0.05 * np.array(verts)).astype(np.float32), (np.array(f0, np.uint32), np.array(f1, np.uint32))


def tiny_png(rng: np.random.Generator) -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(rng.integers(0, 256, (8, 8, 3), dtype=np.uint8)).save(buf, format="PNG")
    return buf.getvalue()


def make_model(seed: int = SEED, *, texture: bool = True, deformation=True, contact=True, sound=True):
    rng = np.random.default_rng(seed)
    v, faces = octahedron_levels()
    V = len(v)
    mesh = MultiresMesh(
        vertices=v, level_faces=faces, source="reconstructed",
        vertex_colors=rng.uniform(0, 1, (V, 3)).astype(np.float32),
        uv=rng.uniform(0, 1, (V, 2)).astype(np.float32) if texture else None,
        texture_png=tiny_png(rng) if texture else None,
    )
    parts = {}
    if deformation:
        free = np.array([0, 1, 2, 3, 4], np.uint32)  # level 0, vertex 5 is on the fixture
        n = len(free)
        a = rng.normal(size=(3 * n, 3 * n))
        parts["deformation"] = GreensFunction(
            level=0, free_ids=free, fixed_ids=np.array([5], np.uint32),
            vertex_areas=rng.uniform(1e-4, 2e-4, n).astype(np.float32),
            U=(1e-7 * (a @ a.T + 3 * n * np.eye(3 * n))).astype(np.float32),
            measured=np.array([2, 2, 1, 0, 2], np.uint8),
            diagnostics={"lts_outliers": 3, "rms_m": 1.5e-4, "method": "tsvd+lts"})
    if contact:
        K, P = 12, 6
        order = rng.integers(0, P + 1, K).astype(np.uint8)
        refl = rng.uniform(-0.95, 0.95, (K, P)).astype(np.float32)
        refl[np.arange(P)[None, :] >= order[:, None]] = 0
        parts["contact_texture"] = ContactTexture(
            vertex_ids=rng.choice(V, K, replace=False).astype(np.uint32),
            mu=rng.uniform(0.1, 0.9, K).astype(np.float32), reflection=refl, order=order,
            sigma=rng.uniform(1e-3, 1e-2, K).astype(np.float32), step=1e-4,
            measured=rng.integers(0, 2, K).astype(np.uint8), diagnostics={"rubs": 7})
    if sound:
        N, K = 9, 4
        parts["sound"] = ModalModel(
            frequencies=np.sort(rng.uniform(200, 9000, N)).astype(np.float32),
            decay_rates=rng.uniform(1, 60, N).astype(np.float32),
            gains=rng.normal(size=(N, K)).astype(np.float32),
            vertex_ids=np.array([0, 4, 7, 17], np.uint32), sample_rate=44100.0,
            diagnostics={"noise_floor_db": -62.5, "per_vertex": [0.1, 0.2, 0.3, 0.4]})
    prov = {"bundle": {"name": "octa", "sha256": "0" * 64}, "software": "physcan test",
            "residuals": {"sound": 0.01, "deformation": 0.05}, "created_by": "tests/modelfile"}
    return BehaviorModel(name="octa", mesh=mesh, provenance=prov, **parts)


def assert_models_equal(a, b):
    """Bit-exact equality of every array and field of two BehaviorModels."""
    assert a.name == b.name and a.provenance == b.provenance
    for field in ("vertices", "vertex_colors", "uv", "corner_uv"):
        x, y = getattr(a.mesh, field), getattr(b.mesh, field)
        assert (x is None) == (y is None), field
        if x is not None:
            assert x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes(), field
    assert a.mesh.source == b.mesh.source and a.mesh.texture_png == b.mesh.texture_png
    assert a.mesh.level_vertex_counts == b.mesh.level_vertex_counts
    assert len(a.mesh.level_faces) == len(b.mesh.level_faces)
    for x, y in zip(a.mesh.level_faces, b.mesh.level_faces):
        assert x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes()
    for part in ("deformation", "contact_texture", "sound"):
        pa, pb = getattr(a, part), getattr(b, part)
        assert (pa is None) == (pb is None), part
        if pa is None:
            continue
        for k, x in vars(pa).items():
            y = getattr(pb, k)
            if isinstance(x, np.ndarray):
                assert x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes(), f"{part}.{k}"
            else:
                assert x == y and type(x) is type(y), f"{part}.{k}: {x!r} != {y!r}"


def write_unchecked(model, path) -> None:
    """Write ``model`` without the writer's checks (to test the reader's)."""
    from physcan.modelfile.encode import encode_model
    from physcan.modelfile.glb import write_glb

    gltf, blobs, n = encode_model(model, str(path), "physcan test")
    with open(path, "wb") as f:
        write_glb(f, gltf, blobs, n)


def rewrite_json(path, edit) -> None:
    """Apply ``edit(gltf_dict)`` to the JSON chunk of the GLB at ``path``, keep the BIN chunk."""
    import json
    import struct

    data = open(path, "rb").read()
    jlen = struct.unpack_from("<I", data, 12)[0]
    gltf = json.loads(data[20:20 + jlen])
    edit(gltf)
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)
    rest = data[20 + jlen:]
    out = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + len(rest)) + struct.pack("<II", len(text), 0x4E4F534A)
    open(path, "wb").write(out + text + rest)
