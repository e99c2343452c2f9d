"""physcan/sound/render.py and wav.py: impact and scrape WAVs from a behavior model."""
import os

import numpy as np
import pytest
import trimesh

from physcan.contact_texture.model import ContactTexture
from physcan.geometry.model import MultiresMesh
from physcan.modelfile.behavior import BehaviorModel
from physcan.sound.model import ModalModel
from physcan.sound.render import hertz_contact, render_impact_wav, render_scrape_wav
from physcan.sound.wav import read_rendered_wav

FS = 44100.0
F = np.array([440.0, 1234.0, 3010.0])
D = np.array([4.0, 7.0, 11.0])
PEAK_HZ_TOL = 1.0          # spectral peak vs model frequency (Hz), 1.5 s render, zero-padded FFT
WAV_QUANT_REL = 1.0 / 32767 # 16-bit round trip, relative to the peak
POINT_REL = 1e-6           # a point on a pinged vertex sounds like the vertex


def _mesh():
    s = trimesh.creation.icosphere(1, radius=0.05)
    return MultiresMesh(s.vertices.astype(np.float32), (s.faces.astype(np.uint32),), "user-mesh")


def _model(freqs=F, decays=D, texture=True, seed=0):
    mesh = _mesh()
    rng = np.random.default_rng(seed)
    ids = np.array([0, 5, 10, 20], np.uint32)
    gains = rng.uniform(0.5, 1.5, (len(freqs), len(ids))).astype(np.float32)
    snd = ModalModel(np.asarray(freqs, np.float32), np.asarray(decays, np.float32), gains, ids, FS)
    ct = None
    if texture:
        V = len(mesh.vertices)
        ct = ContactTexture(np.arange(V, dtype=np.uint32), np.full(V, 0.3, np.float32),
                            np.tile(np.array([[0.6, -0.2]], np.float32), (V, 1)), np.full(V, 2, np.uint8),
                            np.full(V, 0.02, np.float32), 1e-4, np.ones(V, np.uint8))
    return BehaviorModel(name="ball", mesh=mesh, sound=snd, contact_texture=ct)


def _edge_path(mesh, n=6, duration=0.4):
    v, f = mesh.level(-1)
    chain = [int(f[0, 0])]
    for _ in range(n - 1):
        nb = set(f[(f == chain[-1]).any(1)].ravel().tolist()) - set(chain)
        chain.append(min(nb))
    return np.column_stack([np.linspace(0, duration, n), v[chain].astype(np.float64)])


def test_impact_spectrum_peaks_at_model_frequencies(tmp_path):
    y = render_impact_wav(_model(), 0, tmp_path / "a.wav", duration_s=1.5)
    n = 1 << 18
    spec = np.abs(np.fft.rfft(y.astype(np.float64) * np.hanning(len(y)), n))
    fr = np.fft.rfftfreq(n, 1 / FS)
    for f in F:
        band = (fr > f - 50) & (fr < f + 50)
        assert abs(fr[band][np.argmax(spec[band])] - f) < PEAK_HZ_TOL
    strongest = np.sort(fr[np.argsort(spec)[-20:]])
    assert all(np.min(np.abs(strongest - f)) < 5 for f in strongest[[0, -1]])


def test_impact_energy_decays(tmp_path):
    y = render_impact_wav(_model(), 5, tmp_path / "a.wav", duration_s=1.0).astype(np.float64)
    e = np.array([np.sum(w ** 2) for w in np.split(y[:44000], 10)])
    assert np.all(np.diff(e) < 0)
    slowest = 2 * D.min()                   # energy decays no slower than the slowest mode
    assert e[-1] / e[1] < np.exp(-slowest * 0.8) * 1.5


def test_wav_records_gain_and_round_trips(tmp_path):
    y = render_impact_wav(_model(), 0, tmp_path / "a.wav")
    x, fs, G = read_rendered_wav(tmp_path / "a.wav")
    assert fs == 44100 and len(x) == len(y)
    assert np.isclose(np.abs(x).max(), 10 ** (-1 / 20), atol=1e-4)
    assert np.max(np.abs(x * G - y)) <= 0.6 * WAV_QUANT_REL * G
    y2 = render_impact_wav(_model(), 0, tmp_path / "b.wav", fmt="float32")
    x2, _, G2 = read_rendered_wav(tmp_path / "b.wav")
    assert np.allclose(x2 * G2, y2, rtol=1e-6, atol=1e-7 * G2)


def test_hertz_contact_time_law():
    J, tau = hertz_contact(1.0, 1e10)
    assert np.isclose(J, 1.5 * 0.01 * 1.0)
    assert np.isclose(hertz_contact(32.0, 1e10)[1], tau / 2)          # τ ∝ v^(−1/5)
    assert np.isclose(hertz_contact(1.0, 1e10 * 2 ** 2.5)[1], tau / 2)  # τ ∝ E*^(−2/5)
    assert 50e-6 < tau < 500e-6


def test_soft_striker_dulls_high_modes(tmp_path):
    def hf_ratio(hardness):
        y = render_impact_wav(_model(freqs=[440.0, 9000.0], decays=[5.0, 5.0]), 0, tmp_path / "x.wav",
                              hardness=hardness, duration_s=0.3).astype(np.float64)
        s = np.abs(np.fft.rfft(y))
        fr = np.fft.rfftfreq(len(y), 1 / FS)
        return s[np.argmin(np.abs(fr - 9000))] / s[np.argmin(np.abs(fr - 440))]
    assert hf_ratio("felt") < 0.1 * hf_ratio("metal")


def test_point_on_pinged_vertex_sounds_as_vertex(tmp_path):
    m = _model()
    p = m.mesh.vertices[10].astype(np.float64) * 1.001
    a = render_impact_wav(m, 10, tmp_path / "a.wav", duration_s=0.2)
    b = render_impact_wav(m, p, tmp_path / "b.wav", duration_s=0.2)
    assert np.max(np.abs(a - b)) <= POINT_REL * np.abs(a).max() + 1e-3 * np.abs(a).max()


def test_unpinged_vertex_uses_nearest_pinged(tmp_path):
    """An impact at an unpinged vertex sounds exactly as one at the pinged vertex fewest mesh
    edges away (hop distances computed here independently, by scipy's graph search)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import shortest_path
    m = _model()
    v, f = m.mesh.level(-1)
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]).astype(np.int64)
    graph = coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(len(v), len(v)))
    pinged = m.sound.vertex_ids.astype(np.int64)
    all_hops = shortest_path(graph, directed=False, unweighted=True)[:, pinged]
    unique = [i for i in range(len(v)) if i not in set(pinged.tolist())
              and np.sum(all_hops[i] == all_hops[i].min()) == 1]   # no tie for the nearest
    unpinged = unique[0]
    hops = all_hops[unpinged]
    nearest = int(pinged[np.argmin(hops)])
    y = render_impact_wav(m, unpinged, tmp_path / "a.wav", duration_s=0.1)
    y_near = render_impact_wav(m, nearest, tmp_path / "b.wav", duration_s=0.1)
    assert np.abs(y).max() > 0
    np.testing.assert_array_equal(y, y_near)
    y_other = render_impact_wav(m, int(pinged[np.argmax(hops)]), tmp_path / "c.wav", duration_s=0.1)
    assert not np.allclose(y, y_other)      # the gain columns differ: the choice is visible


@pytest.mark.parametrize("where, match", [(10 ** 6, "out of range"), ((1.0, 1.0, 1.0), "from the mesh"),
                                          ((0.0, 0.0), "vertex id or a point")])
def test_bad_impact_location_raises(tmp_path, where, match):
    with pytest.raises(ValueError, match=match):
        render_impact_wav(_model(), where, tmp_path / "a.wav")
    assert not os.listdir(tmp_path)


def test_bad_impact_parameters_raise(tmp_path):
    with pytest.raises(ValueError, match="hardness"):
        render_impact_wav(_model(), 0, tmp_path / "a.wav", hardness="jelly")
    with pytest.raises(ValueError, match="speed_m_s"):
        render_impact_wav(_model(), 0, tmp_path / "a.wav", speed_m_s=0.0)
    with pytest.raises(ValueError, match="no sound part"):
        render_impact_wav(BehaviorModel(name="x", mesh=_mesh()), 0, tmp_path / "a.wav")


def test_scrape_is_deterministic_and_rings_out(tmp_path):
    m = _model()
    path = _edge_path(m.mesh)
    a = render_scrape_wav(m, path, tmp_path / "s.wav", seed=3, tail_s=0.3)
    b = render_scrape_wav(m, path, tmp_path / "t.wav", seed=3, tail_s=0.3)
    c = render_scrape_wav(m, path, tmp_path / "u.wav", seed=4, tail_s=0.3)
    assert len(a) == int(np.floor(0.4 * FS)) + 1 + int(0.3 * FS)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert np.all(np.isfinite(a)) and np.abs(a).max() > 0
    n0 = int(0.4 * FS)
    assert np.sum(a[-4410:] ** 2) < np.sum(a[n0:n0 + 4410] ** 2)    # the tail decays


def test_scrape_pitch_follows_speed(tmp_path):
    """Denser modes (a broadband resonator), a faster scrape: a higher spectral centroid."""
    freqs = np.geomspace(200, 12000, 40)
    m = _model(freqs=freqs, decays=np.full(40, 300.0))
    def centroid(duration):
        y = render_scrape_wav(m, _edge_path(m.mesh, duration=duration), tmp_path / "s.wav",
                              tail_s=0.0).astype(np.float64)
        s = np.abs(np.fft.rfft(y)) ** 2
        fr = np.fft.rfftfreq(len(y), 1 / FS)
        return np.sum(fr * s) / np.sum(s)
    assert centroid(0.2) > 1.2 * centroid(1.6)


def test_scrape_from_csv_and_bad_paths(tmp_path):
    m = _model()
    path = _edge_path(m.mesh)
    np.savetxt(tmp_path / "p.csv", path, delimiter=",", header="t,x,y,z", comments="")
    y = render_scrape_wav(m, tmp_path / "p.csv", tmp_path / "s.wav", tail_s=0.0)
    assert np.array_equal(y, render_scrape_wav(m, path, tmp_path / "s2.wav", tail_s=0.0))
    with pytest.raises(ValueError, match="strictly increasing"):
        render_scrape_wav(m, path[::-1], tmp_path / "x.wav")
    with pytest.raises(ValueError, match=r"\(T ≥ 2, 4\)"):
        render_scrape_wav(m, path[:, :3], tmp_path / "x.wav")
    far = path.copy()
    far[:, 1:] += 1.0
    with pytest.raises(ValueError, match="from the mesh"):
        render_scrape_wav(m, far, tmp_path / "x.wav")
    with pytest.raises(ValueError, match="contact texture"):
        render_scrape_wav(_model(texture=False), path, tmp_path / "x.wav")
    assert not (tmp_path / "x.wav").exists()
