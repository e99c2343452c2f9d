"""A small, fast subset of benchmarks/user_meshes: every broken variant of a closed mesh is
prepared (or refused where it has no volume) as the corpus benchmark expects."""
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "benchmarks" / "user_meshes"))
from corpus import make_variants  # noqa: E402

from physcan.facility.objects.user_mesh import load_user_object  # noqa: E402
from physcan.geometry.simplify import is_closed_manifold  # noqa: E402


@pytest.fixture(scope="module")
def variants(tmp_path_factory):
    # a lumpy closed shape of ~10 units (unitless, like the bunny) standing in for the scan
    s = trimesh.creation.icosphere(3, radius=5.0)
    v = np.asarray(s.vertices) * (1 + 0.15 * np.sin(np.asarray(s.vertices)[:, :1]))
    return make_variants(v, np.asarray(s.faces), tmp_path_factory.mktemp("corpus"), big=False,
                         stem="lump", size_option="12cm")


def _opts(entry):
    o = entry["options"]
    return {k: o[o.index(f) + 1] for f, k in (("--size", "size"), ("--units", "units")) if f in o}


@pytest.mark.parametrize("name", ["original", "no-units", "holes", "flipped", "double-sheet",
                                  "self-intersecting", "mm", "pinched", "point-cloud", "open-sheet",
                                  "flat-sheet"])
def test_variant_scans_or_is_refused_as_expected(variants, name):
    entry = next(e for e in variants if e["name"] == name)
    if entry["expect"] == "refuse":
        with pytest.raises(ValueError, match="units|point cloud|no volume"):
            load_user_object(entry["path"], truth_vertices=600, fem_nodes=1500, **_opts(entry))
        return
    o = load_user_object(entry["path"], truth_vertices=600, fem_nodes=1500, **_opts(entry))
    assert is_closed_manifold(o.surface_vertices, o.surface_faces)
    # --size sets the input's longest side (the pinched pair is two lumps tall); mm is 15 cm
    size = {"mm": 0.15, "pinched": 0.06}.get(name, 0.12)
    rep = o.preparation["repair"]
    if name == "open-sheet":        # --size is the patch's, which the flat back makes deeper
        assert rep["method"] == "relief-back" and rep["back_faces"] > 0
        return
    assert np.ptp(o.surface_vertices, axis=0).max() == pytest.approx(size, rel=0.02)
    # nothing is added farther from the input than a hole's radius (4 % of the size)
    assert rep["repaired_to_input_m"] <= 0.04 * 0.12 or rep["method"] == "winding-number"
