"""Find every manifest key physcan's source reads (for the schema-coverage test).

A read is a chain of ``.get("key", …)`` calls and ``["key"]`` subscripts rooted at a name
``manifest`` / ``man`` or an attribute ``….manifest``, or at a local variable assigned
from such a chain (``fs = manifest["instruments"]["force_sensor"]; fs["gain"]``), or a
``manifest_key(m, "a.b.c")`` call. Stores (``manifest["x"] = …``) are not reads. A
variable assigned from ``manifest_key`` (``pinger = manifest_key(m, "instruments.pinger")``)
is a root too, so reading its members is a read of ``instruments.pinger.…``.

``direct_reads`` lists the reads that do not go through the accessor — chains of ``.get``
and subscripts, also on such a variable — for the test that only ``physcan/bundle/`` reads
the manifest directly.
"""
from __future__ import annotations

import ast
import functools
from pathlib import Path

ROOT_NAMES = {"manifest", "man"}


def _key(node):
    return node.value if isinstance(node, ast.Constant) and isinstance(node.value, str) else None


def _chain(node, env):
    """The dotted key a node reads ("" for the manifest itself), or None."""
    if isinstance(node, ast.Name):
        return "" if node.id in ROOT_NAMES else env.get(node.id)
    if isinstance(node, ast.Attribute) and node.attr == "manifest":
        return ""
    if isinstance(node, ast.BoolOp) and isinstance(node.op, ast.Or):   # (m.get("plan") or {})
        return _chain(node.values[0], env)
    if isinstance(node, ast.Subscript) and isinstance(node.ctx, ast.Load):
        base, k = _chain(node.value, env), _key(node.slice)
        return None if base is None or k is None else (f"{base}.{k}" if base else k)
    if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "get"
            and node.args):
        base, k = _chain(node.func.value, env), _key(node.args[0])
        return None if base is None or k is None else (f"{base}.{k}" if base else k)
    return None


def _accessor_key(node):
    """The dotted key of a ``manifest_key(m, "a.b")`` call, or None."""
    if (isinstance(node, ast.Call) and getattr(node.func, "id", getattr(node.func, "attr", None))
            == "manifest_key" and len(node.args) >= 2 and _key(node.args[1])):
        return _key(node.args[1])
    return None


@functools.lru_cache(maxsize=None)
def _reads(source: str) -> frozenset:
    """(dotted key, line, through the accessor?) for every manifest read in ``source``."""
    tree, found = ast.parse(source), set()
    for func in [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.Module))]:
        env: dict[str, str] = {}
        for node in ast.walk(func):
            if isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name):
                c = _chain(node.value, env)
                c = _accessor_key(node.value) if c is None else c
                if c is not None:                  # "" : an alias of the manifest itself
                    env[node.targets[0].id] = c
            c = _chain(node, env)
            if c and isinstance(node, (ast.Subscript, ast.Call)):   # a member read, not a name's use
                found.add((c, node.lineno, False))
            k = _accessor_key(node)
            if k:
                found.add((k, node.lineno, True))
    return frozenset(found)


def reads_in(source: str) -> set[str]:
    """Dotted manifest keys read in one module's source."""
    return {key for key, _, _ in _reads(source)}


def direct_reads_in(source: str) -> set[tuple[str, int]]:
    """(dotted key, line) of each read in one module's source that bypasses ``manifest_key``."""
    return {(key, line) for key, line, accessor in _reads(source) if not accessor}


def manifest_reads(package: Path) -> dict[str, set[str]]:
    """{dotted key: {module paths reading it}} over every .py file under ``package``."""
    out: dict[str, set[str]] = {}
    for path in sorted(package.rglob("*.py")):
        for key in reads_in(path.read_text("utf-8")):
            out.setdefault(key, set()).add(str(path.relative_to(package.parent)))
    return out


def direct_reads(package: Path, allowed: str = "bundle") -> dict[str, list[str]]:
    """{module path: ["key (line N)", …]} of the direct reads under ``package`` outside its
    ``allowed`` subpackage (the bundle reader, which builds what the accessor walks)."""
    out: dict[str, list[str]] = {}
    for path in sorted(package.rglob("*.py")):
        rel = path.relative_to(package.parent)
        if rel.parts[1] == allowed:
            continue
        found = sorted(direct_reads_in(path.read_text("utf-8")), key=lambda kl: (kl[1], kl[0]))
        if found:
            out[str(rel)] = [f"{k} (line {n})" for k, n in found]
    return out
