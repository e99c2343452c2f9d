"""physcan/sound/preconditions.py: the one clipping rule and check_sound's findings."""
import dataclasses

import numpy as np

from physcan.bundle.records import SoundRecords
from physcan.sound.preconditions import MIN_FIT_SAMPLES, check_sound, clip_end, clip_extent, clip_finding


def _ring(T=4000, peak=1.5):
    t = np.arange(T) / 8000.0
    return np.clip(peak * np.exp(-20 * t) * np.sin(2 * np.pi * 500 * t), -1.0, 1.0 - 2 ** -15)


def test_two_full_scale_samples_are_not_clipping():
    x = np.zeros(1000)
    x[[10, 11, 50, 51]] = [-1.0, -1.0, 1 - 2 ** -15, 1 - 2 ** -15]
    assert clip_extent(x) == (None, 0) and clip_finding(x, "a.wav") is None


def test_clipped_extent_runs_to_the_last_sample_at_the_rail():
    x = _ring()
    first, end = clip_extent(x)
    rail = np.flatnonzero(np.abs(x) >= 1 - 2 ** -15)
    assert first == rail[0] and end == rail[-1] + 1             # later short crests included
    assert clip_end([np.zeros(10), x]) == end


def test_clipped_head_warns_and_clipped_to_the_end_is_an_error():
    x = _ring()
    w = clip_finding(x, "a.wav")
    assert w.level == "warning" and w.code == "sound.clipped" and w.file == "a.wav"
    short = x[:clip_extent(x)[1] + MIN_FIT_SAMPLES - 1]
    e = clip_finding(short, "a.wav")
    assert e.level == "error" and e.code == "sound.clipped_too_much" and e.field == f"sample {clip_extent(x)[0]}"


def test_check_sound_reports_clipping_and_a_missing_background(plate_scan):
    _, _, _, bundle = plate_scan
    assert [f.code for f in check_sound(bundle)] == []
    from physcan.bundle.keys import pinger_trigger_sample
    n, trig = len(bundle.sound.pings[0].audio), pinger_trigger_sample(bundle.manifest, bundle.sound.sample_rate)
    ring = np.concatenate([np.zeros(trig), _ring(n - trig)])      # the strike at the trigger
    p0 = dataclasses.replace(bundle.sound.pings[0], audio=ring)
    snd = SoundRecords(bundle.sound.sample_rate, (p0,) + bundle.sound.pings[1:], np.zeros(0))
    codes = [f.code for f in check_sound(dataclasses.replace(bundle, sound=snd))]
    assert codes == ["sound.clipped", "sound.no_background"]


def test_check_sound_without_microphone_is_an_error(plate_scan):
    _, _, _, bundle = plate_scan
    man = {**bundle.manifest, "instruments": {k: v for k, v in bundle.manifest["instruments"].items()
                                              if k != "microphone"}}
    f = check_sound(dataclasses.replace(bundle, manifest=man))
    assert f[0].level == "error" and f[0].code == "sound.no_microphone"
