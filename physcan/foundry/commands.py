"""``physcan foundry …``: the command group, a thin layer over ``server``, ``users`` and
``client.FoundryClient`` (registered in ``physcan.cli``; same error handling: a user error
exits 2 with its message). Client commands read ``PHYSCAN_SERVER`` / ``PHYSCAN_TOKEN``;
``--json`` prints one JSON object (with ``id``; ``token`` for ``user add``)."""
from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from ..errors import PhyscanError

def _cli():
    """physcan.cli, for its error handling (USER_ERRORS, _fail) and JSON printing; looked up
    when called, since physcan.cli imports this module last (so ``python -m physcan.cli`` works)."""
    from .. import cli
    return cli


foundry_app = typer.Typer(no_args_is_help=True, help="The model foundry: a multi-user service that turns bundles, meshes and scan orders into models (docs/foundry.md).")
user_app = typer.Typer(no_args_is_help=True, help="Foundry users and their API tokens.")
foundry_app.add_typer(user_app, name="user")

MIB = 2 ** 20
_DATA = typer.Option(..., "--data", help="the foundry's data directory (blobs, work, SQLite database)")
_DB = typer.Option(None, "--database", envvar="PHYSCAN_FOUNDRY_DATABASE",
                   help="postgresql://USER@HOST/DB (default: SQLite in --data)")
_SERVER = typer.Option(None, "--server", envvar="PHYSCAN_SERVER", help="the foundry's URL, e.g. http://127.0.0.1:8600")
_TOKEN = typer.Option(None, "--token", envvar="PHYSCAN_TOKEN", help="your API token (from `physcan foundry user add`)")
_JSON = typer.Option(False, "--json", help="print one JSON object")
_CLUSTER = typer.Option(None, "--cluster", envvar="PHYSCAN_CLUSTER",
                        help="a Dask scheduler, tcp://HOST:8786: each fit's independent pieces run on its workers")


@foundry_app.command("serve")
def serve(data: Path = _DATA, database: Optional[str] = _DB,
          port: int = typer.Option(8600, "--port", min=1, max=65535, help="TCP port"),
          host: str = typer.Option("127.0.0.1", "--host", help="address to listen on (0.0.0.0: every interface)"),
          workers: int = typer.Option(2, "--workers", min=0, help="worker processes to start (0: none, e.g. workers on other machines)"),
          max_upload_mb: float = typer.Option(1024, "--max-upload-mb", help="largest upload accepted, MiB"),
          quota_mb: float = typer.Option(10240, "--quota-mb", help="quota of new users, MiB"),
          lease: float = typer.Option(30.0, "--lease", help="job lease, s: a killed worker's job is re-run after it"),
          cluster: Optional[str] = _CLUSTER):
    """Serve the foundry's API (OpenAPI at /openapi.json) and web pages; run its workers."""
    from .server import serve as run
    try:
        run(data, port=port, host=host, database_url=database, workers=workers, cluster=cluster,
            max_upload_bytes=int(max_upload_mb * MIB), default_quota_bytes=int(quota_mb * MIB), lease_s=lease)
    except _cli().USER_ERRORS as err:
        _cli()._fail(err)
    except KeyboardInterrupt:
        pass


@foundry_app.command("worker")
def worker(data: Path = _DATA, database: Optional[str] = _DB, cluster: Optional[str] = _CLUSTER,
           lease: float = typer.Option(30.0, "--lease", help="job lease, s (as the server's)"),
           name: Optional[str] = typer.Option(None, "--name", help="this worker's name in the jobs table (default HOST:PID)")):
    """Run one worker of the foundry: claim its queued jobs and run them, until SIGTERM (e.g. on another machine)."""
    from .worker import run_worker
    try:
        run_worker(data, database, lease_s=lease, name=name, cluster=cluster)
    except _cli().USER_ERRORS as err:
        _cli()._fail(err)


@user_app.command("add")
def user_add(name: str = typer.Argument(..., help="the user's name"), data: Path = _DATA, database: Optional[str] = _DB,
             admin: bool = typer.Option(False, "--admin", help="may read the whole audit log"),
             quota_mb: float = typer.Option(10240, "--quota-mb", help="the user's quota, MiB"),
             as_json: bool = _JSON):
    """Create a user and print their API token (shown once; only its hash is stored)."""
    from .server import open_foundry
    from .users import add_user
    try:
        _, engine = open_foundry(data, database)
        user, token = add_user(engine, name, admin=admin, quota_bytes=int(quota_mb * MIB))
    except _cli().USER_ERRORS as err:
        _cli()._fail(err)
    if as_json:
        _cli()._print_json({"id": user.id, "name": user.name, "admin": user.is_admin, "token": token})
    else:
        typer.echo(f"user {user.name} ({user.id}){' admin' if admin else ''}\ntoken: {token}\n"
                   "(shown once: only its hash is stored)")


@user_app.command("revoke")
def user_revoke(name: str = typer.Argument(..., help="the user's name"), data: Path = _DATA, database: Optional[str] = _DB,
                new_token: bool = typer.Option(False, "--new-token", help="give the user a fresh token instead (printed once)"),
                as_json: bool = _JSON):
    """Revoke a user's API token (it authenticates nothing from then on; servers that saw it
    in the last 5 s may accept it that long). Their jobs, uploads and models stay."""
    from .server import open_foundry
    from .users import revoke_token
    try:
        _, engine = open_foundry(data, database)
        user, token = revoke_token(engine, name, new_token=new_token)
    except _cli().USER_ERRORS as err:
        _cli()._fail(err)
    if as_json:
        _cli()._print_json({"id": user.id, "name": user.name, "revoked": True,
                            **({"token": token} if token else {})})
    else:
        typer.echo(f"user {user.name} ({user.id}): token revoked" +
                   (f"\nnew token: {token}\n(shown once: only its hash is stored)" if token else ""))


@foundry_app.command("gc")
def gc(data: Path = _DATA, database: Optional[str] = _DB,
       upload_expiry_h: float = typer.Option(24.0, "--upload-expiry-h", help="resumable uploads idle this long are abandoned"),
       grace_h: float = typer.Option(1.0, "--grace-h", help="blobs and files younger than this are left alone"),
       as_json: bool = _JSON):
    """Collect garbage once: abandoned resumable uploads, stray files, blobs nothing refers to
    (``serve`` does this every hour)."""
    from .gc import collect_garbage
    from .server import open_foundry
    try:
        cfg, engine = open_foundry(data, database, upload_expiry_s=upload_expiry_h * 3600, gc_grace_s=grace_h * 3600)
        freed = collect_garbage(cfg, engine)
    except _cli().USER_ERRORS as err:
        _cli()._fail(err)
    if as_json:
        _cli()._print_json({"id": str(cfg.data_dir), **freed})
    else:
        typer.echo(f"{freed['expired_uploads']} abandoned uploads, {freed['stray_files']} stray files, "
                   f"{freed['blobs']} unreferenced blobs: {freed['bytes']} bytes freed")


def _client(server, token):
    from .client import FoundryClient
    return FoundryClient(server, token)


def _wait(client, job: dict, as_json: bool) -> dict:
    from ..progress import rich_progress
    with rich_progress(enabled=not as_json) as stage:
        report = stage(f"job {job['id'][:8]} ({job['kind']})")
        return client.wait(job["id"], progress=report)


def _job_line(job: dict) -> str:
    model = f"  model {job['model_id']}" if job.get("model_id") else ""
    error = f"\n  error: {job['error']}" if job.get("error") else ""
    return (f"{job['id']}  {job['kind']:<7} {job['state']:<9} {100 * job['progress']:3.0f}%  "
            f"attempt {job['attempts']}/{job['max_attempts']}  {job['stage']}{model}{error}")


@foundry_app.command("submit")
def submit(target: Optional[Path] = typer.Argument(None, metavar="BUNDLE|MESH", help="a bundle directory or .zip, or a mesh file"),
           virtual: Optional[str] = typer.Option(None, "--virtual", metavar="OBJECT", help="a virtual scan order: tiger, pot or block"),
           server: Optional[str] = _SERVER, token: Optional[str] = _TOKEN,
           material: Optional[str] = typer.Option(None, "--material", help="mesh: material name"),
           units: Optional[str] = typer.Option(None, "--units", help="mesh: mm, cm, m or in"),
           size: Optional[str] = typer.Option(None, "--size", help="mesh: longest side, e.g. 15cm"),
           only: Optional[str] = typer.Option(None, "--only", help="scan: comma-separated modalities"),
           seed: Optional[int] = typer.Option(None, "--seed", help="scan: seed of every random process"),
           wait: bool = typer.Option(False, "--wait", help="wait for the job, with a progress bar"),
           as_json: bool = _JSON):
    """Submit a bundle to fit, a mesh to scan, or a virtual scan order; print the job id."""
    from ..facility.objects.user_mesh import SUFFIXES
    try:
        if (target is None) == (virtual is None):
            raise PhyscanError("give exactly one of BUNDLE|MESH and --virtual OBJECT")
        modalities = _cli()._modalities(only)
        scan_opts = {k: v for k, v in (("seed", seed), ("modalities", list(modalities) if modalities else None)) if v is not None}
        with _client(server, token) as c:
            if virtual is not None:
                job = c.submit_virtual(virtual, **scan_opts)
            elif target.suffix.lower() in SUFFIXES:
                mesh = {k: v for k, v in (("material", material), ("units", units), ("size", size)) if v is not None}
                job = c.submit_mesh(target, **mesh, **scan_opts)
            elif target.is_dir() or target.suffix.lower() == ".zip":
                job = c.submit_bundle(target)
            else:
                raise PhyscanError(f"{target}: allowed: a bundle directory or .zip, or a mesh ending in {', '.join(SUFFIXES)}")
            if wait:
                job = _wait(c, job, as_json)
    except _cli().USER_ERRORS as err:
        _cli()._fail(err)
    _cli()._print_json(job) if as_json else typer.echo(_job_line(job) if wait else job["id"])
    if wait and job["state"] != "succeeded":
        raise typer.Exit(code=3)


@foundry_app.command("status")
def status(job_id: str = typer.Argument(..., metavar="JOB"), server: Optional[str] = _SERVER,
           token: Optional[str] = _TOKEN, as_json: bool = _JSON):
    """Show a job: state, progress, attempts, its model."""
    try:
        with _client(server, token) as c:
            job = c.job(job_id)
    except _cli().USER_ERRORS as err:
        _cli()._fail(err)
    _cli()._print_json(job) if as_json else typer.echo(_job_line(job))


@foundry_app.command("list")
def list_jobs(server: Optional[str] = _SERVER, token: Optional[str] = _TOKEN, as_json: bool = _JSON):
    """List your jobs and models."""
    try:
        with _client(server, token) as c:
            jobs, models, me = c.jobs(), c.models(), c.me()
    except _cli().USER_ERRORS as err:
        _cli()._fail(err)
    if as_json:
        _cli()._print_json({"id": me["id"], "jobs": jobs, "models": models})
        return
    typer.echo("\n".join(_job_line(j) for j in jobs) or "no jobs")
    for m in models:
        typer.echo(f"model {m['id']}  {m['name']}  {m['size']} bytes  from job {m['job_id']}")


@foundry_app.command("download")
def download(job_id: str = typer.Argument(..., metavar="JOB"),
             out: Path = typer.Option(..., "--out", help="the model file to write (.glb)"),
             server: Optional[str] = _SERVER, token: Optional[str] = _TOKEN, as_json: bool = _JSON):
    """Download a succeeded job's model (checked against its sha256)."""
    if out.suffix.lower() != ".glb":
        _cli()._fail(PhyscanError(f"--out {out}: the model file must end in .glb"))
    try:
        with _client(server, token) as c:
            path = c.download(job_id, out)
            job = c.job(job_id)
    except _cli().USER_ERRORS as err:
        _cli()._fail(err)
    _cli()._print_json({"id": job["model_id"], "job_id": job_id, "path": str(path)}) if as_json else typer.echo(f"wrote {path}")


@foundry_app.command("cancel")
def cancel(job_id: str = typer.Argument(..., metavar="JOB"), server: Optional[str] = _SERVER,
           token: Optional[str] = _TOKEN, as_json: bool = _JSON):
    """Cancel a job (a running one stops within a quarter of its lease)."""
    try:
        with _client(server, token) as c:
            job = c.cancel(job_id)
    except _cli().USER_ERRORS as err:
        _cli()._fail(err)
    _cli()._print_json(job) if as_json else typer.echo(_job_line(job))
