"""The code blocks of docs/*.md run, so the docs cannot drift from the code.

Rules (docs/README-style, stated here because the test enforces them):

- every ```` ```python ```` block runs, the blocks of one page in order in one namespace (as a
  reader would paste them), in a temporary folder holding ``pot.glb``, ``models/pot.glb`` and
  ``models/tiger.glb`` (a small synthetic model with all three behaviors,
  tests/viewer/viewer_models.py) and the files a page names as the reader's own (``GIVEN``);
- a block preceded by ``<!-- docs-test: skip — REASON -->`` is not run (a whole scan, a
  server, a browser); the reason is required;
- a shell block (```` ```sh ````) runs only when preceded by ``<!-- docs-test: run -->``: the
  cheap, self-contained ``physcan`` commands (run through ``physcan.cli.app``); each must
  exit 0.
"""
from __future__ import annotations

import re
import shlex
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = sorted((ROOT / "docs").glob("*.md"))
BLOCK = re.compile(r"^(?:<!-- docs-test: (?P<mark>[^>]*?) -->\n)?```(?P<lang>\w*)\n(?P<body>.*?)^```", re.S | re.M)

#: Names a page's prose leaves to the reader ("your probe path", "the contact's speed").
GIVEN = {
    "howto-embed.md": """
import numpy as np
haptic_positions = np.array([[0.0, 0.0, 0.2], [0.0, 0.0, 0.199]])   # a probe path (m) above the ball
speed = np.full(128, 0.05)                                          # contact speed (m/s)
mu = 0.3
bary = np.array([0.2, 0.3, 0.5])
normal_force_vec = np.array([0.0, 0.0, -1.0])
velocity = np.array([0.05, 0.0, 0.0])
""",
}


def blocks(path: Path):
    """(line, lang, mark, body) of every fenced block of ``path``."""
    text = path.read_text(encoding="utf-8")
    for m in BLOCK.finditer(text):
        yield text[:m.start()].count("\n") + 1, m["lang"], (m["mark"] or "").strip(), m["body"]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    sys.path.insert(0, str(ROOT / "tests" / "viewer"))
    import viewer_models
    from physcan.bundle.wav import encode_wav
    from physcan.modelfile import write_model

    d = tmp_path_factory.mktemp("docs")
    (d / "models").mkdir()
    write_model(viewer_models.make_model(), d / "pot.glb")
    for name in ("models/pot.glb", "models/tiger.glb"):
        (d / name).write_bytes((d / "pot.glb").read_bytes())
    rng = np.random.default_rng(0)
    (d / "pen_on_clay.wav").write_bytes(encode_wav(np.round(rng.normal(0, 0.05, 4410) * 2 ** 15) / 2 ** 15, 44100))
    return d


def _marks_are_known(path):
    for line, lang, mark, _ in blocks(path):
        assert mark in ("", "run") or re.fullmatch(r"skip — \S.*", mark), \
            f"{path.name}:{line}: docs-test mark {mark!r}; allowed: 'run' or 'skip — REASON'"


@pytest.mark.parametrize("page", [p for p in DOCS if any(lang == "python" for _, lang, _, _ in blocks(p))],
                         ids=lambda p: p.name)
def test_python_blocks_run(page, workdir, monkeypatch):
    _marks_are_known(page)
    monkeypatch.chdir(workdir)
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "1")
    namespace: dict = {"__name__": f"docs.{page.stem}"}
    exec(GIVEN.get(page.name, ""), namespace)
    ran = 0
    for line, lang, mark, body in blocks(page):
        if lang != "python" or mark.startswith("skip"):
            continue
        try:
            exec(compile(body, f"{page.name}:{line}", "exec"), namespace)
        except Exception as exc:            # name the page and line, then fail
            pytest.fail(f"docs/{page.name}:{line}: {type(exc).__name__}: {exc}")
        ran += 1
    assert ran or any(m.startswith("skip") for _, lang, m, _ in blocks(page) if lang == "python")


def _commands(body: str):
    """The shell block's commands (one a line, ``\\`` continuations joined, comments dropped)."""
    for raw in body.replace("\\\n", " ").splitlines():
        words = shlex.split(raw, comments=True)
        if words:
            yield words


def test_marked_shell_blocks_run(tmp_path, monkeypatch):
    """In-process through the CLI's own entry point (``physcan.cli.app``): the same code as the
    installed command without a new interpreter per line."""
    from typer.testing import CliRunner

    from physcan.cli import app
    marked = [(p, line, body) for p in DOCS for line, lang, mark, body in blocks(p)
              if lang in ("sh", "bash", "shell") and mark == "run"]
    assert marked, "no docs-test: run shell block left (docs/bundle.md has the template check)"
    monkeypatch.chdir(tmp_path)
    for page, line, body in marked:
        for words in _commands(body):
            assert words[0] in ("physcan", ".venv/bin/physcan"), f"docs/{page.name}:{line}: only physcan commands run"
            result = CliRunner().invoke(app, words[1:])
            assert result.exit_code == 0, f"docs/{page.name}:{line}: {shlex.join(words)}\n{result.output}"
