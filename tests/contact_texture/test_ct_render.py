"""Renderer: determinism, block == step, stable interpolation, friction opposes motion."""
import numpy as np
import pytest

from physcan.contact_texture.ar import ar_to_reflection, is_stable, reflection_to_ar
from physcan.contact_texture.model import ContactTexture
from physcan.contact_texture.render import (friction_force, init_texture, scrape_block, step_texture,
                                            texture_block, texture_rows)


def render_texture_path(state, f, b, d):
    return texture_block(state, f, b, d, np.zeros(len(d)))


def scrape_excitation(state, face, bary, speed, n, sample_rate):
    return scrape_block(state, face, bary, np.broadcast_to(float(speed), (n,)), np.zeros(n), sample_rate=sample_rate)


def model(a_rows, mu=(0.142, 0.3, 0.09), sigma=(0.0148, 0.01, 0.002), step=1e-4):
    refl = np.array([ar_to_reflection(a) for a in a_rows])
    n = len(a_rows)
    return ContactTexture(vertex_ids=np.arange(n, dtype=np.uint32), mu=np.array(mu[:n], np.float32),
                          reflection=refl.astype(np.float32), order=np.full(n, refl.shape[1], np.uint8),
                          sigma=np.array(sigma[:n], np.float32), step=step,
                          measured=np.ones(n, np.uint8))


M = model([[0.783, 0.116], [1.2, -0.6], [0.3, 0.1]])


def path(T=3000, seed=0):
    rng = np.random.default_rng(seed)
    b = rng.dirichlet([1, 1, 1], T)
    return np.tile([0, 1, 2], (T, 1)), b, rng.uniform(0, 8e-5, T)


def test_same_seed_same_output_different_seed_differs():
    f, b, d = path()
    x = render_texture_path(init_texture(M, 5), f, b, d)
    y = render_texture_path(init_texture(M, 5), f, b, d)
    z = render_texture_path(init_texture(M, 6), f, b, d)
    assert np.array_equal(x, y) and not np.allclose(x, z)


@pytest.mark.parametrize("block", [1, 7, 256, 1000])
def test_block_equals_step(block):
    f, b, d = path()
    s = init_texture(M, 1)
    one = np.array([step_texture(s, f[t], b[t], d[t]) for t in range(len(d))])
    s = init_texture(M, 1)
    blocks = np.concatenate([render_texture_path(s, f[i:i + block], b[i:i + block], d[i:i + block])
                             for i in range(0, len(d), block)])
    assert np.array_equal(one, blocks)


@pytest.mark.parametrize("block", [64, 128, 1000])
def test_scrape_blocks_equal_one_shot_and_steps(block):
    fs, v, n = 44100.0, 0.05, 4000
    bary = [0.2, 0.5, 0.3]
    one = scrape_excitation(init_texture(M, 3), [0, 1, 2], bary, v, n, sample_rate=fs)
    s = init_texture(M, 3)
    parts = np.concatenate([scrape_excitation(s, [0, 1, 2], bary, v, min(block, n - i), sample_rate=fs)
                            for i in range(0, n, block)])
    np.testing.assert_array_equal(one, parts)
    s = init_texture(M, 3)
    steps = np.array([step_texture(s, [0, 1, 2], bary, v / fs) for _ in range(n)])
    mu = (0.2 * M.mu[0] + 0.5 * M.mu[1] + 0.3 * M.mu[2]).astype(np.float64)
    np.testing.assert_allclose(one, steps - mu, atol=1e-6)


def test_statistics_follow_the_vertex_model():
    s = init_texture(M, 0)
    T = 40000
    x = render_texture_path(s, np.zeros((T, 3), int), np.tile([1.0, 0, 0], (T, 1)), np.full(T, 1e-4))
    a1, a2, sg = 0.783, 0.116, 0.0148
    var = sg ** 2 * (1 - a2) / ((1 + a2) * ((1 - a2) ** 2 - a1 ** 2))
    assert abs(x.mean() - 0.142) < 0.01
    assert abs(x.var() / var - 1) < 0.2


def _ar_from_poles(pairs):
    r = []
    for rho, th in pairs:
        r += [rho * np.exp(1j * th), rho * np.exp(-1j * th)]
    return -np.real(np.poly(r))[1:]


def test_adversarial_neighbours_stay_stable_in_reflection_domain():
    """Two stable AR(4) whose coefficient average is unstable (AR(2)'s stability triangle is
    convex, AR(4)'s region is not); reflection-domain mixing is always stable."""
    a_p = _ar_from_poles([(0.97, 2.001), (0.97, 0.848)])
    a_q = _ar_from_poles([(0.97, 0.129), (0.97, 0.052)])
    assert is_stable(a_p) and is_stable(a_q)
    assert not is_stable(0.5 * a_p + 0.5 * a_q)   # the naive approach fails
    kp, kq = ar_to_reflection(a_p), ar_to_reflection(a_q)
    assert all(is_stable(reflection_to_ar((1 - w) * kp + w * kq)) for w in np.linspace(0, 1, 41))
    m = model([a_p, a_q, np.zeros(4)], sigma=(0.001, 0.001, 0.001))
    T = 20000
    x = render_texture_path(init_texture(m, 0), np.tile([0, 1, 2], (T, 1)),
                            np.tile([0.5, 0.5, 0.0], (T, 1)), np.full(T, 1e-4))
    assert np.all(np.isfinite(x)) and np.abs(x[T // 2:]).max() < 10


def test_friction_opposes_motion_and_mu_nonnegative():
    rng = np.random.default_rng(0)
    for _ in range(50):
        fn, v = rng.standard_normal(3), rng.standard_normal(3)
        f = friction_force(0.3, fn, v)
        assert f @ v < 0 and abs(f @ fn) < 1e-12
        assert np.isclose(np.linalg.norm(f), 0.3 * np.linalg.norm(fn))
    assert np.all(friction_force(0.3, [0, 0, 1.0], [0, 0, 0]) == 0)
    m = model([[0.9, 0.0]], mu=(0.001,), sigma=(0.05,))
    x = render_texture_path(init_texture(m, 0), np.zeros((2000, 3), int), np.tile([1.0, 0, 0], (2000, 1)),
                            np.full(2000, 1e-4))
    assert x.min() >= 0


def test_bad_contact_input_is_clamped_not_raised():
    s = init_texture(M, 0)
    with pytest.warns(RuntimeWarning):
        v = step_texture(s, [0, 1, 99], [np.nan, -1, 2], -1.0)
    assert np.isfinite(v)


@pytest.mark.parametrize("field,value,match", [
    ("reflection", np.array([[1.2, 0.0]] * 3, np.float32), "in \\(−1, 1\\)"),
    ("mu", np.array([0.1, np.nan, 0.1], np.float32), "NaN"),
    ("sigma", np.array([0.1, -1, 0.1], np.float32), "≥ 0"),
    ("step", 0.0, "step"),
    ("mu", np.zeros(2, np.float32), "disagree"),
])
def test_bad_model_rejected_at_init(field, value, match):
    import dataclasses
    with pytest.raises(ValueError, match=match):
        init_texture(dataclasses.replace(M, **{field: value}), 0)


def test_texture_rows_use_the_nearest_textured_vertex_along_edges():
    from types import SimpleNamespace
    # a strip 0-1-2-3-4-5 of triangles and a vertex 6 on no triangle; models at 5 (row 0) and 0 (row 1)
    faces = np.array([[0, 1, 2], [1, 2, 3], [2, 3, 4], [3, 4, 5]])
    mesh = SimpleNamespace(level=lambda level: (np.zeros((7, 3)), faces))
    tex = SimpleNamespace(vertex_ids=np.array([5, 0], np.uint32))
    np.testing.assert_array_equal(texture_rows(tex, mesh), [1, 1, 1, 0, 0, 0, 0])
