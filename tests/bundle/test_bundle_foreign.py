"""docs/bundle.md is the contract: bundles written from it alone, with other tools (numpy's
``np.save``, trimesh for the PLY levels, soundfile for the WAVs, the csv module for the
tables — never physcan's writer), for an object physcan's facility did not make (a box of
known friction and roughness, a resonator of known modes), pass ``physcan bundle validate``
and ``physcan fit`` gives the known truth back.

The truth here is analytic, not physcan's simulator: contact texture μ = 0.25 on the box's
left half and 0.40 on its right with an AR(1) roughness (a1 = 0.6, innovation σ = 0.01 on
the 0.1 mm step), forces of 0.5 N with 5 mN white noise and 10 µm tip noise; sound: three
damped modes (f, decay) at 44.1 kHz, 16-bit PCM, the strike given by ``trigger_s`` only;
deformation: an isotropic Gaussian Green's function G(x, y) = 1 mm/N · exp(−|x − y|²/2ℓ²),
ℓ = 1 cm (a local response), 8 pushes of 1 N in a 40° cone at 4 vertices, one range-flow
view of 2,000-odd surface points with 20 µm noise. Degraded cases exit 3 (``--allow-partial``: 0).
"""
from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest
import soundfile
import trimesh
from typer.testing import CliRunner

from physcan.cli import app

UNITS = {"length": "m", "force": "N", "torque": "N*m", "time": "s", "frequency": "Hz",
         "pressure": "Pa", "mass": "kg", "angle": "rad"}
MU = {"left": 0.25, "right": 0.40}
AR1, SIGMA = 0.6, 0.01                     # roughness AR(1) on the 0.1 mm step
NORMAL_N, SPEED, RATE, F_NOISE, X_NOISE = 0.5, 0.01, 1000.0, 0.005, 1e-5
MODES = [(612.0, 9.0), (1437.0, 16.0), (2711.0, 31.0)]      # (Hz, 1/s)
FS, TRIGGER_S = 44100, 0.05


def _box_levels():
    """A 8 × 6 × 3 cm box on z = 0 and two midpoint subdivisions (trimesh keeps a level's
    vertices first, so the levels have subdivision connectivity as the docs require)."""
    box = trimesh.creation.box(extents=(0.08, 0.06, 0.03))
    v, f = box.vertices + [0, 0, 0.015], box.faces
    levels = [(v, f)]
    for _ in range(2):
        v, f = trimesh.remesh.subdivide(v, f)
        levels.append((v, f))
    return levels


def _manifest(**parts) -> dict:
    return {"schema": "physcan-bundle", "schema_version": "1.0", "object": {"name": "box"},
            "units": UNITS, "frame": {"handedness": "right", "up": "+z", "support_plane_z": 0.0},
            "created_by": {"software": "a lab's own script", "facility": "simulated", "seed": 7},
            **parts}


def _write_geometry(root: Path) -> tuple[dict, np.ndarray]:
    (root / "geometry").mkdir(parents=True)
    names = []
    for i, (v, f) in enumerate(_box_levels()):
        name = f"geometry/level_{i}.ply"
        trimesh.Trimesh(v, f, process=False).export(root / name)
        names.append(name)
    return {"source": "user-mesh", "levels": names}, _box_levels()[-1][0]


def _write_csv(path: Path, header: list, rows: list) -> None:
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        w.writerows(rows)


def _roughness(n: int, rng) -> np.ndarray:
    r = np.zeros(n + 200)
    e = rng.normal(0, SIGMA, len(r))
    for i in range(1, len(r)):
        r[i] = AR1 * r[i - 1] + e[i]
    return r[200:]


def _rub_samples(centre, rng, one_way=False) -> tuple[np.ndarray, np.ndarray]:
    """A straight 1 cm rub along x through ``centre`` on the top face: forward then back at
    10 mm/s, 1 kHz; the force on the object presses in (−z) and drags along the motion."""
    mu = MU["left"] if centre[0] < 0 else MU["right"]
    a, b = centre - [0.005, 0, 0], centre + [0.005, 0, 0]
    n = int(round(0.01 / SPEED * RATE))
    texture = _roughness(101, rng)                          # one value per 0.1 mm bin
    rows, t0 = [], 0.0
    for stroke in ((1,) if one_way else (1, -1)):
        u = np.linspace(0, 1, n)
        p = (a + np.outer(u, b - a)) if stroke == 1 else (b + np.outer(u, a - b))
        s = p[:, 0] - a[0]
        m = mu + texture[np.clip((s / 1e-4).astype(int), 0, 100)]
        d = (b - a) / np.linalg.norm(b - a) * stroke
        F = np.column_stack([m * NORMAL_N * d[0], m * NORMAL_N * d[1], np.full(n, -NORMAL_N)])
        F += rng.normal(0, F_NOISE, F.shape)
        T = rng.normal(0, 2e-4, (n, 3))
        t = t0 + np.arange(n) / RATE
        t0 = t[-1] + 1 / RATE
        rows.append(np.column_stack([t, p + rng.normal(0, X_NOISE, p.shape), F, T, np.full(n, stroke)]))
    path = np.linspace(a, b, 11)
    return path, np.concatenate(rows)


def write_contact_bundle(root: Path, one_way_rub: bool = False) -> dict:
    geometry, V = _write_geometry(root)
    (root / "contact_texture").mkdir()
    rng = np.random.default_rng(3)
    top = np.flatnonzero((np.abs(V[:, 2] - 0.03) < 1e-9) & (np.abs(V[:, 0]) < 0.03) & (np.abs(V[:, 1]) < 0.02))
    rubbed = [int(v) for v in top if abs(V[v, 0]) > 0.01]
    rows = []
    for i, v in enumerate(rubbed):
        path, samples = _rub_samples(V[v], rng, one_way=one_way_rub and i == 0)
        np.save(root / f"contact_texture/p{i}.npy", path)
        np.save(root / f"contact_texture/s{i}.npy", samples)
        rows.append([i, v, SPEED, NORMAL_N, f"contact_texture/p{i}.npy", f"contact_texture/s{i}.npy"])
    _write_csv(root / "contact_texture/rubs.csv",
               ["rub_id", "vertex", "speed_m_s", "normal_force_n", "path_file", "samples_file"], rows)
    man = _manifest(
        instruments={"force_sensor": {"rate_hz": RATE, "gain": [1] * 6, "bias": [0] * 6,
                                      "noise_std": [F_NOISE] * 3 + [2e-4] * 3},
                     "probe_position": {"noise_std_m": X_NOISE}},
        geometry=geometry, contact_texture={"rubs": "contact_texture/rubs.csv"})
    (root / "bundle.json").write_text(json.dumps(man, indent=1), encoding="utf-8")
    return {v: (MU["left"] if V[v, 0] < 0 else MU["right"]) for v in rubbed}


def _ping(rng, gains, n=int(0.4 * FS)) -> np.ndarray:
    t = np.arange(n) / FS - TRIGGER_S
    y = np.zeros(n)
    on = t >= 0
    for (f, d), g in zip(MODES, gains):
        y[on] += g * np.exp(-d * t[on]) * np.sin(2 * np.pi * f * t[on])
    return y + rng.normal(0, 3e-4, n)


def write_sound_bundle(root: Path) -> None:
    geometry, V = _write_geometry(root)
    (root / "sound").mkdir()
    rng = np.random.default_rng(5)
    struck = [int(v) for v in np.flatnonzero(np.abs(V[:, 2] - 0.03) < 1e-9)[:3]]
    rows = []
    for k, v in enumerate(struck):
        gains = np.array([0.2, 0.12, 0.07]) * (1 + 0.3 * k) * [1, (-1) ** k, 1]
        for rep in range(2):
            name = f"sound/v{v}_r{rep}.wav"
            soundfile.write(root / name, _ping(rng, gains), FS, subtype="PCM_16")
            rows.append([len(rows), v, rep, 1e-3, name])
    soundfile.write(root / "sound/room.wav", rng.normal(0, 3e-4, FS // 2), FS, subtype="PCM_16")
    _write_csv(root / "sound/pings.csv", ["ping_id", "vertex", "repeat", "impulse_n_s", "file"], rows)
    man = _manifest(
        instruments={"microphone": {"bits": 16, "gain_pa_per_full_scale": 20.0, "sample_rate_hz": FS},
                     "pinger": {"trigger_s": TRIGGER_S}},
        geometry=geometry, sound={"sample_rate_hz": FS, "pings": "sound/pings.csv",
                                  "background": "sound/room.wav"})
    (root / "bundle.json").write_text(json.dumps(man, indent=1), encoding="utf-8")


def _validate(path: Path) -> dict:
    res = CliRunner().invoke(app, ["bundle", "validate", str(path), "--json"])
    assert res.exit_code == 0, res.output
    return json.loads(res.output)


def _fit(path: Path, out: Path, *extra) -> tuple[int, str]:
    res = CliRunner().invoke(app, ["fit", str(path), "--out", str(out), *extra])
    return res.exit_code, res.output


def test_a_geometry_only_bundle_from_trimesh_fits_to_its_own_mesh(tmp_path):
    root = tmp_path / "box.bundle"
    geometry, V = _write_geometry(root)
    (root / "bundle.json").write_text(json.dumps(_manifest(instruments={}, geometry=geometry)), "utf-8")
    summary = _validate(root)
    assert summary["errors"] == 0 and summary["geometry"]["vertices"] == [8, 26, 98]
    code, out = _fit(root, tmp_path / "box.glb")
    assert code == 0, out
    from physcan.modelfile import read_model
    mesh = read_model(tmp_path / "box.glb").mesh
    assert np.abs(np.asarray(mesh.vertices, float) - V).max() < 1e-6


@pytest.fixture(scope="module")
def contact(tmp_path_factory):
    root = tmp_path_factory.mktemp("ct") / "box.bundle"
    return root, write_contact_bundle(root)


def test_a_contact_bundle_from_the_docs_gives_the_true_friction_and_roughness(contact, tmp_path):
    root, truth = contact
    summary = _validate(root)
    assert summary["errors"] == 0 and summary["warnings"] == 0, summary["findings"]
    code, out = _fit(root, tmp_path / "ct.glb")
    assert code == 0, out
    from physcan.modelfile import read_model
    ct = read_model(tmp_path / "ct.glb").contact_texture
    ids = np.array(sorted(truth))
    mu, sigma = np.asarray(ct.mu, float)[ids], np.asarray(ct.sigma, float)[ids]
    assert np.abs(mu - [truth[v] for v in ids]).max() < 0.01, mu
    assert np.all(np.abs(sigma / SIGMA - 1) < 0.3), sigma


def test_a_one_way_rub_written_by_another_tool_exits_3_naming_it(tmp_path):
    root = tmp_path / "one_way.bundle"
    write_contact_bundle(root, one_way_rub=True)
    code, out = _fit(root, tmp_path / "m.glb")
    assert code == 3 and "degraded: rub 0" in out, out
    assert _fit(root, tmp_path / "m2.glb", "--allow-partial")[0] == 0


def test_a_sound_bundle_from_soundfile_gives_the_true_modes(tmp_path):
    root = tmp_path / "box.bundle"
    write_sound_bundle(root)
    summary = _validate(root)
    assert summary["errors"] == 0, summary["findings"]
    code, out = _fit(root, tmp_path / "s.glb")
    assert code == 0, out
    from physcan.modelfile import read_model
    snd = read_model(tmp_path / "s.glb").sound
    f, d = np.asarray(snd.frequencies, float), np.asarray(snd.decay_rates, float)
    for f0, d0 in MODES:
        k = int(np.argmin(np.abs(f - f0)))
        assert abs(f[k] / f0 - 1) < 2e-3 and abs(d[k] / d0 - 1) < 0.15, (f0, d0, f[k], d[k])


def _codes(root: Path, level: str = "error") -> set:
    from physcan.bundle.validate import validate_bundle
    return {f["code"] for f in validate_bundle(root)["findings"] if f["level"] == level}


def _edit_manifest(root: Path, edit) -> None:
    m = json.loads((root / "bundle.json").read_text("utf-8"))
    edit(m)
    (root / "bundle.json").write_text(json.dumps(m), "utf-8")


@pytest.mark.parametrize("trigger_s, code", [(0.2, "sound.strike_before_trigger"),     # gains × exp(d·0.15 s)
                                             (0.0, "sound.strike_after_trigger"),      # silence fitted as modes
                                             (5.0, "sound.trigger_past_end")])
def test_a_trigger_that_misses_the_strike_is_an_error(tmp_path, trigger_s, code):
    """Each of these validated and fitted before (the first two with exit 0: gains 3.9× low,
    or three spurious ~600 Hz modes with gains 1e7)."""
    root = tmp_path / "b.bundle"
    write_sound_bundle(root)
    _edit_manifest(root, lambda m: m["instruments"]["pinger"].update(trigger_s=trigger_s))
    from physcan.bundle.validate import validate_bundle
    findings = validate_bundle(root)["findings"]
    assert {f["code"] for f in findings if f["level"] == "error"} == {code}
    assert findings and all(f["file"].startswith("sound/v") for f in findings)   # named as in pings.csv


def test_forces_left_in_a_sensor_frame_are_an_error(tmp_path):
    """Fx and Fy swapped (a sensor frame turned 90° about z, written unrotated): μ still came
    out right, but the friction lay across the stroke and every roughness σ came out 0."""
    root = tmp_path / "b.bundle"
    write_contact_bundle(root)
    for f in (root / "contact_texture").glob("s*.npy"):
        a = np.load(f)
        a[:, [4, 5]] = a[:, [5, 4]]
        np.save(f, a)
    assert "contact_texture.friction_direction" in _codes(root)


def test_one_rub_across_among_many_along_is_a_warning(tmp_path):
    """A frame slip turns every rub; one rub whose friction lies across (over an edge or a sharp
    rim, as on a relief's back edge) among rubs along their motion is a warning, not an error."""
    root = tmp_path / "b.bundle"
    write_contact_bundle(root)
    files = sorted((root / "contact_texture").glob("s*.npy"))
    assert len(files) >= 3
    a = np.load(files[0])
    a[:, [4, 5]] = a[:, [5, 4]]
    np.save(files[0], a)
    assert "contact_texture.friction_direction" not in _codes(root)
    assert "contact_texture.friction_direction" in _codes(root, "warning")


def test_holding_out_every_pinged_vertex_is_an_error(tmp_path):
    root = tmp_path / "b.bundle"
    write_sound_bundle(root)
    with open(root / "sound/pings.csv", newline="", encoding="utf-8") as fh:
        struck = sorted({int(r["vertex"]) for r in csv.DictReader(fh)})
    _edit_manifest(root, lambda m: m.setdefault("plan", {}).update(sound={"holdout": struck}))
    assert _codes(root) == {"sound.all_held_out"}


ELL2, G0 = 1e-4, 1e-3            # the deformation truth: G(x, y) = G0 exp(-|x - y|^2 / (2 ELL2)) I3, m/N


def _green(a, b):
    return G0 * np.exp(-np.sum((np.asarray(a) - b) ** 2, axis=-1) / (2 * ELL2))


def write_deformation_bundle(root: Path, one_direction_at: int | None = None) -> tuple[np.ndarray, list]:
    """Probes at 4 top vertices (8 pushes each: rest 0.1 s, ramp 0.2 s, hold; the force on
    the object along the push), tip positions at 100 Hz, one flow view; the bottom fixed.
    ``one_direction_at``: that probed vertex's 8 pushes share one direction (rank 1)."""
    geometry, V = _write_geometry(root)
    F = _box_levels()[-1][1]
    (root / "deformation").mkdir()
    rng = np.random.default_rng(2)
    _write_csv(root / "deformation/fixed_vertices.csv", ["vertex"], [[int(v)] for v in np.flatnonzero(V[:, 2] < 1e-9)])
    pts = np.asarray(trimesh.sample.sample_surface(trimesh.Trimesh(V, F, process=False), 3000, seed=1)[0])
    pts = pts[pts[:, 2] > 1e-4]                                 # the camera does not see the table side
    top = np.flatnonzero((np.abs(V[:, 2] - 0.03) < 1e-9) & (np.abs(V[:, 0]) < 0.03) & (np.abs(V[:, 1]) < 0.02))
    probed, rows = [int(v) for v in top[:4]], []
    t, tp = np.arange(600) / 1000.0, np.arange(60) / 100.0
    for i, v in enumerate(probed):
        for k in range(8):
            th, ph = (0.0, 0.0) if i == one_direction_at else (np.radians(20 * (k % 2 + 1) * (k > 0)), np.pi * k / 4)
            d = np.array([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), -np.cos(th)])
            force = np.column_stack([t, np.clip((t - 0.1) / 0.2, 0, 1)[:, None] * d, np.zeros((600, 3))])
            force[:, 1:] += rng.normal(0, 0.005, (600, 6))
            tip = V[v] + np.clip((tp - 0.1) / 0.2, 0, 1)[:, None] * (_green(V[v], V[v]) * d)
            flow = np.column_stack([pts, _green(pts, V[v])[:, None] * d + rng.normal(0, 2e-5, pts.shape)])
            pid = len(rows)
            names = [f"deformation/p{pid}_force.npy", f"deformation/p{pid}_tip.npy", f"deformation/p{pid}_view0.npy"]
            for name, a in zip(names, (force, np.column_stack([tp, tip + rng.normal(0, 1e-5, tip.shape)]), flow)):
                np.save(root / name, a)
            rows.append([pid, v, *d, *names])
    _write_csv(root / "deformation/probes.csv",
               ["probe_id", "vertex", "dir_x", "dir_y", "dir_z", "force_file", "position_file", "flow_files"], rows)
    man = _manifest(instruments={"force_sensor": {"rate_hz": 1000.0, "gain": [1] * 6, "bias": [0] * 6},
                                 "probe_position": {"rate_hz": 100.0, "noise_std_m": 1e-5}},
                    geometry=geometry, deformation={"level": 2, "probe_level": 2, "probes": "deformation/probes.csv",
                                                    "fixed_vertices": "deformation/fixed_vertices.csv"})
    (root / "bundle.json").write_text(json.dumps(man, indent=1), "utf-8")
    return V, probed


def test_a_deformation_bundle_from_the_docs_gives_the_true_greens_function(tmp_path):
    root = tmp_path / "box.bundle"
    V, probed = write_deformation_bundle(root)
    assert _validate(root)["errors"] == 0
    code, out = _fit(root, tmp_path / "d.glb")
    assert code == 0, out
    from physcan.modelfile import read_model
    gf = read_model(tmp_path / "d.glb").deformation
    free, U, area = list(np.asarray(gf.free_ids)), np.asarray(gf.U, float), np.asarray(gf.vertex_areas, float)
    true_of = lambda v: np.kron(_green(V[free], V[v])[:, None], np.eye(3))          # noqa: E731  (3n, 3) m/N
    for v in probed:
        j = free.index(v)
        col, true = U[:, 3 * j:3 * j + 3] / area[j], true_of(v)                        # m/Pa → m/N
        near = np.repeat(np.linalg.norm(V[free] - V[v], axis=1) < 0.015, 3)
        assert np.linalg.norm(col[near] - true[near]) / np.linalg.norm(true[near]) < 0.05, v
        assert np.linalg.norm(col - true) / np.linalg.norm(true) < 0.4, v              # measured 0.09-0.26


def test_pushes_in_one_direction_make_deformation_partial_exit_3(tmp_path):
    root = tmp_path / "box.bundle"
    _, probed = write_deformation_bundle(root, one_direction_at=0)
    code, out = _fit(root, tmp_path / "d.glb")
    assert code == 3 and f"vertex {probed[0]}" in out and "deformation: partial" in out, out
    assert _fit(root, tmp_path / "d2.glb", "--allow-partial")[0] == 0


def test_vertex_ids_of_another_level_are_errors(tmp_path):
    """Probes and fixed vertices numbered on the finest level while the manifest says the
    deformation lives on a coarser one: the ids past that level are named, not fitted (the
    reader already refuses ids past the finest level, naming file, line and value)."""
    root = tmp_path / "b.bundle"
    write_deformation_bundle(root)
    _edit_manifest(root, lambda m: m["deformation"].update(level=0, probe_level=0))
    assert {"deformation.probe_vertex_range", "deformation.fixed_vertex_range"} <= _codes(root)
    res = CliRunner().invoke(app, ["bundle", "validate", str(root)])
    assert res.exit_code == 2 and "probes.csv" in res.output and "fixed_vertices.csv" in res.output
