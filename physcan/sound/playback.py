"""Optional live playback of rendered sound (issue 3 "Rendering": "optional live playback
when an audio device exists").

Uses the ``sounddevice`` package (PortAudio bindings, MIT) when it is installed and an
output device exists; it is not a dependency of physcan (``pip install sounddevice``, and
on Debian ``apt install libportaudio2``). Without either, ``play`` raises a clear
``RuntimeError`` naming what is missing; WAV output (``render.py``) always works.
"""
from __future__ import annotations

import numpy as np

NO_DEVICE = "no audio output device"


def _backend():
    """The sounddevice module and the default output device index, or RuntimeError."""
    try:
        import sounddevice as sd
    except (ImportError, OSError) as e:           # OSError: the PortAudio library is missing
        raise RuntimeError(f"{NO_DEVICE}: live playback needs the 'sounddevice' package and PortAudio "
                           f"({type(e).__name__}: {e}); write a WAV with --out instead") from None
    try:
        devices = sd.query_devices()
        outputs = [i for i, d in enumerate(devices) if d.get("max_output_channels", 0) > 0]
    except Exception as e:                        # PortAudio errors have their own class
        raise RuntimeError(f"{NO_DEVICE}: PortAudio could not list devices ({e})") from None
    if not outputs:
        raise RuntimeError(f"{NO_DEVICE}: PortAudio found no device with output channels")
    default = sd.default.device[1] if isinstance(sd.default.device, (list, tuple)) else sd.default.device
    return sd, (default if default is not None and default in outputs else outputs[0])


def playback_available() -> bool:
    """True when ``play`` can reach an output device."""
    try:
        _backend()
    except RuntimeError:
        return False
    return True


def play(samples, rate: float, *, blocking: bool = True, peak: float = 0.9) -> None:
    """Play a mono signal (T,) (Pa or any unit) on the default output device.

    The signal is normalised so its peak is ``peak`` of full scale (a rendered pressure in
    Pa has no fixed relation to a loudspeaker's level).

    Parameters
    ----------
    samples : (T,) float, the signal; rate : Hz, its sample rate (an integer, e.g. 44100)
    blocking : wait until playback ends; peak : (0, 1], output peak level

    Raises
    ------
    ValueError
        Empty, multi-dimensional or non-finite samples; a non-positive or non-integer rate;
        peak outside (0, 1].
    RuntimeError
        "no audio output device …": sounddevice/PortAudio missing, or no output device.
    """
    x = np.asarray(samples, dtype=np.float64)
    if x.ndim != 1 or x.size == 0:
        raise ValueError(f"samples have shape {x.shape}; need a non-empty mono signal (T,)")
    if not np.all(np.isfinite(x)):
        raise ValueError("samples contain NaN or inf")
    if not (np.isfinite(rate) and rate > 0 and float(rate) == int(rate)):
        raise ValueError(f"rate={rate!r} Hz; need a positive integer sample rate (e.g. 44100)")
    if not 0 < peak <= 1:
        raise ValueError(f"peak={peak!r}; allowed: (0, 1]")
    sd, device = _backend()
    m = float(np.max(np.abs(x)))
    y = (x * (peak / m) if m > 0 else x).astype(np.float32)
    sd.play(y, samplerate=int(rate), device=device, blocking=blocking)
