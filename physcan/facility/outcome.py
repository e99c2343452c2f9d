"""Honest outcomes of a virtual scan: a modality whose result means nothing is a failure.

``physcan.fit_status`` names what a fit itself dropped (rubs, columns, pings). A virtual
scan can also come out whole yet meaningless: an object too stiff for the probe gives a
Green's function of zeros (every displacement under the range-flow noise), one with no
modes in the audible band gives no sound. Those are reported here per modality with the
reason and what to change, in the ``fit_status`` item form (``{"item", "why"}``), so the
scan fails (exit 3) instead of writing a success.

A modality that cannot be acquired at all on this object (no mode in the audible band:
nothing to ping) raises ``ModalityFailed`` from its instrument; the scan catches it for that
modality alone, records the reason and still acquires, fits and writes the others.
"""
from __future__ import annotations

import numpy as np

from physcan.fit_status import zero_greens_item


class ModalityFailed(ValueError):
    """One modality cannot be measured on this object (the others may be): ``modality``,
    ``item`` (what failed, as in ``fit_status``) and ``why`` (the reason and what to change)."""

    def __init__(self, modality: str, item: str, why: str):
        super().__init__(why)
        self.modality, self.item, self.why = modality, item, why

    def as_items(self) -> list:
        """The failure as ``fit_status`` items: ``[{"item": ..., "why": ...}]``."""
        return [{"item": self.item, "why": self.why}]


def no_modes_error(obj, f_max: float, boundary: str | None = "fixtured") -> ModalityFailed:
    """The sound modality's failure when ``obj`` has no mode in (20 Hz, ``f_max``], with
    ``no_modes_message`` as its reason."""
    return ModalityFailed("sound", "every ping", no_modes_message(obj, f_max, boundary))


def degenerate_modalities(model, obj=None) -> dict:
    """Modalities of ``model`` (a BehaviorModel) whose result is degenerate, with reasons.

    Parameters
    ----------
    model : BehaviorModel
    obj : VirtualObject or None — the truth, only for the hint (its material and size)

    Returns
    -------
    dict mapping a modality name to a list of ``{"item": str, "why": str}``; empty when
    every modality present carries information.
    """
    out = {}
    what = _describe(obj)
    d = getattr(model, "deformation", None)
    if d is not None and zero_greens_item(d) is not None:
        out["deformation"] = [{
            "item": "Green's function",
            "why": (f"all zeros: no displacement under the probe's force rose above the "
                    f"range-flow noise{what}. The object is too stiff (or too large) for "
                    "the probe: use a softer material (--material, --young) or leave "
                    "deformation out (--only contact_texture,sound)")}]
    s = getattr(model, "sound", None)
    if s is not None and len(getattr(s, "frequencies", [])) == 0:
        out["sound"] = [{"item": "every ping", "why": f"no vibration mode in band{what}; change the "
                         "size (--size) or material, or leave sound out (--only)"}]
    return out


def merge_into_status(status: dict, degenerate: dict) -> dict:
    """``status`` (from ``fit_status``) with each degenerate modality marked unusable; an item
    ``fit_status`` already named (the same ``item``) is replaced by the scan's, which says what to change."""
    from physcan.fit_status import EXIT_DEGRADED
    out = dict(status)
    for name, items in degenerate.items():
        part = dict(out.get(name) or {"status": "ok", "items": [], "warnings": []})
        named = {i["item"] for i in items}
        part["items"] = [i for i in part["items"] if i["item"] not in named] + items
        part["status"] = "unusable"
        out[name] = part
    if degenerate:
        out["degraded"], out["exit_code"] = True, EXIT_DEGRADED
    return out


def _describe(obj) -> str:
    if obj is None:
        return ""
    size = float(np.ptp(obj.surface_vertices, axis=0).max())
    return (f" ({obj.material}, E = {float(np.median(obj.young)):.3g} Pa, longest side "
            f"{size:.3g} m)")


def no_modes_message(obj, f_max: float, boundary: str | None = "fixtured") -> str:
    """Why ``obj`` has no vibration mode in the band (20 Hz, ``f_max``] — which way it is out.

    Computes the lowest mode alone (one more eigen-solve, only on this failure path): below
    20 Hz the object is too large or soft (make it smaller or stiffer); above ``f_max`` too
    small or stiff (make it larger or softer).
    """
    from physcan.facility.truth.modal import modal_analysis
    if boundary is None:      # as ``true_modal_model`` resolves it (the pinger's default)
        boundary = "fixtured" if np.any(obj.fixed_nodes) else "free"
    f, _ = modal_analysis(obj, f_max=np.inf, max_modes=1, boundary=boundary)
    what = _describe(obj)
    if len(f) == 0:
        return (f"object {obj.name!r} has no vibration mode in 20–{f_max:g} Hz: its lowest modes "
                f"are below the 20 Hz floor{what}, so it is too large or too soft to ring; scan "
                "it smaller (--size, --units) or stiffer (--material, --young), or leave sound "
                "out (--only deformation,contact_texture)")
    return (f"object {obj.name!r} has no vibration mode in 20–{f_max:g} Hz: its lowest mode is "
            f"{float(f[0]):.4g} Hz{what}, so it is too small or too stiff; scan it larger "
            "(--size, --units) or softer (--material, --young), or leave sound out "
            "(--only deformation,contact_texture)")
