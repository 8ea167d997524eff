"""The reference case against the exact answers of `analytic.py`, with bounds from the statistics of a finite
record.

Wiener road (Gaussian): |RMS_measured / RMS_exact − 1| ≤ 4 σ + 0.0005, where σ is the relative standard deviation of
an RMS estimate of a Gaussian process with the output's PSD over the record length (Bendat & Piersol, PSD folded for
the 10 ms sampling: `analytic.rms_relative_std`), and 0.0005 allows for the discretisation bias of the first-order
hold at 1 ms, docs/model/discretisation.md (≤ 0.04 %). The default Spectral road (random phase, fixed amplitudes, windowed segments) is not a
Gaussian process, so its bound is its own spread, measured over several roads (seeds).
Sampled RMS of a stationary signal is unbiased whatever the sampling interval, so 10 ms output keeps the runs fast.
The FMU starts at static equilibrium; the start transient (a few tenths of a second of body-mode decay) is kept.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
import scipy.stats

import analytic as an
from checks import rms

T = 600.0
DT = 0.01
V = 60 / 3.6
SIGNALS = ["seat.acceleration", "body.heaveAcceleration", "body.pitchAcceleration", "engine.acceleration",
           "axle.front.acceleration", "axle.rear.acceleration", "suspension.front.travel", "suspension.rear.travel",
           "tire.front.load", "tire.rear.load"]
BIAS_ALLOWANCE = 0.0005
N_SIGMA = 4.0

# docs/model/verification.md#exact-answers printed values, for a sanity print only (never the expected value).
SPEC_BAND = {"seat.acceleration": 1.2665, "body.heaveAcceleration": 1.2726, "axle.front.acceleration": 16.150,
             "suspension.front.travel": 9.962e-3, "suspension.rear.travel": 9.441e-3}
SPEC_CUTOFF = {"seat.acceleration": 1.2640, "body.heaveAcceleration": 1.2702, "axle.front.acceleration": 16.92,
               "suspension.front.travel": 9.866e-3, "suspension.rear.travel": 9.372e-3}

# The exact answers are for the linear model (docs/model/verification.md#exact-answers): tyre contact and stops off,
# and the point-contact tyre (its road input is the road itself).
BASE = {"tire.unilateralContact": False, "suspension.stops": False, "tire.enveloping": 1,
        "engine.unbalance": 0.0, "vehicle.speed": V, "road.class": 3, "solver.internalStep": 0.001,
        "road.minFrequency": 0.011, "road.maxFrequency": 2.83}


def _check(simulate, start_values, road, spec_values, label):
    t0 = time.perf_counter()
    res = simulate(start_values, output=SIGNALS + ["vehicle.distance"], stop_time=T, output_interval=DT)
    wall = time.perf_counter() - t0
    assert res["time"][-1] == pytest.approx(T)
    assert res["vehicle.distance"][-1] == pytest.approx(V * T, rel=1e-9)
    veh = an.Vehicle()
    expect = an.expected_rms_and_sigma(veh, road, SIGNALS, T=T, dt=DT)
    lines, failures = [f"{label}: {T:.0f} s in {wall:.1f} s wall"], []
    for n in SIGNALS:
        exact, sigma = expect[n]
        got = rms(res[n])
        dev = got / exact - 1
        bound = N_SIGMA * sigma + BIAS_ALLOWANCE
        spec = f" (spec {spec_values[n]:.5g})" if n in spec_values else ""
        lines.append(f"  {n:26s} measured {got:.5g}  exact {exact:.5g}{spec}  dev {dev:+.3%}  bound ±{bound:.3%}"
                     f"  (σ {sigma:.3%})")
        if abs(dev) > bound:
            failures.append(f"{n}: measured {got:.6g}, exact {exact:.6g}, deviation {dev:+.3%} > ±{bound:.3%}")
    print("\n".join(lines))
    assert not failures, "\n".join(failures)


# The Spectral road (fixed line amplitudes, random phases, windowed segments) is not a Gaussian process: its bound is
# its own spread, measured in the test over the default road and these seeds.
SPECTRAL_SEEDS = tuple(range(21, 36))
# Two-sided 1e-4 quantile of Student's t for the sample of 1 + len(SPECTRAL_SEEDS) roads.
T_QUANTILE = float(scipy.stats.t.ppf(1 - 0.5e-4, len(SPECTRAL_SEEDS)))


def test_reference_case_spectral_hard_band(simulate):
    """Default Spectral generator: hard band 0.011–2.83 cycle/m, Gq = Gd n0² v / f² inside. The default road's RMS
    within the t quantile of the spread over 16 roads (+ first-order hold allowance), and the mean over the 16 within
    the same quantile of its standard error, a bound about a quarter of one record's."""
    road = an.Road(kind="band", v=V, n_min=0.011, n_max=2.83)
    start = {**BASE, "road.generator": 1}
    expect = an.expected_rms_and_sigma(an.Vehicle(), road, SIGNALS, T=T, dt=DT)
    ratios = {n: [] for n in SIGNALS}
    for seed in (None, *SPECTRAL_SEEDS):
        res = simulate(start if seed is None else {**start, "road.seed": seed}, output=SIGNALS, stop_time=T,
                       output_interval=DT)
        for n in SIGNALS:
            ratios[n].append(rms(res[n]) / expect[n][0])
    lines = [f"Spectral, class C, 60 km/h, default road and seeds {SPECTRAL_SEEDS[0]}…{SPECTRAL_SEEDS[-1]}:"]
    failures = []
    for n in SIGNALS:
        dev = np.array(ratios[n]) - 1
        spread = float(np.std(dev, ddof=1))
        bound = T_QUANTILE * spread + BIAS_ALLOWANCE
        mean_bound = T_QUANTILE * spread / np.sqrt(len(dev)) + BIAS_ALLOWANCE
        spec = f" (spec {SPEC_BAND[n]:.5g})" if n in SPEC_BAND else ""
        lines.append(f"  {n:26s} default road {dev[0]:+.3%} bound ±{bound:.3%}; mean {np.mean(dev):+.3%}"
                     f" bound ±{mean_bound:.3%}; spread {spread:.3%} (Gaussian σ {expect[n][1]:.3%}){spec}")
        if abs(dev[0]) > bound:
            failures.append(f"{n}: default road {dev[0]:+.3%} > ±{bound:.3%}")
        if abs(np.mean(dev)) > mean_bound:
            failures.append(f"{n}: mean over the roads {np.mean(dev):+.3%} > ±{mean_bound:.3%}")
    print("\n".join(lines))
    assert not failures, "\n".join(failures)


# The FMU's Wiener road: AR(1) on a 1 cm distance grid, linear in between (src/ride/road/wiener.rs, WIENER_DX).
# Not an FMU variable; if it changes there, change it here. Against the continuous cut-off road it lowers the axle
# acceleration RMS by 0.40 % and the tyre loads by 0.31 % (body signals 0.01 %), a bias the statistics need not hide.
WIENER_DX = 0.01


def test_reference_case_wiener_cutoff(simulate):
    """Wiener generator with cut-off 0.011 cycle/m: Gq = Gd n0² v / (f² + (n_c v)²), as realised on the FMU's
    distance grid (continuous cut-off values printed by the spec for comparison)."""
    road = an.Road(kind="ar1", v=V, n_c=0.011, dx=WIENER_DX)
    _check(simulate, {**BASE, "road.generator": 3, "road.cutoffFrequency": 0.011}, road, SPEC_CUTOFF,
           "Wiener n_c = 0.011, class C, 60 km/h")


def test_wiener_mean_over_seeds(simulate):
    """Eight independent Wiener roads (seeds 11…18): the mean of the eight RMS ratios is within 4σ/√8 (+ bias
    allowance) of 1 — a sharper check for a systematic error than one record."""
    road = an.Road(kind="ar1", v=V, n_c=0.011, dx=WIENER_DX)
    expect = an.expected_rms_and_sigma(an.Vehicle(), road, SIGNALS, T=T, dt=DT)
    seeds = range(11, 19)
    ratios = {n: [] for n in SIGNALS}
    for seed in seeds:
        res = simulate({**BASE, "road.generator": 3, "road.cutoffFrequency": 0.011, "road.seed": seed},
                       output=SIGNALS, stop_time=T, output_interval=DT)
        for n in SIGNALS:
            ratios[n].append(rms(res[n]) / expect[n][0])
    failures, lines = [], [f"Wiener, {len(seeds)} seeds, mean RMS ratio − 1:"]
    for n in SIGNALS:
        dev = float(np.mean(ratios[n])) - 1
        bound = N_SIGMA * expect[n][1] / np.sqrt(len(seeds)) + BIAS_ALLOWANCE
        lines.append(f"  {n:26s} {dev:+.3%}  bound ±{bound:.3%}  (spread of single runs {np.std(ratios[n]):.3%},"
                     f" σ predicted {expect[n][1]:.3%})")
        if abs(dev) > bound:
            failures.append(f"{n}: mean deviation {dev:+.3%} > ±{bound:.3%}")
    print("\n".join(lines))
    assert not failures, "\n".join(failures)
