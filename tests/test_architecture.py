"""The package's shape (issue 15): planners read the mesh only and live in ``physcan.plan``;
every virtual instrument is one class implementing its ``physcan.rig`` protocol; the
modality list is defined once; per-object scan defaults are declared by the object.

(The layering rule, "no estimator imports ``physcan.facility``", is ``tests/test_layering.py``.)
"""
import ast
import inspect
from pathlib import Path

import pytest

import physcan
from physcan import rig
from physcan.modalities import MODALITIES, PARTS

PKG = Path(physcan.__file__).parent


def _functions(path: Path):
    return [n.name for n in ast.walk(ast.parse(path.read_text(), str(path)))
            if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))]


def test_the_facility_defines_no_planner():
    """A ``plan_*`` function in the facility is a planner beside its instrument (issue 15);
    ``plan_and_acquire_*`` drivers, which run a rig, are the facility's."""
    found = [f"{p.relative_to(PKG.parent)}: {name}" for p in sorted((PKG / "facility").rglob("*.py"))
             for name in _functions(p) if name.startswith("plan_") and "acquire" not in name]
    assert not found, "planners belong in physcan/plan/:\n" + "\n".join(found)


@pytest.mark.parametrize("module, name", [("probes", "plan_probes"), ("probes", "plan_views"),
                                          ("pings", "plan_pings"), ("rubs", "plan_rubs"),
                                          ("rubs", "plan_rubs_at")])
def test_a_mesh_planner_takes_the_mesh_and_no_object(module, name):
    import importlib
    fn = getattr(importlib.import_module(f"physcan.plan.{module}"), name)
    params = list(inspect.signature(fn).parameters)
    assert params[0] == "mesh" and not {"obj", "truth", "virtual_object"} & set(params), params


def test_every_virtual_instrument_implements_its_rig_protocol():
    from physcan.facility.instruments.camera import VirtualColorCamera
    from physcan.facility.instruments.pinger import VirtualPinger
    from physcan.facility.instruments.probe import VirtualContactProbe
    from physcan.facility.instruments.range_scanner import VirtualRangeScanner
    from physcan.facility.instruments.rubber import VirtualRubbingProbe
    pairs = [(VirtualRangeScanner(None, seed=0), rig.RangeScanner),
             (VirtualColorCamera(None, seed=0), rig.ColorCamera),
             (VirtualContactProbe(None, None, seed=0), rig.ContactProbe),
             (VirtualRubbingProbe(None, None, seed=0), rig.RubbingProbe),
             (VirtualPinger(None, None, seed=0), rig.Pinger)]
    for instrument, protocol in pairs:
        assert isinstance(instrument, protocol), (type(instrument).__name__, protocol.__name__)
    # the check can fail: a class without acquire is not a rig
    assert not isinstance(object(), rig.Pinger)


def test_the_modality_list_is_written_once():
    """No module of the package spells the three modalities out as a literal tuple again."""
    literal = [m for m in MODALITIES]
    found = []
    for p in sorted(PKG.rglob("*.py")):
        if p == PKG / "modalities.py" or '"contact_texture"' not in (text := p.read_text()):
            continue
        for node in ast.walk(ast.parse(text, str(p))):
            if isinstance(node, (ast.Tuple, ast.List)) and all(isinstance(e, ast.Constant) for e in node.elts):
                values = [e.value for e in node.elts]
                if values in (literal, list(PARTS)):
                    found.append(f"{p.relative_to(PKG.parent)}:{node.lineno}")
    assert not found, "use physcan.modalities.MODALITIES / PARTS:\n" + "\n".join(found)


def test_scan_defaults_are_declared_by_the_object_not_its_name(tmp_path):
    """The tiger and pot declare what a scan measures; an object merely *named* "tiger" (a
    user's mesh file tiger.obj) gets its own defaults, not the demo tiger's."""
    import dataclasses

    from physcan.facility.objects.block import make_block
    from physcan.facility.objects.pot import SCAN_DEFAULTS as POT
    from physcan.facility.objects.tiger import SCAN_DEFAULTS as TIGER
    from physcan.scan import default_geometry, default_modalities
    assert TIGER["scan_modalities"] == ("deformation", "contact_texture")
    assert POT["scan_modalities"] == ("contact_texture", "sound")
    block = make_block()
    assert default_modalities(block) == MODALITIES and default_geometry(block) == "simplified-truth"
    renamed = dataclasses.replace(block, name="tiger")
    assert default_modalities(renamed) == MODALITIES and default_geometry(renamed) == "simplified-truth"
    declared = dataclasses.replace(block, scan_modalities=("sound",), scan_geometry="reconstructed")
    assert default_modalities(declared) == ("sound",) and default_geometry(declared) == "reconstructed"
