"""Foundry status latency (issue 16: "status calls p95 ≤ 50 ms while the workers are busy"),
against a minimal FastAPI/uvicorn server on the same machine, in the same run.

For each set-up (``sqlite:W``, ``postgresql:W``: the database and the number of workers) a
real ``physcan foundry serve`` is started, and beside it the *baseline*: a FastAPI app of one
route, ``GET /api/jobs/{id}``, that answers a constant job of the same shape with no
authentication and no database, served by the same uvicorn (``--serve-baseline``). Ten
client processes (one foundry user each) submit fits of the geometry template bundle to keep
the workers busy, then for ``--seconds`` poll one of their jobs' status, every ``--poll-ms``
(100) ms, on the foundry and on the baseline in turn — so both servers are measured under the
same load, by the same client code (one ``httpx.Client`` each, kept-alive connections).

Reported per server: median, p95 and max latency of a status call, and the server
process's own CPU time per call (``/proc/PID/stat``; the foundry's workers are other
processes). The difference between the two servers is the foundry's own cost (token check,
rate limit, database read, serialisation, security headers); the baseline is the machine's
and the framework's.

    python benchmarks/foundry/latency.py [--setups sqlite:0,sqlite:2,postgresql:2] [--seconds 30]
"""
from __future__ import annotations

import argparse
import multiprocessing
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT / "tests" / "foundry"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

CLIENTS = 10
JOB = {"id": "0" * 32, "kind": "fit", "state": "running", "upload_id": "1" * 32, "options": {"texture": True},
       "attempts": 1, "max_attempts": 3, "progress": 0.5, "stage": "geometry", "error": None, "model_id": None,
       "created_at": 1.0e9, "started_at": 1.0e9, "finished_at": None}


def baseline_app():
    """The baseline: one FastAPI route answering a constant job (no auth, no database), and
    one that writes a request body to a file."""
    from fastapi import FastAPI, Request
    app = FastAPI()

    @app.get("/api/jobs/{job_id}")
    def job(job_id: str) -> dict:
        return {**JOB, "id": job_id}

    @app.post("/sink")
    async def sink(request: Request, path: str) -> dict:
        """The upload baseline (``upload.py``): the body streamed into ``path``, fsynced."""
        n = 0
        with open(path, "wb") as f:
            async for piece in request.stream():
                f.write(piece)
                n += len(piece)
            f.flush()
            os.fsync(f.fileno())
        return {"size": n}
    return app


def _start_baseline():
    from run import _free_port
    import httpx
    port = _free_port()
    proc = subprocess.Popen([sys.executable, __file__, "--serve-baseline", str(port)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    for _ in range(600):
        try:
            httpx.get(url + "/api/jobs/x", timeout=1.0)
            return proc, url
        except httpx.HTTPError:
            time.sleep(0.1)
    raise RuntimeError("the baseline server did not start")


def _renice_children(pid: int, nice: int) -> int:
    """Set the niceness of ``pid``'s child processes (the foundry's workers; their job
    processes inherit it); how many."""
    n = 0
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            ppid = int(stat.read_text().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        if ppid == pid:
            os.setpriority(os.PRIO_PROCESS, int(stat.parent.name), nice)
            n += 1
    return n


def _cpu_s(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _client(foundry_url, baseline_url, token, bundle, n_jobs, seconds, poll_s, start_at, out):
    import httpx
    try:
        from physcan.foundry.client import FoundryClient
        with FoundryClient(foundry_url, token) as c:
            upload = c.upload(bundle, "bundle")
            ids = [c.submit("fit", upload["id"])["id"] for _ in range(n_jobs)]
        lat = {"foundry": [], "baseline": []}
        auth = {"Authorization": f"Bearer {token}"}
        with httpx.Client(base_url=foundry_url, headers=auth, timeout=30) as f, \
                httpx.Client(base_url=baseline_url, timeout=30) as b:
            time.sleep(max(0.0, start_at - time.time()))
            end, i = time.time() + seconds, 0
            while time.time() < end:
                path = f"/api/jobs/{ids[i % len(ids)]}"
                for name, client in (("foundry", f), ("baseline", b)):
                    t = time.perf_counter()
                    r = client.get(path)
                    lat[name].append(time.perf_counter() - t)
                    r.raise_for_status()
                    time.sleep(poll_s / 2)
                i += 1
        out.put({"latency_s": lat})
    except Exception as err:       # reported, never a hung benchmark
        out.put({"error": f"{type(err).__name__}: {err}"})


def _stats(xs: list[float]) -> dict:
    xs = sorted(xs)
    return {"calls": len(xs), "median_ms": 1e3 * statistics.median(xs),
            "p95_ms": 1e3 * xs[int(0.95 * (len(xs) - 1))], "max_ms": 1e3 * xs[-1]}


def run_setup(kind: str, workers: int, bundle: Path, pg, seconds: float, poll_s: float,
              worker_nice: int | None = None) -> dict:
    from run import _start_server
    from physcan.foundry.server import open_foundry
    from physcan.foundry.users import add_user
    with tempfile.TemporaryDirectory(prefix="foundry-latency-") as tmp:
        database = pg.new_database() if kind == "postgresql" else None
        cfg, engine = open_foundry(Path(tmp) / "data", database)
        tokens = [add_user(engine, f"client{i}", quota_bytes=10 ** 9)[1] for i in range(CLIENTS)]
        engine.dispose()
        server, url = _start_server(Path(tmp) / "data", workers, database)
        base, base_url = _start_baseline()
        try:
            time.sleep(3.0)                          # the workers import the fitting code
            reniced = _renice_children(server.pid, worker_nice) if worker_nice is not None else 0
            ctx, start_at = multiprocessing.get_context("fork"), time.time() + 8.0
            out = ctx.Queue()
            # Enough fits to keep the workers busy for the whole measurement (~0.5 s each).
            n_jobs = max(2, int(seconds * max(workers, 1) * 3 / CLIENTS))
            procs = [ctx.Process(target=_client, args=(url, base_url, t, bundle, n_jobs, seconds, poll_s,
                                                         start_at, out)) for t in tokens]
            for p in procs:
                p.start()
            time.sleep(max(0.0, start_at - time.time()))
            cpu0 = {"foundry": _cpu_s(server.pid), "baseline": _cpu_s(base.pid)}
            load0 = os.getloadavg()[0]
            results = [out.get(timeout=seconds + 600) for _ in procs]
            cpu1 = {"foundry": _cpu_s(server.pid), "baseline": _cpu_s(base.pid)}
            for p in procs:
                p.join()
        finally:
            for proc in (server, base):
                proc.send_signal(signal.SIGINT)
                proc.wait(60)
    failed = [r["error"] for r in results if "error" in r]
    if failed:
        raise RuntimeError(f"{len(failed)} client(s) failed: {failed[0]}")
    row = {"database": kind, "workers": workers, "worker_nice": worker_nice, "reniced": reniced,
           "load_1min": round(load0, 2),
           "load_1min_after": round(os.getloadavg()[0], 2)}
    for name in ("foundry", "baseline"):
        stats = _stats([x for r in results for x in r["latency_s"][name]])
        stats["server_cpu_ms_per_call"] = 1e3 * (cpu1[name] - cpu0[name]) / stats["calls"]
        row[name] = stats
    return row


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--setups", default="sqlite:0,sqlite:2:0,sqlite:2,postgresql:2",
                   help="DATABASE:WORKERS[:NICE] (NICE: the workers' niceness, set by this benchmark; "
                        "without it, what serve gives them: +10)")
    p.add_argument("--seconds", type=float, default=30.0, help="measurement time per set-up")
    p.add_argument("--poll-ms", type=float, default=100.0, help="each client's pause between two status calls")
    p.add_argument("--serve-baseline", type=int, default=None, help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.serve_baseline:
        import uvicorn
        uvicorn.run(baseline_app(), host="127.0.0.1", port=args.serve_baseline, log_level="warning",
                    timeout_keep_alive=30)
        return
    from record import write_result
    from pg_server import PostgresServer, postgres_bin
    from physcan.bundle.template import write_template
    setups = [(s.split(":") + [None])[:3] for s in args.setups.split(",") if s]
    pg = PostgresServer(postgres_bin()).start() if any(k == "postgresql" for k, _, _ in setups) else None
    rows = []
    try:
        with tempfile.TemporaryDirectory() as tmp:
            bundle = write_template("geometry", Path(tmp) / "geometry.zip")
            for kind, workers, nice in setups:
                rows.append(run_setup(kind, int(workers), bundle, pg, args.seconds, args.poll_ms / 1e3,
                                      None if nice is None else int(nice)))
                print(f"{kind}:{workers}:{nice} done", flush=True)
    finally:
        if pg:
            pg.stop()
    print("| database | workers (nice) | server | calls | median ms | p95 ms | max ms | server CPU ms/call | load |\n"
          + "|---" * 9 + "|")
    for r in rows:
        for name in ("foundry", "baseline"):
            s = r[name]
            nice = "serve's" if r["worker_nice"] is None else r["worker_nice"]
            print(f"| {r['database']} | {r['workers']} ({nice}) | {name} | {s['calls']} | {s['median_ms']:.1f} | "
                  f"{s['p95_ms']:.1f} | {s['max_ms']:.0f} | {s['server_cpu_ms_per_call']:.2f} | "
                  f"{r['load_1min']}–{r['load_1min_after']} |")
    path = write_result("foundry_latency", {
        "goal": {"status_p95_ms_max": 50}, "clients": CLIENTS, "poll_ms": args.poll_ms, "seconds": args.seconds,
        "baseline": "FastAPI + uvicorn, one route answering a constant job (no auth, no database)",
        "setups": rows})
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
