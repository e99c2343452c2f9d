"""Fixtures for tests/modelfile."""
from __future__ import annotations

import pytest
from modelfile_fixtures import make_model


@pytest.fixture
def model():
    """A BehaviorModel with every behavior (octahedron + one subdivision)."""
    return make_model()
