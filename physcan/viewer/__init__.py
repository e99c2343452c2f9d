"""The interactive web viewer's Python side: a local server for the built static files.

The TypeScript sources are in ``viewer/`` at the repository root; ``npm run build`` there
writes ``static/`` here (committed, so an installed physcan needs no Node).
"""
from .server import serve_viewer, STATIC_DIR

__all__ = ["serve_viewer", "STATIC_DIR"]
