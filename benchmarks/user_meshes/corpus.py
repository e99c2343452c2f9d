"""The corpus of user meshes: a public range-scan reconstruction and broken variants of it.

The real scan is the Stanford bunny as shipped by the npm package ``bunny`` (public domain;
1,839 vertices, 3,674 triangles, in unknown units ~10 long), fetched with ``npm pack`` into
a cache folder outside the repository (nothing large is committed). The variants are made
from it, each with one defect a downloaded or phone-scanned mesh has:

- ``holes``: three patches of faces removed (scanner shadows);
- ``flipped``: 30 % of the faces with reversed winding;
- ``double-sheet``: a patch of faces duplicated and pushed 0.5 % outward (a second,
  unmerged scan pass);
- ``self-intersecting``: the bunny and a copy shifted by a third of its size (two
  overlapping shells);
- ``mm``: the bunny at 15 cm written in millimetres (needs ``--units mm``);
- ``pinched``: two bunnies touching at one vertex (one non-manifold vertex);
- ``point-cloud``: the vertices only (a PLY without faces: refused, with its own message);
- ``open-sheet``: one patch of the surface alone (no volume: refused);
- ``1M``: the bunny Loop-subdivided 4× with 0.05 % noise, plus a floating debris sphere of
  81,920 triangles: 1,022,464 triangles.
"""
from __future__ import annotations

import json
import re
import subprocess
import tarfile
from pathlib import Path

import numpy as np
import trimesh

CACHE = Path.home() / ".cache" / "physcan-bench" / "user_meshes"


def fetch_bunny(cache: Path = CACHE) -> tuple[np.ndarray, np.ndarray]:
    """The npm ``bunny`` package's vertices (V, 3) and faces (F, 3), fetched once with npm."""
    cache.mkdir(parents=True, exist_ok=True)
    js = cache / "package" / "index.js"
    if not js.is_file():
        out = subprocess.run(["npm", "pack", "bunny@1.0.1"], cwd=cache, capture_output=True, text=True,
                             timeout=300, check=True).stdout.strip().splitlines()[-1]
        with tarfile.open(cache / out) as tar:
            tar.extractall(cache, filter="data")
    text = js.read_text()
    pos = json.loads(re.search(r"exports\.positions=(\[.*?\]\])", text).group(1))
    cells = json.loads(re.search(r"exports\.cells=(\[.*?\]\])", text).group(1))
    return np.asarray(pos, dtype=np.float64), np.asarray(cells, dtype=np.int64)


def _patch(v, f, centre, radius):
    """(F,) bool: faces whose centroid is within ``radius`` of vertex ``centre``."""
    return np.linalg.norm(v[f].mean(1) - v[centre], axis=1) < radius


def make_corpus(out: Path, cache: Path = CACHE, big: bool = True) -> list[dict]:
    """Write the corpus files into ``out``; returns one dict per mesh: ``name``, ``path``,
    ``options`` (extra ``physcan scan`` arguments), ``expect`` ("scan" or "refuse")."""
    return make_variants(*fetch_bunny(cache), out, big=big)


def make_variants(v: np.ndarray, f: np.ndarray, out: Path, big: bool = True, stem: str = "bunny",
                  size_option: str = "15cm") -> list[dict]:
    """The original closed mesh (v, f) (unknown units) and its broken variants, as files in
    ``out`` (see the module docstring); the same list as ``make_corpus``."""
    out.mkdir(parents=True, exist_ok=True)
    size = float(np.ptp(v, axis=0).max())
    rng = np.random.default_rng(17)
    entries = []

    def put(name, verts, faces, options=("--size", size_option), expect="scan", suffix=".ply"):
        path = out / f"{stem}-{name}{suffix}"
        if faces is None:
            trimesh.PointCloud(verts).export(path)
        else:
            trimesh.Trimesh(verts, faces, process=False).export(path)
        entries.append({"name": name, "path": str(path), "options": list(options), "expect": expect,
                        "faces": 0 if faces is None else int(len(faces))})

    put("original", v, f)
    put("no-units", v, f, options=(), expect="refuse")
    holes = np.zeros(len(f), dtype=bool)
    for c in rng.choice(len(v), 3, replace=False):
        holes |= _patch(v, f, c, 0.04 * size)
    put("holes", v, f[~holes], suffix=".stl")
    flip = f.copy()
    sel = rng.random(len(f)) < 0.3
    flip[sel] = flip[sel, ::-1]
    put("flipped", v, flip, suffix=".off")
    sheet = _patch(v, f, int(rng.integers(len(v))), 0.15 * size)
    used = np.unique(f[sheet])
    nrm = trimesh.Trimesh(v, f, process=False).vertex_normals
    extra = v[used] + 0.005 * size * nrm[used]
    remap = np.full(len(v), -1)
    remap[used] = len(v) + np.arange(len(used))
    put("double-sheet", np.vstack([v, extra]), np.vstack([f, remap[f[sheet]]]), suffix=".obj")
    shift = v + (size / 3, 0, 0)
    put("self-intersecting", np.vstack([v, shift]), np.vstack([f, f + len(v)]))
    put("mm", v * (150.0 / size), f, options=("--units", "mm"), suffix=".stl")
    top = int(np.argmax(v[:, 2]))
    mirror = v.copy()
    mirror[:, 2] = 2 * v[top, 2] - v[:, 2]
    pinched = trimesh.Trimesh(np.vstack([v, mirror]), np.vstack([f, f[:, ::-1] + len(v)]))  # merges the tip
    put("pinched", np.asarray(pinched.vertices), np.asarray(pinched.faces))
    put("point-cloud", v, None, expect="refuse")
    put("open-sheet", v, f[_patch(v, f, top, 0.25 * size)], expect="refuse")
    if big:
        bv, bf = v, f
        for _ in range(4):
            bv, bf = trimesh.remesh.subdivide_loop(bv, bf, iterations=1)
        bv = bv + rng.normal(scale=5e-4 * size, size=bv.shape)
        debris = trimesh.creation.icosphere(6, radius=0.02 * size)
        debris.apply_translation(bv.max(0) + 0.1 * size)
        put("1M", np.vstack([bv, debris.vertices]), np.vstack([bf, np.asarray(debris.faces) + len(bv)]))
    return entries
