"""Progress reporting shared by long-running stages.

A stage reports through a plain callable ``progress(fraction_done, message)`` so library
code stays free of any terminal library; the CLI supplies one backed by rich.
"""
from __future__ import annotations

from contextlib import contextmanager
from typing import Callable, Iterator

Progress = Callable[[float, str], None]


def null_progress(fraction: float, message: str = "") -> None:
    """A progress sink that ignores everything (the library default)."""


@contextmanager
def rich_progress(enabled: bool = True) -> Iterator[Callable[[str], Progress]]:
    """Yield ``stage(name) -> progress`` that draws one rich progress bar per stage.

    With ``enabled=False`` (e.g. ``--json`` output) every stage gets ``null_progress``.
    """
    if not enabled:
        yield lambda name: null_progress
        return
    from rich.progress import BarColumn, Progress as RichProgress, TextColumn, TimeElapsedColumn

    with RichProgress(TextColumn("{task.description:<28}"), BarColumn(), TextColumn("{task.percentage:>3.0f}%"),
                      TimeElapsedColumn(), TextColumn("{task.fields[note]}")) as bar:
        def stage(name: str) -> Progress:
            task = bar.add_task(name, total=1.0, note="")

            def report(fraction: float, message: str = "") -> None:
                bar.update(task, completed=min(max(float(fraction), 0.0), 1.0), note=message)
            return report
        yield stage


@contextmanager
def line_progress(stream=None) -> Iterator[Callable[[str], Progress]]:
    """Yield ``stage(name) -> progress`` that writes plain lines (no terminal needed, e.g. output
    redirected to a log): one when a stage starts reporting, one at each further quarter
    done, and one when it is done, each with the stage's latest message and elapsed seconds."""
    import sys
    import time
    out = stream or sys.stdout
    t0 = time.perf_counter()

    def stage(name: str) -> Progress:
        state = {"step": -1}

        def report(fraction: float, message: str = "") -> None:
            step = int(4 * min(max(float(fraction), 0.0), 1.0))
            if step <= state["step"]:
                return
            state["step"] = step
            note = f" — {message}" if message else ""
            print(f"[{time.perf_counter() - t0:7.1f} s] {name}: {25 * step:3d} %{note}", file=out, flush=True)
        return report
    yield stage


def stage_progress(enabled: bool = True, stream=None):
    """``rich_progress`` when standard output is a terminal, ``line_progress`` to it otherwise;
    nothing if not ``enabled``."""
    import sys
    out = stream or sys.stdout
    if enabled and not (hasattr(out, "isatty") and out.isatty()):
        return line_progress(out)
    return rich_progress(enabled)
