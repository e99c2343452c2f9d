"""Dask distributed against Ray, for the foundry's scale-out (issue 16 item 4): which engine.

Each engine is measured in an interpreter of its own (``--dask-python``, ``--ray-python``:
virtual environments holding only that engine and numpy, so neither's imports slow the
other), with the same probe (``_probe`` below, run as ``python engines.py --probe ENGINE``):

- install size: the engine's packages in that environment, numpy/pip/setuptools left out;
- import time of the client module;
- start of a local cluster of a scheduler and two worker processes (one thread each), until
  a first task has come back;
- task overhead: 500 tiny tasks (``x + 1``) submitted at once and gathered, per task;
  and an ordered map of 20 tasks of 1 MB numpy arrays in and out, per task (the shape of the
  in-fit spread: columns, bands, views);
- shut-down time.

Printed as a table, written to ``benchmarks/results/foundry_engines.json``. The licenses are
read from the installed packages' metadata.

    python benchmarks/foundry/engines.py --dask-python /tmp/dask-venv/bin/python --ray-python /tmp/ray-venv/bin/python
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = {"dask": ["dask", "distributed", "cloudpickle", "tornado", "msgpack", "toolz", "partd", "zict", "tblib",
                     "psutil", "sortedcontainers", "fsspec", "locket", "click", "yaml", "jinja2", "markupsafe",
                     "importlib_metadata", "zipp", "packaging", "lazy_importer"],
            "ray": ["ray", "protobuf", "google", "msgpack", "jsonschema", "jsonschema_specifications", "referencing",
                    "rpds", "requests", "urllib3", "idna", "certifi", "charset_normalizer", "filelock", "attrs",
                    "click", "yaml", "packaging", "typing_extensions"]}


def _tree_mb(path: Path) -> float:
    return sum(f.stat().st_size for f in path.rglob("*") if f.is_file()) / 2 ** 20


def _install_mb(engine: str) -> float:
    import site
    sp = Path(site.getsitepackages()[0])
    total = 0.0
    for entry in sp.iterdir():
        stem = entry.name.split("-")[0].split(".")[0].lower()
        if stem in PACKAGES[engine] or stem.startswith("_cffi") or (stem == "_yaml"):
            total += _tree_mb(entry) if entry.is_dir() else entry.stat().st_size / 2 ** 20
    return total


def _license(dist: str) -> str:
    from importlib.metadata import metadata
    meta = metadata(dist)
    return meta.get("License-Expression") or meta.get("License") or next(
        (c.split("::")[-1].strip() for c in meta.get_all("Classifier") or [] if c.startswith("License")), "?")


def _inc(x):
    return x + 1


def _double(a):
    return a * 2.0


def _probe_dask() -> dict:
    t = time.perf_counter()
    from dask.distributed import Client, LocalCluster
    out = {"import_s": time.perf_counter() - t}
    t = time.perf_counter()
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    client = Client(cluster)
    client.submit(_inc, 1).result()
    out["start_s"] = time.perf_counter() - t
    return out | _tasks(lambda f, xs: client.gather(client.map(f, xs, pure=False))) | _stop(
        lambda: (client.close(), cluster.close()))


def _probe_ray() -> dict:
    t = time.perf_counter()
    import ray
    out = {"import_s": time.perf_counter() - t}
    t = time.perf_counter()
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    remote = {f: ray.remote(num_cpus=1)(f) for f in (_inc, _double)}
    ray.get(remote[_inc].remote(1))
    out["start_s"] = time.perf_counter() - t
    return out | _tasks(lambda f, xs: ray.get([remote[f].remote(x) for x in xs])) | _stop(ray.shutdown)


def _tasks(run_map) -> dict:
    import numpy as np
    tiny, big = [], []
    arrays = [np.full(131072, float(i)) for i in range(20)]       # 1 MiB each
    for _ in range(3):
        t = time.perf_counter()
        assert run_map(_inc, list(range(500))) == list(range(1, 501))
        tiny.append((time.perf_counter() - t) / 500)
        t = time.perf_counter()
        res = run_map(_double, arrays)
        assert all(float(r[0]) == 2.0 * i for i, r in enumerate(res))
        big.append((time.perf_counter() - t) / 20)
    return {"tiny_task_ms": 1e3 * statistics.median(tiny), "mib_task_ms": 1e3 * statistics.median(big)}


def _stop(stop) -> dict:
    t = time.perf_counter()
    stop()
    return {"stop_s": time.perf_counter() - t}


def probe(engine: str) -> dict:
    out = {"_probe_dask": _probe_dask, "_probe_ray": _probe_ray}[f"_probe_{engine}"]()
    dist = {"dask": "distributed", "ray": "ray"}[engine]
    from importlib.metadata import version
    return out | {"install_mb": _install_mb(engine), "license": _license(dist), "version": version(dist)}


def _run_probe(python: str, engine: str) -> dict:
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "RAY_USAGE_STATS_ENABLED": "0"}
    t = time.perf_counter()
    proc = subprocess.run([python, __file__, "--probe", engine], capture_output=True, text=True, env=env, timeout=600)
    if proc.returncode:         # recorded, not raised: a cluster that fails to start is a result
        last = [ln for ln in proc.stderr.strip().splitlines() if ln.strip()][-1:] or ["?"]
        return {"failed": last[0][:300], "whole_s": time.perf_counter() - t}
    return json.loads(proc.stdout.strip().splitlines()[-1]) | {"whole_s": time.perf_counter() - t}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--probe", choices=["dask", "ray"], help=argparse.SUPPRESS)
    p.add_argument("--dask-python", default=sys.executable)
    p.add_argument("--ray-python", default=sys.executable)
    p.add_argument("--repeat", type=int, default=3, help="whole probes per engine (medians quoted)")
    args = p.parse_args()
    if args.probe:
        print(json.dumps(probe(args.probe)))
        return
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from record import write_result
    load = os.getloadavg()
    rows = {}
    for engine, python in (("dask", args.dask_python), ("ray", args.ray_python)):
        runs = [_run_probe(python, engine) for _ in range(args.repeat)]
        ok = [r for r in runs if "failed" not in r]
        rows[engine] = {k: (statistics.median(r[k] for r in ok) if isinstance(v, float) else v)
                        for k, v in (ok[0] if ok else {}).items()} | {"runs": runs, "failed_runs": len(runs) - len(ok)}
    cols = ("version", "license", "install_mb", "import_s", "start_s", "tiny_task_ms", "mib_task_ms", "stop_s", "whole_s",
            "failed_runs")
    print("| engine | " + " | ".join(cols) + " |\n|" + "---|" * (len(cols) + 1))
    for engine, r in rows.items():
        print(f"| {engine} | " + " | ".join(f"{r[c]:.3g}" if isinstance(r.get(c), float) else str(r.get(c, "-"))
                                            for c in cols) + " |")
    print(f"load average at start {load[0]:.2f}, at end {os.getloadavg()[0]:.2f}; medians of {args.repeat}")
    write_result("foundry_engines", {"engines": rows, "load_start": load, "load_end": os.getloadavg(),
                                     "repeat": args.repeat})


if __name__ == "__main__":
    main()
