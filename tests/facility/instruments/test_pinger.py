"""Pinger and microphone: plan contents, seeding, sensor model, bad inputs."""
import json

import numpy as np
import pytest

from physcan.facility.instruments.microphone import Microphone
from physcan.facility.instruments.pinger import acquire_pings
from physcan.plan.pings import plan_pings
from physcan.facility.objects.block import make_block
from physcan.geometry.model import MultiresMesh


def _setup():
    obj = make_block(size=(0.2, 0.1, 0.02), divisions=(6, 3, 1), material="clay")
    mesh = MultiresMesh(obj.surface_vertices.astype(np.float32), (obj.surface_faces.astype(np.uint32),),
                        "simplified-truth")
    return obj, mesh


def test_plan_is_json_with_holdout():
    _, mesh = _setup()
    plan = plan_pings(mesh, seed=3, holdout_fraction=0.2)
    json.dumps(plan)
    assert len(plan["vertices"]) == len(mesh.vertices)
    assert len(plan["holdout"]) == round(0.2 * len(mesh.vertices))


@pytest.mark.parametrize("fs", [44100.0, 48000.0])
def test_acquire_is_seeded_quantised_and_calibrated(fs):
    obj, mesh = _setup()
    plan = plan_pings(mesh, repeats=2, boundary="free", duration_s=0.1, sample_rate=fs)
    r1, ins = acquire_pings(obj, mesh, plan, seed=5)
    r2, _ = acquire_pings(obj, mesh, plan, seed=5)
    assert r1.sample_rate == fs and len(r1.pings) == 2 * len(mesh.vertices)
    assert all(np.array_equal(a.audio, b.audio) for a, b in zip(r1.pings, r2.pings))
    a = r1.pings[0].audio
    assert np.abs(a).max() <= 1.0 and np.array_equal(a * 32768, np.round(a * 32768))   # k / 2^15: a 16-bit PCM WAV
    assert ins["microphone"]["gain_pa_per_full_scale"] > 0 and ins["pinger"]["pulse_width_s"] == 1e-4
    assert not np.array_equal(r1.pings[0].audio, r1.pings[1].audio)   # strikes differ
    from physcan.bundle.wav import encode_wav, read_audio
    wav = read_audio(encode_wav(a, fs), "ping.wav")   # what the bundle stores: 2 bytes a sample, lossless
    assert wav.subtype == "PCM_16" and np.array_equal(wav.samples[:, 0], a)


def test_background_has_mains_hum():
    mic = Microphone(noise_rms_pa=1e-4, hum_rms_pa=1e-4, hum_hz=60.0)
    x = mic.room_noise(44100, np.random.default_rng(0))
    P = np.abs(np.fft.rfft(x)) ** 2
    assert P[60] > 100 * np.median(P[40:80])


def test_bad_plan_inputs_are_errors():
    _, mesh = _setup()
    with pytest.raises(ValueError, match="repeats"):
        plan_pings(mesh, repeats=0)
    with pytest.raises(ValueError, match="unknown ping option"):
        plan_pings(mesh, colour="red")
    with pytest.raises(ValueError, match="level"):
        plan_pings(mesh, level=4)
