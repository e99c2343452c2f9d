"""Rig protocols: the one shape every measuring instrument has (paper §3).

A rig executes a plan (JSON-serialisable data from a ``physcan.plan`` planner, which reads
only the mesh) and returns the records a bundle stores plus the manifest ``instruments``
entries that calibrate them::

    records, instruments = rig.acquire(plan)

The virtual facility implements each protocol (``physcan.facility.instruments``:
``VirtualRangeScanner``, ``VirtualColorCamera``, ``VirtualContactProbe``,
``VirtualRubbingProbe``, ``VirtualPinger``); a real robot's driver for a new instrument is one
class implementing the same one method; :class:`ReplayRubbingProbe` serves a recorded
bundle's rubs, so active exploration can run against recorded data. Estimators take
records, never a rig's internals, and never import ``physcan.facility`` (a test enforces it).

==================  ============================================  ===========================
protocol            plan                                          records
==================  ============================================  ===========================
``RangeScanner``    ``plan_range_scans``: poses, intrinsics       list of ``RangeScan``
``ColorCamera``     ``cameras_from_plan``: list of ``Camera``     list of ``ColorImage``
``ContactProbe``    ``plan_probes``: vertex, direction, depth     ``DeformationRecords``
``RubbingProbe``    ``plan_rubs_at``: paths, speed, normal force  ``ContactTextureRecords``
``Pinger``          ``plan_pings``: vertices, repeats             ``SoundRecords``
==================  ============================================  ===========================
"""
from __future__ import annotations

import dataclasses
from typing import Protocol, runtime_checkable

import numpy as np

from physcan.bundle.records import ContactTextureRecords


@runtime_checkable
class RangeScanner(Protocol):
    """A range scanner (paper §4): poses and intrinsics in, range images as point lists out."""

    def acquire(self, plan: dict) -> tuple[list, dict]:
        """Execute a range-scan plan → (list of RangeScan, ``{"range_scanner": …}``)."""


@runtime_checkable
class ColorCamera(Protocol):
    """A calibrated colour camera (paper §4, texture): cameras in, 8-bit sRGB images out."""

    def acquire(self, cameras: list) -> list:
        """Photograph from each ``Camera`` → list of ``ColorImage`` (8-bit sRGB)."""


@runtime_checkable
class ContactProbe(Protocol):
    """A contact probe with a force sensor (paper §5): probe actions in, force logs and range-flow out."""

    def acquire(self, plan: dict) -> tuple[object, dict]:
        """Execute a probe plan → (DeformationRecords, instruments dict)."""


@runtime_checkable
class RubbingProbe(Protocol):
    """A rubbing probe under force control (paper §6): rub paths in, positions and wrenches out."""

    def acquire(self, plan: dict) -> tuple[ContactTextureRecords, dict]:
        """Execute a rub plan (``physcan.plan.rubs``) → (ContactTextureRecords, instruments dict)."""


@runtime_checkable
class Pinger(Protocol):
    """A pinging solenoid and microphone (paper §7): ping vertices in, recordings out."""

    def acquire(self, plan: dict) -> tuple[object, dict]:
        """Execute a ping plan → (SoundRecords, instruments dict)."""


class ReplayRubbingProbe:
    """A rubbing probe that serves the rubs of a recorded bundle.

    Each planned rub is answered by a recorded rub at the same vertex (the next unused one,
    in recording order); a planned vertex with no recorded rub left is answered by nothing
    (the plan's rub is simply not measured), as a rig that could not reach it would.

    Parameters
    ----------
    records : ContactTextureRecords, the recorded rubs
    instruments : dict, the recorded manifest ``instruments`` entries
    """

    def __init__(self, records: ContactTextureRecords, instruments: dict):
        self.instruments = dict(instruments)
        self._by_vertex: dict[int, list] = {}
        for r in records.rubs:
            self._by_vertex.setdefault(int(r.vertex), []).append(r)
        self._used: dict[int, int] = {}

    def remaining(self, vertex: int) -> int:
        """Recorded rubs at ``vertex`` not yet served."""
        return len(self._by_vertex.get(int(vertex), ())) - self._used.get(int(vertex), 0)

    def acquire(self, plan: dict) -> tuple[ContactTextureRecords, dict]:
        out = []
        for rub_id, v in zip(plan["rub_ids"], np.asarray(plan["vertices"], dtype=np.int64)):
            v = int(v)
            if self.remaining(v) <= 0:
                continue
            rec = self._by_vertex[v][self._used.get(v, 0)]
            self._used[v] = self._used.get(v, 0) + 1
            out.append(dataclasses.replace(rec, rub_id=int(rub_id)))
        return ContactTextureRecords(rubs=tuple(out)), self.instruments
