"""Validates the analytic module itself (no FMU needed): two independent variance routes agree, and the module
reproduces the spec's closed forms and eigenvalues."""

import math

import numpy as np
import pytest

import analytic as an


@pytest.fixture(scope="module")
def veh():
    return an.Vehicle()


def test_tire_stiffness_law():
    # Rhyne law evaluated by hand: sqrt(195·381) = 272.58, 0.00028·250·272.58 + 3.45 = 22.53 kgf/mm
    k = an.tire_stiffness(250e3, 0.195, 0.381)
    assert k == pytest.approx((0.00028 * 250 * math.sqrt(195 * 381) + 3.45) * 9.80665e3, rel=1e-12)
    # docs/model/tyre.md printed values (kN/m per tyre) at 0.20 / 0.25 / 0.30 MPa
    for p, printed in [(200e3, 183.5), (250e3, 220.9), (300e3, 258.4)]:
        assert an.tire_stiffness(p) / 1e3 == pytest.approx(printed, abs=0.06)


def test_matrices_symmetric_and_static(veh):
    K, C, M = veh.K(), veh.C(), veh.M()
    assert np.allclose(K, K.T) and np.allclose(C, C.T)
    assert np.all(np.linalg.eigvalsh(K) > 0) and np.all(np.diag(M) > 0)
    # a uniform road lift h moves every coordinate heave by h, pitch 0: K·[1,0,1,1,1] = Kq·[1,1]
    lift = np.array([1.0, 0, 1, 1, 1])
    assert np.allclose(K @ lift, veh.Kq() @ np.ones(2))
    # potential energy check V = ½ Σ k Δ² for a random displacement
    rng = np.random.default_rng(0)
    q = rng.normal(size=5)
    zb, th, ze, zf, zr = q
    d_f = zb + veh.a * th - zf
    d_r = zb - veh.b * th - zr
    d_m = ze - zb - veh.e * th
    V = 0.5 * (veh.kf * d_f**2 + veh.kr * d_r**2 + veh.km * d_m**2 + veh.ktf * zf**2 + veh.ktr * zr**2)
    assert 0.5 * q @ K @ q == pytest.approx(V, rel=1e-12)


def test_static_axle_loads(veh):
    front, rear = veh.static_axle_loads()
    assert front == pytest.approx(800.5, abs=0.06)
    assert rear == pytest.approx(532.5, abs=0.06)
    assert front / (front + rear) == pytest.approx(0.6005, abs=5e-5)


def test_undamped_natural_frequencies(veh):
    # docs/model/vehicle.md#default-vehicle derived: 1.198, 1.354, 10.33, 12.06, 12.71 Hz
    f = an.undamped_frequencies(veh)
    assert f == pytest.approx([1.198, 1.354, 10.33, 12.06, 12.71], abs=0.006)


def test_damped_modes(veh):
    # docs/model/vehicle.md#default-vehicle derived: 1.216 (0.259), 1.372 (0.276), 10.38 (0.094), 11.82 (0.286), 12.55 (0.216)
    modes = an.damped_modes(veh)
    assert [m[0] for m in modes] == pytest.approx([1.216, 1.372, 10.38, 11.82, 12.55], abs=0.006)
    assert [m[1] for m in modes] == pytest.approx([0.259, 0.276, 0.094, 0.286, 0.216], abs=0.0006)


def test_parameter_variants_frequencies(veh):
    # docs/model/vehicle.md#default-vehicle: hop modes at 0.20 / 0.30 MPa; first mode with springs ×0.75 / ×1.25
    f20 = an.undamped_frequencies(veh.replace(tire_pressure=200e3))
    f30 = an.undamped_frequencies(veh.replace(tire_pressure=300e3))
    assert f20[3:] == pytest.approx([11.11, 11.68], abs=0.006)
    assert f30[3:] == pytest.approx([12.95, 13.67], abs=0.006)
    f075 = an.undamped_frequencies(veh.replace(kf=veh.kf * 0.75, kr=veh.kr * 0.75))
    f125 = an.undamped_frequencies(veh.replace(kf=veh.kf * 1.25, kr=veh.kr * 1.25))
    assert f075[0] == pytest.approx(1.050, abs=6e-4)
    assert f125[0] == pytest.approx(1.323, abs=6e-4)


def test_quarter_car_closed_form():
    # docs/model/verification.md#exact-answers example; closed form, its own Lyapunov solution, and the printed numbers (the spec's closed form
    # evaluated) must agree.
    p = dict(ms=400.0, mu=40.0, ks=20e3, cs=1500.0, kt=200e3, Gd=an.ROAD_CLASSES["C"], v=20.0)
    va, vt = an.quarter_car_closed_form(**p)
    la, lt = an.quarter_car_lyapunov(**p)
    assert la == pytest.approx(va, rel=1e-9)
    assert lt == pytest.approx(vt, rel=1e-9)
    assert math.sqrt(va) == pytest.approx(1.1481, abs=6e-5)
    assert math.sqrt(vt) * 1e3 == pytest.approx(12.175, abs=6e-4)


def test_frequency_route_agrees_with_lyapunov(veh):
    """Cut-off road: the PSD integral and the Lyapunov/Sylvester solution agree to ~1e-6 (both are exact routes)."""
    for v in (60 / 3.6, 5.0, 30.0):
        road = an.Road(kind="cutoff", v=v)
        lyap = an.variance_lyapunov(veh, road)
        freq, err = an.variance_freq(veh, road, return_error=True)
        for name in an.OUTPUT_NAMES:
            assert err[name] < 1e-7, name
            assert freq[name] == pytest.approx(lyap[name], rel=1e-6), (v, name)


def test_frequency_route_converged_band(veh):
    road = an.Road(kind="band")
    fine = an.variance_freq(veh, road, points_per_decade=16000, check=False)
    std = an.variance_freq(veh, road)
    for k in fine:
        assert std[k] == pytest.approx(fine[k], rel=1e-8), k


def test_gridded_wiener_road(veh):
    """The Wiener road on a 1 cm grid: body signals ≈ the continuous cut-off road, wheel signals a little lower
    (sinc² roll-off of the interpolated profile), and the grid → 0 limit is the continuous road."""
    names = ["seat.acceleration", "axle.front.acceleration", "tire.front.load"]
    cont = an.variance_freq(veh, an.Road(kind="cutoff"), names)
    grid = an.variance_freq(veh, an.Road(kind="ar1", dx=0.01), names)
    fine = an.variance_freq(veh, an.Road(kind="ar1", dx=1e-5), names)
    assert grid["seat.acceleration"] == pytest.approx(cont["seat.acceleration"], rel=5e-4)
    assert 0.98 < grid["axle.front.acceleration"] / cont["axle.front.acceleration"] < 0.999
    for n in names:
        assert fine[n] == pytest.approx(cont[n], rel=1e-3)


def test_uncorrelated_wheels_differ(veh):
    # docs/model/verification.md#exact-answers: treating front and rear as uncorrelated is off by several % (checks the coherence term matters)
    road = an.Road(kind="cutoff")
    f = np.logspace(-4, 4, 200001)
    H = an.frequency_response(veh, f, ["seat.acceleration"])["seat.acceleration"]
    G_unc = (np.abs(H[:, 0]) ** 2 + np.abs(H[:, 1]) ** 2) * road.Gq(f)
    G_coh = an.output_psd(veh, road, f, ["seat.acceleration"])["seat.acceleration"]
    ratio = math.sqrt(np.trapezoid(G_unc, f) / np.trapezoid(G_coh, f))
    assert abs(ratio - 1) > 0.02


def test_road_variance():
    road = an.Road(kind="cutoff")
    assert math.sqrt(road.variance()) == pytest.approx(0.0191, abs=5e-5)  # docs/model/road.md: σ = 19.1 mm
    f = np.logspace(-6, 6, 400001)
    assert np.trapezoid(road.Gq(f), f) == pytest.approx(road.variance(), rel=1e-4)
    ar1 = an.Road(kind="ar1", dx=0.01)
    fa = np.logspace(-6, 7, 2000001)
    assert np.trapezoid(ar1.Gq(fa), fa) == pytest.approx(ar1.variance(), rel=1e-4)
    band = an.Road(kind="band")
    lo, hi = band.band_hz()
    fb = np.logspace(math.log10(lo), math.log10(hi), 200001)
    assert np.trapezoid(band.Gq(fb), fb) == pytest.approx(band.variance(), rel=1e-6)


def test_reference_cases_sanity(veh):
    """The spec's derived RMS values for the docs/model/verification.md#exact-answers reference case, as a cross-check of the module (not of the FMU)."""
    cut = an.rms_freq(veh, an.Road(kind="cutoff"))
    band = an.rms_freq(veh, an.Road(kind="band"))
    printed_cut = {"body.heaveAcceleration": 1.2702, "seat.acceleration": 1.2640, "body.pitchAcceleration": 0.8318,
                   "engine.acceleration": 3.175, "axle.front.acceleration": 16.92,
                   "suspension.front.travel": 9.866e-3, "suspension.rear.travel": 9.372e-3,
                   "tire.front.load": 1639, "tire.rear.load": 1668}
    printed_band = {"seat.acceleration": 1.2665, "body.heaveAcceleration": 1.2726, "axle.front.acceleration": 16.150,
                    "axle.rear.acceleration": 19.929, "body.pitchAcceleration": 0.8321,
                    "engine.acceleration": 3.1776, "suspension.front.travel": 9.960e-3,
                    "suspension.rear.travel": 9.440e-3, "tire.front.load": 1584, "tire.rear.load": 1613}
    for k, v in printed_cut.items():
        assert cut[k] == pytest.approx(v, rel=6e-4), k
    for k, v in printed_band.items():
        assert band[k] == pytest.approx(v, rel=6e-4), k


def test_scatter_formula():
    # flat band B of length T: rel std of variance = 1/sqrt(B T); RMS: half
    f = np.linspace(0, 10.0, 10001)
    G = np.ones_like(f)
    assert an.rms_relative_std(f, G, T=100.0) == pytest.approx(0.5 / math.sqrt(1000), rel=1e-6)
    # sampled at the Nyquist rate of the band: same answer; sampled slower: folding raises the scatter
    assert an.rms_relative_std(f, G, T=100.0, dt=0.05) == pytest.approx(0.5 / math.sqrt(1000), rel=1e-3)
    assert an.rms_relative_std(f, G, T=100.0, dt=0.2) > 1.9 * an.rms_relative_std(f, G, T=100.0)


def test_scatter_formula_by_monte_carlo():
    """Gaussian AR(1) records: the observed scatter of the sampled RMS matches the folded formula."""
    rng = np.random.default_rng(1)
    dt, n, reps, fc = 0.01, 20000, 400, 2.0
    phi = math.exp(-2 * math.pi * fc * dt)
    from scipy.signal import lfilter

    e = rng.normal(size=(reps, n)) * math.sqrt(1 - phi**2)

    x0 = rng.normal(size=(reps, 1))  # stationary start
    y, _ = lfilter([1.0], [1.0, -phi], e[:, 1:], axis=1, zi=phi * x0)
    x = np.concatenate([x0, y], axis=1)
    rms = np.sqrt(np.mean(x**2, axis=1))
    observed = np.std(rms) / np.mean(rms)
    # DT AR(1): one-sided PSD on [0, 1/(2dt)]
    f = np.linspace(0, 0.5 / dt, 20001)
    G = 2 * dt * (1 - phi**2) / np.abs(1 - phi * np.exp(-2j * np.pi * f * dt)) ** 2
    predicted = an.rms_relative_std(f, G, T=n * dt, dt=dt)
    assert observed == pytest.approx(predicted, rel=0.15)  # 400 replicates: ~3.5 % std of the std estimate
