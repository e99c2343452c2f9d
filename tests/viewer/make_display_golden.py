"""Write tests/golden/viewer_display.json: the display surface's numbers from the Python side
(physcan.geometry.display_fields) for the viewer's DisplayMap to reproduce (viewer/test/
display.test.ts, under Node) — displacement after a poke, friction μ and complex gains at
every display vertex of a test model.

Run: .venv/bin/python tests/viewer/make_display_golden.py. ``test_display_golden_is_current``
(tests/viewer/test_viewer_display.py) checks that Python still gives these numbers.
"""
from __future__ import annotations

import dataclasses
import json
import sys
from pathlib import Path

import numpy as np
import trimesh

sys.path.insert(0, str(Path(__file__).parent))
import viewer_models  # noqa: E402

from physcan.deformation.contact import init_contact, step_contact
from physcan.geometry.display import bind_display_surface
from physcan.geometry.display_fields import display_displacement, display_friction, display_gains

GOLDEN = Path(__file__).parents[1] / "golden" / "viewer_display.json"
POKE_VERTEX, DEPTH = 20, 0.01     # free vertex pushed, m


def display_model(subdivisions: int = 2):
    """The viewer's test ball with a display surface: an icosphere of 162 (subdivisions 2) or
    2,562 (4) vertices turned 0.3 rad about x, radius 1 % above the model's, with vertex
    colours (a vertical gradient) — its vertices lie off the model's, so every weight matters."""
    m = viewer_models.make_model("displayball")
    s = trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.01 * viewer_models.RADIUS)
    c, r = np.cos(0.3), np.sin(0.3)
    v = np.asarray(s.vertices) @ np.array([[1, 0, 0], [0, c, -r], [0, r, c]]).T
    v = v + np.asarray(m.mesh.vertices, np.float64).mean(axis=0)
    colors = np.stack([0.2 + 0.6 * (v[:, 2] - v[:, 2].min()) / np.ptp(v[:, 2]), np.full(len(v), 0.4),
                       np.full(len(v), 0.6)], axis=1)
    return dataclasses.replace(m, display=bind_display_surface(v, np.asarray(s.faces), m.mesh, vertex_colors=colors))


def poke_u(model) -> np.ndarray:
    """Free-vertex displacements (3n,) m after a probe descends DEPTH along a vertex normal."""
    st = init_contact(model.deformation, model.mesh)
    x, n = st.model.positions[POKE_VERTEX], st.model.normals[POKE_VERTEX]
    for k in range(1, 6):
        step_contact(st, x + (st.model.radius - DEPTH * k / 5) * n)
    return st.live.displacement.copy()


def golden(model) -> dict:
    d, mesh = model.display, model.mesh
    u = poke_u(model)
    g = display_gains(model)
    f32 = lambda a: [float(x) for x in np.asarray(a, np.float32).ravel()]
    ints = lambda a: [int(x) for x in np.asarray(a).ravel()]
    return {
        "levels": [{"faces": ints(f), "vertexCount": int(c)} for f, c in zip(mesh.level_faces, mesh.level_vertex_counts)],
        "deformation": {"level": int(model.deformation.level), "freeIds": ints(model.deformation.free_ids),
                        "fixedIds": ints(model.deformation.fixed_ids)},
        "texture": {"vertexIds": ints(model.contact_texture.vertex_ids), "mu": f32(model.contact_texture.mu)},
        "sound": {"vertexIds": ints(model.sound.vertex_ids), "gains": f32(model.sound.gains),
                  "phases": f32(model.sound.phases), "modeCount": int(len(model.sound.frequencies))},
        "display": {"face": ints(d.face), "bary": f32(d.bary)},
        "uFree": [float(x) for x in u.ravel()],
        "expected": {"displacement": [float(x) for x in display_displacement(model, u).ravel()],
                     "mu": [float(x) for x in display_friction(model)],
                     "gainsRe": [float(x) for x in g.real.ravel()], "gainsIm": [float(x) for x in g.imag.ravel()]},
    }


if __name__ == "__main__":
    GOLDEN.write_text(json.dumps(golden(display_model()), separators=(",", ":")) + "\n")
    print(f"wrote {GOLDEN} ({GOLDEN.stat().st_size:,} bytes)")
