"""One record of where and from what a benchmark ran, and one way to write its result.

Every ``benchmarks/*/run.py`` stamps its JSON with :func:`run_record` — the git commit (and
whether the tree had uncommitted changes), one machine record (CPU model and SIMD level,
cores, memory, OS, Python, numpy and its BLAS), the load average when it started and the
UTC time — and writes it with :func:`write_result` (temporary file, then rename), so a
result can always be traced to the code and the machine that produced it.

Use from a benchmark script (run as ``python benchmarks/NAME/run.py``)::

    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from record import write_result
    write_result("NAME", result_dict)      # -> benchmarks/results/NAME.json
"""
from __future__ import annotations

import datetime as _dt
import json
import os
import platform
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"


def _git(*args: str) -> str:
    try:
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def _cpu() -> tuple[str, str]:
    """CPU model name and the widest x86 vector extension it reports (avx512f, avx2, sse4_2, …)."""
    model, flags = platform.processor() or platform.machine(), set()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, val = line.partition(":")
            if key.strip() == "model name":
                model = val.strip()
            elif key.strip() == "flags":
                flags = set(val.split())
                break
    except OSError:
        pass
    simd = next((f for f in ("avx512f", "avx2", "avx", "sse4_2") if f in flags), platform.machine())
    return model, simd


def _memory_gib() -> float | None:
    try:
        return round(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2 ** 30, 1)
    except (ValueError, OSError, AttributeError):
        return None


def _blas() -> str:
    try:
        from threadpoolctl import threadpool_info
        libs = [f"{i.get('internal_api')} {i.get('version')} ({i.get('architecture')}, {i.get('num_threads')} threads)"
                for i in threadpool_info() if i.get("user_api") == "blas"]
        return "; ".join(libs)
    except Exception:   # threadpoolctl absent or unable to inspect: the record says so
        return "unknown"


def machine_record() -> dict:
    """The machine as one dict: cpu, simd, cores, memory_gib, os, python, numpy, blas."""
    import numpy
    model, simd = _cpu()
    return {"cpu": model, "simd": simd, "cores": os.cpu_count(), "memory_gib": _memory_gib(),
            "os": platform.platform(), "python": platform.python_version(), "numpy": numpy.__version__,
            "blas": _blas()}


def run_record() -> dict:
    """Commit, dirty flag, machine, load average and UTC time of this run."""
    try:
        load = [round(x, 2) for x in os.getloadavg()]
    except OSError:
        load = None
    return {"commit": _git("rev-parse", "HEAD"), "dirty": bool(_git("status", "--porcelain", "--untracked-files=no")),
            "machine": machine_record(), "load_average": load,
            "utc": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")}


def write_result(name: str, result: dict, *, indent: int = 1, out: Path | None = None) -> Path:
    """Write ``result`` plus ``{"run": run_record()}`` to ``benchmarks/results/NAME.json``
    (or to ``out``) atomically; returns the path written."""
    out = Path(out) if out is not None else RESULTS / f"{name}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.tmp")
    tmp.write_text(json.dumps({**result, "run": run_record()}, indent=indent, default=float) + "\n")
    os.replace(tmp, out)
    return out
