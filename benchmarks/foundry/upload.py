"""Foundry upload throughput (issue 16: "upload of a 300 MB bundle … throughput ≥ 50 % of the
disk's write speed"), against the disk itself in the same run.

In one run, on one file of ``--mb`` (300) MiB (a template bundle plus a stored member of
random bytes, so a real bundle zip):

- ``dd``: ``dd if=FILE of=DATA/x bs=8M conv=fsync`` — the disk's sequential write speed
  with the data made durable, the reference of the goal;
- ``cp``: a plain file copy (``cp`` then ``sync -f``) — what a local copy costs;
- the baseline: a minimal FastAPI route on the same uvicorn that streams the body into a
  file and fsyncs it (``latency.baseline_app``) — what the framework itself reaches here;
- the foundry, a real ``physcan foundry serve`` over loopback HTTP: the one-shot upload
  (``POST /api/uploads``, the body streamed), the resumable upload of ``FoundryClient``
  (``--chunk-mb`` chunks, each on disk before it is acknowledged), the same with its
  connection cut once mid-chunk and resumed, and (if installed) the tus client ``tuspy``
  against the tus endpoint.

Each foundry row's time runs from the first request to the answer that holds the finished,
verified upload (sha256 computed, blob in place, bundle checked). Reported: MiB/s and the
fraction of ``dd``'s speed.

    python benchmarks/foundry/upload.py [--mb 300] [--chunk-mb 8]
"""
from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT / "tests" / "foundry"))
sys.path.insert(0, str(Path(__file__).resolve().parent))
MIB = 2 ** 20


def _timed(fn) -> tuple[float, object]:
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def _dd(src: Path, dst: Path) -> None:
    subprocess.run(["dd", f"if={src}", f"of={dst}", "bs=8M", "conv=fsync"], check=True, capture_output=True)
    dst.unlink()


def _cp(src: Path, dst: Path) -> None:
    subprocess.run(["cp", str(src), str(dst)], check=True)
    subprocess.run(["sync", "-f", str(dst)], check=True)
    dst.unlink()


def _tus(url: str, token: str, path: Path, chunk: int):
    try:
        from tusclient import client as tus
    except ImportError:
        return None
    from physcan.foundry.client import FoundryClient
    c = tus.TusClient(url + "/api/tus/", headers={"Authorization": f"Bearer {token}"})
    uploader = c.uploader(str(path), chunk_size=chunk, metadata={"filename": path.name, "kind": "bundle"})
    uploader.upload()
    with FoundryClient(url, token) as fc:         # the finished upload, as the API lists it
        return fc._call("GET", "/api/uploads")[0]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--mb", type=int, default=300)
    p.add_argument("--chunk-mb", type=int, default=8)
    args = p.parse_args()
    import httpx
    from record import write_result
    from latency import _cpu_s
    from run import _big_bundle, _start_server
    from test_foundry_upload import _cut_request
    from physcan.bundle.template import write_template
    from physcan.foundry.client import FoundryClient
    from physcan.foundry.server import open_foundry
    from physcan.foundry.users import add_user
    chunk = args.chunk_mb * MIB
    rows, load0 = [], os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="foundry-upload-") as tmp:
        tmp = Path(tmp)
        big = _big_bundle(write_template("geometry", tmp / "geometry.zip"), tmp / "big.zip", args.mb)
        size = big.stat().st_size
        data = tmp / "data"
        cfg, engine = open_foundry(data, None, max_upload_bytes=2 * size)
        tokens = [add_user(engine, f"u{i}", quota_bytes=20 * size)[1] for i in range(5)]
        engine.dispose()
        def measure(what: str, fn, pid: int | None = None):
            """Time ``fn``, and the CPU seconds of process ``pid`` (a server) meanwhile."""
            c0 = _cpu_s(pid) if pid else 0.0
            seconds, out = _timed(fn)
            rows.append((what, seconds, _cpu_s(pid) - c0 if pid else None))
            return out
        measure("dd (disk write, fsync)", lambda: _dd(big, data / "dd.bin"))
        measure("cp + sync", lambda: _cp(big, data / "cp.bin"))
        measure("sha256sum (the hash the blob store must compute)", lambda: subprocess.run(
            ["sha256sum", str(big)], check=True, capture_output=True))
        from latency import _start_baseline
        base, base_url = _start_baseline()
        try:
            with open(big, "rb") as body:
                measure("baseline: FastAPI + uvicorn, body → file + fsync", lambda: httpx.post(
                    base_url + "/sink", params={"path": str(data / "sink.bin")}, content=body, timeout=600),
                    base.pid)
        finally:
            base.send_signal(signal.SIGINT)
            base.wait(60)
        server, url = _start_server(data, 0, None)
        try:
            with FoundryClient(url, tokens[0], timeout_s=600) as c, open(big, "rb") as body:
                measure("foundry one-shot POST", lambda: c._call(
                    "POST", "/api/uploads", params={"kind": "bundle", "filename": "big.zip"},
                    content=body, headers={"Content-Type": "application/octet-stream"}), server.pid)
            with FoundryClient(url, tokens[1], timeout_s=600) as c, open(big, "rb") as body:
                measure(f"foundry resumable, {args.chunk_mb} MiB chunks",
                        lambda: c.upload_resumable(body, size, "bundle", "big.zip", chunk), server.pid)
            with FoundryClient(url, tokens[2], timeout_s=600) as c, open(big, "rb") as body:
                def cut_once():
                    sid = c._call("POST", "/api/uploads/resumable",
                                  params={"kind": "bundle", "filename": "big.zip", "size": size})["id"]
                    c._call("PATCH", f"/api/uploads/resumable/{sid}", content=body.read(chunk),
                            headers={"Upload-Offset": "0"})
                    _cut_request(url, tokens[2], sid, chunk, body.read(chunk // 2), chunk)
                    return c.upload_resumable(body, size, "bundle", "big.zip", chunk, session_id=sid)
                up = measure("foundry resumable, cut once and resumed", cut_once, server.pid)
                assert up["size"] == size
            try:
                up = measure(f"tuspy {args.chunk_mb} MiB chunks (tus 1.0.0)",
                             lambda: _tus(url, tokens[3], big, chunk), server.pid)
                assert up["size"] == size, up
            except Exception as err:          # reported, not hidden
                print(f"tuspy failed: {type(err).__name__}: {err}")
        finally:
            server.send_signal(signal.SIGINT)
            server.wait(60)
    disk = size / rows[0][1] / MIB
    out = [{"what": what, "seconds": s, "mib_s": size / s / MIB, "fraction_of_dd": size / s / MIB / disk,
            "server_cpu_s": cpu_s} for what, s, cpu_s in rows]
    print(f"file: {size / MIB:.0f} MiB; load {load0:.1f}–{os.getloadavg()[0]:.1f}")
    print("| what | s | MiB/s | of dd | server CPU s |\n|---|---|---|---|---|")
    for r in out:
        cpu_s = "" if r["server_cpu_s"] is None else f"{r['server_cpu_s']:.2f}"
        print(f"| {r['what']} | {r['seconds']:.2f} | {r['mib_s']:.0f} | {100 * r['fraction_of_dd']:.0f} % | {cpu_s} |")
    path = write_result("foundry_upload", {"goal": {"fraction_of_disk_min": 0.5}, "bytes": size,
                                           "chunk_mib": args.chunk_mb, "load_1min": round(load0, 2),
                                           "load_1min_after": round(os.getloadavg()[0], 2), "rows": out})
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
