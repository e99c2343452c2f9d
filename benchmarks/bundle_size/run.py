"""Bundle size and read time, format 1.0 vs 1.1 (compact), and the model fitted from each.

For each scan directory given (the output of ``physcan scan OBJECT --out DIR``, which
writes format 1.1), the bundle is rewritten from the same records as format 1.0 (the
exact NPY/PLY files) and both are measured side by side: size on disk (bytes, by kind of
file) and the time ``read_bundle`` takes (median of ``--repeats``). With ``--model-1.0
A.glb`` (a model fitted from a 1.0 bundle of the same scan and seed, e.g. by an earlier
physcan) the 1.1 scan's model is compared with it: Green's function and contact-texture
differences relative to their scale.

    python benchmarks/bundle_size/run.py /tmp/tiger1 /tmp/pot1 [--model-1.0 tiger=/tmp/tiger0/tiger.glb]

With ``--rewrite`` the 1.1 side is the scan's records written again by this code's writer
(an earlier scan's bundle then measures this code's manifest layout and grids; records
already on the 1.1 grids are unchanged by the rewrite).

Prints a Markdown table and writes benchmarks/results/bundle_size.json (with the git
commit and a machine record). Timings are not pass/fail figures: the machine is shared.
"""
from __future__ import annotations

import argparse
import copy
import dataclasses
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from record import write_result  # noqa: E402

from physcan.bundle import read_bundle, write_bundle  # noqa: E402

GOALS_MB = {"tiger": 60.0, "pot": 25.0}


def sizes(bundle_dir: Path) -> dict:
    """Bytes per kind of file (flow, scan, force, samples, image, other) and in all."""
    out: dict = {}
    for root, _, files in os.walk(bundle_dir):
        for f in files:
            kind = next((k for k in ("flow", "scan", "force", "samples", "image", "ping", "background")
                         if k in f), "other")
            out[kind] = out.get(kind, 0) + os.path.getsize(os.path.join(root, f))
    out["total"] = sum(out.values())
    return out


def read_seconds(path: Path) -> tuple[float, float]:
    """(wall, CPU) seconds of one ``read_bundle(path)``: on a shared machine the wall time is
    mostly waiting for a core, the CPU time (``time.process_time``) what the read costs."""
    t, c = time.perf_counter(), time.process_time()
    read_bundle(path)
    return time.perf_counter() - t, time.process_time() - c


def compare_models(a_path: Path, b_path: Path) -> dict:
    """Max |difference| / max |value| of the Green's function and contact-texture fields."""
    from physcan.modelfile import read_model
    a, b = read_model(a_path), read_model(b_path)
    out = {}
    if a.deformation is not None and b.deformation is not None:
        ua, ub = (np.asarray(m.deformation.U, dtype=np.float64) for m in (a, b))
        out["greens_max_rel"] = float(np.abs(ua - ub).max() / np.abs(ua).max())
        out["greens_rms_rel"] = float(np.sqrt(np.mean((ua - ub) ** 2)) / np.sqrt(np.mean(ua ** 2)))
    if a.contact_texture is not None and b.contact_texture is not None:
        for key in ("mu", "sigma"):
            x, y = (np.asarray(getattr(m.contact_texture, key), dtype=np.float64) for m in (a, b))
            out[f"contact_{key}_max_abs"] = float(np.abs(x - y).max())
            out[f"contact_{key}_scale"] = float(np.abs(x).max())
    if a.sound is not None and b.sound is not None:
        fa, fb = (np.asarray(m.sound.frequencies, dtype=np.float64) for m in (a, b))
        out["sound_modes"] = [len(fa), len(fb)]
        if len(fa) == len(fb):
            out["sound_freq_max_rel"] = float(np.max(np.abs(fa - fb) / fa)) if len(fa) else 0.0
    return out


def refit_and_compare(old: Path, new: Path, out_dir: Path, lenient: bool, parts=None) -> dict:
    """Fit both bundles with this code and compare the models (``compare_models``).
    ``lenient``: the deformation fit's precondition errors are kept as warnings (only to
    compare the formats on a bundle those checks reject in both formats)."""
    from physcan.modelfile import write_model
    from physcan.scan import fit_bundle
    if lenient:
        import physcan.deformation.fit as dfit
        check = dfit.check_deformation
        dfit.check_deformation = lambda b, m: [dataclasses.replace(f, level="warning") for f in check(b, m)]
    paths = []
    for tag, path in (("1.0", old), ("1.1", new)):
        t = time.perf_counter()
        b = read_bundle(path)
        if parts:   # fit only these modalities
            b = dataclasses.replace(b, **{m: None for m in ("deformation", "contact_texture", "sound")
                                          if m not in parts})
        model = fit_bundle(b)
        paths.append(write_model(model, out_dir / f"fit_{tag}.glb"))
        print(f"fitted {tag} in {time.perf_counter() - t:.0f} s", flush=True)
    return compare_models(*paths)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scans", nargs="+", type=Path, help="scan output directories (DIR/NAME.bundle, DIR/NAME.glb)")
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--model-1.0", dest="model10", action="append", default=[],
                    help="NAME=PATH.glb, a model fitted from a 1.0 bundle of the same scan")
    ap.add_argument("--refit", action="store_true", help="fit the 1.0 and 1.1 bundles with this code and compare")
    ap.add_argument("--rewrite", action="store_true", help="measure the 1.1 records as this code writes them")
    ap.add_argument("--refit-parts", default="", help="with --refit: comma-separated modalities to fit (default all)")
    ap.add_argument("--lenient-deformation", action="store_true",
                    help="with --refit: deformation precondition errors kept as warnings (see refit_and_compare)")
    args = ap.parse_args()
    ref = dict(s.split("=", 1) for s in args.model10)
    rows, result = [], {"config": {"repeats": args.repeats, "scans": [str(s) for s in args.scans],
                                   "refit": args.refit}, "objects": {}}
    for scan in args.scans:
        bundle_dir = next(scan.glob("*.bundle"))
        name = bundle_dir.name[: -len(".bundle")]
        b = read_bundle(bundle_dir)
        m = copy.deepcopy(b.manifest)
        m["schema_version"] = "1.0"
        with tempfile.TemporaryDirectory(dir=scan) as tmp:
            old = write_bundle(dataclasses.replace(b, manifest=m), Path(tmp) / f"{name}.bundle")
            new = write_bundle(b, Path(tmp) / "v11" / f"{name}.bundle") if args.rewrite else bundle_dir
            s10, s11 = sizes(old), sizes(new)
            t10, t11 = [], []
            for _ in range(args.repeats):      # interleaved, so both see the same load
                t10.append(read_seconds(old))
                t11.append(read_seconds(new))
            (r10, c10), (r11, c11) = ((statistics.median(x[0] for x in t), statistics.median(x[1] for x in t))
                                      for t in (t10, t11))
            parts = [p for p in args.refit_parts.split(",") if p]
            refit = (refit_and_compare(old, new, scan, args.lenient_deformation, parts)
                     if args.refit else None)
        rec = {"format_1.0": {"bytes": s10, "read_s": round(r10, 2), "read_cpu_s": round(c10, 2)},
               "format_1.1": {"bytes": s11, "read_s": round(r11, 2), "read_cpu_s": round(c11, 2)},
               "goal_mb": GOALS_MB.get(name), "schema_version_scanned": b.manifest["schema_version"],
               "rewritten_by_this_code": bool(args.rewrite), "load_average": list(os.getloadavg())}
        if name in ref:
            rec["model_vs_1.0"] = compare_models(Path(ref[name]), scan / f"{name}.glb")
        if refit is not None:
            rec["model_vs_1.0"] = refit
            rec["lenient_deformation"] = bool(args.lenient_deformation)
            rec["refit_parts"] = parts or "all"
        result["objects"][name] = rec
        rows.append(f"| {name} | {s10['total'] / 1e6:.2f} | {s11['total'] / 1e6:.2f} | "
                    f"{GOALS_MB.get(name, float('nan')):g} | {r10:.1f} | {r11:.1f} | {c10:.2f} | {c11:.2f} |")
    print("| object | 1.0 MB | 1.1 MB | goal MB | read 1.0 s | read 1.1 s | read CPU 1.0 s | read CPU 1.1 s |\n"
          "|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    for name, rec in result["objects"].items():
        if "model_vs_1.0" in rec:
            print(f"{name} model, 1.1 vs 1.0: {rec['model_vs_1.0']}")
    previous = Path(__file__).resolve().parents[1] / "results" / "bundle_size.json"
    if previous.exists():   # objects measured by an earlier run (one scan per run) are kept
        import json
        old = json.loads(previous.read_text())
        for name, rec in old.get("objects", {}).items():
            result["objects"].setdefault(name, {**rec, "run": rec.get("run", old.get("run"))})
    write_result("bundle_size", result)


if __name__ == "__main__":
    main()
