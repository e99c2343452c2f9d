"""Build and load a small C kernel with the system compiler, no build dependencies.

Shared by the compiled paths (``physcan.sound.kernel``, ``physcan.deformation.kernel``). On
first use a C file is compiled with ``$CC`` (else ``cc``, ``gcc``, ``clang``) into a shared
library cached under ``$PHYSCAN_CACHE`` (default ``$XDG_CACHE_HOME/physcan`` or
``~/.cache/physcan``), named by a hash of the source, compiler, flags and CPU
(``-march=native`` code must not be reused on another CPU). The library is written to a
temporary file and renamed into place, so concurrent first uses never load a half-written
file, and loaded with ctypes. ``PHYSCAN_NO_KERNEL=1`` disables every kernel; without a working
compiler ``load_compiled`` returns None and warns once per kernel and process.
"""
from __future__ import annotations

import ctypes
import hashlib
import os
import platform
import shutil
import subprocess
import tempfile
import warnings
from pathlib import Path
from typing import Callable

FLAG_SETS = (("-O3", "-march=native", "-fPIC", "-shared"), ("-O3", "-fPIC", "-shared"))
DISABLED = "disabled by PHYSCAN_NO_KERNEL"


def _cpu_key() -> str:
    try:
        txt = Path("/proc/cpuinfo").read_text()
        lines = [ln for ln in txt.splitlines() if ln.startswith(("flags", "model name", "Features"))]
        return "\n".join(sorted(set(lines)))
    except OSError:
        return platform.processor()


def cache_dir() -> Path:
    """Where compiled kernels are kept."""
    if os.environ.get("PHYSCAN_CACHE"):
        return Path(os.environ["PHYSCAN_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "physcan"


def find_cc() -> str | None:
    """The C compiler's path: ``$CC`` (default ``cc``), else gcc or clang; None if none."""
    return shutil.which(os.environ.get("CC", "cc")) or shutil.which("gcc") or shutil.which("clang")


def compile_library(cc: str, src: Path, stem: str, out_dir: Path,
                    flag_sets=FLAG_SETS) -> tuple[Path | None, str]:
    """``out_dir/{stem}-{hash}.so`` built from ``src`` with the first flag set that compiles
    (reused if it exists); (None, the compiler errors) if none does."""
    code = src.read_bytes()
    errors = []
    for flags in flag_sets:
        key = hashlib.sha256(b"\0".join([code, cc.encode(), " ".join(flags).encode(),
                                         platform.machine().encode(), _cpu_key().encode()]))
        lib = out_dir / f"{stem}-{key.hexdigest()[:16]}.so"
        if lib.exists():
            return lib, ""
        fd, tmp = tempfile.mkstemp(suffix=".so", dir=out_dir)
        os.close(fd)
        try:
            r = subprocess.run([cc, *flags, "-o", tmp, str(src)], capture_output=True, text=True,
                               timeout=120)
            if r.returncode == 0:
                os.replace(tmp, lib)
                return lib, ""
            errors.append(r.stderr.strip()[:300])
        except (OSError, subprocess.SubprocessError) as e:
            errors.append(str(e))
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
    return None, "; ".join(errors)


def load_compiled(src: Path, stem: str, cache: dict, wrap: Callable[[ctypes.CDLL, Path], object],
                  warning: Callable[[str], str], flag_sets=FLAG_SETS):
    """``wrap(CDLL, path)`` of the compiled ``src``, memoised in ``cache["kernel"]``; None
    (after one ``RuntimeWarning`` with text ``warning(why)``, none if disabled) when it is
    disabled or cannot be built or loaded. ``cache["error"]`` keeps the compiler's errors."""
    if "kernel" in cache:
        return cache["kernel"]
    kern, why = None, ""
    if os.environ.get("PHYSCAN_NO_KERNEL"):
        why = DISABLED
    else:
        cc = find_cc()
        if cc is None:
            why = "no C compiler (cc) found"
        else:
            try:
                d = cache_dir()
                d.mkdir(parents=True, exist_ok=True)
                lib, err = compile_library(cc, src, stem, d, flag_sets)
                if lib is None:
                    cache["error"] = err
                    why = f"compiling {src.name} failed: {err}"
                else:
                    kern = wrap(ctypes.CDLL(str(lib)), lib)
            except OSError as e:
                why = f"building or loading the kernel failed: {e}"
    if kern is None and why != DISABLED:
        warnings.warn(warning(why), RuntimeWarning, stacklevel=3)
    cache["kernel"] = kern
    return kern
