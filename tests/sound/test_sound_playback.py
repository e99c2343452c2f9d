"""physcan/sound/playback.py: optional live playback through sounddevice (faked here)."""
import sys
import types

import numpy as np
import pytest

from physcan.sound.playback import NO_DEVICE, play, playback_available


def _fake_sounddevice(monkeypatch, devices):
    sd = types.ModuleType("sounddevice")
    sd.calls = []
    sd.query_devices = lambda: devices
    sd.default = types.SimpleNamespace(device=[None, None])
    sd.play = lambda y, samplerate, device, blocking: sd.calls.append((y, samplerate, device, blocking))
    monkeypatch.setitem(sys.modules, "sounddevice", sd)
    return sd


def test_without_sounddevice_play_says_no_audio_output_device(monkeypatch):
    monkeypatch.setitem(sys.modules, "sounddevice", None)      # import raises ImportError
    with pytest.raises(RuntimeError, match=NO_DEVICE):
        play(np.ones(10), 44100)
    assert not playback_available()


def test_no_output_device_is_a_clear_error(monkeypatch):
    _fake_sounddevice(monkeypatch, [{"name": "mic", "max_output_channels": 0}])
    with pytest.raises(RuntimeError, match=NO_DEVICE):
        play(np.ones(10), 44100)


def test_play_normalises_and_uses_an_output_device(monkeypatch):
    sd = _fake_sounddevice(monkeypatch, [{"name": "mic", "max_output_channels": 0},
                                         {"name": "speaker", "max_output_channels": 2}])
    play(np.array([0.0, 2e-3, -4e-3]), 48000, peak=0.5)
    (y, rate, device, blocking), = sd.calls
    assert rate == 48000 and device == 1 and blocking
    assert y.dtype == np.float32 and np.allclose(y, [0.0, 0.25, -0.5])
    assert playback_available()


@pytest.mark.parametrize("samples, rate, msg", [
    ([], 44100, "shape"), (np.zeros((2, 3)), 44100, "shape"), ([0.0, np.nan], 44100, "NaN"),
    ([0.0, 1.0], 0, "rate"), ([0.0, 1.0], 44100.5, "rate")])
def test_bad_playback_input_is_an_error(samples, rate, msg):
    with pytest.raises(ValueError, match=msg):
        play(samples, rate)
