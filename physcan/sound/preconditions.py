"""What ``fit_sound`` needs from a bundle, stated once (``check_sound``), and the one
clipping rule that import, ``physcan bundle validate`` and ``fit`` share.

Clipping. A converter that saturates holds the waveform at its rail, so a sample is
*clipped* when it has a run of at least ``layout.CLIP_RUN`` (3) consecutive samples with
|x| ≥ ``CLIP_LEVEL`` (the 16-bit positive rail 1 − 2⁻¹⁵; every finer format's rails lie
above it, and two lone full-scale samples are a legal waveform); its clipped extent then
runs from that run to its last sample at the rail (later crests clip in shorter runs). A
struck object is
loudest at the onset, so clipping sits at the head of a ring-out: the fit starts after the
last clipped sample of any recording (the samples before it are masked out, the model's
t = 0 stays where it was) and warns; it refuses only when fewer than
``MIN_FIT_SAMPLES`` samples would be left.
"""
from __future__ import annotations

import numpy as np

from physcan.bundle import layout
from physcan.bundle.findings import Finding
from physcan.bundle.keys import manifest_key, pinger_trigger_sample

#: |x| at or above this (full-scale units) counts as "at the rail"
CLIP_LEVEL = 1.0 - 2.0 ** -15
#: Fewest samples the fit needs after the trigger (and after the last clipped sample)
MIN_FIT_SAMPLES = 256
#: Where the strike may lie against the trigger: its largest sample no more than
#: STRIKE_EARLY_S before it, its onset (first |x| ≥ ONSET_FRACTION of the largest) no more
#: than STRIKE_LATE_S after it (a microphone a metre away hears the strike 3 ms late); both
#: widened by twice the pulse width. Chosen on analytic pings (tests/bundle/test_bundle_foreign.py)
#: and checked for no finding on the facility's pot and the imported real percussion.
STRIKE_EARLY_S, STRIKE_LATE_S, ONSET_FRACTION = 1e-3, 0.01, 0.1
#: A strike is placed only when its largest sample stands this far above the noise RMS (a
#: ping at a vertex where no mode sounds is noise, its largest sample anywhere)
STRIKE_SNR = 10.0


def clip_extent(x: np.ndarray) -> tuple[int | None, int]:
    """(first clipped sample or None, one past the last clipped sample (0 if none)) of
    samples ``x`` (T,) in full-scale units (module docstring)."""
    rail = np.abs(np.asarray(x, dtype=np.float64)) >= CLIP_LEVEL
    if not rail.any():                     # most recordings: no run to look for (reading a pot's 451 pings: 2.2 s)
        return None, 0
    n = max(layout.CLIP_RUN, 1)
    run = np.convolve(rail.astype(np.int32), np.ones(n, np.int32), "valid")
    hits = np.flatnonzero(run == n)
    if not hits.size:
        return None, 0
    # once a recording is known to clip, every later sample at the rail is clipped too: a
    # decaying waveform's last crests above full scale clip in runs of one or two samples
    return int(hits[0]), int(np.flatnonzero(rail)[-1]) + 1


def clip_finding(x: np.ndarray, file: str, start: int = 0) -> Finding | None:
    """None if ``x`` is not clipped; else a warning (the clipped head will be masked out of
    the fit) or, when fewer than ``MIN_FIT_SAMPLES`` samples follow both ``start`` (the
    trigger sample) and the last clipped sample, an error."""
    first, end = clip_extent(x)
    if first is None:
        return None
    left = len(x) - max(end, start)
    if left < MIN_FIT_SAMPLES:
        return Finding("error", file, f"sample {first}", "full scale",
                       f"fewer than {layout.CLIP_RUN} consecutive samples at full scale, or at least "
                       f"{MIN_FIT_SAMPLES} unclipped samples after the last clipped one (there are {left})",
                       "the recording clipped: tap softer or lower the input gain, and re-record",
                       "sound.clipped_too_much")
    return Finding("warning", file, f"sample {first}", f"clipped through sample {end - 1}",
                   "no clipping; the clipped samples are left out of the fit",
                   "tap softer or lower the input gain for a better fit", "sound.clipped")


def trigger_finding(x: np.ndarray, file: str, trigger: int, fs: float, pulse_width_s=None,
                    noise_rms: float = 0.0) -> Finding | None:
    """None if the strike in ``x`` (T,) starts at the trigger sample ``trigger`` (or if ``x``
    does not stand ``STRIKE_SNR`` above ``noise_rms``, full-scale units); else an error: the
    fit reads the ring-down from the trigger on, so a trigger after the strike scales every
    gain by exp(decay · delay) and one long before it models the silence as modes."""
    a = np.abs(np.asarray(x, dtype=np.float64))
    if a.size and trigger + MIN_FIT_SAMPLES > a.size:
        return Finding("error", file, "trigger", f"sample {trigger}",
                       f"at least {MIN_FIT_SAMPLES} samples after the trigger (the recording has {a.size})",
                       "instruments.pinger.trigger_sample counts samples, trigger_s seconds, from the "
                       "recording's first sample", "sound.trigger_past_end")
    if a.size == 0 or trigger < 0 or a.max() <= STRIKE_SNR * noise_rms or not a.max():
        return None
    widen = 2.0 * float(pulse_width_s or 0.0)
    peak = int(np.argmax(a))
    if peak < trigger - (STRIKE_EARLY_S + widen) * fs:
        return Finding("error", file, "samples before the trigger", f"largest sample {peak}, "
                       f"{(trigger - peak) / fs * 1e3:.1f} ms before the trigger (sample {trigger})",
                       "the strike at or after instruments.pinger.trigger_sample / trigger_s",
                       "set the trigger to the strike's start (a late trigger scales every gain "
                       "by exp(decay × delay))", "sound.strike_before_trigger")
    onset = trigger + int(np.argmax(a[trigger:] >= ONSET_FRACTION * a[peak]))
    if onset - trigger > (STRIKE_LATE_S + widen) * fs:
        return Finding("error", file, "samples after the trigger", f"onset at sample {onset}, "
                       f"{(onset - trigger) / fs * 1e3:.1f} ms after the trigger (sample {trigger})",
                       f"the strike within {STRIKE_LATE_S * 1e3:g} ms after the trigger",
                       "set the trigger to the strike's start (the fit would model the silence "
                       "before it as modes)", "sound.strike_after_trigger")
    return None


def check_sound(bundle) -> list[Finding]:
    """Every finding about a bundle's sound records that ``fit_sound`` acts on.

    Errors: no microphone calibration, a microphone rate that disagrees with the
    recordings', an empty or multichannel ping, every ping in the holdout, a recording
    clipped so badly that too little is left, a strike that does not start at the trigger. Warnings: clipping that the fit masks out,
    no background recording (the noise floor then comes from the signal's own floor).
    A bundle without sound has no findings.
    """
    snd = bundle.sound
    if snd is None:
        return []
    out: list[Finding] = []
    man = bundle.manifest
    mic_rate = manifest_key(man, "instruments.microphone.sample_rate_hz", snd.sample_rate)
    if manifest_key(man, "instruments.microphone") is None:
        out.append(Finding("error", layout.MANIFEST, "instruments.microphone", None,
                           "microphone calibration (gain_pa_per_full_scale)", code="sound.no_microphone"))
    elif abs(float(mic_rate) - float(snd.sample_rate)) > 1e-6:
        out.append(Finding("error", layout.MANIFEST, "instruments.microphone.sample_rate_hz",
                           mic_rate, f"the recordings' rate {snd.sample_rate} Hz",
                           code="sound.rate_mismatch"))
    fs = float(snd.sample_rate)
    trig = pinger_trigger_sample(man, fs)
    hold = set(manifest_key(man, "plan.sound.holdout"))
    fitted = 0
    width = manifest_key(man, "instruments.pinger.pulse_width_s")
    bg = np.asarray(snd.background if snd.background is not None else [], dtype=np.float64)
    for p in snd.pings:
        a = np.asarray(p.audio)
        file = getattr(p, "file", "") or layout.ping_file(p.ping_id)      # the name in pings.csv
        if a.ndim != 1 or a.size == 0:
            out.append(Finding("error", file, "audio", f"shape {a.shape}", "a non-empty mono recording",
                               code="sound.empty_ping"))
            continue
        fitted += p.vertex not in hold
        tail = np.asarray(a[-max(len(a) // 10, 1):], dtype=np.float64)
        noise = float(np.sqrt(np.mean((bg if bg.size and np.any(bg) else tail) ** 2)))
        clip = clip_finding(a, file, trig)
        if clip is not None:
            out.append(clip)
        late = trigger_finding(a, file, trig, fs, width, noise)
        if late is not None:
            out.append(late)
    if snd.pings and not fitted:
        out.append(Finding("error", layout.MANIFEST, "plan.sound.holdout", sorted(hold),
                           "at least one pinged vertex outside the holdout", code="sound.all_held_out"))
    if not snd.pings:
        out.append(Finding("error", layout.MANIFEST, "sound.pings", 0, "at least one ping",
                           code="sound.no_pings"))
    if snd.background is None or len(snd.background) == 0 or not np.any(snd.background):
        out.append(Finding("warning", layout.BACKGROUND, "background", "missing or silent",
                           "a recording of the room without taps",
                           "the noise floor falls back to 1e-10 of the signal's: more weak modes are kept",
                           "sound.no_background"))
    return out


def clip_end(recordings) -> int:
    """One past the last clipped sample of any of ``recordings`` (each (T,) full-scale
    units); 0 if none clipped. The fit masks out every sample before it."""
    return max((clip_extent(x)[1] for x in recordings), default=0)
