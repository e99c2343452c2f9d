import numpy as np
import pytest

from physcan.facility.objects.mesh_units import parse_size, scale_factor

BOX = np.array([[0, 0, 0], [150, 80, 40]], dtype=float)     # a 15 cm object in mm


@pytest.mark.parametrize("text,metres", [("15cm", 0.15), ("0.2 m", 0.2), ("150mm", 0.15),
                                         ("6in", 0.1524), ("1e-1m", 0.1)])
def test_parse_size(text, metres):
    assert parse_size(text) == pytest.approx(metres)


@pytest.mark.parametrize("text", ["15", "cm", "-3cm", "0cm", "15 ft"])
def test_parse_size_rejects_what_is_not_a_length(text):
    with pytest.raises(ValueError, match="positive length with a unit"):
        parse_size(text)


def test_units_and_size_scale_the_longest_side():
    assert scale_factor(BOX, units="mm") == 1e-3
    assert scale_factor(BOX, units="in") == 0.0254
    assert scale_factor(BOX, size="30cm") * 150 == pytest.approx(0.30)
    assert scale_factor(BOX / 1000) == 1.0                    # plausible as metres


def test_implausible_size_points_the_right_way():
    with pytest.raises(ValueError, match=r"mm.stl: .*longest side 150\).*too large.*as mm 150 mm"):
        scale_factor(BOX, name="mm.stl")
    with pytest.raises(ValueError, match=r"too small.*--units.*--size"):
        scale_factor(BOX * 1e-5, name="tiny.ply")


def test_bad_unit_both_options_and_no_extent():
    with pytest.raises(ValueError, match="--units 'ft'; allowed: mm, cm, m, in"):
        scale_factor(BOX, units="ft")
    with pytest.raises(ValueError, match="not both"):
        scale_factor(BOX, units="mm", size="10cm")
    with pytest.raises(ValueError, match="no extent"):
        scale_factor(np.zeros((3, 3)))
