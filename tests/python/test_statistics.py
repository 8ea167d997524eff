"""docs/model/verification.md#exact-answers reference case against the exact answers of `analytic.py`, with bounds from the statistics of a finite
record.

Bound: |RMS_measured / RMS_exact − 1| ≤ 4 σ + 0.0005, where σ is the relative standard deviation of an RMS estimate
of a Gaussian process with the output's PSD over the record length (Bendat & Piersol, PSD folded for the 10 ms
sampling: `analytic.rms_relative_std`), and 0.0005 allows for the discretisation bias of docs/model/discretisation.md (first-order hold
at 1 ms: ≤ 0.04 %). The default Spectral road (random phase, fixed amplitudes) scatters less than a Gaussian process
of the same PSD, so for it the bound is conservative; the Wiener road is Gaussian and the bound applies directly.
Sampled RMS of a stationary signal is unbiased whatever the sampling interval, so 10 ms output keeps the runs fast.
The FMU starts at static equilibrium; the start transient (a few tenths of a second of body-mode decay) is kept.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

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
             "suspension.front.travel": 9.960e-3, "suspension.rear.travel": 9.440e-3}
SPEC_CUTOFF = {"seat.acceleration": 1.2640, "body.heaveAcceleration": 1.2702, "axle.front.acceleration": 16.92,
               "suspension.front.travel": 9.866e-3, "suspension.rear.travel": 9.372e-3}

# The exact answers are for the linear model (docs/model/verification.md#exact-answers): tyre contact and stops off.
BASE = {"tire.unilateralContact": False, "suspension.stops": False,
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


def test_reference_case_spectral_hard_band(simulate):
    """Default Spectral generator: hard band 0.011–2.83 cycle/m, Gq = Gd n0² v / f² inside."""
    road = an.Road(kind="band", v=V, n_min=0.011, n_max=2.83)
    _check(simulate, {**BASE, "road.generator": 1}, road, SPEC_BAND, "Spectral, class C, 60 km/h")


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
