"""The foundry's HTTP application: authentication, limits, security headers, and routes.

Libraries, and why: **FastAPI** (on Starlette) for the JSON API — the OpenAPI document at
``/openapi.json`` and the ``/docs`` page come from the route signatures themselves, request
bodies are checked by pydantic (already a dependency of typer's stack here); **uvicorn** to
serve it (the reference ASGI server, pure-Python fallback, no C build needed);
**SQLAlchemy 2** + **Alembic** so one code path serves SQLite and PostgreSQL, with versioned
migrations; **psycopg 3** for PostgreSQL (binary wheels, the driver SQLAlchemy recommends).
All four are widely used and actively released.

Authentication: ``Authorization: Bearer TOKEN`` on every API call. The web pages keep the
token in an HttpOnly, SameSite=Strict cookie, which is accepted for GET/HEAD, and for
other methods only with the ``X-Physcan-Page: 1`` header the pages' script sends (a forged
cross-site form cannot send it), so a forged request cannot change anything. A request for another user's job, upload or
model answers 404 exactly as for an id that does not exist (ids cannot be probed).
A token's user is cached for 5 s (``UserCache``). Rate limit: a token bucket per user (``FoundryConfig.rate_per_s``/``rate_burst``), 429 with
``Retry-After`` past it. Every answer has ``X-Content-Type-Options: nosniff``, a
Content-Security-Policy (the API's: nothing may load; the pages': their own scripts and
styles only), ``Cache-Control: no-store`` and ``Referrer-Policy: no-referrer``.
"""
from __future__ import annotations

import asyncio
import logging
import threading
import time
from contextlib import asynccontextmanager

from fastapi import Depends, FastAPI, HTTPException, Request
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import JSONResponse

from .. import __version__
from .blobs import BlobStore
from .config import FoundryConfig
from .db import make_engine, read_session
from .users import hash_token, user_for_token

log = logging.getLogger(__name__)
COOKIE = "physcan_token"
PAGE_HEADER = "x-physcan-page"
API_CSP = "default-src 'none'; frame-ancestors 'none'; base-uri 'none'; form-action 'none'"


class RateLimiter:
    """A token bucket per key: ``rate`` requests per second, bursts of ``burst``."""

    def __init__(self, rate: float, burst: float):
        self.rate, self.burst = rate, burst
        self._buckets: dict[str, tuple[float, float]] = {}
        self._lock = threading.Lock()

    def wait_s(self, key: str) -> float:
        """0 if a request by ``key`` may go now (and count it), else seconds until it may."""
        t = time.monotonic()
        with self._lock:
            level, last = self._buckets.get(key, (self.burst, t))
            level = min(self.burst, level + (t - last) * self.rate)
            if level < 1.0:
                self._buckets[key] = (level, t)
                return (1.0 - level) / self.rate
            self._buckets[key] = (level - 1.0, t)
            return 0.0


class SecurityHeaders:
    """ASGI middleware adding the security headers to every answer (a plain ASGI wrapper:
    Starlette's ``BaseHTTPMiddleware`` costs several ms a request)."""

    FIXED = [(b"x-content-type-options", b"nosniff"), (b"referrer-policy", b"no-referrer")]
    DEFAULTS = [(b"content-security-policy", API_CSP.encode()), (b"cache-control", b"no-store")]

    def __init__(self, app):
        self.app = app

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)

        async def send_with_headers(message):
            if message["type"] == "http.response.start":
                headers = list(message.get("headers", []))
                have = {k.lower() for k, _ in headers}
                headers += self.FIXED + [(k, v) for k, v in self.DEFAULTS if k not in have]
                message = {**message, "headers": headers}
            await send(message)
        await self.app(scope, receive, send_with_headers)


class UserCache:
    """Users by token for ``ttl_s`` seconds (a status call then costs one query, not two).
    Keyed by the token's hash, so no token is kept in clear even in memory longer than a
    request."""

    def __init__(self, ttl_s: float = 5.0, size: int = 4096):
        self.ttl_s, self.size = ttl_s, size
        self._items: dict[str, tuple[float, object]] = {}

    def get(self, token: str | None):
        if not token:
            return None
        hit = self._items.get(hash_token(token))
        return hit[1] if hit and hit[0] > time.monotonic() else None

    def put(self, token: str, user) -> None:
        if len(self._items) >= self.size:
            self._items.clear()
        self._items[hash_token(token)] = (time.monotonic() + self.ttl_s, user)

    def forget(self, user_id: str) -> None:
        """Drop every entry of ``user_id`` (their token was just revoked by this process)."""
        self._items = {k: v for k, v in self._items.items() if v[1].id != user_id}


def bearer_token(request: Request) -> str | None:
    """The request's token: the Authorization header, or the page cookie for GET/HEAD and
    for a page's own script (``X-Physcan-Page: 1``: a custom header, which a cross-site
    form cannot send and a cross-site script may not without a CORS grant, never given)."""
    header = request.headers.get("authorization", "")
    if header.lower().startswith("bearer "):
        return header[7:].strip()
    if request.method in ("GET", "HEAD") or request.headers.get(PAGE_HEADER) == "1":
        return request.cookies.get(COOKIE)
    return None


async def current_user(request: Request):
    """The authenticated user (401 without a valid token, 429 past the rate limit). A token
    seen in the last ``UserCache.ttl_s`` answers from memory, on the event loop (no thread
    hop, no database: most of a status call's cost, ``benchmarks/foundry/latency.py``); any
    other goes to the database in the thread pool."""
    state = request.app.state
    token = bearer_token(request)
    user = state.users.get(token)
    if user is None and token:
        user = await run_in_threadpool(_lookup_user, state.engine, token)
        if user is not None:
            state.users.put(token, user)
    if user is None:
        raise HTTPException(401, "a valid API token is required: Authorization: Bearer TOKEN "
                                 "(from `physcan foundry user add NAME`; a revoked token is not valid)",
                            headers={"WWW-Authenticate": "Bearer"})
    wait = state.limiter.wait_s(user.id)
    if wait > 0:
        raise HTTPException(429, f"rate limit: {state.cfg.rate_per_s:g} requests/s per user; retry in {wait:.2f} s",
                            headers={"Retry-After": str(max(1, round(wait)))})
    return user


def _lookup_user(engine, token: str):
    with read_session(engine) as s:
        return user_for_token(s, token)


def not_found(what: str, ident: str) -> HTTPException:
    return HTTPException(404, f"no {what} {ident!r} (ids are per user)")


async def _collect_periodically(app: FastAPI) -> None:
    """``gc.collect_garbage`` every ``cfg.gc_interval_s`` (in the thread pool), logged, never fatal."""
    from .gc import collect_garbage
    cfg = app.state.cfg
    while True:
        await asyncio.sleep(cfg.gc_interval_s)
        try:
            freed = await run_in_threadpool(collect_garbage, cfg, app.state.engine)
            if any(freed.values()):
                log.info("foundry gc: %s", freed)
        except Exception:                     # a full disk, a database restart: try next time
            log.exception("foundry gc failed")


@asynccontextmanager
async def _lifespan(app: FastAPI):
    task = asyncio.create_task(_collect_periodically(app))
    try:
        yield
    finally:
        task.cancel()


def create_app(cfg: FoundryConfig, engine=None) -> FastAPI:
    """The ASGI application of the foundry ``cfg`` (the database must be migrated:
    ``migrate.upgrade_database``)."""
    from .pages import add_pages
    from .resumable import router as resumable_router
    from .routes import router
    from .tus import router as tus_router
    app = FastAPI(title="physcan model foundry", version=__version__, docs_url=None, redoc_url=None, lifespan=_lifespan,
                  description="Upload scan bundles and meshes, order virtual scans, and get behavior "
                              "models back (docs/foundry.md). Every call needs `Authorization: Bearer TOKEN`.")
    app.state.cfg = cfg
    app.state.engine = engine or make_engine(cfg.database_url)
    app.state.store = BlobStore(cfg.blob_dir)
    app.state.limiter = RateLimiter(cfg.rate_per_s, cfg.rate_burst)
    app.state.users = UserCache()
    app.include_router(router, prefix="/api", dependencies=[Depends(current_user)])
    app.include_router(resumable_router, prefix="/api", dependencies=[Depends(current_user)])
    app.include_router(tus_router, prefix="/api", dependencies=[Depends(current_user)])
    add_pages(app)

    app.add_middleware(SecurityHeaders)

    @app.exception_handler(ValueError)
    async def bad_input(request: Request, err: ValueError):
        return JSONResponse({"detail": str(err)}, status_code=400)
    return app
