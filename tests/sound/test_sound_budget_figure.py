"""physcan/sound/figure.py: the report's LSD / EDC-vs-mode-count curve (a round trip on the
virtual clay plate: pinged, fitted, then the curve against its own recordings)."""
import numpy as np

from physcan.sound.figure import budget_curve, figure_mode_budget
from physcan.sound.fit import fit_sound


def test_budget_curve_falls_to_the_model_and_is_plotted(plate_scan, tmp_path):
    _, mesh, _, bundle = plate_scan
    model = fit_sound(bundle, mesh)
    c = budget_curve(model, bundle)
    assert c["n"][-1] == len(model.frequencies) and c["n"] == sorted(c["n"])
    assert len(c["lsd_db"]) == len(c["n"]) == len(c["edc_db"])
    assert np.all(np.isfinite(c["lsd_db"])) and np.all(np.isfinite(c["edc_db"]))
    assert c["lsd_db"][-1] < c["lsd_db"][0]           # more modes, closer to the recording
    assert c["lsd_db"][-1] < 3.0 and c["edc_db"][-1] < 2.0
    png = figure_mode_budget(model, bundle, tmp_path / "b.png")
    assert png.read_bytes()[:4] == b"\x89PNG"
