"""The committed viewer build (physcan/viewer/static/, what an installed physcan serves) is the
build of the committed viewer/src: a change to the TypeScript without a rebuild fails here."""
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
STATIC = "physcan/viewer/static"


def _committed(name: str) -> bytes:
    return subprocess.run(["git", "show", f"HEAD:{STATIC}/{name}"], cwd=ROOT, capture_output=True,
                          check=True).stdout


def test_committed_viewer_build_is_current(tmp_path):
    if not (ROOT / ".git").exists() or shutil.which("git") is None:
        pytest.skip("not a git checkout: nothing committed to compare with")
    if not (ROOT / "viewer" / "node_modules" / "esbuild").exists():
        pytest.fail("viewer/node_modules is missing: run `make viewer` (make test installs it)")
    env = dict(os.environ, PHYSCAN_VIEWER_OUT=str(tmp_path))
    subprocess.run(["node", "build.mjs"], cwd=ROOT / "viewer", env=env, check=True, capture_output=True, timeout=300)
    built = sorted(p.name for p in tmp_path.iterdir())
    committed = sorted(subprocess.run(["git", "ls-tree", "--name-only", "HEAD", f"{STATIC}/"], cwd=ROOT,
                                      capture_output=True, text=True, check=True).stdout.split())
    assert built == sorted(Path(c).name for c in committed), (built, committed)
    stale = [n for n in built if (tmp_path / n).read_bytes() != _committed(n)]
    assert not stale, (f"{STATIC}/ differs from a build of viewer/src in {stale}: run `make viewer` "
                       f"and commit {STATIC}/")
