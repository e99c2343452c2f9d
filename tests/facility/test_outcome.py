"""A virtual scan whose modality means nothing fails, saying why and which way to change."""
from types import SimpleNamespace

import numpy as np
import pytest

from physcan.facility.objects.block import make_block
from physcan.facility.outcome import degenerate_modalities, merge_into_status, no_modes_message


def _model(U=None, frequencies=None):
    d = None if U is None else SimpleNamespace(U=U, diagnostics={})
    s = None if frequencies is None else SimpleNamespace(frequencies=np.asarray(frequencies))
    return SimpleNamespace(deformation=d, sound=s, contact_texture=None)


def test_a_greens_function_of_zeros_is_a_failure_of_deformation():
    obj = make_block(material="clay", divisions=(2, 2, 2))
    bad = degenerate_modalities(_model(U=np.zeros((6, 6), np.float32)), obj)
    assert list(bad) == ["deformation"]
    assert "all zeros" in bad["deformation"][0]["why"] and "too stiff" in bad["deformation"][0]["why"]
    assert degenerate_modalities(_model(U=np.eye(6, dtype=np.float32) * 1e-9)) == {}


def test_no_modes_is_a_failure_of_sound_and_both_merge_into_the_status():
    bad = degenerate_modalities(_model(U=np.zeros((3, 3)), frequencies=[]))
    status = {"degraded": False, "exit_code": 0,
              "sound": {"status": "ok", "items": [], "warnings": []}}
    merged = merge_into_status(status, bad)
    assert merged["degraded"] and merged["exit_code"] == 3
    assert merged["sound"]["status"] == "unusable" and merged["deformation"]["status"] == "unusable"
    assert merge_into_status(status, {}) == status
    from physcan.fit_status import fit_status
    merged = merge_into_status(fit_status(_model(U=np.zeros((3, 3)), frequencies=[])), bad)
    assert [i["item"] for i in merged["deformation"]["items"]] == ["Green's function"]   # one cause, one item:
    assert "--only" in merged["deformation"]["items"][0]["why"]                          # the scan's, with its hint
    assert [i["item"] for i in merged["sound"]["items"]] == ["every ping"]


def test_no_modes_message_points_the_right_way():
    big = make_block(size=(20.0, 12.0, 10.0), divisions=(2, 2, 2), material="rubber")
    assert "too large or too soft" in no_modes_message(big, 20000.0)
    assert "smaller" in no_modes_message(big, 20000.0)
    small = make_block(size=(0.004, 0.003, 0.002), divisions=(2, 2, 2), material="steel")
    msg = no_modes_message(small, 20000.0)
    assert "too small or too stiff" in msg and "larger" in msg


def test_no_modes_fails_sound_alone_and_the_other_modalities_are_still_written(tmp_path):
    from physcan.fit_status import fit_status
    from physcan.modelfile import read_model
    from physcan.scan import scan_object
    small = make_block(size=(0.02, 0.015, 0.01), divisions=(3, 2, 2), material="steel")   # lowest mode 71 kHz
    result = scan_object(small, tmp_path, modalities=("contact_texture", "sound"), levels=1, base_vertices=40,
                         plan_options={"contact_texture": {"mode": "uniform"}})
    assert list(result.failed) == ["sound"]
    why = result.failed["sound"][0]["why"]
    assert "too small or too stiff" in why and "larger" in why and "--only" in why
    model = read_model(result.model_path)            # written, with what could be measured
    assert model.contact_texture is not None and model.sound is None
    status = merge_into_status(fit_status(result.model), {**degenerate_modalities(result.model, small),
                                                          **result.failed})
    assert status["sound"]["status"] == "unusable" and status["exit_code"] == 3
    assert status["sound"]["items"] == result.failed["sound"]
