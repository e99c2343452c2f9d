"""The curated public API: every name listed in physcan's table of contents resolves."""
import physcan


def test_every_public_name_resolves_to_a_documented_object():
    for name in physcan.__all__:
        obj = getattr(physcan, name)
        if name != "__version__":
            assert obj.__doc__, f"physcan.{name} has no docstring"


def test_unknown_names_raise_attribute_error():
    try:
        physcan.no_such_thing
    except AttributeError as err:
        assert "no_such_thing" in str(err)
    else:
        raise AssertionError("expected AttributeError")
