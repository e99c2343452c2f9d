"""Helpers of the fault-injection tests (imported by name: a module called ``conftest``
could be another folder's): run the real command, check the exit code, the message, that
no traceback was printed and that nothing was written."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def listing(directory) -> list:
    """Every path under ``directory`` (hidden ones too), relative, sorted."""
    directory = Path(directory)
    return sorted(p.relative_to(directory).as_posix() for p in directory.rglob("*")) if directory.exists() else []


@dataclass
class Run:
    """One physcan command's outcome: exit status, everything it printed, what it raised."""

    returncode: int
    output: str
    exception: BaseException | None = None


def run_physcan(*args) -> Run:
    """Run ``physcan ARGS`` in this process (typer's CliRunner)."""
    from typer.testing import CliRunner

    from physcan.cli import app
    result = CliRunner().invoke(app, [str(a) for a in args])
    raised = None if isinstance(result.exception, SystemExit) else result.exception
    return Run(result.exit_code, result.output, raised)


def run_physcan_readonly(readonly, commands) -> list:
    """Run each of ``commands`` (argument lists) with the directory ``readonly`` read-only:
    in a private mount namespace with a read-only bind mount when running as root (whom
    permission bits do not stop), else with mode 0o555. One subprocess for all commands."""
    script = ("import json, sys\nsys.path.insert(0, sys.argv[1])\nfrom faults_helpers import run_physcan\n"
              "runs = [run_physcan(*c) for c in json.loads(sys.argv[2])]\n"
              "print(json.dumps([[r.returncode, r.output, repr(r.exception) if r.exception else None] for r in runs]))\n")
    cmd = [sys.executable, "-c", script, str(Path(__file__).parent), json.dumps([[str(a) for a in c] for c in commands])]
    if os.geteuid() == 0:
        if shutil.which("unshare") is None or subprocess.run(["unshare", "-m", "true"]).returncode != 0:
            pytest.skip("running as root without a permitted unshare -m: cannot make a read-only directory")
        cmd = ["unshare", "-m", "sh", "-c", 'mount --bind -o ro "$0" "$0" && exec "$@"', str(readonly), *cmd]
    else:
        os.chmod(readonly, 0o555)
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300, env=env, cwd=REPO)
    finally:
        if os.geteuid() != 0:
            os.chmod(readonly, 0o755)
    assert proc.returncode == 0, proc.stderr
    return [Run(code, out, exc) for code, out, exc in json.loads(proc.stdout.splitlines()[-1])]


def assert_clean_exit_2(run: Run, *fragments: str) -> None:
    """Exit status 2, each fragment in the message, and no exception escaping (no traceback)."""
    assert run.exception is None, repr(run.exception)
    assert run.returncode == 2, run.output
    assert "Traceback" not in run.output, run.output
    text = " ".join(run.output.split())     # rich may wrap long messages
    for fragment in fragments:
        assert fragment in text, run.output
