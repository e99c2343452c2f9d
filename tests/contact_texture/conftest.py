"""pytest fixtures for tests/contact_texture (the shared definitions live in ct_fixtures.py, which the
test modules import by that unique name: several folders have a conftest.py)."""
from ct_fixtures import *  # noqa: F401,F403
