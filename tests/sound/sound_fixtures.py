"""Shared fixtures and tolerances for the sound tests (all tolerances named here)."""
import numpy as np
import pytest

from physcan.bundle.records import GeometryRecords, ScanBundle
from physcan.facility.instruments.pinger import acquire_pings
from physcan.plan.pings import plan_pings
from physcan.facility.objects.block import make_block
from physcan.geometry.model import MultiresMesh

CLEAN_FD_REL = 1e-6        # clean Eq. 3: relative f and d error
CLEAN_GAIN_REL = 1e-4      # clean Eq. 3: gain error relative to the largest gain
CRB_FACTOR = {"pencil": 2.0, "paper": 5.0}  # 40 dB SNR: RMS error within this many CRBs
PING_GAIN_DB = 2.0         # pinger round trip: median |gain error| per mode, below 10 kHz
SNR_RECOVER_DB = 25.0      # truth modes at least this far above the noise must be recovered
WIDTH_REL = 0.01           # per-strike pulse width from modal phases (relative)
BLOCK_REL = 5e-5           # block vs one-shot synthesis, relative to the peak


def block_mesh(obj):
    return MultiresMesh(obj.surface_vertices.astype(np.float32),
                        (obj.surface_faces.astype(np.uint32),), "simplified-truth")


@pytest.fixture(scope="session")
def plate_scan():
    """A free clay plate pinged at every surface vertex (small: 0.25 s recordings, 2 repeats)."""
    obj = make_block(size=(0.2, 0.1, 0.02), divisions=(6, 3, 1), material="clay")
    mesh = block_mesh(obj)
    plan = plan_pings(mesh, seed=0, repeats=2, boundary="free", duration_s=0.25, snr_db=40.0)
    rec, ins = acquire_pings(obj, mesh, plan, seed=1)
    geo = GeometryRecords(mesh.vertices.astype(np.float64), (mesh.level_faces[0].astype(np.int64),),
                          "simplified-truth")
    bundle = ScanBundle(manifest={"object": {"name": "plate"}, "instruments": ins,
                                  "plan": {"sound": plan}}, geometry=geo, sound=rec)
    return obj, mesh, plan, bundle
