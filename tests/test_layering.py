"""Estimation never reads the truth: no estimator package imports the virtual facility.

The facility (ground truth and simulated instruments) may use the estimators' records and
planners; the estimators, the two file formats, the planners and the rig protocols must not
import ``physcan.facility`` — not at module level, not inside a function (DESIGN.md, step 3).
"""
import ast
from pathlib import Path

import physcan

PKG = Path(physcan.__file__).parent
ESTIMATION = ("geometry", "deformation", "contact_texture", "sound", "bundle", "modelfile", "plan",
              "rig.py", "pinhole.py")


def imported_modules(path: Path, pkg: str | None = None):
    """(line, absolute module name) of every import in ``path``, relative imports resolved
    against ``pkg`` (default: the package ``path`` lies in under physcan/)."""
    pkg = pkg or ".".join(("physcan",) + path.relative_to(PKG).parent.parts)
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield node.lineno, a.name
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = pkg.split(".")[: len(pkg.split(".")) - node.level + 1]
                base = ".".join(parts + ([base] if base else []))
            yield node.lineno, base
            for a in node.names:   # "from physcan import facility"
                yield node.lineno, f"{base}.{a.name}"


def estimation_files():
    for name in ESTIMATION:
        p = PKG / name
        yield from ([p] if p.suffix == ".py" else sorted(p.rglob("*.py")))


def test_estimators_never_import_the_facility():
    bad = [f"{p.relative_to(PKG.parent)}:{line} imports {mod}"
           for p in estimation_files() for line, mod in imported_modules(p)
           if mod == "physcan.facility" or mod.startswith("physcan.facility.")]
    assert not bad, "estimation must not read the truth:\n" + "\n".join(bad)


def test_the_layering_check_sees_relative_and_function_level_imports(tmp_path):
    """The checker itself can fail: a relative import of the facility inside a function of a
    module of physcan.sound is found (the module is written to a temporary folder, not the package)."""
    fake = tmp_path / "probe.py"
    fake.write_text("def f():\n    from ..facility.truth import modal\n    return modal\n")
    mods = [m for _, m in imported_modules(fake, "physcan.sound")]
    assert "physcan.facility.truth" in mods and "physcan.facility.truth.modal" in mods
