"""The foundry's web pages: server-rendered HTML, one small script, no framework.

``/`` asks for the token (kept in an HttpOnly, SameSite=Strict cookie) and then shows the
catalog of the user's models and their jobs; ``/jobs/ID`` shows a job's live progress
(server-sent events, ``static/foundry.js``); ``/models/ID`` embeds the existing viewer
(``physcan/viewer/static``, served under ``/viewer/``) with ``?model=/api/models/ID/file``,
fetched with the cookie. A model's card shows its picture (``thumbnails``: drawn on the
CPU, ``/api/models/ID/thumbnail``) over a tile with its initial, which shows through when
no picture can be drawn. Another user's ids answer 404.
"""
from __future__ import annotations

import html
import time
from pathlib import Path

from fastapi import FastAPI, Form, HTTPException, Request
from fastapi.responses import FileResponse, HTMLResponse, RedirectResponse
from sqlalchemy import select

from ..modalities import MODALITIES
from ..viewer.server import STATIC_DIR as VIEWER_DIR
from .api import COOKIE
from .db import Job, Model, loads, read_session, write_session
from .users import audit, user_for_token

HERE = Path(__file__).resolve().parent / "static"
PAGE_CSP = ("default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
            "connect-src 'self'; frame-src 'self'; form-action 'self'; base-uri 'none'; frame-ancestors 'none'")
#: The viewer's own policy (physcan.viewer.server.CSP), framed by our model page only.
VIEWER_CSP = ("default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:; "
              "connect-src 'self' blob:; worker-src 'self'; base-uri 'none'; form-action 'none'; "
              "frame-ancestors 'self'")
_TYPES = {".js": "text/javascript", ".css": "text/css", ".html": "text/html; charset=utf-8"}
e = html.escape


def _page(title: str, body: str, user=None, status: int = 200) -> HTMLResponse:
    who = (f'<span>{e(user.name)}</span><form method="post" action="/logout">'
           '<button>sign out</button></form>') if user else ""
    doc = (f'<!doctype html><html lang="en"><head><meta charset="utf-8"><title>{e(title)} · physcan foundry</title>'
           '<link rel="icon" href="data:,"><link rel="stylesheet" href="/static/foundry.css"></head><body>'
           f'<header><a href="/">physcan foundry</a>{who}</header><main>{body}</main>'
           '<script type="module" src="/static/foundry.js"></script></body></html>')
    return HTMLResponse(doc, status_code=status, headers={"Content-Security-Policy": PAGE_CSP})


def _page_user(request: Request):
    with read_session(request.app.state.engine) as s:
        return user_for_token(s, request.cookies.get(COOKIE))


def _owned_row(request: Request, table, ident: str, what: str):
    """``(user, row)`` for a page about ``ident``: ``(None, None)`` when not signed in; 404
    when the row is not the user's (``routes.owned``)."""
    from .routes import owned
    user = _page_user(request)
    if user is None:
        return None, None
    with read_session(request.app.state.engine) as s:
        return user, owned(s, table, ident, user, what)


def _login_form(message: str = "") -> str:
    note = f'<p class="error">{e(message)}</p>' if message else ""
    return ('<h1>Sign in</h1><p>Paste the API token that <code>physcan foundry user add NAME</code> printed.</p>'
            f'{note}<form method="post" action="/login"><input name="token" type="password" size="60" '
            'autocomplete="off" aria-label="API token" required> <button>sign in</button></form>')


def _catalog(s, user) -> str:
    models = s.scalars(select(Model).where(Model.owner_id == user.id).order_by(Model.created_at.desc())).all()
    jobs = s.scalars(select(Job).where(Job.owner_id == user.id).order_by(Job.created_at.desc()).limit(50)).all()
    cards = "".join(
        f'<a class="card" href="/models/{m.id}"><div class="thumb" aria-hidden="true">{e(m.name[:1].upper())}'
        f'<img src="/api/models/{m.id}/thumbnail" alt="" loading="lazy" width="256" height="256"></div>'
        f'<b>{e(m.name)}</b><br><small>{e(", ".join(k for k in MODALITIES if (loads(m.summary) or {}).get(k)) or "geometry")}'
        f' · {m.size // 1024} KiB</small></a>' for m in models) or "<p>No models yet.</p>"
    rows = "".join(f'<tr><td><a href="/jobs/{j.id}">{j.id[:8]}</a></td><td>{e(j.kind)}</td><td>{e(j.state)}</td>'
                   f'<td>{e(j.stage)}</td><td>{time.strftime("%Y-%m-%d %H:%M", time.gmtime(j.created_at))} UTC</td></tr>'
                   for j in jobs)
    return (f'<h1>Your models</h1><div class="grid">{cards}</div><h2>Your jobs</h2>'
            f'<table><tr><th>job</th><th>kind</th><th>state</th><th>stage</th><th>submitted</th></tr>{rows}</table>'
            '<p><small>Also: <code>physcan foundry submit</code>.</small></p>')


UPLOAD_FORM = ('<form id="upload"><label>A scan bundle (.zip) to fit, or a mesh (.ply .obj .stl .off .glb) to scan: '
               '<input type="file" name="file" accept=".zip,.ply,.obj,.stl,.off,.glb,.gltf" required></label> '
               '<button>submit</button> <span class="error" id="upload-error"></span></form>')


def add_pages(app: FastAPI) -> None:
    """Add the web pages and their static files to ``app``."""

    @app.get("/", include_in_schema=False)
    def index(request: Request):
        user = _page_user(request)
        if user is None:
            return _page("sign in", _login_form())
        with read_session(request.app.state.engine) as s:
            return _page("models", UPLOAD_FORM + _catalog(s, user), user)

    @app.post("/login", include_in_schema=False)
    def login(request: Request, token: str = Form(...)):
        # Login CSRF: browsers say where a form was sent from (Sec-Fetch-Site; Origin is
        # "null" under our no-referrer policy, so it is checked only when it names a site).
        origin = request.headers.get("origin", "null")
        if request.headers.get("sec-fetch-site", "same-origin") not in ("same-origin", "none") or \
                (origin != "null" and origin.split("//", 1)[-1] != request.headers.get("host")):
            raise HTTPException(403, "cross-site sign-in refused")
        with write_session(request.app.state.engine) as s:
            user = user_for_token(s, token.strip())
            if user is None:
                return _page("sign in", _login_form("That token is not valid."), status=401)
            audit(s, user.id, "web.login")
        page = RedirectResponse("/", status_code=303)
        page.set_cookie(COOKIE, token.strip(), httponly=True, samesite="strict",
                        secure=request.url.scheme == "https", max_age=30 * 86400)
        return page

    @app.post("/logout", include_in_schema=False)
    def logout():
        page = RedirectResponse("/", status_code=303)
        page.delete_cookie(COOKIE)
        return page

    @app.get("/jobs/{job_id}", include_in_schema=False)
    def job_page(job_id: str, request: Request):
        user, job = _owned_row(request, Job, job_id, "job")
        if user is None:
            return RedirectResponse("/", status_code=303)
        body = (f'<h1>Job {e(job.id[:8])} · {e(job.kind)}</h1><div data-job="{e(job.id)}" data-state="{e(job.state)}">'
                f'<progress max="1" value="{job.progress}"></progress><p class="state">{e(job.state)}</p>'
                f'<p class="stage">{e(job.stage)}</p><p class="error">{e(job.error or "")}</p>'
                '<a class="model" hidden>open the model</a></div>')
        return _page(f"job {job.id[:8]}", body, user)

    @app.get("/models/{model_id}", include_in_schema=False)
    def model_page(model_id: str, request: Request):
        user, model = _owned_row(request, Model, model_id, "model")
        if user is None:
            return RedirectResponse("/", status_code=303)
        src = f"/viewer/index.html?model=/api/models/{model.id}/file"
        body = (f'<h1>{e(model.name)}</h1><iframe class="viewer" src="{e(src)}" title="viewer" allow="autoplay"></iframe>'
                f'<p><a href="/api/models/{model.id}/file" download="{e(model.name)}.glb">download .glb</a> · '
                f'sha256 <code>{model.sha256}</code> · from job <a href="/jobs/{model.job_id}">{model.job_id[:8]}</a></p>')
        return _page(model.name, body, user)

    def _static(folder: Path, name: str, csp: str):
        path = (folder / name).resolve()
        if folder not in path.parents or not path.is_file():
            raise HTTPException(404, "no such file")
        return FileResponse(path, media_type=_TYPES.get(path.suffix, "application/octet-stream"),
                            headers={"Content-Security-Policy": csp})

    @app.get("/viewer/{name}", include_in_schema=False)
    def viewer_file(name: str):
        return _static(VIEWER_DIR, name, VIEWER_CSP)

    @app.get("/static/{name}", include_in_schema=False)
    def foundry_file(name: str):
        return _static(HERE, name, PAGE_CSP)
