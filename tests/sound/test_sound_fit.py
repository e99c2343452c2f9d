"""Round trips of the estimators on Eq. 3 signals and on virtual pinger scans."""
import numpy as np
import pytest
from sound_fixtures import CLEAN_FD_REL, CLEAN_GAIN_REL, CRB_FACTOR, PING_GAIN_DB, SNR_RECOVER_DB

from physcan.errors import BundleError
from physcan.facility.truth.modal import true_modal_model
from physcan.sound.fit import fit_recordings, fit_sound
from physcan.bundle.calibration import calibrate_audio
from physcan.sound.fit import _noise_psd_fn
from physcan.sound.gains import modal_snr
from physcan.sound.pulse import pulse_response, pulse_transfer

FS = 44100.0


def eq3(f, d, G, T):
    t = np.arange(T) / FS
    return pulse_response(-np.asarray(d) + 2j * np.pi * np.asarray(f), G, t, None, 1.0)


@pytest.mark.parametrize("method", ["pencil", "paper"])
def test_clean_eq3_round_trip(method):
    rng = np.random.default_rng(3)
    N, K = 8, 3
    f = np.sort(rng.uniform(300, 15000, N))
    d = rng.uniform(5, 60, N)
    G = rng.normal(size=(N, K))
    r = fit_recordings(eq3(f, d, G, int(0.25 * FS)), FS, method=method)
    assert len(r["frequencies"]) == N
    assert np.max(np.abs(r["frequencies"] / f - 1)) < CLEAN_FD_REL
    assert np.max(np.abs(r["decay_rates"] / d - 1)) < CLEAN_FD_REL
    assert np.max(np.abs(r["gains"] - G)) / np.abs(G).max() < CLEAN_GAIN_REL


def crb_single_mode(a, f, d, sigma, T):
    """Cramér–Rao bound (σ_f Hz, σ_d 1/s) for y = a e^{−dt} sin(2πft + φ) + white noise σ."""
    t = np.arange(T) / FS
    e = np.exp(-d * t)
    ph = 2 * np.pi * f * t
    # parameters: a, φ, f, d (φ = 0 true)
    J = np.stack([e * np.sin(ph), a * e * np.cos(ph), a * e * np.cos(ph) * 2 * np.pi * t,
                  -a * t * e * np.sin(ph)], axis=1)
    C = np.linalg.inv(J.T @ J) * sigma ** 2
    return np.sqrt(C[2, 2]), np.sqrt(C[3, 3])


@pytest.mark.parametrize("method", ["pencil", "paper"])
def test_40db_snr_near_cramer_rao(method):
    f, d, a, T = 2000.0, 20.0, 1.0, int(0.1 * FS)
    y = eq3([f], [d], np.array([[a]]), T)[0]
    sigma = np.sqrt(np.mean(y ** 2)) / 100.0
    sf, sd = crb_single_mode(a, f, d, sigma, T)
    rng = np.random.default_rng(0)
    ef, ed = [], []
    for _ in range(30):
        noise = rng.normal(scale=sigma, size=T)
        bg = rng.normal(scale=sigma, size=T)
        r = fit_recordings(y[None] + noise, FS, background=bg, method=method)
        j = int(np.argmin(np.abs(r["frequencies"] - f)))
        ef.append(r["frequencies"][j] - f)
        ed.append(r["decay_rates"][j] - d)
    assert np.sqrt(np.mean(np.square(ef))) < CRB_FACTOR[method] * sf
    assert np.sqrt(np.mean(np.square(ed))) < CRB_FACTOR[method] * sd


@pytest.mark.parametrize("method", ["pencil", "paper"])
def test_close_pair_one_linewidth_apart_resolved(method):
    d = 30.0
    f = np.array([3000.0, 3000.0 + d / np.pi])
    G = np.array([[1.0], [0.8]])
    r = fit_recordings(eq3(f, [d, d], G, int(0.3 * FS)), FS, method=method)
    assert len(r["frequencies"]) == 2
    assert np.max(np.abs(np.sort(r["frequencies"]) - f)) < 1e-3


def test_pinger_round_trip_recovers_truth_modes(plate_scan):
    obj, mesh, plan, bundle = plate_scan
    model = fit_sound(bundle, mesh, method="pencil")
    truth = true_modal_model(obj, mesh, plan["vertices"], boundary="free")
    cols = [list(truth.vertex_ids).index(v) for v in model.vertex_ids]
    assert not set(plan["holdout"]) & set(int(v) for v in model.vertex_ids)
    assert np.all(model.decay_rates > 0)
    fs = bundle.sound.sample_rate
    psd = _noise_psd_fn(calibrate_audio(bundle.sound.background, bundle.manifest), fs, plan["repeats"], 1e-300)
    s_true = -truth.decay_rates.astype(float) + 2j * np.pi * truth.frequencies.astype(float)
    c_true = truth.gains[:, cols].T * pulse_transfer(s_true, 1e-4, 1e-3)[None, :]
    audible = modal_snr(c_true, s_true, psd).max(axis=0) > 10 ** (SNR_RECOVER_DB / 10)
    assert audible.sum() >= 5
    for i, (f, d) in enumerate(zip(truth.frequencies, truth.decay_rates)):
        if not audible[i]:
            continue
        j = int(np.argmin(np.abs(model.frequencies - f)))
        assert abs(model.frequencies[j] / f - 1) < 1e-4, f"truth mode {f} Hz not recovered"
        assert abs(model.decay_rates[j] / d - 1) < 1e-2
        if f < 10000:
            gt, ge = truth.gains[i, cols], model.gains[j]
            big = np.abs(gt) > 0.1 * np.abs(gt).max()
            db = 20 * np.log10(np.abs(ge[big]) / np.abs(gt[big]))
            assert np.median(np.abs(db)) < PING_GAIN_DB, SNR_RECOVER_DB
            assert np.mean(np.sign(ge[big]) == np.sign(gt[big])) > 0.95


def test_no_sound_in_bundle_is_an_error(plate_scan):
    from dataclasses import replace
    _, mesh, _, bundle = plate_scan
    with pytest.raises(BundleError, match="sound"):
        fit_sound(replace(bundle, sound=None), mesh)


def test_unknown_method_is_an_error():
    with pytest.raises(ValueError, match="method"):
        fit_recordings(np.zeros((1, 1000)), FS, method="magic")


def test_mode_budget_keeps_the_strongest_truth_modes(plate_scan):
    obj, mesh, plan, bundle = plate_scan
    full = fit_sound(bundle, mesh, max_modes=None)
    small = fit_sound(bundle, mesh, max_modes=3)
    assert len(full.frequencies) > 3 and len(small.frequencies) == 3
    assert small.diagnostics["budget"] == {"max_modes": 3, "candidates": len(full.frequencies)}
    energy = np.sum(full.gains.astype(float) ** 2, axis=1) / (2 * full.decay_rates)
    top = np.sort(full.frequencies[np.argsort(-energy)[:3]])
    assert np.allclose(np.sort(small.frequencies), top, rtol=1e-4)   # here the loudest also explain the most
