"""ISO 2631-1 comfort outputs of the FMU (docs/model/comfort.md, docs/model/verification.md#exact-answers; the `comfort.*` variables) against exact answers.

Expected values come from `analytic.py`: the weightings Wk/We written from the spec's formulas (Hh·Hl·Ht·Hs,
p = j2πf; checked against the standard's table here), the model's frequency response to the engine force, and the
variance integral of |W(f)|² G_y(f) with the coherent front/rear road PSD (cut-off road also by Lyapunov).

What the FMU does (model description, docs/variables.md): the comfort figures are taken from the weighted signals
sampled at the internal grid t0 + n h (h = solver.internalStep = 1 ms), counting the grid points t ≥
comfort.startTime; a_w = RMS of those samples, running RMS over the last τ = 1 s (linear), MTVV = largest running
RMS, VDV = (Σ a⁴ h)^¼, crest factor = peak / a_w, overall a_v = √(a_w² + (0.4 a_w,pitch)²), reaction from a_v.

Sine tests put comfort.startTime just after a whole number of seconds (10.0005 s: the first counted grid sample is
10.001 s) and stop at 20 s: exactly N = 10000 samples over 10 s, a whole number of periods for every tested
frequency, after ~18 time constants of the slowest pole (Wk high-pass 0.4 Hz, decay 1.78 s⁻¹). Sampled sums of cos²
and cos⁴ over whole periods are then exact (2fh, 4fh not integers), so a_w = A_w/√2 and VDV = A_w (3T/8)^¼ hold for
the samples themselves, and the only tolerance left is the sampled peak: the grid misses the crest by at most half
a step, |phase error| ≤ π f h, so √2 cos(π f h) ≤ crest factor ≤ √2.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
import scipy.stats

import analytic as an
from slave import instantiate_slave

H = 0.001  # solver.internalStep (default): the comfort sampling grid
V = 60 / 3.6
T_REF = 600.0
DT_REF = 0.01
N_SIGMA = 4.0
BIAS_ALLOWANCE = 0.0005  # docs/model/discretisation.md: first-order hold at 1 ms, ≤ 0.04 % in body/seat signals

SPEC_PRINTED = {"band": 1.0788, "cutoff": 1.0778}  # docs/model/verification.md#exact-answers seat a_w, sanity print only

COMFORT = ["comfort.seat.weightedAcceleration", "comfort.seat.runningRms", "comfort.seat.aw", "comfort.seat.mtvv",
           "comfort.seat.vdv", "comfort.seat.crestFactor", "comfort.pitch.aw", "comfort.overall"]
SINE_FREQS = [2.0, 4.0, 8.0, 16.0, 31.5, 60.0]
SINE_SETTLE = 10.0
SINE_T = 10.0
SINE_AW = 0.5  # m/s², weighted seat level the engine unbalance is chosen for

REACTION_NAMES = ["NotUncomfortable", "ALittleUncomfortable", "FairlyUncomfortable", "Uncomfortable",
                  "VeryUncomfortable", "ExtremelyUncomfortable"]
# Comfort scale of docs/model/comfort.md; the overlapping bands are split at the geometric means of their overlaps.
_OVERLAPS = [(0.5, 0.63), (0.8, 1.0), (1.25, 1.6), (2.0, 2.5)]
THRESHOLDS = [0.315] + [math.sqrt(lo * hi) for lo, hi in _OVERLAPS]

VEH = an.Vehicle()


def _rel(a, b):
    return abs(a / b - 1.0)


def _engine_sine_start(f, unbalance, start_time):
    return {"road.generator": 4, "engine.order": 1, "engine.speed": 60.0 * f, "engine.unbalance": unbalance,
            "comfort.startTime": start_time}


def _make(unzipdir, model_description, start_values, inputs=None, name="comfort"):
    s = instantiate_slave(unzipdir, model_description, name=name, logging=True)
    s.initialize(start_values, inputs=inputs)
    return s


def _warnings(s):
    return [(c, m) for st, c, m in s.messages if st >= 1]


# --------------------------------------------------------------------------------------------------------------------
# The analytic weightings themselves (they are the yardstick of everything below)
# --------------------------------------------------------------------------------------------------------------------


def test_analytic_weightings_match_standard_table():
    """analytic.py's Wk and Wd (spec formulas) meet the standard's table within 0.1 dB at all 37 nominal
    frequencies; the second-order-section state space reproduces the direct product formula."""
    f = np.array(an.ISO2631_NOMINAL_HZ)
    for name, table in an.ISO2631_TABLE.items():
        db = 20 * np.log10(an.weighting_gain(an.WEIGHTINGS[name], f) * 1000 / np.array(table))
        assert np.max(np.abs(db)) < 0.1, f"{name}: worst {np.max(np.abs(db)):.3f} dB"
    for w in (an.WK, an.WE):
        A, B, C, D = an.weighting_state_space(w)
        ff = np.logspace(-1, 2.5, 50)
        Hss = np.array([(C @ np.linalg.solve(2j * np.pi * x * np.eye(len(A)) - A, B) + D)[0, 0] for x in ff])
        np.testing.assert_allclose(Hss, an.weighting_response(w, ff), rtol=1e-9)


def test_analytic_aw_two_routes():
    """Cut-off road: frequency-domain integral and Lyapunov route (weighting filters as states) agree to 1e-7."""
    road = an.Road(kind="cutoff", v=V, n_c=0.011)
    fd = an.comfort_aw_freq(VEH, road)
    td = an.comfort_aw_lyapunov(VEH, road)
    for n in fd:
        assert _rel(fd[n], td[n]) < 1e-7, (n, fd[n], td[n])


# --------------------------------------------------------------------------------------------------------------------
# 1. Engine-only sine
# --------------------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("f", SINE_FREQS)
def test_engine_sine(unzipdir, model_description, f):
    """Road off (External, height 0), engine order 1 at 60 f rpm: a_w, VDV, crest factor of a pure sine."""
    amp1 = an.engine_sine_amplitudes(VEH, f, 1.0)
    U = SINE_AW / float(amp1["seat_weighted"][0])
    expect = an.engine_sine_amplitudes(VEH, f, U)
    A_seat, A_w = float(expect["seat"][0]), float(expect["seat_weighted"][0])
    A_pitch_w = float(expect["pitch_weighted"][0])
    n_per = f * SINE_T
    assert abs(n_per - round(n_per)) < 1e-9, "record must hold a whole number of periods"

    s = _make(unzipdir, model_description, _engine_sine_start(f, U, SINE_SETTLE + H / 2),
              inputs={"road.heightInput": 0.0})
    try:
        s.step(SINE_SETTLE)
        names = ["seat.acceleration", "comfort.seat.weightedAcceleration"] + COMFORT[2:]
        t, y = s.run([H] * int(round(SINE_T / H)), names)
        warns = _warnings(s)
    finally:
        s.free()
    col = {n: y[:, i] for i, n in enumerate(names)}
    t_s, a_s = t[1:], col["seat.acceleration"][1:]  # the 10000 counted grid samples (10.001 … 20 s)
    assert len(t_s) == int(round(SINE_T / H))
    # amplitude of seat.acceleration by projection on cos/sin over whole periods (exact for sampled sinusoids)
    c, sn = np.cos(2 * np.pi * f * t_s), np.sin(2 * np.pi * f * t_s)
    A_meas = 2 / len(t_s) * math.hypot(a_s @ c, a_s @ sn)
    resid = a_s - (2 / len(t_s)) * ((a_s @ c) * c + (a_s @ sn) * sn)
    wk = float(an.weighting_gain(an.WK, f)[0])
    aw, mtvv, vdv, cf = (col[n][-1] for n in ("comfort.seat.aw", "comfort.seat.mtvv", "comfort.seat.vdv",
                                               "comfort.seat.crestFactor"))
    aw_expect = A_seat * wk / math.sqrt(2)
    vdv_expect = A_w * (3 * SINE_T / 8) ** 0.25
    cf_lo = math.sqrt(2) * math.cos(math.pi * f * H)
    pitch_expect = A_pitch_w / math.sqrt(2)
    print(f"\n{f:5.1f} Hz U={U:.4g}: seat amp measured {A_meas:.6g} model {A_seat:.6g} ({A_meas / A_seat - 1:+.2e});"
          f" a_w {aw:.6g} vs {aw_expect:.6g} ({aw / aw_expect - 1:+.2e}); VDV {vdv:.6g} vs {vdv_expect:.6g}"
          f" ({vdv / vdv_expect - 1:+.2e}); CF {cf:.6f} in [{cf_lo:.6f}, {math.sqrt(2):.6f}];"
          f" pitch a_w {col['comfort.pitch.aw'][-1]:.6g} vs {pitch_expect:.6g}; MTVV/a_w {mtvv / aw:.6f}")

    # Counted after the transients have died out, over whole periods: each figure is exact up to rounding
    # (measured 2e-13 to 1e-12), so 1e-9 leaves room for rounding, not for a filter constant 0.1 % off.
    exact = 1e-9
    assert np.max(np.abs(resid)) < 1e-6 * A_seat, "seat acceleration is not a pure sine at f (transient left?)"
    assert _rel(A_meas, A_seat) < exact, f"seat amplitude {A_meas} vs model {A_seat}"
    assert _rel(aw, aw_expect) < exact, f"a_w {aw} vs A·Wk/√2 = {aw_expect}"
    assert _rel(aw, A_meas * wk / math.sqrt(2)) < exact
    assert _rel(vdv, vdv_expect) < exact, f"VDV {vdv} vs A_w (3T/8)^¼ = {vdv_expect}"
    assert cf_lo * (1 - exact) <= cf <= math.sqrt(2) * (1 + exact), f"crest factor {cf}"
    assert _rel(col["comfort.pitch.aw"][-1], pitch_expect) < exact
    assert _rel(col["comfort.overall"][-1], math.hypot(aw, 0.4 * col["comfort.pitch.aw"][-1])) < 1e-12
    # A whole number of periods per 1 s window: the running RMS of the steady sine is flat at a_w.
    if abs(f - round(f)) < 1e-9:
        assert _rel(mtvv, aw) < exact
    assert not warns, f"engine sine logged warnings: {warns}"


# --------------------------------------------------------------------------------------------------------------------
# 2. + 7. Reference case (docs/model/verification.md#exact-answers), 600 s
# --------------------------------------------------------------------------------------------------------------------

# The exact answers are for the linear model (docs/model/verification.md#exact-answers): tyre contact and stops off,
# and the point-contact tyre (its road input is the road itself).
REF_BASE = {"engine.unbalance": 0.0, "vehicle.speed": V, "road.class": 3, "road.minFrequency": 0.011,
            "road.maxFrequency": 2.83, "solver.internalStep": H, "tire.unilateralContact": False,
            "suspension.stops": False, "tire.enveloping": 1}
REF_CASES = {
    "band": ({**REF_BASE, "road.generator": 1}, an.Road(kind="band", v=V, n_min=0.011, n_max=2.83)),
    "cutoff": ({**REF_BASE, "road.generator": 3, "road.cutoffFrequency": 0.011},
               an.Road(kind="cutoff", v=V, n_c=0.011)),
}
REF_NAMES = COMFORT[1:]


@pytest.fixture(scope="module")
def reference_runs(unzipdir, model_description):
    """Both 600 s reference runs, 10 ms communication steps, every communication point recorded, logger captured."""
    runs = {}
    for key, (start, _) in REF_CASES.items():
        s = _make(unzipdir, model_description, start, name=f"ref-{key}")
        try:
            t, y = s.run([DT_REF] * int(round(T_REF / DT_REF)), REF_NAMES)
            runs[key] = {"t": t, **{n: y[:, i] for i, n in enumerate(REF_NAMES)}, "messages": list(s.messages),
                         "reaction": s.get("comfort.reaction")}
        finally:
            s.free()
    return runs


# The Spectral road (fixed line amplitudes, random phases, windowed segments) is not a Gaussian record: its bound is
# its own spread, measured in the test over the default road and these seeds (each one 600 s step).
SPECTRAL_SEEDS = tuple(range(21, 36))
# Two-sided 1e-4 quantile of Student's t for the sample of 1 + len(SPECTRAL_SEEDS) roads.
T_QUANTILE = float(scipy.stats.t.ppf(1 - 0.5e-4, len(SPECTRAL_SEEDS)))


@pytest.fixture(scope="module")
def spectral_aw_over_seeds(unzipdir, model_description):
    """{name: [final a_w on road.seed = s for s in SPECTRAL_SEEDS]} of the band case."""
    start, _ = REF_CASES["band"]
    out = {"comfort.seat.aw": [], "comfort.pitch.aw": []}
    for seed in SPECTRAL_SEEDS:
        s = _make(unzipdir, model_description, {**start, "road.seed": seed}, name=f"band-{seed}")
        try:
            s.step(T_REF)
            for n in out:
                out[n].append(s.get(n))
        finally:
            s.free()
    return out


def _bound(key, n, sigma, spectral_aw_over_seeds, exact, got):
    """(bound on one record's relative deviation, bound on the mean's, mean deviation, description)."""
    if key != "band":  # the Wiener road is Gaussian: the Gaussian-process σ applies directly
        return N_SIGMA * sigma + BIAS_ALLOWANCE, None, None, f"4σ Gaussian, σ {sigma:.3%}"
    dev = np.array([got, *spectral_aw_over_seeds[n]]) / exact - 1
    spread = float(np.std(dev, ddof=1))
    return (T_QUANTILE * spread + BIAS_ALLOWANCE, T_QUANTILE * spread / math.sqrt(len(dev)) + BIAS_ALLOWANCE,
            float(np.mean(dev)), f"spread over {len(dev)} roads {spread:.3%} (Gaussian σ {sigma:.3%})")


@pytest.mark.parametrize("key", ["band", "cutoff"])
def test_reference_aw(reference_runs, spectral_aw_over_seeds, key):
    """Seat a_w (Wk) and pitch a_w (We) at 600 s against the analytic value. Wiener road: within 4σ (+ first-order
    hold allowance), σ = the relative std of an RMS estimate of a Gaussian record of 600 s sampled at the 1 ms
    comfort grid with the weighted PSD. Spectral road: the record within the t quantile of the 16 roads' own spread,
    and their mean within the same quantile of its standard error (measured ±0.65 % seat, ±1.4 % pitch: a 1 %
    systematic error of the seat a_w fails, which the Gaussian 4σ bound of ±2.9 % let through)."""
    r = reference_runs[key]
    road = REF_CASES[key][1]
    expect = an.expected_comfort_aw_and_sigma(VEH, road, T=T_REF, dt=H)
    lines, failures = [f"{key}: (spec prints seat a_w {SPEC_PRINTED[key]})"], []
    if key == "cutoff":
        ar1 = an.comfort_aw_freq(VEH, an.Road(kind="ar1", v=V, n_c=0.011, dx=0.01))
        lines.append(f"  (FMU's AR(1) 1 cm realisation: seat {ar1['comfort.seat.aw']:.6g},"
                     f" pitch {ar1['comfort.pitch.aw']:.6g})")
    for n in ("comfort.seat.aw", "comfort.pitch.aw"):
        exact, sigma = expect[n]
        got = float(r[n][-1])
        dev = got / exact - 1
        bound, mean_bound, mean_dev, how = _bound(key, n, sigma, spectral_aw_over_seeds, exact, got)
        lines.append(f"  {n}: FMU {got:.6g}  analytic {exact:.6g}  dev {dev:+.3%}  bound ±{bound:.3%} ({how})")
        if abs(dev) > bound:
            failures.append(f"{key} {n}: {got:.6g} vs {exact:.6g}, {dev:+.3%} outside ±{bound:.3%}")
        if mean_bound is not None:
            lines.append(f"    mean over the roads: dev {mean_dev:+.3%}  bound ±{mean_bound:.3%}")
            if abs(mean_dev) > mean_bound:
                failures.append(f"{key} {n}: mean over the roads {mean_dev:+.3%} outside ±{mean_bound:.3%}")
    print("\n" + "\n".join(lines))
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("key", ["band", "cutoff"])
def test_reference_overall_and_reaction(reference_runs, key):
    """comfort.overall = √(a_w² + (0.4 a_w,pitch)²) at every point (1e-12), and comfort.reaction matches it."""
    r = reference_runs[key]
    av = np.hypot(r["comfort.seat.aw"], an.PITCH_K * r["comfort.pitch.aw"])
    got = r["comfort.overall"]
    assert np.all(np.abs(got - av) <= 1e-12 * np.maximum(av, 1e-300)), np.max(np.abs(got - av) / np.maximum(av, 1e-300))
    expect_reaction = 1 + int(np.searchsorted(THRESHOLDS, got[-1], side="right"))
    assert r["reaction"] == expect_reaction, (got[-1], r["reaction"])


@pytest.mark.parametrize("key", ["band", "cutoff"])
def test_reference_mtvv_monotone(reference_runs, key):
    """MTVV never decreases and is at least every running RMS sampled at the communication points."""
    r = reference_runs[key]
    m, rr = r["comfort.seat.mtvv"], r["comfort.seat.runningRms"]
    assert np.all(np.diff(m) >= 0)
    assert np.all(m >= rr * (1 - 1e-12))


ADVISORIES = {
    "mtvv": ("MTVV/a_w", 1.5),
    "vdv": ("VDV/(a_w", 1.75),
    "crest": ("crest factor", 9.0),
}


@pytest.mark.parametrize("key", ["band", "cutoff"])
def test_reference_advisories(reference_runs, key):
    """Each ISO 2631-1 advisory is logged (logStatusWarning, fmi2Warning) at most once, exactly when the ratio of
    the outputs first exceeds its limit at a communication point once 1 s of record exists, and never otherwise."""
    r = reference_runs[key]
    t, aw = r["t"], r["comfort.seat.aw"]
    ok = (t >= 1.0 - 1e-9) & (aw > 0)
    ratios = {
        "mtvv": r["comfort.seat.mtvv"] / np.where(aw > 0, aw, 1),
        "vdv": r["comfort.seat.vdv"] / (np.where(aw > 0, aw, 1) * np.maximum(t, 1e-300) ** 0.25),
        "crest": r["comfort.seat.crestFactor"],
    }
    msgs = [(st, c, m) for st, c, m in r["messages"] if "advisory" in m.lower()]
    for st, c, m in msgs:
        assert st == 1 and c == "logStatusWarning", (st, c, m)
        kinds = [k for k, (needle, _) in ADVISORIES.items() if needle.lower() in m.lower()]
        assert len(kinds) == 1, f"advisory message not attributable to one criterion: {m}"
    lines = [f"{key}: final MTVV/a_w {ratios['mtvv'][-1]:.4f}, VDV/(a_w T^¼) {ratios['vdv'][-1]:.4f},"
             f" crest {ratios['crest'][-1]:.3f}"]
    for kind, (needle, limit) in ADVISORIES.items():
        logged = [m for _, _, m in msgs if needle.lower() in m.lower()]
        assert len(logged) <= 1, f"{kind} advisory logged {len(logged)} times: {logged}"
        above = ok & (ratios[kind] > limit)
        if not logged:
            assert not np.any(above), f"{kind} ratio exceeded {limit} (max {np.max(ratios[kind][ok]):.4f}) unlogged"
            continue
        tm = float(re.search(r"t = ([0-9.eE+-]+) s", logged[0]).group(1))
        i = int(np.argmin(np.abs(t - tm)))
        assert abs(t[i] - tm) < 1e-6, f"advisory time {tm} is not a communication point"
        lines.append(f"  {kind} advisory at t = {tm} s, ratio there {ratios[kind][i]:.4f}")
        assert ratios[kind][i] > limit, f"{kind} advisory at t = {tm} s but ratio {ratios[kind][i]:.6f} ≤ {limit}"
        assert not np.any(above[:i]), f"{kind} advisory late: ratio above {limit} from t = {t[above][0]} s"
    print("\n" + "\n".join(lines))


# --------------------------------------------------------------------------------------------------------------------
# 3. Comfort reaction boundaries
# --------------------------------------------------------------------------------------------------------------------


def test_reaction_enumeration_in_xml(model_description, variables):
    v = variables["comfort.reaction"]
    assert v.causality == "output" and v.type == "Enumeration"
    items = [(it.name, int(it.value)) for it in v.declaredType.items]
    assert items == [(n, i + 1) for i, n in enumerate(REACTION_NAMES)], items
    assert THRESHOLDS == pytest.approx([0.315, 0.5612, 0.8944, 1.4142, 2.2361], abs=5e-5)


REACTION_F = 8.0
REACTION_MARGIN = 0.005  # a_v 0.5 % below / above each threshold


@pytest.mark.parametrize("threshold", THRESHOLDS)
def test_reaction_boundaries(unzipdir, model_description, threshold):
    """Engine-only 8 Hz sine, unbalance chosen from the linear model so that a_v = threshold × (1 ∓ 0.5 %)."""
    amp = an.engine_sine_amplitudes(VEH, REACTION_F, 1.0)
    av_per_U = math.hypot(float(amp["seat_weighted"][0]), an.PITCH_K * float(amp["pitch_weighted"][0])) / math.sqrt(2)
    level = THRESHOLDS.index(threshold) + 2  # reaction just above the threshold
    for factor, expect in ((1 - REACTION_MARGIN, level - 1), (1 + REACTION_MARGIN, level)):
        U = threshold * factor / av_per_U
        s = _make(unzipdir, model_description, _engine_sine_start(REACTION_F, U, SINE_SETTLE + H / 2),
                  inputs={"road.heightInput": 0.0})
        try:
            s.step(SINE_SETTLE)
            s.step(2.0)  # 16 whole periods counted
            av, reaction = s.get("comfort.overall"), s.get("comfort.reaction")
        finally:
            s.free()
        assert _rel(av, threshold * factor) < 1e-4, f"a_v {av} vs planned {threshold * factor}"
        assert reaction == expect, f"a_v = {av:.5f} (threshold {threshold:.4f}): reaction {reaction}, expected {expect}"


# --------------------------------------------------------------------------------------------------------------------
# 4. comfort.startTime
# --------------------------------------------------------------------------------------------------------------------


def _grid_run(unzipdir, model_description, start_values, T):
    s = _make(unzipdir, model_description, start_values, name="grid")
    try:
        t, y = s.run([H] * int(round(T / H)), COMFORT)
    finally:
        s.free()
    return t, {n: y[:, i] for i, n in enumerate(COMFORT)}


def test_start_time(unzipdir, model_description):
    """startTime = 5 s: a_w (and VDV, crest factor) at 8 s are those of the weighted samples at the grid points
    t ≥ 5 s; nothing is counted before; the figures differ from the startTime = 0 run."""
    T = 8.0
    t, c5 = _grid_run(unzipdir, model_description, {"comfort.startTime": 5.0}, T)
    _, c0 = _grid_run(unzipdir, model_description, {"comfort.startTime": 0.0}, T)
    np.testing.assert_array_equal(c5["comfort.seat.weightedAcceleration"], c0["comfort.seat.weightedAcceleration"])
    w = c5["comfort.seat.weightedAcceleration"]
    sel = t >= 5.0 - 1e-9
    ws = w[sel]
    assert len(ws) == 3001
    aw5 = math.sqrt(np.mean(ws**2))
    assert _rel(c5["comfort.seat.aw"][-1], aw5) < 1e-12, (c5["comfort.seat.aw"][-1], aw5)
    assert _rel(c5["comfort.seat.vdv"][-1], (np.sum(ws**4) * H) ** 0.25) < 1e-12
    assert _rel(c5["comfort.seat.crestFactor"][-1], np.max(np.abs(ws)) / aw5) < 1e-12
    before = t < 5.0 - 1e-9
    assert np.all(c5["comfort.seat.aw"][before] == 0) and np.all(c5["comfort.seat.mtvv"][before] == 0)
    w0 = w[1:]  # grid samples 0.001 … 8 s (the start point t0 is not a step's end and is not counted)
    assert _rel(c0["comfort.seat.aw"][-1], math.sqrt(np.mean(w0**2))) < 1e-12
    print(f"\na_w(8 s): startTime 5 → {c5['comfort.seat.aw'][-1]:.6g},"
          f" startTime 0 → {c0['comfort.seat.aw'][-1]:.6g}")
    assert _rel(c5["comfort.seat.aw"][-1], c0["comfort.seat.aw"][-1]) > 1e-3


# --------------------------------------------------------------------------------------------------------------------
# 5. Independence of the communication step
# --------------------------------------------------------------------------------------------------------------------


def test_communication_step_independence(unzipdir, model_description):
    """1 ms, 10 ms, 7.3 ms and a random sequence (0.1–25 ms, off-grid points) give the same a_w, MTVV, VDV at the
    shared times k·0.73 s within 1e-9 relative (the figures see the same grid samples)."""
    period, K = 0.73, 10
    rng = np.random.default_rng(7)
    rand_pts = []
    for k in range(K):
        pts = np.sort(rng.uniform(k * period, (k + 1) * period, 60))
        rand_pts += list(pts) + [(k + 1) * period]
    schedules = {
        "1 ms": [i * 0.001 for i in range(1, 7301)],
        "10 ms": [i * 0.01 for i in range(1, 731)],
        "7.3 ms": [i * 0.0073 for i in range(1, 1001)],
        "random": rand_pts,
    }
    names = ["comfort.seat.aw", "comfort.seat.mtvv", "comfort.seat.vdv"]
    shared = [(k + 1) * period for k in range(K)]
    got = {}
    for label, pts in schedules.items():
        s = _make(unzipdir, model_description, {}, name=f"step-{label}")
        try:
            vals, prev = {}, 0.0
            for tp in pts:
                s.fmu.doStep(currentCommunicationPoint=prev, communicationStepSize=tp - prev)
                prev = tp
                s.time = tp
                for ts in shared:
                    if abs(tp - ts) < 1e-9:
                        vals[ts] = s.reals(names)
            got[label] = np.array([vals[ts] for ts in shared])
        finally:
            s.free()
    ref = got["1 ms"]
    worst = 0.0
    for label, arr in got.items():
        rel = np.max(np.abs(arr / ref - 1))
        worst = max(worst, rel)
        assert rel < 1e-9, f"{label}: max relative difference {rel:.3e} against 1 ms"
    print(f"\nworst relative difference over schedules: {worst:.2e}")


# --------------------------------------------------------------------------------------------------------------------
# 6. Running RMS and MTVV
# --------------------------------------------------------------------------------------------------------------------


def test_running_rms_and_mtvv(unzipdir, model_description):
    """At 1 ms outputs (every grid point): running RMS = RMS of the last 1000 weighted samples (linear window of
    1 s) at several times; MTVV = running maximum of the running RMS within 1e-12."""
    T = 6.0
    t, c = _grid_run(unzipdir, model_description, {}, T)
    w, rr, m = c["comfort.seat.weightedAcceleration"], c["comfort.seat.runningRms"], c["comfort.seat.mtvv"]
    n = int(round(1.0 / H))
    for ts in (1.0, 1.5, 2.345, 4.0, 6.0):
        i = int(round(ts / H))
        assert abs(t[i] - ts) < 1e-9
        window = w[i - n + 1:i + 1]  # grid samples in (t − 1 s, t]
        assert len(window) == n
        expect = math.sqrt(np.mean(window**2))
        assert _rel(rr[i], expect) < 1e-9, f"t = {ts}: running RMS {rr[i]} vs {expect}"
    cummax = np.maximum.accumulate(rr[1:])
    assert np.all(m[1:] >= rr[1:] * (1 - 1e-12))
    np.testing.assert_allclose(m[1:], cummax, rtol=1e-12, atol=0)
