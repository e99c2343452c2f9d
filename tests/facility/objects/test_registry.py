import pytest

from physcan.facility.objects.registry import get_object, truth_from_manifest

VIRTUAL = {"facility": "virtual", "software": "physcan"}


def test_built_in_objects_carry_a_recipe_that_rebuilds_them():
    obj = get_object("block", material="rubber", divisions=(4, 3, 2))
    assert obj.recipe == {"object": "block", "params": {"material": "rubber", "divisions": (4, 3, 2)}}
    again = truth_from_manifest({"object": {"name": "block", "truth_recipe": obj.recipe},
                                 "created_by": VIRTUAL})
    assert again.material == obj.material and again.tets.shape == obj.tets.shape
    assert (again.tet_nodes == obj.tet_nodes).all()


@pytest.mark.parametrize("manifest", [
    {"object": {"name": "block"}, "created_by": VIRTUAL},                                  # no recipe
    {"object": {"name": "x", "truth_recipe": {"object": "block"}}, "created_by": {"facility": "real"}},
    {"object": {"name": "x", "truth_recipe": {"object": "/tmp/a.ply"}}, "created_by": VIRTUAL},
])
def test_no_truth_for_real_rigs_or_unknown_recipes(manifest):
    assert truth_from_manifest(manifest) is None
