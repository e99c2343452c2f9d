"""Serve the web viewer and one model on localhost (``physcan view MODEL.glb``).

A small threaded ``http.server`` bound to 127.0.0.1 (never another interface): ``/`` and
the static files from ``static/`` (built from ``viewer/``; no CDN, nothing fetched from
outside), and the model at ``/model.glb``. The page reads ``?model=`` (default
``model.glb``), so ``/?model=other.glb`` also works for any ``.glb`` beside the model.

Hardened against a hostile web page in the same browser and hostile names on disk:

- the ``Host`` header must be ``127.0.0.1``, ``localhost`` or ``[::1]`` with the server's
  port, else 421 (a DNS-rebinding page reaches the port under its own host name);
- only GET and HEAD of regular files: no directory listings, and no path that resolves
  (through ``..`` or a symbolic link) outside ``static/`` or outside the model's folder —
  404; a sibling ``.glb`` must start with the GLB magic;
- a malformed path (a NUL or control character, ``%`` not followed by two hex digits, a
  percent-encoding that is not UTF-8) gets 400, and no traceback;
- every answer carries ``X-Content-Type-Options: nosniff``, ``Cache-Control: no-store``
  and ``CSP`` (below): the page's own scripts, styles, images and worklet; ``blob:`` images
  and fetches for the textures GLTFLoader decodes, ``data:`` images for the page's empty
  icon; no eval, no inline script or style, no frames, forms or plug-ins.

``serve_viewer`` checks the model before serving: a file that is not a physcan behavior
model (GLB magic, a JSON chunk, ``PHYSCAN_behavior`` in ``extensionsUsed``) is refused.
"""
from __future__ import annotations

import os
import re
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
#: What the viewer needs and nothing more (checked by the browser tests in tests/viewer).
CSP = ("default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:; "
       "connect-src 'self' blob:; worker-src 'self'; base-uri 'none'; form-action 'none'; "
       "frame-ancestors 'none'")
_BAD_ESCAPE = re.compile(r"%(?![0-9A-Fa-f]{2})")
_ALLOWED_HOSTS = ("127.0.0.1", "localhost", "[::1]")
GLB_MAGIC = b"glTF"


def _inside(path: Path, folder: Path) -> bool:
    return path == folder or folder in path.parents


class _Handler(SimpleHTTPRequestHandler):
    """Static files from STATIC_DIR; ``/model.glb`` → the model; other ``*.glb`` from its folder."""

    model_path: Path = Path()

    def __init__(self, *args, model_path: Path, **kw):
        self.model_path = model_path
        super().__init__(*args, directory=str(STATIC_DIR), **kw)

    def _host_ok(self) -> bool:
        port = self.server.server_address[1]
        host = (self.headers.get("Host") or "").strip().lower()
        return host in {f"{h}:{port}" for h in _ALLOWED_HOSTS}

    def _resolve(self, raw: str):
        """The file to send for the request path ``raw``, or an HTTPStatus to answer with."""
        path = urlsplit(raw).path
        if _BAD_ESCAPE.search(path):
            return HTTPStatus.BAD_REQUEST
        try:
            name = unquote(path, errors="strict").lstrip("/")
        except UnicodeDecodeError:
            return HTTPStatus.BAD_REQUEST
        if any(ord(c) < 32 or ord(c) == 127 for c in name) or "\\" in name:
            return HTTPStatus.BAD_REQUEST
        if name == "model.glb":
            return self.model_path
        if name.endswith(".glb") and "/" not in name:
            folder = self.model_path.parent
            candidate = (folder / name).resolve()
            if not (_inside(candidate, folder) and candidate.is_file()):
                return HTTPStatus.NOT_FOUND
            try:
                with open(candidate, "rb") as f:
                    if f.read(4) != GLB_MAGIC:
                        return HTTPStatus.NOT_FOUND
            except OSError:
                return HTTPStatus.NOT_FOUND
            return candidate
        candidate = (STATIC_DIR / (name or "index.html")).resolve()
        if not (_inside(candidate, STATIC_DIR) and candidate.is_file()):
            return HTTPStatus.NOT_FOUND
        return candidate

    def send_head(self):
        if not self._host_ok():
            self.send_error(HTTPStatus.MISDIRECTED_REQUEST,
                            "Host must be 127.0.0.1, localhost or [::1] with this server's port")
            return None
        target = self._resolve(self.path)
        if isinstance(target, HTTPStatus):
            self.send_error(target)
            return None
        try:
            f = open(target, "rb")
            size = os.fstat(f.fileno()).st_size
        except OSError:
            self.send_error(HTTPStatus.NOT_FOUND)
            return None
        self.send_response(HTTPStatus.OK)
        self.send_header("Content-Type", self.guess_type(target))
        self.send_header("Content-Length", str(size))
        self.end_headers()
        return f

    def guess_type(self, path) -> str:
        return _TYPES.get(Path(str(path)).suffix.lower()) or "application/octet-stream"

    def end_headers(self):
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Content-Security-Policy", CSP)
        self.send_header("Referrer-Policy", "no-referrer")
        super().end_headers()

    def do_POST(self):  # the viewer only reads
        self.send_error(HTTPStatus.METHOD_NOT_ALLOWED)

    do_PUT = do_DELETE = do_PATCH = do_OPTIONS = do_POST

    def log_message(self, fmt, *args):  # quiet: the URL is printed once
        pass


def check_model_file(model_path) -> Path:
    """``model_path`` resolved, after checking that it is a physcan behavior model (.glb).

    Reads only the GLB header and JSON chunk (``physcan.modelfile.glb.read_glb``).

    Raises
    ------
    FileNotFoundError
        If there is no such file.
    ModelFileError
        If the file is not a GLB, or its glTF does not use ``PHYSCAN_behavior``.
    """
    from ..modelfile.glb import read_glb
    from ..errors import ModelFileError
    path = Path(model_path).resolve()
    if not path.is_file():
        raise FileNotFoundError(f"model_path={str(model_path)!r}: no such file (expected a .glb behavior model)")
    with open(path, "rb") as f:
        gltf, _, _ = read_glb(f, str(model_path))
    used = gltf.get("extensionsUsed")
    if not isinstance(used, list) or "PHYSCAN_behavior" not in used:
        raise ModelFileError(str(model_path), "extensionsUsed", used,
                             "a list naming 'PHYSCAN_behavior' (a physcan behavior model)")
    return path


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
    ModelFileError
        If ``model_path`` is not a physcan behavior model (``check_model_file``).
    ValueError
        If ``port`` is not an int in 0…65535.
    """
    path = check_model_file(model_path)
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
