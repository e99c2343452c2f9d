"""Launch Debian's headless Chromium through Playwright, as the viewer's browser tests and
its frame-rate benchmark both do (one place for the path and the flags).

No browser download: Chromium comes from ``apt-get install chromium`` (``/usr/bin/chromium``,
or ``$PHYSCAN_CHROMIUM``); Playwright (PyPI) only drives it. Flags: root needs
``--no-sandbox``; ``--disable-gpu`` makes WebGL run on SwiftShader (the software rasteriser,
as on a machine without a GPU); background networking, component updates, sync and QUIC are
off on this closed network; ``--autoplay-policy=no-user-gesture-required`` lets a page's
AudioContext run without a real gesture (the live-audio test). Headless Chromium renders
audio into a fake output sink when the machine has no sound device, so an AudioContext still
advances and AnalyserNodes still see the signal.
"""
from __future__ import annotations

import os
from contextlib import contextmanager
from pathlib import Path

CHROMIUM = os.environ.get("PHYSCAN_CHROMIUM", "/usr/bin/chromium")
ARGS = ("--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
        "--no-first-run", "--disable-sync", "--disable-quic", "--autoplay-policy=no-user-gesture-required")
#: present frames as fast as they are made (no 60 Hz pacing): for frame-rate measurements only
UNPACED_ARGS = ("--disable-frame-rate-limit", "--disable-gpu-vsync")
#: WebGL and compositing both in the GPU process on SwiftShader (ANGLE's Vulkan backend), instead
#: of ``--disable-gpu``'s software compositing, which reads every WebGL frame back to the CPU
#: compositor; Chromium asks for ``--enable-unsafe-swiftshader`` to allow SwiftShader WebGL this way.
#: Use with ``without=("--disable-gpu",)``; benchmarks/viewer_fps compares the two.
SWIFTSHADER_GPU_ARGS = ("--use-angle=swiftshader", "--enable-unsafe-swiftshader")


def browser_unavailable() -> str | None:
    """Why Chromium cannot be launched here (a sentence for a skip message), or None."""
    if not Path(CHROMIUM).exists():
        return f"no Chromium at {CHROMIUM} (apt-get install -y chromium, or set PHYSCAN_CHROMIUM)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "playwright is not installed (.venv/bin/pip install playwright)"
    return None


@contextmanager
def launched_chromium(extra_args=(), *, headless: bool = True, without=()):
    """Yield a Playwright ``Browser`` on Debian's Chromium with ``ARGS`` (less the flags in
    ``without``) + ``extra_args``.

    Raises
    ------
    RuntimeError
        If Chromium or Playwright is missing (the message says which and how to install).
    """
    why = browser_unavailable()
    if why:
        raise RuntimeError(why)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=headless, args=[*(a for a in ARGS if a not in without), *extra_args])
        try:
            yield b
        finally:
            b.close()
