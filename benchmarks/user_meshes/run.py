"""User-mesh corpus benchmark (issue 17): does every mesh a user brings scan, or get refused
for a reason the user can act on, within 5 min and 4 GB up to 1 M triangles?

For every corpus mesh (``corpus.py``: twelve real scans from CGAL's data set as Debian
ships it, the npm Stanford bunny and broken variants of it) it runs, each in its own
process so the peak RSS is that run's alone:

1. **scan** (the meshes named by ``--scan``; default every real scan, the npm original and
   the 1 M input) — ``physcan scan FILE --out DIR --json`` with the default modalities:
   exit status, each modality's status and reason, the preparation (repair made, the
   Hausdorff distances input↔repaired and repaired↔truth surface), seconds, peak RSS, and
   the Khronos glTF-Validator's errors/warnings; a real scan counts as scanned whole with
   exit 0 and no validator error (goal: ≥ 9 of 10);
2. **prepare** only, for the others — ``load_user_object`` (read, scale, repair, truth
   surface, FEM truth): prepared / refused with the message, seconds, peak RSS.

The peer is the state before this issue: the old loader refused every mesh that was not
already a single watertight, consistently oriented manifold and had no unit options; its
verdict per mesh is reported beside ours (``old_loader``), computed by the same checks it
made (trimesh ``is_watertight``, ``is_winding_consistent``, one part).

Prints a markdown table and writes benchmarks/results/user_meshes.json. Timings are
machine-dependent (2 cores, shared); the JSON records the load average at the start.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))
from corpus import make_corpus  # noqa: E402
from record import write_result  # noqa: E402

PYTHON = sys.executable
PHYSCAN = str(Path(sys.executable).with_name("physcan"))
GOAL_S, GOAL_GB = 300.0, 4.0

_PREPARE = r"""
import json, sys, time
from physcan.facility.objects.user_mesh import load_user_object
path, opts = sys.argv[1], json.loads(sys.argv[2])
t = time.perf_counter()
try:
    o = load_user_object(path, **opts)
    print(json.dumps({"outcome": "prepared", "preparation": o.preparation,
                      "seconds": time.perf_counter() - t}))
except ValueError as err:
    print(json.dumps({"outcome": "refused", "message": str(err), "seconds": time.perf_counter() - t}))
"""

_OLD_LOADER = r"""
import json, sys, trimesh
m = trimesh.load(sys.argv[1], force="mesh")
m.merge_vertices(); m.update_faces(m.nondegenerate_faces()); m.remove_unreferenced_vertices()
ok = len(m.faces) > 0 and m.is_watertight and m.is_winding_consistent and len(m.split(only_watertight=False)) == 1
closed = len(m.faces) > 0 and bool(m.is_watertight)   # no open edge: the 1 % Hausdorff goal applies
print(json.dumps({"accepted": bool(ok), "closed": closed}))
"""


def _run(cmd: list, timeout: float = 1800.0) -> tuple[int, str, float, float, float]:
    """(exit status, stdout, wall seconds, peak RSS in GB, CPU seconds) of one child process.

    CPU seconds (user + system) tell what the run cost when the shared machine is loaded
    (its wall time then grows with the other users' load)."""
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    t = time.perf_counter()
    with tempfile.TemporaryFile("w+") as out:
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, env=env)
        deadline = time.monotonic() + timeout
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() > deadline:
                proc.kill()
                pid, status, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(0.2)
        out.seek(0)
        text = out.read()
    code = os.waitstatus_to_exitcode(status)
    cpu = usage.ru_utime + usage.ru_stime
    return code, text, time.perf_counter() - t, usage.ru_maxrss / 1e6, cpu   # KiB → GB (≈)


def _options(entry) -> dict:
    o, opts = entry["options"], {}
    for flag, key in (("--size", "size"), ("--units", "units")):
        if flag in o:
            opts[key] = o[o.index(flag) + 1]
    return opts


def _last_json(text: str):
    for line in reversed(text.strip().splitlines()):
        if line.startswith("{"):
            return json.loads(line)
    start = text.find("{\n")
    return json.loads(text[start:]) if start >= 0 else None


def prepare(entry) -> dict:
    code, text, wall, gb, cpu = _run([PYTHON, "-c", _PREPARE, entry["path"], json.dumps(_options(entry))])
    res = _last_json(text) or {"outcome": "crashed", "message": text[-400:]}
    _, old, _, _, _ = _run([PYTHON, "-c", _OLD_LOADER, entry["path"]])
    res["old_loader"] = _old_verdict(old)
    res["input_closed"] = _input_closed(old)
    res.update(wall_s=round(wall, 1), cpu_s=round(cpu, 1), peak_rss_gb=round(gb, 2), exit=code)
    return res


def _old_verdict(text: str) -> str:
    try:
        return "accepted" if json.loads(text.strip().splitlines()[-1])["accepted"] else "refused"
    except (ValueError, IndexError, KeyError):
        return "error"


def _input_closed(text: str):
    """Whether the input had no open edge (merged vertices, trimesh), or None if unknown."""
    try:
        return bool(json.loads(text.strip().splitlines()[-1])["closed"])
    except (ValueError, IndexError, KeyError):
        return None


def scanned_whole(row) -> bool:
    """A scan that succeeded: exit 0 (every default modality whole) and a glTF-Validator
    report without errors."""
    s = row.get("scan") or {}
    gv = s.get("gltf_validator")
    return s.get("exit") == 0 and isinstance(gv, dict) and gv["errors"] == 0


def scan(entry, out_dir: Path) -> dict:
    from physcan.modelfile.gltf_validator import GltfValidatorMissing, run_gltf_validator
    out = out_dir / entry["name"]
    code, text, wall, gb, cpu = _run([PHYSCAN, "scan", entry["path"], "--out", str(out), "--json",
                                      *entry["options"]])
    res = {"exit": code, "wall_s": round(wall, 1), "cpu_s": round(cpu, 1), "peak_rss_gb": round(gb, 2)}
    try:
        js = json.loads(text[text.index("{"):])
        res["preparation"] = js.get("preparation")
        res["status"] = {k: v["status"] for k, v in js.get("fit_status", {}).items() if isinstance(v, dict)}
        res["why"] = {k: [i["why"] for i in v.get("items", [])] for k, v in js.get("fit_status", {}).items()
                      if isinstance(v, dict) and v.get("status") != "ok"}
        res["seconds"] = js.get("seconds")
        glb = Path(js["model"])
        try:
            rep = run_gltf_validator(glb)["issues"]
            res["gltf_validator"] = {"errors": rep["numErrors"], "warnings": rep["numWarnings"]}
        except GltfValidatorMissing as err:
            res["gltf_validator"] = f"not run: {err}"
        res["model_mb"] = round(glb.stat().st_size / 1e6, 2)
    except (ValueError, KeyError):
        res["message"] = text[-600:]
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scan", default="real,original,1M",
                    help="comma-separated corpus names to scan fully ('real' for every real scan, 'all' for every mesh)")
    ap.add_argument("--only", default=None, help="comma-separated corpus names to run (default: all)")
    ap.add_argument("--keep", action="store_true",
                    help="keep the last result's rows for the meshes this run leaves out (--only)")
    ap.add_argument("--no-big", action="store_true", help="leave the 1 M-triangle mesh out")
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="physcan-user-meshes-"))
    entries = make_corpus(work / "corpus", big=not args.no_big)
    if args.only:
        order = args.only.split(",")       # in the order given
        entries = sorted((e for e in entries if e["name"] in order), key=lambda e: order.index(e["name"]))
    kept = []
    if args.keep:           # rows of the last result for meshes this run leaves out
        import json as _json
        last = _json.loads((HERE.parent / "results" / "user_meshes.json").read_text()).get("rows", [])
        kept = [r for r in last if r["name"] not in {e["name"] for e in entries}]
    names = set(args.scan.split(","))
    chosen = {e["name"] for e in entries if args.scan == "all" or e["name"] in names
              or ("real" in names and e.get("kind") == "real")}
    rows = []
    print("| mesh | faces | old loader | outcome | repair | Hausdorff in↔rep (% diag; closed input?) | "
          "truth Hausdorff | prepare s (CPU s) | prepare GB | scan exit | modalities | scan s (CPU s) | "
          "scan GB | glTF-Validator |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for e in entries:
        row = {"name": e["name"], "kind": e.get("kind", "variant"), "what": e.get("what", ""),
               "faces": e["faces"], "expect": e["expect"], "options": e["options"],
               "measured": {"utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
                            "loadavg_1m": round(os.getloadavg()[0], 2)}}
        if e["name"] in chosen:     # the scan prepares too (its JSON has the preparation)
            row["scan"] = s = scan(e, work / "out")
            _, old, _, _, _ = _run([PYTHON, "-c", _OLD_LOADER, e["path"]])
            p = {"outcome": "prepared" if s.get("preparation") else "refused",
                 "preparation": s.get("preparation"), "old_loader": _old_verdict(old),
                 "input_closed": _input_closed(old),
                 "wall_s": s["wall_s"], "cpu_s": s["cpu_s"], "peak_rss_gb": s["peak_rss_gb"],
                 **({} if s.get("preparation") else {"message": s.get("message", "")[-300:]})}
        else:
            p = prepare(e)
        row["prepare"] = p
        rows.append(row)
        _write(rows + kept, chosen, args, partial=True)      # a killed run keeps what it measured
        prep = p.get("preparation") or {}
        rep = prep.get("repair", {})
        s = row.get("scan", {})
        what = (prep.get("repair_summary", "").split(": ", 1)[-1][:70] if p["outcome"] == "prepared"
                else p.get("message", "")[:90])
        gv = s.get("gltf_validator")
        scan_time = f"{s['wall_s']} ({s.get('cpu_s', '')})" if s else ""
        gv_text = f"{gv['errors']} errors, {gv['warnings']} warnings" if isinstance(gv, dict) else (gv or "")
        print(f"| {e['name']} | {e['faces']:,} | {p['old_loader']} | {p['outcome']} | {what} | "
              f"{rep.get('hausdorff_m', 0) * 1e3:.2f} mm ({100 * rep.get('hausdorff_fraction', 0):.2f} %; "
              f"{'closed' if p.get('input_closed') else 'open'}) | {prep.get('truth_hausdorff_m', 0) * 1e3:.2f} mm | "
              f"{p['wall_s']} ({p['cpu_s']}) | {p['peak_rss_gb']} | {s.get('exit', '')} | "
              f"{', '.join(f'{k} {v}' for k, v in s.get('status', {}).items())} | "
              f"{scan_time} | "
              f"{s.get('peak_rss_gb', '')} | {gv_text} |", flush=True)
    summary = _write(rows + kept, chosen, args, partial=False)
    print(f"\nreal scans scanned whole (exit 0, valid glTF): {summary['real_scans_whole']}; "
          f"as expected (scans where it should, refused where it should): {summary['as_expected']}; "
          f"old loader accepted {summary['old_loader_accepted']}; over 5 min / 4 GB: {summary['over_budget']}; "
          f"1 M goal: {summary['goal_1M']}")


def _summary(rows) -> dict:
    ok = sum((r["prepare"]["outcome"] == "prepared") == (r["expect"] == "scan") for r in rows)
    real = [r for r in rows if r.get("kind") == "real"]
    real_ok = [r["name"] for r in real if scanned_whole(r)]
    big = [r for r in rows if r["name"] == "1M" and "scan" in r]
    return {
        "as_expected": f"{ok}/{len(rows)}",
        "real_scans_whole": f"{len(real_ok)}/{len(real)}",
        "real_scans_not_whole": {r["name"]: (r.get("scan") or {}).get("why") or r["prepare"].get("message", "")
                                 for r in real if not scanned_whole(r)},
        "old_loader_accepted": sum(r["prepare"]["old_loader"] == "accepted" for r in rows),
        # goal: a repaired surface within 1 % of the bounding-box diagonal where the input was closed
        "closed_inputs_over_1pct_hausdorff": {
            r["name"]: round(100 * ((r["prepare"].get("preparation") or {}).get("repair") or {})
                             .get("hausdorff_fraction", 0.0), 2)
            for r in rows if r["prepare"].get("input_closed") and 100 * (
                ((r["prepare"].get("preparation") or {}).get("repair") or {}).get("hausdorff_fraction", 0.0)) > 1.0},
        "over_budget": [r["name"] for r in rows if "scan" in r and (
            r["scan"]["wall_s"] > GOAL_S or r["scan"]["peak_rss_gb"] > GOAL_GB)],
        "goal_1M": None if not big else {
            "wall_s": big[0]["scan"]["wall_s"], "cpu_s": big[0]["scan"]["cpu_s"],
            "peak_rss_gb": big[0]["scan"]["peak_rss_gb"],
            "met": big[0]["scan"]["wall_s"] <= GOAL_S and big[0]["scan"]["peak_rss_gb"] <= GOAL_GB},
    }


def _write(rows, chosen, args, partial: bool) -> dict:
    summary = _summary(rows)
    write_result("user_meshes", {"config": {"scanned": sorted(chosen), "big": not args.no_big, "partial": partial,
                                            "note": "full scan (default modalities) for the scanned meshes, "
                                                    "prepare only for the others; each row says when it was "
                                                    "measured and the load then (rows kept from an earlier "
                                                    "run with --keep may say nothing)"},
                                 "summary": summary, "rows": rows})
    return summary


if __name__ == "__main__":
    main()
