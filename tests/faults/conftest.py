"""Fixtures of the fault-injection tests; the helpers are in faults_helpers.py."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))


@pytest.fixture
def sound_model(tmp_path):
    """A tiny sound-only behavior model (an octahedron with two modes)."""
    from physcan.geometry.model import MultiresMesh
    from physcan.geometry.subdivide import subdivide_midpoint
    from physcan.modelfile import write_model
    from physcan.modelfile.behavior import BehaviorModel
    from physcan.sound.model import ModalModel
    v = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float) * 0.05
    f = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    v1, f1 = subdivide_midpoint(v, f)
    mesh = MultiresMesh(vertices=v1.astype(np.float32), source="user-mesh",
                        level_faces=(f.astype(np.uint32), f1.astype(np.uint32)))
    sound = ModalModel(frequencies=np.array([440.0, 1250.0], np.float32),
                       decay_rates=np.array([3.0, 9.0], np.float32),
                       gains=np.array([[1.0, 0.5, 0.2], [0.1, 0.7, 0.3]], np.float32),
                       vertex_ids=np.array([0, 2, 4], np.uint32), sample_rate=44100.0)
    path = tmp_path / "models" / "octa.glb"
    path.parent.mkdir()
    write_model(BehaviorModel(name="octa", mesh=mesh, sound=sound), path)
    return path
