"""The viewer's TypeScript unit tests (viewer/test/*.test.ts: the real-time contract of every
TypeScript renderer) under Node's built-in test runner, bundled by esbuild (viewer/test/run.mjs)."""
import shutil
import subprocess
from pathlib import Path

import pytest

VIEWER = Path(__file__).resolve().parents[2] / "viewer"


def test_typescript_unit_tests_pass():
    if shutil.which("node") is None:
        pytest.fail("node is missing: run `make install` (the viewer's tests need Node)")
    if not (VIEWER / "node_modules" / "esbuild").exists():
        pytest.fail("viewer/node_modules is missing: run `make viewer` (make test installs it)")
    r = subprocess.run(["node", "test/run.mjs"], cwd=VIEWER, capture_output=True, text=True, timeout=300)
    summary = [line for line in r.stdout.splitlines() if line.startswith(("# pass", "# fail", "not ok"))]
    assert r.returncode == 0, "\n".join(summary) + "\n" + r.stdout[-4000:] + r.stderr[-2000:]
    assert any(line.startswith("# pass") and int(line.split()[-1]) > 0 for line in summary), r.stdout[-2000:]
