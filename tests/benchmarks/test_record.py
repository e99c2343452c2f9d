"""benchmarks/record.py: every result names its commit and one machine record."""
import json
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
import record  # noqa: E402


def test_run_record_names_commit_and_machine():
    r = record.run_record()
    assert re.fullmatch(r"[0-9a-f]{40}", r["commit"])
    assert isinstance(r["dirty"], bool)
    m = r["machine"]
    assert set(m) == {"cpu", "simd", "cores", "memory_gib", "os", "python", "numpy", "blas"}
    assert m["cores"] >= 1 and m["memory_gib"] > 0


def test_write_result_is_atomic_and_stamped(tmp_path):
    out = record.write_result("x", {"rows": [1, 2]}, out=tmp_path / "sub" / "x.json")
    data = json.loads(out.read_text())
    assert data["rows"] == [1, 2] and data["run"]["commit"]
    assert sorted(p.name for p in out.parent.iterdir()) == ["x.json"]   # no temporary left
