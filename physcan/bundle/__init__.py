"""The scan bundle: physcan's input contract (docs/bundle.md).

A directory (or a ``.zip`` of it) holding ``bundle.json`` plus PLY, NPY, CSV and WAV
files that any rig can write without Python. :func:`read_bundle` validates it once and
returns a :class:`ScanBundle` of raw records; :func:`write_bundle` writes one atomically
and deterministically.
"""
from physcan.bundle.read import read_bundle
from physcan.bundle.records import (ContactTextureRecords, DeformationRecords, FlowView,
                                    GeometryRecords, PingRecord, ProbeRecord, RubRecord,
                                    ScanBundle, SoundRecords)
from physcan.bundle.validate import bundle_hash, validate_bundle
from physcan.bundle.write import write_bundle

__all__ = ["read_bundle", "write_bundle", "validate_bundle", "bundle_hash", "ScanBundle",
           "GeometryRecords", "FlowView", "ProbeRecord", "DeformationRecords", "RubRecord",
           "ContactTextureRecords", "PingRecord", "SoundRecords"]
