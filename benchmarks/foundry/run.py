"""Foundry benchmark (issue 16): 200 small jobs from 10 concurrent clients.

For each set-up — SQLite with 1, 2 and 4 worker processes (4 on this 2-core machine: real
processes, contending), and PostgreSQL (a server started in a temporary directory, as in
tests/foundry) with 2 — a real ``physcan foundry serve`` is started; 10 client threads, one
user each (``FoundryClient``), upload the geometry template bundle once and submit N/10 fit
jobs, then poll their jobs' status (one call every ``--poll-ms`` (100) ms per client: 100
calls/s offered in all) until all have ended. Each client is a process of its own (forked), so the latency
measured is the server's, not the clients' shared interpreter lock.
Reported: jobs lost (not succeeded) and duplicated (models per job ≠ 1, counted in the
database), the status call latency (median, p95, max; measured by the client while the
workers are busy), and the throughput (jobs / s from the first submission to the last
finish). Goals: none lost or duplicated; status p95 ≤ 50 ms while the workers are busy.

Then a resumable upload of a ``--upload-mb`` (300) MiB bundle in 8 MiB chunks whose
connection is cut once mid-chunk, against the disk's sequential write speed (goal ≥ 50 %).

    python benchmarks/foundry/run.py [--jobs 200] [--setups sqlite:1,sqlite:2,sqlite:4,postgresql:2] [--upload-mb 300]
"""
from __future__ import annotations

import argparse
import multiprocessing
import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT / "tests" / "foundry"))
from record import write_result  # noqa: E402

import httpx  # noqa: E402
from sqlalchemy import func, select  # noqa: E402

from physcan.foundry.client import FoundryClient  # noqa: E402
from physcan.foundry.db import Job, Model, read_session  # noqa: E402
from physcan.foundry.server import open_foundry  # noqa: E402
from physcan.foundry.users import add_user  # noqa: E402

CLIENTS = 10


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _start_server(data: Path, workers: int, database: str | None):
    port = _free_port()
    cmd = [sys.executable, "-m", "physcan.cli", "foundry", "serve", "--data", str(data), "--port", str(port),
           "--workers", str(workers), "--lease", "10"]
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    if database:
        env["PHYSCAN_FOUNDRY_DATABASE"] = database
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 120
    while True:
        try:
            httpx.get(url + "/openapi.json", timeout=1.0, verify=False)
            return proc, url
        except httpx.HTTPError:
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("the foundry server did not start")
            time.sleep(0.2)


def _client_run(url, token, bundle, n_jobs, poll_s, out):
    try:
        _client_jobs(url, token, bundle, n_jobs, poll_s, out)
    except Exception as err:       # reported, never a hung benchmark
        out.put({"error": f"{type(err).__name__}: {err}"})


def _client_jobs(url, token, bundle, n_jobs, poll_s, out):
    with FoundryClient(url, token) as c:
        upload = c.upload(bundle, "bundle")
        t0 = time.perf_counter()
        ids = [c.submit("fit", upload["id"])["id"] for _ in range(n_jobs)]
        submit_s = time.perf_counter() - t0
        pending, lat = set(ids), []
        while pending:
            for job_id in list(pending):
                t = time.perf_counter()
                job = c.job(job_id)
                lat.append(time.perf_counter() - t)
                if job["state"] in ("succeeded", "failed", "cancelled"):
                    pending.discard(job_id)
                time.sleep(poll_s)
        out.put({"ids": ids, "latency_s": lat, "submit_s": submit_s})


def run_setup(database_kind: str, workers: int, n_jobs: int, bundle: Path, pg, poll_s: float) -> dict:
    with tempfile.TemporaryDirectory(prefix="foundry-bench-") as tmp:
        data = Path(tmp) / "data"
        database = pg.new_database() if database_kind == "postgresql" else None
        cfg, engine = open_foundry(data, database)
        tokens = [add_user(engine, f"client{i}", quota_bytes=10 ** 9)[1] for i in range(CLIENTS)]
        proc, url = _start_server(data, workers, database)
        try:
            time.sleep(3.0)          # let the workers finish importing before the clock starts
            ctx = multiprocessing.get_context("fork")
            queue = ctx.Queue()
            clients = [ctx.Process(target=_client_run, args=(url, tokens[i], bundle, n_jobs // CLIENTS, poll_s, queue))
                       for i in range(CLIENTS)]
            for c in clients:
                c.start()
            results = [queue.get(timeout=1800) for _ in clients]
            for c in clients:
                c.join()
            failed = [r["error"] for r in results if "error" in r]
            if failed:
                raise RuntimeError(f"{len(failed)} client(s) failed: {failed[0]}")
        finally:
            proc.send_signal(signal.SIGINT)
            proc.wait(60)
        ids = [j for r in results for j in r["ids"]]
        with read_session(engine) as s:
            jobs = s.scalars(select(Job).where(Job.id.in_(ids))).all()
            per_job = dict(s.execute(select(Model.job_id, func.count()).group_by(Model.job_id)).all())
        engine.dispose()
    lat = sorted(x for r in results for x in r["latency_s"])
    first = min(j.created_at for j in jobs)
    last = max(j.finished_at or 0 for j in jobs)
    return {"database": database_kind, "workers": workers, "jobs": len(ids),
            "succeeded": sum(j.state == "succeeded" for j in jobs),
            "lost": len(ids) - sum(j.state == "succeeded" for j in jobs),
            "duplicated": sum(1 for j in jobs if per_job.get(j.id, 0) > 1),
            "without_model": sum(1 for j in jobs if per_job.get(j.id, 0) == 0),
            "attempts_max": max(j.attempts for j in jobs),
            "status_calls": len(lat), "status_median_ms": 1e3 * statistics.median(lat),
            "status_p95_ms": 1e3 * lat[int(0.95 * (len(lat) - 1))], "status_max_ms": 1e3 * lat[-1],
            "seconds": last - first, "jobs_per_s": len(ids) / (last - first)}


def _big_bundle(template: Path, out: Path, megabytes: int) -> Path:
    """The template bundle plus one stored (uncompressed) file of random bytes: ``megabytes`` MiB."""
    import zipfile
    with zipfile.ZipFile(template) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_STORED) as dst:
        for info in src.infolist():
            dst.writestr(info, src.read(info))
        with dst.open("extra/noise.bin", "w", force_zip64=True) as f:
            for _ in range(megabytes):
                f.write(os.urandom(2 ** 20))
    return out


def _disk_write_mb_s(folder: Path, size: int) -> float:
    """Sequential write speed of ``folder``'s disk: ``size`` bytes in 8 MiB writes, then fsync."""
    block, path = os.urandom(8 * 2 ** 20), folder / "disk-speed.bin"
    t0 = time.perf_counter()
    with open(path, "wb") as f:
        for _ in range(size // len(block)):
            f.write(block)
        f.flush()
        os.fsync(f.fileno())
    seconds = time.perf_counter() - t0
    path.unlink()
    return size / seconds / 2 ** 20


def run_upload(bundle: Path, megabytes: int) -> dict:
    """A ``megabytes`` MiB bundle uploaded in 8 MiB resumable chunks, its connection cut once
    (a chunk half sent), resumed; throughput against the disk's own write speed."""
    sys.path.insert(0, str(ROOT / "tests" / "foundry"))
    from test_foundry_upload import _cut_request
    with tempfile.TemporaryDirectory(prefix="foundry-upload-") as tmp:
        data = Path(tmp) / "data"
        cfg, engine = open_foundry(data, None, max_upload_bytes=2 * megabytes * 2 ** 20)
        token = add_user(engine, "uploader", quota_bytes=10 * megabytes * 2 ** 20)[1]
        big = _big_bundle(bundle, Path(tmp) / "big.zip", megabytes)
        size = big.stat().st_size
        disk = _disk_write_mb_s(data, size)
        proc, url = _start_server(data, 0, None)
        try:
            with FoundryClient(url, token, timeout_s=300) as c, open(big, "rb") as body:
                chunk = 8 * 2 ** 20
                t0 = time.perf_counter()
                sid = c._call("POST", "/api/uploads/resumable", params={"kind": "bundle", "filename": "big.zip",
                                                                       "size": size})["id"]
                first = body.read(chunk)
                c._call("PATCH", f"/api/uploads/resumable/{sid}", content=first, headers={"Upload-Offset": "0"})
                _cut_request(url, token, sid, chunk, body.read(chunk // 2), chunk)     # the cut
                upload = c.upload_resumable(body, size, "bundle", "big.zip", chunk, session_id=sid)
                seconds = time.perf_counter() - t0
        finally:
            proc.send_signal(signal.SIGINT)
            proc.wait(60)
        engine.dispose()
    return {"bytes": size, "seconds": seconds, "upload_mb_s": size / seconds / 2 ** 20, "disk_write_mb_s": disk,
            "fraction_of_disk": size / seconds / 2 ** 20 / disk, "resumed": upload["size"] == size}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--jobs", type=int, default=200)
    p.add_argument("--setups", default="sqlite:1,sqlite:2,sqlite:4,postgresql:2")
    p.add_argument("--poll-ms", type=float, default=100.0, help="each client's pause between status calls")
    p.add_argument("--reuse-setups", type=Path, default=None,
                   help="take the job set-ups' rows from this earlier result (recorded as such) and run only the upload")
    p.add_argument("--upload-mb", type=int, default=300, help="size of the resumable-upload test (0: none)")
    args = p.parse_args()
    from physcan.bundle.template import write_template
    from pg_server import PostgresServer, postgres_bin
    setups = [(s.split(":")[0], int(s.split(":")[1])) for s in args.setups.split(",") if s]
    pg = None
    if any(kind == "postgresql" for kind, _ in setups):
        bindir = postgres_bin()
        if bindir is None:
            raise SystemExit("PostgreSQL binaries missing: make postgresql")
        pg = PostgresServer(bindir).start()
    rows = []
    try:
        with tempfile.TemporaryDirectory() as tmp:
            bundle = write_template("geometry", Path(tmp) / "geometry.zip")
            for kind, workers in setups:
                load = os.getloadavg()[0]
                row = run_setup(kind, workers, args.jobs, bundle, pg, args.poll_ms / 1e3)
                row["load_1min_before"] = round(load, 2)
                rows.append(row)
                print(f"{kind}:{workers} done: {row['jobs_per_s']:.2f} jobs/s", flush=True)
            upload = run_upload(bundle, args.upload_mb) if args.upload_mb else None
    finally:
        if pg:
            pg.stop()
    reused = None
    if args.reuse_setups:
        import json
        earlier = json.loads(args.reuse_setups.read_text())
        rows, reused = earlier["setups"], {"from": str(args.reuse_setups), "run": earlier["run"]}
    head = ("| database | workers | jobs | lost | duplicated | status median ms | status p95 ms | status max ms "
            "| jobs/s | load before |")
    print(head + "\n|" + "---|" * 10)
    for r in rows:
        print(f"| {r['database']} | {r['workers']} | {r['jobs']} | {r['lost']} | {r['duplicated']} | "
              f"{r['status_median_ms']:.1f} | {r['status_p95_ms']:.1f} | {r['status_max_ms']:.0f} | "
              f"{r['jobs_per_s']:.2f} | {r['load_1min_before']} |")
    if upload:
        print(f"\nresumable upload of {upload['bytes'] / 2 ** 20:.0f} MiB, cut once and resumed: "
              f"{upload['upload_mb_s']:.0f} MiB/s = {100 * upload['fraction_of_disk']:.0f} % of the disk's "
              f"{upload['disk_write_mb_s']:.0f} MiB/s (goal ≥ 50 %)")
    path = write_result("foundry", {"goal": {"lost": 0, "duplicated": 0, "status_p95_ms_max": 50,
                                             "upload_fraction_of_disk_min": 0.5},
                                    "clients": CLIENTS, "poll_ms": args.poll_ms, "job": "fit of the geometry template bundle",
                                    "setups": rows, "setups_reused": reused, "upload": upload})
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
