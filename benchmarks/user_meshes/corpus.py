"""The corpus of user meshes: public scanned meshes, and broken variants of one of them.

**Real scans** (``SCANS``): meshes of scanned objects from CGAL 5.5's data set as Debian
ships it in the package ``libcgal-demo`` (``data/meshes/`` inside its ``data.tar.gz``),
fetched once with ``apt-get download`` into a cache folder outside the repository
(``apt-get update`` must have run once on the machine). The data set records no
provenance per file; the entries kept are those known as scans — the Stanford 3-D Scanning
Repository's bunny (37,706 vertices, the hole-filled reconstruction) and armadillo
(decimated), the Chinese dragon, mannequin, lion-head, hand, femur, Nefertiti and
triceratops scans of the AIM@SHAPE repository — with the classic sculpture/figure scans
``man`` and ``bear``, and the STL ``pig`` (17 pieces) of the issue's own first try. Each gets
the longest side of the real object (``--size``), since the files carry no unit. Their
licences are the original repositories' (research use); nothing of them is committed.

**Variants** of the npm ``bunny``: the Stanford bunny as shipped by the npm package ``bunny`` (public domain;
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
- ``open-sheet``: one patch of the surface alone (a relief seen from one side: closed by a
  flat back, ``geometry.repair_relief``);
- ``flat-sheet``: the same patch pressed flat onto its plane (no volume: refused);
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

from physcan.geometry.repair_relief import facing_direction

CACHE = Path.home() / ".cache" / "physcan-bench" / "user_meshes"

#: The Debian package holding CGAL's data set, and its version this corpus was measured with.
CGAL_PACKAGE, CGAL_VERSION = "libcgal-demo", "5.5.1-2"

#: Real scans: (file in data/meshes/, longest side of the object, what it is).
SCANS = (
    ("bunny00.off", "15cm", "Stanford bunny, range-scan reconstruction, holes filled (75k faces)"),
    ("armadillo.off", "20cm", "Stanford armadillo, range scan, decimated (52k faces)"),
    ("ChineseDragon-10kv.off", "20cm", "Chinese dragon statuette scan, open (20k faces)"),
    ("mannequin-devil.off", "30cm", "mannequin head scan, open at the neck (26k faces)"),
    ("lion-head.off", "20cm", "lion-head sculpture scan, open (17k faces)"),
    ("hand.off", "20cm", "hand scan (2.4k faces)"),
    ("femur.off", "45cm", "femur (bone) scan (7.8k faces)"),
    ("nefertiti.off", "50cm", "Nefertiti bust scan, front only (562 faces)"),
    ("triceratops.off", "20cm", "triceratops figure scan (5.7k faces)"),
    ("man.off", "30cm", "statue-of-a-man scan (35k faces)"),
    ("bear.off", "20cm", "bear figure scan (28k faces)"),
    ("pig.stl", "15cm", "pig figure, STL in 17 pieces (17k faces)"),
)


def fetch_cgal_meshes(names, cache: Path = CACHE) -> dict:
    """{name: Path} of the named files of CGAL's data/meshes, from Debian's ``libcgal-demo``.

    Downloads the package once (``apt-get download``, about 24 MB) and unpacks only the
    named files into ``cache/cgal``."""
    import io
    out = cache / "cgal"
    out.mkdir(parents=True, exist_ok=True)
    paths = {n: out / n for n in names}
    missing = [n for n, p in paths.items() if not p.is_file()]
    if not missing:
        return paths
    debs = sorted(cache.glob(f"{CGAL_PACKAGE}_*.deb"))
    if not debs:
        subprocess.run(["apt-get", "download", CGAL_PACKAGE], cwd=cache, capture_output=True,
                       text=True, timeout=600, check=True)
        debs = sorted(cache.glob(f"{CGAL_PACKAGE}_*.deb"))
    # a .deb is an ar archive whose data.tar holds usr/share/doc/libcgal-dev/data.tar.gz
    fs = subprocess.run(["dpkg-deb", "--fsys-tarfile", str(debs[-1])], capture_output=True,
                        timeout=600, check=True).stdout
    with tarfile.open(fileobj=io.BytesIO(fs)) as outer:
        member = next(m for m in outer.getmembers() if m.name.endswith("/data.tar.gz"))
        with tarfile.open(fileobj=outer.extractfile(member)) as data:
            for n in missing:
                src = data.extractfile(f"data/meshes/{n}")
                paths[n].write_bytes(src.read())
    return paths


def real_scans(cache: Path = CACHE) -> list[dict]:
    """One corpus entry per real scan (``SCANS``): expected to scan at its real size."""
    paths = fetch_cgal_meshes([n for n, _, _ in SCANS], cache)
    return [{"name": Path(n).stem, "path": str(paths[n]), "options": ["--size", size],
             "expect": "scan", "kind": "real", "what": what,
             "faces": int(len(trimesh.load(paths[n], force="mesh", process=False).faces))}
            for n, size, what in SCANS]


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
    return real_scans(cache) + make_variants(*fetch_bunny(cache), out, big=big)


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
                        "faces": 0 if faces is None else int(len(faces)), "kind": "variant"})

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
    patch = f[_patch(v, f, top, 0.25 * size)]
    put("open-sheet", v, patch)
    d = facing_direction(v, patch)
    put("flat-sheet", v - np.outer(v @ d, d), patch, expect="refuse")
    if big:
        bv, bf = v, f
        for _ in range(4):
            bv, bf = trimesh.remesh.subdivide_loop(bv, bf, iterations=1)
        bv = bv + rng.normal(scale=5e-4 * size, size=bv.shape)
        debris = trimesh.creation.icosphere(6, radius=0.02 * size)
        debris.apply_translation(bv.max(0) + 0.1 * size)
        put("1M", np.vstack([bv, debris.vertices]), np.vstack([bf, np.asarray(debris.faces) + len(bv)]))
    return entries
