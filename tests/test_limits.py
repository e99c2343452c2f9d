"""physcan.limits: the declared limits, their environment overrides, the JSON depth count."""
import pytest

from physcan.limits import (JSONLimitError, ZipLimits, json_depth, json_max_depth, loads_json_limited,
                            zip_limits)


def test_json_depth_counts_arrays_and_objects_without_recursion():
    assert json_depth(1) == 0 and json_depth([]) == 1 and json_depth({"a": [1, {"b": []}]}) == 4
    deep = []
    for _ in range(50_000):
        deep = [deep]
    assert json_depth(deep) == 50_001


def test_the_depth_limit_is_inclusive():
    limit = json_max_depth()
    assert loads_json_limited(b"[" * limit + b"]" * limit) is not None
    with pytest.raises(JSONLimitError, match=f"{limit + 1} levels"):
        loads_json_limited(b"[" * (limit + 1) + b"]" * (limit + 1))


def test_zip_limits_default_and_override(monkeypatch):
    assert zip_limits() == ZipLimits()
    monkeypatch.setenv("PHYSCAN_ZIP_MAX_ENTRY_BYTES", "1024")
    monkeypatch.setenv("PHYSCAN_ZIP_MAX_RATIO", "10")
    assert zip_limits().max_entry_bytes == 1024 and zip_limits().max_ratio == 10.0
    monkeypatch.setenv("PHYSCAN_ZIP_MAX_TOTAL_BYTES", "-5")
    with pytest.raises(ValueError, match="PHYSCAN_ZIP_MAX_TOTAL_BYTES='-5'; allowed: a positive integer"):
        zip_limits()
