"""The compiled contact step (physcan/deformation/_contact_kernel.c) against the numpy step:
the same active sets and forces along sliding and pressing paths, allocation-free, the
shared cached build (physcan/ckernel.py), and the fallback to numpy."""
import tracemalloc

import numpy as np
import pytest

from physcan.deformation import kernel as kernel_mod
from physcan.deformation.contact import init_contact, run_haptic, step_contact

TOP = 0.04                                    # the block's top face, m
KERNEL_REL = 1e-12                            # |F_c − F_numpy| / max_t |F_numpy| along a path

needs_kernel = pytest.mark.skipif(kernel_mod.load_kernel() is None, reason="no C compiler")


def _path(R, T=400, seed=0):
    """Slide 6 cm across the top while the press depth oscillates 0.1 R … 0.4 R, with a
    seeded lateral wobble (m)."""
    rng = np.random.default_rng(seed)
    x = np.linspace(-0.03, 0.03, T)
    y = 0.003 + 0.002 * np.sin(np.linspace(0, 6, T) + rng.uniform(0, 6))
    depth = R * (0.25 + 0.15 * np.sin(np.linspace(0, 5 * 2 * np.pi, T)))
    return np.stack([x, y, TOP + R - depth], 1)


@needs_kernel
@pytest.mark.parametrize("R", [0.006, 0.012, 0.02, 0.03])
def test_c_and_numpy_give_the_same_active_sets_and_forces(truth, mesh, R):
    a = init_contact(truth, mesh, radius=R, backend="numpy")
    b = init_contact(truth, mesh, radius=R, backend="c")
    assert (a.model.backend, b.model.backend) == ("numpy", "c")
    P = _path(R, seed=int(R * 1e4))
    Fa, Fb, sizes = np.zeros((len(P), 3)), np.zeros((len(P), 3)), []
    for t, p in enumerate(P):
        disp = t % 7 == 0
        Fa[t] = step_contact(a, p, displacement=disp)
        Fb[t] = step_contact(b, p, displacement=disp)
        assert a.live.n_active == b.live.n_active and np.array_equal(a.live.active[:a.live.n_active], b.live.active[:b.live.n_active]), f"active sets differ at step {t}"
        assert np.array_equal(a.live.in_active, b.live.in_active)
        if disp:
            assert np.abs(a.live.displacement - b.live.displacement).max() <= KERNEL_REL * max(np.abs(a.live.displacement).max(), 1e-300)
        sizes.append(a.live.n_active)
    scale = np.abs(Fa).max()
    assert scale > 0 and max(sizes) >= 1
    assert np.abs(Fa - Fb).max() <= KERNEL_REL * scale
    s = a.live.n_active
    np.testing.assert_allclose(b.live.inverse[:s, :s], a.live.inverse[:s, :s], rtol=0, atol=KERNEL_REL * np.abs(a.live.inverse[:s, :s]).max())
    np.testing.assert_allclose(b.scratch.disc, a.scratch.disc, rtol=0, atol=KERNEL_REL * np.abs(a.scratch.disc).max())


@needs_kernel
def test_c_matches_numpy_through_releases_saturation_and_few_changes(truth, mesh):
    """max_changes=1 (S lags the probe), a full S (saturated) and lifting off to nothing."""
    for kw in (dict(max_contacts=64), dict(max_contacts=3)):
        a = init_contact(truth, mesh, radius=0.03, backend="numpy", **kw)
        b = init_contact(truth, mesh, radius=0.03, backend="c", **kw)
        P = np.concatenate([_path(0.03, 150, seed=3), [[0.0, 0.0, TOP + 0.1]] * 70])  # one release a step
        for p in P:
            Fa = step_contact(a, p, max_changes=1).copy()
            Fb = step_contact(b, p, max_changes=1)
            assert a.live.n_active == b.live.n_active and np.array_equal(a.live.active[:a.live.n_active], b.live.active[:b.live.n_active])
            assert a.live.saturated == b.live.saturated
            assert np.abs(Fa - Fb).max() <= KERNEL_REL * max(np.abs(Fa).max(), 1e-300)
        assert b.live.n_active == 0 and np.all(b.live.force == 0)
    assert b.live.saturated                             # max_contacts=3 filled up


@needs_kernel
def test_c_step_writes_preallocated_buffers_without_allocating(truth, mesh):
    st = init_contact(truth, mesh, radius=0.03, backend="c")
    u_buf, f_buf = st.live.displacement, st.live.force
    P = _path(0.03, 120)
    for p in P[:20]:
        step_contact(st, p)
    tracemalloc.start()
    base = tracemalloc.get_traced_memory()[0]
    for p in P[20:]:
        step_contact(st, p)
    peak = tracemalloc.get_traced_memory()[1] - base
    tracemalloc.stop()
    assert st.live.displacement is u_buf and st.live.force is f_buf and st.live.n_active > 0
    assert peak < 8 * len(st.model.positions)                              # not even one n-vector temporary


@needs_kernel
def test_run_haptic_on_c_backend_equals_numpy(truth, mesh):
    P = _path(0.02, 200, seed=5)
    Fa = run_haptic(init_contact(truth, mesh, radius=0.02, backend="numpy"), P)
    Fc = run_haptic(init_contact(truth, mesh, radius=0.02, backend="c"), P)
    assert np.abs(Fa - Fc).max() <= KERNEL_REL * np.abs(Fa).max()


def test_unknown_backend_is_an_error(truth, mesh):
    with pytest.raises(ValueError, match="backend"):
        init_contact(truth, mesh, backend="cuda")


def test_disabled_kernel_falls_back_to_numpy(monkeypatch, truth, mesh):
    monkeypatch.setattr(kernel_mod, "_cache", {})
    monkeypatch.setenv("PHYSCAN_NO_KERNEL", "1")
    assert init_contact(truth, mesh).model.backend == "numpy"
    with pytest.raises(ValueError, match="unavailable"):
        init_contact(truth, mesh, backend="c")


def test_missing_compiler_warns_once_and_falls_back(monkeypatch, tmp_path, truth, mesh):
    import shutil
    monkeypatch.setattr(kernel_mod, "_cache", {})
    monkeypatch.setenv("PHYSCAN_CACHE", str(tmp_path))
    monkeypatch.setattr(shutil, "which", lambda name: None)
    with pytest.warns(RuntimeWarning, match="no C compiler"):
        st = init_contact(truth, mesh, radius=0.02)
    assert st.model.backend == "numpy"
    assert init_contact(truth, mesh).model.backend == "numpy"        # no second warning needed
    assert not list(tmp_path.iterdir())
    assert np.linalg.norm(step_contact(st, np.array([0.004, 0.003, TOP + 0.02 - 0.003]))) > 0
