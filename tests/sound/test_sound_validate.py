"""Held-out prediction and the Fig. 10 figure."""
import json

from physcan.sound.figure import figure_sound
from physcan.sound.fit import fit_sound
from physcan.sound.validate import validate_sound


def test_validate_predicts_holdout_and_figure_is_written(plate_scan, tmp_path):
    _, mesh, plan, bundle = plate_scan
    model = fit_sound(bundle, mesh)
    v = validate_sound(model, bundle)
    json.dumps(v)
    assert v["n_holdout"] == len(plan["holdout"]) > 0
    assert v["log_spectral_distance_db"] is not None and v["log_spectral_distance_db"] >= 0
    p = figure_sound(model, bundle, tmp_path / "sound.png")
    assert p.exists() and p.stat().st_size > 10_000
