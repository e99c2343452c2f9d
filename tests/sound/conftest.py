"""pytest fixtures for tests/sound (the shared definitions live in sound_fixtures.py, which the
test modules import by that unique name: several folders have a conftest.py)."""
from sound_fixtures import *  # noqa: F401,F403
