"""Did a fit come out whole? The degraded parts of a behavior model, named item by item.

``physcan fit`` exits with status 3 (unless ``--allow-partial``) when a modality came out
**unusable** (nothing estimated from measurements) or **partial** (some rubs, columns or
pings dropped), and prints each degraded item with its reason, so a misfit never passes
as a clean run. What counts, per modality (from the fit's own diagnostics):

- contact texture: every rub the fit rejected (``diagnostics["rejected_rubs"]``, rub id →
  reason); a fit with no usable rub raises instead (exit 2);
- deformation: every probed vertex whose column is rank-deficient
  (``diagnostics["rank_deficient"]``: the probe directions span fewer than 3 dimensions)
  and every column neither measured nor inferred (``diagnostics["unknown_columns"]``,
  set to zero); unusable when every probed column is rank-deficient, or when the whole
  Green's function is zero or non-finite (no displacement rose above the flow noise: an
  object too stiff for the probe — a real one as much as a virtual one);
- sound: no mode found (unusable);
- any modality: items its fit lists in ``diagnostics["degraded"]`` (a list of
  ``{"item": str, "why": str}``) and ``diagnostics["unusable"]`` (bool) — the convention
  a fit uses to report what it refused (e.g. pings).

The fits' warnings (``diagnostics["warnings"]``, from the bundle preconditions) are listed
too, but do not by themselves make a fit degraded.
"""
from __future__ import annotations

import numpy as np

from physcan.bundle.keys import manifest_key
from physcan.modalities import MODALITIES

#: Exit status of ``physcan fit`` for a degraded model (2 is bad input, 0 a whole fit).
EXIT_DEGRADED = 3


def _deformation_items(diag: dict, bundle) -> tuple[list, bool]:
    items = [{"item": f"vertex {d['vertex']}", "why": f"column rank {d['rank']} < 3: the probe "
              "directions there span too few dimensions (column not identifiable)"}
             for d in diag.get("rank_deficient", [])]
    unknown = list(diag.get("unknown_columns", []))
    if unknown:
        shown = ", ".join(str(v) for v in unknown[:10]) + (" …" if len(unknown) > 10 else "")
        items.append({"item": f"{len(unknown)} vertices ({shown})",
                      "why": "columns neither measured nor inferred: set to zero"})
    probed = set()
    if bundle is not None and bundle.deformation is not None:
        hold = set(int(h) for h in manifest_key(bundle.manifest, "plan.deformation.holdout", []))
        probed = {int(p.vertex) for p in bundle.deformation.probes if int(p.probe_id) not in hold}
    deficient = {int(d["vertex"]) for d in diag.get("rank_deficient", [])}
    return items, bool(probed) and probed <= deficient


def zero_greens_item(gf) -> dict | None:
    """The item for a Green's function ``gf`` that carries nothing (empty, all zero or not
    finite), else None."""
    U = np.asarray(gf.U)
    if U.size and np.isfinite(U).all() and float(np.abs(U).max()) > 0.0:
        return None
    return {"item": "Green's function", "why": "all zeros: no displacement under the probe's force "
            "rose above the range-flow noise (the object is too stiff, or too large, for the probe)"}


def fit_status(model, bundle=None) -> dict:
    """The degraded parts of ``model`` (a BehaviorModel; ``bundle`` its ScanBundle, optional).

    Returns
    -------
    dict
        ``degraded`` (bool), ``exit_code`` (0 or ``EXIT_DEGRADED``), and per modality
        present: ``{"status": "ok" | "partial" | "unusable", "items": [{"item", "why"}],
        "warnings": [message, ...]}``.
    """
    out = {}
    for name in MODALITIES:
        part = getattr(model, name, None)
        if part is None:
            continue
        diag = dict(getattr(part, "diagnostics", None) or {})
        items = list(diag.get("degraded", []))
        unusable = bool(diag.get("unusable", False))
        if name == "contact_texture":
            items += [{"item": f"rub {rid}", "why": why} for rid, why in diag.get("rejected_rubs", {}).items()]
        elif name == "deformation":
            more, unusable_d = _deformation_items(diag, bundle)
            zero = zero_greens_item(part)
            items += more + ([zero] if zero else [])
            unusable |= unusable_d or zero is not None
        elif name == "sound" and len(getattr(part, "frequencies", [1])) == 0:
            items.append({"item": "every ping", "why": "no mode found above the noise"})
            unusable = True
        warnings = [w["message"] if isinstance(w, dict) else str(w) for w in diag.get("warnings", [])]
        out[name] = {"status": "unusable" if unusable else "partial" if items else "ok",
                     "items": items, "warnings": warnings}
    degraded = any(p["status"] != "ok" for p in out.values())
    return {"degraded": degraded, "exit_code": EXIT_DEGRADED if degraded else 0, **out}


def format_status(status: dict) -> str:
    """``fit_status`` as text: one line per modality, then each degraded item and warning."""
    lines = []
    for name, part in status.items():
        if not isinstance(part, dict):
            continue
        lines.append(f"{name.replace('_', ' ')}: {part['status']}")
        lines += [f"  degraded: {it['item']}: {it['why']}" for it in part["items"]]
        lines += [f"  warning: {w}" for w in part["warnings"]]
    if status["degraded"]:
        lines.append(f"the model is degraded (exit {EXIT_DEGRADED}; --allow-partial accepts it)")
    return "\n".join(lines)
