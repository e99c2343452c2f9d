"""The speed-up of one fit spread over a local Dask cluster (issue 16 item 4), honestly.

Fits one bundle (``--bundle``, e.g. the ``pot.bundle`` that ``physcan scan pot`` writes) the
way ``physcan fit`` does, ``--repeat`` times each: here (serial ``ordered_map``), and inside
``physcan.foundry.cluster.connect`` to a ``LocalProcessCluster`` of ``--workers`` worker
processes (one thread each) started by this script, the fitting code imported on each first
(``foundry.worker.preload``, as a foundry worker does).
Reported per set-up: wall time (median), CPU seconds of this process and of every cluster
process (scheduler + workers, read from /proc), the wall time of each stage (the fit's own
progress stages), the load average, and whether the model bytes equal the local fit's.
On a machine shared with other work the wall-time ratio is bounded by the cores actually
free, so the CPU seconds and the load are printed beside it.

    python benchmarks/foundry/cluster_speedup.py --bundle /tmp/pot/pot.bundle [--workers 2] [--repeat 3]
"""
from __future__ import annotations

import argparse
import hashlib
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))
from record import write_result  # noqa: E402

from physcan.bundle import bundle_hash, read_bundle  # noqa: E402
from physcan.foundry.cluster import LocalProcessCluster, connect  # noqa: E402
from physcan.foundry.worker import preload  # noqa: E402
from physcan.modelfile import write_model  # noqa: E402
from physcan.modelfile.greens import PRODUCT_ENCODING  # noqa: E402
from physcan.scan import fit_bundle  # noqa: E402


def _cpu_s(pids) -> float:
    """User + system CPU seconds of processes ``pids`` so far (/proc/PID/stat)."""
    tick, total = os.sysconf("SC_CLK_TCK"), 0.0
    for pid in pids:
        try:
            fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
            total += (int(fields[11]) + int(fields[12])) / tick
        except (FileNotFoundError, IndexError):
            pass
    return total


def _fit(path: Path, out: Path):
    stages, last = {}, [time.perf_counter(), None]

    def stage(name):
        def report(fraction, message=""):
            t = time.perf_counter()
            if last[1] is not None:
                stages[last[1]] = stages.get(last[1], 0.0) + t - last[0]
            last[0], last[1] = t, name
        return report
    records = read_bundle(path)
    t0, c0 = time.perf_counter(), time.process_time()
    model = fit_bundle(records, stage=stage, bundle_id={"name": path.name, "sha256": bundle_hash(path)})
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    if last[1] is not None:
        stages[last[1]] = stages.get(last[1], 0.0) + time.perf_counter() - last[0]
    sha = hashlib.sha256(write_model(model, out, u_encoding=PRODUCT_ENCODING).read_bytes()).hexdigest()
    return wall, cpu, stages, sha


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--bundle", type=Path, required=True)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--repeat", type=int, default=3)
    args = p.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="physcan-speedup-"))
    rows = {}
    load0 = os.getloadavg()
    runs = [_fit(args.bundle, tmp / f"local{i}.glb") for i in range(args.repeat)]
    rows["local"] = runs
    with LocalProcessCluster(args.workers) as cluster, connect(cluster.address) as client:
        pids = [p.pid for p in cluster.procs]
        client.run(preload)                        # the workers import the fitting code, as a foundry worker does
        spread = []
        for i in range(args.repeat):
            c0 = _cpu_s(pids)
            wall, cpu, stages, sha = _fit(args.bundle, tmp / f"cluster{i}.glb")
            spread.append((wall, cpu, stages, sha, _cpu_s(pids) - c0))
        rows["cluster"] = spread
    local_sha = runs[0][3]
    out = {"bundle": str(args.bundle), "workers": args.workers, "repeat": args.repeat, "load_start": load0,
           "load_end": os.getloadavg(), "identical": all(r[3] == local_sha for r in runs + spread)}
    for name, rs in rows.items():
        out[name] = {"wall_s": statistics.median(r[0] for r in rs), "cpu_here_s": statistics.median(r[1] for r in rs),
                     "cpu_cluster_s": statistics.median(r[4] for r in rs) if name == "cluster" else 0.0,
                     "stages_s": {k: statistics.median(r[2].get(k, 0.0) for r in rs) for k in rs[0][2]},
                     "walls": [r[0] for r in rs]}
    out["speedup"] = out["local"]["wall_s"] / out["cluster"]["wall_s"]
    print("| set-up | wall s (median) | CPU s here | CPU s cluster processes | " +
          " | ".join(f"{k} s" for k in out["local"]["stages_s"]) + " |")
    print("|---|---|---|---|" + "---|" * len(out["local"]["stages_s"]))
    for name in ("local", "cluster"):
        r = out[name]
        print(f"| {name} | {r['wall_s']:.1f} | {r['cpu_here_s']:.1f} | {r['cpu_cluster_s']:.1f} | " +
              " | ".join(f"{r['stages_s'].get(k, 0.0):.1f}" for k in out["local"]["stages_s"]) + " |")
    print(f"speed-up (wall) {out['speedup']:.2f}x with {args.workers} workers; models identical: {out['identical']}; "
          f"load average {load0[0]:.1f} at start, {out['load_end'][0]:.1f} at end")
    write_result("foundry_cluster_speedup", out)


if __name__ == "__main__":
    main()
