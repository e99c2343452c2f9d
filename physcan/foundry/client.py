"""``FoundryClient``: the Python client of a foundry server (what ``physcan foundry`` uses).

    from physcan.foundry.client import FoundryClient
    c = FoundryClient("http://127.0.0.1:8600", token)       # or from PHYSCAN_SERVER / PHYSCAN_TOKEN
    job = c.submit_bundle("pot.bundle")                       # a directory is zipped first
    job = c.wait(job["id"], progress=lambda f, text: ...)     # server-sent events
    c.download(job["id"], "pot.glb")                          # verified against its sha256

Every method returns the server's JSON (dicts with ``id``). A refused request raises
FoundryError (a PhyscanError) with the HTTP status and the server's message, e.g. 404 for
another user's id or 413 over the upload limit or quota.
"""
from __future__ import annotations

import hashlib
import json
import os
import tempfile
import time
import zipfile
from contextlib import contextmanager
from pathlib import Path
from typing import Callable, Iterator, Optional

import httpx

from ..atomic import atomic_path
from ..errors import PhyscanError

FINAL = ("succeeded", "failed", "cancelled")
#: Resumable chunk: 32 MiB went up 1.3x faster than 8 MiB (a 300 MiB bundle, 15 vs 12 MiB/s at
#: load 17: one request, one fsync per chunk), and a cut costs at most one chunk again.
CHUNK_BYTES = 32 * 2 ** 20


class FoundryError(PhyscanError):
    """A request the server refused (``status``: the HTTP status; 0: no answer)."""

    def __init__(self, status: int, message: str):
        self.status = status
        super().__init__(f"foundry: {message}" + (f" (HTTP {status})" if status else ""))


@contextmanager
def zipped(path: Path) -> Iterator[Path]:
    """``path`` itself if it is a file, else a temporary zip of the directory ``path``."""
    path = Path(path)
    if not path.is_dir():
        yield path
        return
    fd, tmp = tempfile.mkstemp(suffix=".zip")
    os.close(fd)
    try:
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
            for f in sorted(path.rglob("*")):
                if f.is_file():
                    z.write(f, f.relative_to(path).as_posix())
        yield Path(tmp)
    finally:
        os.remove(tmp)


class FoundryClient:
    """A client of the foundry at ``server`` (e.g. ``http://127.0.0.1:8600``) as the user
    whose API token is ``token``. Defaults: ``$PHYSCAN_SERVER``, ``$PHYSCAN_TOKEN``."""

    def __init__(self, server: Optional[str] = None, token: Optional[str] = None, timeout_s: float = 60.0):
        server = server or os.environ.get("PHYSCAN_SERVER")
        token = token or os.environ.get("PHYSCAN_TOKEN")
        if not server:
            raise PhyscanError("no server: give --server URL or set PHYSCAN_SERVER")
        if not token:
            raise PhyscanError("no token: give --token T or set PHYSCAN_TOKEN (from `physcan foundry user add`)")
        self.server = server.rstrip("/")
        # Plain http needs no CA store (loading it costs 0.2-0.5 s per client).
        self._http = httpx.Client(base_url=self.server, timeout=timeout_s, verify=self.server.startswith("https:"),
                                  headers={"Authorization": f"Bearer {token}"})

    def close(self) -> None:
        self._http.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _call(self, method: str, url: str, **kw):
        # A GET is repeated (twice at most) when the connection broke under it: a kept-alive
        # connection the server has just closed answers the next request with a reset.
        for attempt in range(3 if method == "GET" else 1):
            try:
                r = self._http.request(method, url, **kw)
                break
            except httpx.TransportError as err:
                if attempt == (2 if method == "GET" else 0):
                    raise FoundryError(0, f"{self.server}{url}: {err}") from None
            except httpx.HTTPError as err:
                raise FoundryError(0, f"{self.server}{url}: {err}") from None
        if r.status_code >= 400:
            try:
                detail = r.json().get("detail", r.text)
            except ValueError:
                detail = r.text
            raise FoundryError(r.status_code, detail if isinstance(detail, str) else json.dumps(detail))
        return r.json() if r.content and r.headers.get("content-type", "").startswith("application/json") else None

    def me(self) -> dict:
        return self._call("GET", "/api/me")

    def upload(self, path, kind: str, chunk_bytes: int = CHUNK_BYTES) -> dict:
        """Upload a bundle (a zip, or a directory zipped here) or a mesh file; the upload.
        A file over ``chunk_bytes`` goes up in chunks that resume after a broken connection
        (``upload_resumable``)."""
        path = Path(path)
        if not path.exists():
            raise FileNotFoundError(2, "No such file or directory", str(path))
        name = path.name + (".zip" if path.is_dir() else "")
        with zipped(path) as f, open(f, "rb") as body:
            size = os.fstat(body.fileno()).st_size
            if size > chunk_bytes:
                return self.upload_resumable(body, size, kind, name, chunk_bytes)
            return self._call("POST", "/api/uploads", params={"kind": kind, "filename": name}, content=body,
                              headers={"Content-Type": "application/octet-stream", "Content-Length": str(size)})

    def upload_resumable(self, body, size: int, kind: str, filename: str, chunk_bytes: int = CHUNK_BYTES,
                         retries: int = 5, session_id: Optional[str] = None) -> dict:
        """Send the open file ``body`` (``size`` bytes) as a resumable upload, in chunks of
        ``chunk_bytes``; after a failed request, ask the server what it holds and go on from
        there (up to ``retries`` failures in a row). ``session_id`` resumes an upload opened
        earlier (e.g. by a process that died). The finished upload."""
        if session_id is None:
            session_id = self._call("POST", "/api/uploads/resumable",
                                    params={"kind": kind, "filename": filename, "size": size})["id"]
        received, failures = self._call("GET", f"/api/uploads/resumable/{session_id}")["received"], 0
        while True:
            body.seek(received)
            chunk = body.read(chunk_bytes)
            try:
                answer = self._call("PATCH", f"/api/uploads/resumable/{session_id}", content=chunk,
                                    headers={"Upload-Offset": str(received),
                                             "Content-Type": "application/offset+octet-stream"})
            except FoundryError as err:
                failures += 1
                if failures > retries or (err.status and err.status != 409):
                    raise
                time.sleep(min(2.0 ** failures * 0.1, 5.0))
                received = self._call("GET", f"/api/uploads/resumable/{session_id}")["received"]
                continue
            failures, received = 0, answer["received"]
            if "upload" in answer:
                return answer["upload"]

    def submit(self, kind: str, upload_id: Optional[str] = None, options: Optional[dict] = None) -> dict:
        """Queue a job of ``kind`` (fit, scan, virtual); the job."""
        return self._call("POST", "/api/jobs", json={"kind": kind, "upload_id": upload_id, "options": options or {}})

    def submit_bundle(self, path, **options) -> dict:
        """Upload the bundle at ``path`` and queue its fit (options: texture, max_modes)."""
        return self.submit("fit", self.upload(path, "bundle")["id"], options)

    def submit_mesh(self, path, **options) -> dict:
        """Upload the mesh at ``path`` and queue its scan (options: material, units, size,
        modalities, seed, levels, base_vertices, …)."""
        return self.submit("scan", self.upload(path, "mesh")["id"], options)

    def submit_virtual(self, obj: str, **options) -> dict:
        """Queue a virtual scan of ``obj`` (tiger, pot, block; options: seed, modalities, …)."""
        return self.submit("virtual", None, {"object": obj, **options})

    def job(self, job_id: str) -> dict:
        return self._call("GET", f"/api/jobs/{job_id}")

    def jobs(self) -> list:
        return self._call("GET", "/api/jobs")

    def models(self) -> list:
        return self._call("GET", "/api/models")

    def cancel(self, job_id: str) -> dict:
        return self._call("POST", f"/api/jobs/{job_id}/cancel")

    def events(self, job_id: str) -> Iterator[dict]:
        """The job's server-sent events (each a job dict) until it ends."""
        try:
            with self._http.stream("GET", f"/api/jobs/{job_id}/events", timeout=None) as r:
                if r.status_code >= 400:
                    r.read()
                    raise FoundryError(r.status_code, r.json().get("detail", r.text))
                for line in r.iter_lines():
                    if line.startswith("data: "):
                        yield json.loads(line[6:])
        except httpx.HTTPError as err:
            raise FoundryError(0, f"{self.server}: events of job {job_id}: {err}") from None

    def wait(self, job_id: str, progress: Optional[Callable[[float, str], None]] = None,
             timeout_s: Optional[float] = None) -> dict:
        """Follow the job until it ends (``progress(fraction, stage)`` on each change); the job.
        A dropped event stream is reopened."""
        t_end = None if timeout_s is None else time.monotonic() + timeout_s
        while True:
            try:
                for job in self.events(job_id):
                    if progress:
                        progress(job["progress"], job["stage"])
                    if job["state"] in FINAL:
                        return job
            except FoundryError as err:
                if err.status:
                    raise
            if t_end is not None and time.monotonic() > t_end:
                raise FoundryError(0, f"job {job_id} still not finished after {timeout_s} s")
            time.sleep(0.5)

    def download(self, job_id: str, out) -> Path:
        """Write the model of the (succeeded) job to ``out`` atomically, after checking its
        sha256; the path."""
        job = self.job(job_id)
        if job["state"] != "succeeded" or not job["model_id"]:
            raise FoundryError(409, f"job {job_id} is {job['state']}; only a succeeded job has a model"
                                    + (f" ({job['error']})" if job.get("error") else ""))
        model = self._call("GET", f"/api/models/{job['model_id']}")
        digest = hashlib.sha256()
        with atomic_path(out) as tmp, open(tmp, "wb") as f:
            with self._http.stream("GET", f"/api/models/{model['id']}/file") as r:
                if r.status_code >= 400:
                    r.read()
                    raise FoundryError(r.status_code, r.text)
                for chunk in r.iter_bytes(1 << 20):
                    digest.update(chunk)
                    f.write(chunk)
            f.flush()
            if digest.hexdigest() != model["sha256"]:
                raise FoundryError(0, f"model {model['id']}: the download's sha256 {digest.hexdigest()} "
                                      f"is not the model's {model['sha256']}")
        return Path(out)
