"""Vertices without a response (measured = 0): marked, warned, and never passed through by
a probe — the contact uses the nearest vertex with a response, in Python and in the viewer."""
import dataclasses
import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from deformation_helpers import make_bundle, poke_force
from physcan.deformation.contact import init_contact, step_contact
from physcan.deformation.fit import fit_deformation

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def six_probed(scan, mesh):
    """infer="none" on the scan's records at six vertices: every other column has no response."""
    plan, rec, ins, _ = scan
    six = sorted({p["vertex"] for p in plan["probes"] if not p["holdout"]})[::5][:6]
    sub = dataclasses.replace(rec, probes=tuple(p for p in rec.probes if p.vertex in six))
    return six, fit_deformation(make_bundle(plan, sub, ins), mesh, infer="none")


def test_columns_without_response_are_marked_and_warned(six_probed, mesh):
    """measured = 0, zero columns, a warning, and each names its nearest vertex with a response."""
    six, g = six_probed
    none = np.flatnonzero(g.measured == 0)
    assert len(none) == len(g.free_ids) - 6 and np.sum(g.measured == 2) == 6
    assert np.array_equal(g.free_ids[none], np.asarray(g.diagnostics["unknown_columns"]))
    assert not np.any(g.U[:, np.repeat(g.measured == 0, 3)])
    assert any("no response" in w for w in g.diagnostics["warnings"])
    x = mesh.level(1)[0].astype(np.float64)
    stand = dict(g.diagnostics["stand_in"])
    assert sorted(stand) == sorted(g.diagnostics["unknown_columns"])
    for k, j in stand.items():
        d = np.linalg.norm(x[six] - x[k], axis=1)
        assert j in six and np.isclose(np.linalg.norm(x[j] - x[k]), d.min())


def _top_unknown(g, mesh, k=4):
    free = g.free_ids.astype(np.int64)
    z = mesh.level(g.level)[0][free, 2]
    return [int(c) for c in np.flatnonzero((g.measured == 0) & (z > z.max() - 1e-6))[:k]]


def test_poke_at_a_vertex_without_response_pushes_back(six_probed, truth, mesh):
    """A 2 mm poke there pushes back within a factor 2 of the FEM truth (it was 0 N: the
    probe passed through), with the stand-in the fit's diagnostics name."""
    six, g = six_probed
    cols = _top_unknown(g, mesh)
    ratio = poke_force(g, mesh, cols) / poke_force(truth, mesh, cols)
    assert np.all((ratio > 0.5) & (ratio < 2.0)), ratio
    st = init_contact(g, mesh, backend="numpy")
    stand = dict(g.diagnostics["stand_in"])
    assert all(int(g.free_ids[st.model.stand_in[c]]) == stand[int(g.free_ids[c])] for c in cols)


def _path(st, cols, steps=6, depth=2e-3):
    """Probe centres descending onto each vertex of ``cols`` in turn."""
    X, N, R = st.model.positions, st.model.normals, st.model.radius
    return np.array([X[c] + (R - depth * (s + 1) / steps) * N[c] for c in cols for s in range(steps)])


def test_numpy_c_and_viewer_agree_at_vertices_without_response(six_probed, mesh, tmp_path):
    six, g = six_probed
    cols = _top_unknown(g, mesh)
    st = init_contact(g, mesh, backend="numpy")
    centres = _path(st, cols)
    ref = np.array([step_contact(st, c, displacement=False).copy() for c in centres])
    assert np.all(np.linalg.norm(ref, axis=1) > 0)
    stc = init_contact(g, mesh, backend="auto")
    got = np.array([step_contact(stc, c, displacement=False).copy() for c in centres])
    np.testing.assert_allclose(got, ref, rtol=1e-9, atol=1e-12)
    esbuild = ROOT / "viewer" / "node_modules" / ".bin" / "esbuild"
    if shutil.which("node") is None or not esbuild.exists():
        pytest.fail("node or viewer/node_modules is missing: run `make viewer`")
    v = mesh.vertices
    model = {"vertices": v.ravel().tolist(), "level": int(g.level), "radius": st.model.radius,
             "levels": [{"faces": mesh.level(k)[1].ravel().tolist(), "count": len(mesh.level(k)[0])}
                        for k in range(mesh.levels)],
             "free_ids": g.free_ids.tolist(), "fixed_ids": g.fixed_ids.tolist(),
             "areas": g.vertex_areas.tolist(), "U": g.U.ravel().tolist(), "measured": g.measured.tolist(),
             "centres": centres.ravel().tolist()}
    (tmp_path / "model.json").write_text(json.dumps(model))
    bundle = tmp_path / "driver.mjs"
    subprocess.run([str(esbuild), str(Path(__file__).parent / "contact_stand_in_driver.ts"), "--bundle",
                    "--platform=node", "--format=esm", f"--outfile={bundle}", "--log-level=warning"],
                   check=True, timeout=120)
    r = subprocess.run(["node", str(bundle), str(tmp_path / "model.json")], capture_output=True, text=True,
                       timeout=120, check=True)
    out = json.loads(r.stdout)
    assert out["stand_in"] == st.model.stand_in.tolist()
    np.testing.assert_allclose(np.array(out["force"]).reshape(-1, 3), ref, rtol=1e-9, atol=1e-12)
