"""FEM modal truth: physical invariants and determinism."""
import numpy as np
import pytest

from physcan.facility.objects.block import make_block
from physcan.facility.truth.modal import modal_analysis, true_modal_model
from physcan.geometry.model import MultiresMesh
from physcan.facility.truth.fem import assemble_elasticity


def _mesh(obj):
    return MultiresMesh(obj.surface_vertices.astype(np.float32), (obj.surface_faces.astype(np.uint32),),
                        "simplified-truth")


def test_modes_are_mass_normalised_eigenvectors():
    obj = make_block(size=(0.2, 0.1, 0.02), divisions=(6, 3, 1), material="clay")
    f, phi = modal_analysis(obj, boundary="free")
    sys = assemble_elasticity(obj)
    assert len(f) > 3 and np.all(np.diff(f) >= 0) and f.max() <= 20000
    G = phi.T @ (sys.M @ phi)
    assert np.allclose(G, np.eye(len(f)), atol=1e-8)
    lam = (2 * np.pi * f) ** 2
    assert np.allclose(sys.K @ phi, (sys.M @ phi) * lam[None, :], rtol=0, atol=1e-6 * lam.max() * np.abs(phi).max())


def test_decay_follows_rayleigh_law_and_gains_are_deterministic():
    obj = make_block(size=(0.2, 0.1, 0.02), divisions=(6, 3, 1), material="clay")
    mesh = _mesh(obj)
    m1 = true_modal_model(obj, mesh, np.arange(10), boundary="free")
    a, b = obj.rayleigh
    w = 2 * np.pi * m1.frequencies.astype(float)
    assert np.allclose(m1.decay_rates, a / 2 + b * w ** 2 / 2, rtol=1e-6)
    assert np.all(m1.decay_rates > 0)
    from physcan.facility.truth import modal
    modal._CACHE.clear()
    m2 = true_modal_model(obj, mesh, np.arange(10), boundary="free")
    assert np.array_equal(m1.gains, m2.gains)


def test_fixturing_never_lowers_an_eigenvalue():
    """Rayleigh's theorem of constraint: the k-th eigenvalue of the fixtured body is at least the
    k-th of the free body, whose list starts with its 6 rigid modes at 0 Hz: f_fix[k + 6] ≥
    f_free[k]. (The fundamental itself may fall: a block clamped on its base rings lower than
    the free block's first elastic mode, as a cantilever rings below a free–free beam.)"""
    obj = make_block(material="clay")
    f_fix, _ = modal_analysis(obj, boundary="fixtured", max_modes=20, f_max=1e6)
    f_free, _ = modal_analysis(obj, boundary="free", max_modes=20, f_max=1e6)
    n = min(len(f_fix) - 6, len(f_free))
    assert n >= 10 and f_fix[0] > 1000
    assert np.all(f_fix[6:6 + n] >= f_free[:n]), (f_fix[6:6 + n], f_free[:n])


def test_bad_boundary_is_an_error():
    with pytest.raises(ValueError, match="boundary"):
        modal_analysis(make_block(material="clay"), boundary="glued")
