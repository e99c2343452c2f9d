"""Serve the web viewer and one model on localhost (``physcan view MODEL.glb``).

A small threaded ``http.server`` bound to 127.0.0.1 (never another interface): ``/`` and
the static files from ``static/`` (built from ``viewer/``; no CDN, nothing fetched from
outside), and the model at ``/model.glb``. The page reads ``?model=`` (default
``model.glb``), so ``/?model=other.glb`` also works for any ``.glb`` beside the model.
"""
from __future__ import annotations

import mimetypes
import threading
import webbrowser
from functools import partial
from http import HTTPStatus
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import unquote, urlsplit

STATIC_DIR = Path(__file__).resolve().parent / "static"
_TYPES = {".js": "text/javascript", ".css": "text/css", ".html": "text/html; charset=utf-8",
          ".glb": "model/gltf-binary", ".png": "image/png"}


class _Handler(SimpleHTTPRequestHandler):
    """Static files from STATIC_DIR; ``/model.glb`` → the model; other ``*.glb`` from its folder."""

    model_path: Path = Path()

    def __init__(self, *args, model_path: Path, **kw):
        self.model_path = model_path
        super().__init__(*args, directory=str(STATIC_DIR), **kw)

    def translate_path(self, path: str) -> str:
        name = unquote(urlsplit(path).path).lstrip("/")
        if name == "model.glb":
            return str(self.model_path)
        if name.endswith(".glb") and "/" not in name:
            return str(self.model_path.parent / name)
        return super().translate_path(path)

    def guess_type(self, path) -> str:
        return _TYPES.get(Path(str(path)).suffix.lower()) or mimetypes.guess_type(str(path))[0] or "application/octet-stream"

    def end_headers(self):
        self.send_header("Cache-Control", "no-store")
        super().end_headers()

    def do_POST(self):  # the viewer only reads
        self.send_error(HTTPStatus.METHOD_NOT_ALLOWED)

    def log_message(self, fmt, *args):  # quiet: the URL is printed once
        pass


def serve_viewer(model_path, port: int = 0, open_browser: bool = True, *, quiet: bool = False):
    """Start the viewer server in a background thread and return ``(url, server)``.

    Parameters
    ----------
    model_path : str or os.PathLike, the ``.glb`` behavior model to show
    port : int, TCP port on 127.0.0.1; 0 picks a free one
    open_browser : bool, open the URL in the default browser when one is available
    quiet : bool, do not print the URL

    Returns
    -------
    url : str, e.g. ``http://127.0.0.1:8765/``
    server : ThreadingHTTPServer, serving until ``server.shutdown()``; ``server.server_close()``
        releases the port. ``server.thread`` is the serving thread (a daemon).

    Raises
    ------
    FileNotFoundError
        If ``model_path`` does not exist, or the built viewer (``static/index.html``) is
        missing (run ``npm ci && npm run build`` in ``viewer/``).
    ValueError
        If ``port`` is not an int in 0…65535.
    """
    path = Path(model_path).resolve()
    if not path.is_file():
        raise FileNotFoundError(f"model_path={str(model_path)!r}: no such file (expected a .glb behavior model)")
    if not (STATIC_DIR / "index.html").is_file():
        raise FileNotFoundError(f"the built viewer is missing at {STATIC_DIR}; run `npm ci && npm run build` in viewer/")
    if isinstance(port, bool) or not isinstance(port, int) or not 0 <= port <= 65535:
        raise ValueError(f"port={port!r}; allowed: an int in 0…65535 (0 picks a free port)")
    server = ThreadingHTTPServer(("127.0.0.1", port), partial(_Handler, model_path=path))
    server.daemon_threads = True
    url = f"http://127.0.0.1:{server.server_address[1]}/"
    thread = threading.Thread(target=server.serve_forever, name="physcan-viewer", daemon=True)
    thread.start()
    server.thread = thread
    if not quiet:
        print(f"physcan viewer: {url}  (model {path.name}; Ctrl-C to stop)", flush=True)
    if open_browser:
        try:
            webbrowser.open(url)
        except Exception:  # no browser here: the printed URL is enough
            pass
    return url, server
