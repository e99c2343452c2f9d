"""physcan fit never hides a degraded result: exit 3 naming each rejected rub (unless
--allow-partial); fit_status's rules per modality."""
import copy
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from typer.testing import CliRunner

sys.path.insert(0, str(Path(__file__).parent / "contact_texture"))
from ct_fixtures import surface_mesh, top_vertices, two_region_maps  # noqa: E402

from physcan.bundle import write_bundle  # noqa: E402
from physcan.bundle.records import ContactTextureRecords, GeometryRecords, ScanBundle  # noqa: E402
from physcan.cli import app  # noqa: E402
from physcan.fit_status import EXIT_DEGRADED, fit_status, format_status  # noqa: E402


def block_bundle(one_way_rub: bool) -> ScanBundle:
    import dataclasses
    from physcan.facility.instruments.rubber import acquire_rubs
    try:                           # the planner is moving out of the facility
        from physcan.plan.rubs import plan_rubs_at
    except ImportError:
        from physcan.plan.rubs import plan_rubs_at
    from physcan.facility.objects.block import make_block
    block = dataclasses.replace(make_block(divisions=(16, 10, 4)), maps=two_region_maps())
    mesh = surface_mesh(block)
    plan = plan_rubs_at(mesh, top_vertices(block)[::8][:3], seed=0)
    recs, inst = acquire_rubs(block, mesh, plan, seed=1)
    rubs = list(recs.rubs)
    if one_way_rub:
        rubs[2] = dataclasses.replace(rubs[2], stroke=np.ones_like(rubs[2].stroke))
    inst = copy.deepcopy(inst)
    assert inst["probe_position"]["noise_std_m"] > 0       # the facility writes the documented key
    man = {"schema": "physcan-bundle", "schema_version": "1.0", "object": {"name": "block"},
           "units": {"length": "m", "force": "N", "torque": "N*m", "time": "s", "frequency": "Hz",
                     "pressure": "Pa", "mass": "kg", "angle": "rad"},
           "frame": {"handedness": "right", "up": "+z", "support_plane_z": 0.0},
           "created_by": {"software": "test rig", "facility": "simulated", "seed": None},
           "instruments": inst, "geometry": {"source": "user-mesh"}}
    geo = GeometryRecords(level_vertices=mesh.vertices.astype(np.float64),
                          level_faces=(mesh.level_faces[0].astype(np.int64),), source="user-mesh")
    return ScanBundle(manifest=man, geometry=geo, contact_texture=ContactTextureRecords(rubs=tuple(rubs)))


@pytest.fixture(scope="module")
def one_way(tmp_path_factory):
    return write_bundle(block_bundle(True), tmp_path_factory.mktemp("b") / "block.bundle")


def test_fit_with_a_rejected_rub_exits_3_and_names_it(one_way, tmp_path):
    res = CliRunner().invoke(app, ["fit", str(one_way), "--out", str(tmp_path / "m.glb")])
    assert res.exit_code == EXIT_DEGRADED, res.output
    rub_id = int((one_way / "contact_texture/rubs.csv").read_text().splitlines()[3].split(",")[0])
    assert f"degraded: rub {rub_id}: " in res.output and "reverse" in res.output
    assert "contact texture: partial" in res.output and (tmp_path / "m.glb").exists()
    res = CliRunner().invoke(app, ["fit", str(one_way), "--out", str(tmp_path / "m2.glb"), "--allow-partial"])
    assert res.exit_code == 0, res.output


def test_a_whole_fit_exits_0(tmp_path):
    path = write_bundle(block_bundle(False), tmp_path / "good.bundle")
    res = CliRunner().invoke(app, ["fit", str(path), "--out", str(tmp_path / "m.glb")])
    assert res.exit_code == 0 and "contact texture: ok" in res.output, res.output


def part(U=np.eye(3), **diag):
    return SimpleNamespace(diagnostics=diag, frequencies=np.ones(3), U=U)


def test_a_greens_function_of_zeros_is_unusable_on_any_bundle():
    """Not only a virtual scan: a real stiff object's bundle fitted by ``physcan fit`` gives
    zeros too, and that is no success."""
    s = fit_status(SimpleNamespace(deformation=part(U=np.zeros((6, 6), np.float32)), contact_texture=None,
                                   sound=None))
    assert s["deformation"]["status"] == "unusable" and s["exit_code"] == EXIT_DEGRADED
    assert "all zeros" in format_status(s)


def test_rank_deficient_columns_make_deformation_partial_or_unusable():
    probes = [SimpleNamespace(probe_id=i, vertex=v) for i, v in enumerate((4, 4, 7))]
    bundle = SimpleNamespace(manifest={}, deformation=SimpleNamespace(probes=probes))
    model = SimpleNamespace(deformation=part(rank_deficient=[{"vertex": 4, "rank": 2}]),
                            contact_texture=None, sound=None)
    s = fit_status(model, bundle)
    assert s["deformation"]["status"] == "partial" and s["exit_code"] == EXIT_DEGRADED
    assert "vertex 4" in format_status(s)
    model.deformation = part(rank_deficient=[{"vertex": 4, "rank": 2}, {"vertex": 7, "rank": 1}])
    assert fit_status(model, bundle)["deformation"]["status"] == "unusable"


def test_sound_without_modes_or_with_refused_pings_is_degraded():
    empty = SimpleNamespace(diagnostics={}, frequencies=np.zeros(0))
    s = fit_status(SimpleNamespace(sound=empty, deformation=None, contact_texture=None))
    assert s["sound"]["status"] == "unusable"
    refused = part(degraded=[{"item": "ping 3", "why": "clipped"}])
    s = fit_status(SimpleNamespace(sound=refused, deformation=None, contact_texture=None))
    assert s["sound"]["status"] == "partial" and "ping 3: clipped" in format_status(s)
    ok = fit_status(SimpleNamespace(sound=part(warnings=["a warning"]), deformation=None, contact_texture=None))
    assert ok["degraded"] is False and ok["exit_code"] == 0 and "warning: a warning" in format_status(ok)
