"""Session fixtures for the deformation tests: a soft block, a two-level box mesh on it,
its FEM truth, a probe scan and its fit."""
from __future__ import annotations

import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))
from deformation_helpers import box_mesh, make_bundle  # noqa: E402
from physcan.facility.objects.block import make_block  # noqa: E402


@pytest.fixture(scope="session")
def block():
    return make_block(divisions=(8, 6, 4), material="soft-toy")


@pytest.fixture(scope="session")
def mesh():
    return box_mesh()


@pytest.fixture(scope="session")
def truth(block, mesh):
    from physcan.facility.truth.elasticity import true_greens_function
    return true_greens_function(block, mesh, 1)


@pytest.fixture(scope="session")
def scan(block, mesh):
    """(plan, records, instruments, bundle) of a default-ish probe scan of the block."""
    from physcan.facility.instruments.probe import acquire_probes
    from physcan.plan.probes import plan_probes
    plan = plan_probes(mesh, seed=0, depth=2e-3, flow_density=8)
    rec, ins = acquire_probes(block, mesh, plan, seed=1)
    return plan, rec, ins, make_bundle(plan, rec, ins)


@pytest.fixture(scope="session")
def fitted(scan, mesh):
    from physcan.deformation.fit import fit_deformation
    return fit_deformation(scan[3], mesh)


@pytest.fixture(scope="session")
def foam():
    """The issue-11 object: a stiff heterogeneous foam pad, local response, one level."""
    from physcan.facility.objects.foam_block import make_foam_block, make_foam_block_mesh
    obj = make_foam_block()
    return obj, make_foam_block_mesh(obj)


@pytest.fixture(scope="session")
def foam_scan(foam):
    """15 % of the free vertices probed 8 times, 2 of every 8 spoiled, one camera, a flow
    outlier patch per probe: (plan, records, instruments, bundle, spoiled ids)."""
    from deformation_helpers import local_scan
    return local_scan(*foam)


@pytest.fixture(scope="session")
def foam_fit(foam, foam_scan):
    from physcan.deformation.fit import fit_deformation
    return fit_deformation(foam_scan[3], foam[1])


@pytest.fixture(scope="session")
def foam_truth(foam):
    from physcan.facility.truth.elasticity import true_greens_function
    return true_greens_function(*foam, 0)
