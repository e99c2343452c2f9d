"""physcan bundle template: each modality's template validates with no error, fits whole,
and explains its fields in a README.md."""
import pytest
from typer.testing import CliRunner

from physcan.bundle import read_bundle, validate_bundle
from physcan.bundle.template import MODALITIES
from physcan.cli import app
from physcan.fit_status import fit_status
from physcan.scan import fit_bundle


@pytest.mark.parametrize("modality", MODALITIES)
def test_template_validates_and_fits_whole(modality, tmp_path):
    res = CliRunner().invoke(app, ["bundle", "template", "--modality", modality, "--out", str(tmp_path / "t")])
    assert res.exit_code == 0, res.output
    s = validate_bundle(tmp_path / "t")
    assert s["errors"] == 0 and s["warnings"] == 0, s["findings"]
    assert (modality == "geometry") == all(s[m] is None for m in ("deformation", "contact_texture", "sound"))
    readme = (tmp_path / "t" / "README.md").read_text()
    assert "bundle.json" in readme and (modality == "geometry" or f"{modality.split('_')[0]}" in readme)
    bundle = read_bundle(tmp_path / "t")
    status = fit_status(fit_bundle(bundle), bundle)
    assert status["degraded"] is False, status


def test_unknown_modality_exits_2(tmp_path):
    res = CliRunner().invoke(app, ["bundle", "template", "--modality", "smell", "--out", str(tmp_path / "t")])
    assert res.exit_code == 2 and "allowed" in res.output
