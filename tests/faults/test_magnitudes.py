"""Finite and plausible magnitudes at the bundle boundary: a 1e300 N force or a 1e308 N·s
impulse is an error naming the file, the column and the documented range — not a dropped
rub or an overflow in the fit (physcan.limits.MAGNITUDES, checked in bundle/tables.py)."""
from __future__ import annotations

import importlib.util
import io
import sys
from pathlib import Path

import numpy as np
import pytest
from faults_helpers import assert_clean_exit_2, run_physcan

from physcan.bundle import write_bundle
from physcan.limits import MAGNITUDES

BUNDLE_TESTS = Path(__file__).resolve().parents[1] / "bundle"


@pytest.fixture
def bundle_dir(tmp_path):
    """The bundle tests' small synthetic bundle (an octahedron, probes, rubs, pings) on disk."""
    sys.path.insert(0, str(BUNDLE_TESTS))
    spec = importlib.util.spec_from_file_location("bundle_tests_conftest", BUNDLE_TESTS / "conftest.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return write_bundle(module.make_bundle(), tmp_path / "octa.bundle")


def _set_csv(path: Path, column: str, value: str) -> None:
    lines = path.read_text().splitlines()
    c = lines[0].split(",").index(column)
    cells = lines[1].split(",")
    cells[c] = value
    lines[1] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")


def _set_npy(path: Path, row: int, column: int, value: float) -> None:
    a = np.load(path)
    a[row, column] = value
    buf = io.BytesIO()
    np.save(buf, a)
    path.write_bytes(buf.getvalue())


def test_the_unmodified_bundle_reads(bundle_dir):
    from physcan.bundle import read_bundle
    assert len(read_bundle(bundle_dir).sound.pings) == 3


def test_an_impulse_of_1e308_is_refused_naming_the_column_and_range(bundle_dir):
    _set_csv(bundle_dir / "sound" / "pings.csv", "impulse_n_s", "1e308")
    assert_clean_exit_2(run_physcan("bundle", "validate", bundle_dir), "sound/pings.csv", "line 2, column impulse_n_s",
                        "1e+308", "|impulse_n_s| ≤ 1000 N*s")


def test_a_normal_force_of_1e300_is_refused(bundle_dir):
    _set_csv(bundle_dir / "contact_texture" / "rubs.csv", "normal_force_n", "1e300")
    assert_clean_exit_2(run_physcan("bundle", "validate", bundle_dir), "contact_texture/rubs.csv",
                        "column normal_force_n", "|normal_force_n| ≤ 10000 N")


def test_a_1e300_newton_sample_in_a_rub_is_refused_naming_row_and_column(bundle_dir):
    samples = sorted((bundle_dir / "contact_texture").glob("rub_*_samples.npy"))[0]
    _set_npy(samples, 3, 6, 1e300)
    assert_clean_exit_2(run_physcan("bundle", "validate", bundle_dir), samples.name, "row 3, column 6 (Fz)",
                        "|Fz| ≤ 10000 N")


def test_a_probe_force_in_kilonewtons_of_millinewtons_is_refused(bundle_dir):
    force = sorted((bundle_dir / "deformation").glob("probe_*_force.npy"))[0]
    _set_npy(force, 0, 1, -2.5e6)
    assert_clean_exit_2(run_physcan("fit", bundle_dir, "--out", bundle_dir.parent / "m.glb"), force.name,
                        "column 1 (Fx)", "|Fx| ≤ 10000 N", "check the unit")
    assert not (bundle_dir.parent / "m.glb").exists()


def test_every_declared_range_is_positive_and_finite():
    assert all(0 < limit < 1e300 and unit for limit, unit in MAGNITUDES.values())
