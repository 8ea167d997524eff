"""The `study` package: analysis exactness, a_w against the FMU, the studies end to end, Dask parity and
failure isolation, the measured-record comparison. Short simulated durations; whole file well under 90 s on 2 cores."""

from __future__ import annotations

import base64
import html.parser
import math
import os
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from checks import lacking  # noqa: E402
from study import analysis as an  # noqa: E402
from study import cli, modes  # noqa: E402
from study.measured import Record, load_record  # noqa: E402
from study.runner import Executor, RunSpec, run_one  # noqa: E402
from study.studies import Settings, parse_param, speed_sweep_study, sweep_study  # noqa: E402

WK_TABLE = [31.2, 48.6, 79.0, 121, 182, 263, 352, 418, 459, 477, 482, 484, 494, 531, 631, 804, 967, 1039, 1054,
            1036, 988, 902, 768, 636, 513, 405, 314, 246, 186, 132, 88.7, 54.0, 28.5, 15.2, 7.90, 3.98, 1.95]
NOMINAL = [x * 10.0 ** d for d in range(-1, 3) for x in (1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8)][:37]


# ---------------------------------------------------------------------------------------------------------------------
# analysis
# ---------------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("k, amp", [(512, 1.7), (25, 0.3), (1500, 2.0)])
def test_sine_psd_frequency_and_power_exact(k, amp):
    """A sine on a Welch bin: the PSD's maximum is at its frequency and Σ PSD·Δf = A²/2 within 1e-9."""
    fs, n = 200.0, 4096
    f0 = k * fs / n  # 25 Hz for k = 512
    t = np.arange(10 * n) / fs
    x = amp * np.cos(2 * np.pi * f0 * t + 0.3)
    f, g = an.welch_psd(x, fs, nperseg=n, overlap=0.5)
    assert an.main_peak(f, g, fmin=0.0)[0] == f0
    assert abs(an.psd_power(f, g) - amp ** 2 / 2) < 1e-9


def test_wk_analog_meets_standard_table():
    g = an.wk_gain(np.array(NOMINAL)) * 1000
    assert np.max(np.abs(20 * np.log10(g / np.array(WK_TABLE)))) < 0.1


def test_wk_digital_within_0p1_db_to_80hz():
    assert an.wk_digital_error_db(an.WEIGHTING_RATE) < 0.1
    # a sine through the time-domain path: a_w = |Wk(f)|·A/√2
    fs, f0, amp = 200.0, 6.25, 1.0
    x = amp * np.sin(2 * np.pi * f0 * np.arange(int(40 * fs)) / fs)
    assert an.aw_time(x, fs, settle=10.0) == pytest.approx(an.wk_gain(f0) * amp / math.sqrt(2), rel=2e-3)


def test_modes_match_the_spec():
    np.testing.assert_allclose(modes.undamped_frequencies(), [1.198, 1.354, 10.33, 12.06, 12.71], atol=6e-3)


# ---------------------------------------------------------------------------------------------------------------------
# the FMU through the study's runner
# ---------------------------------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def fmu(fmu_path):
    return fmu_path


def test_aw_from_psd_path_equals_fmu_aw(fmu):
    """Welch + analog Wk gain on the seat acceleration = the FMU's comfort.seat.aw within 2 % (same run)."""
    spec = RunSpec.make("aw", {"road.seed": 7}, duration=60.0, interval=0.005, settle=3.0)
    r = run_one(spec, fmu)
    assert r["ok"], r["error"]
    t = r["series"]["time"]
    x = r["series"]["seat.acceleration"][t >= 3.0 - 1e-9]
    f, g = an.welch_psd(x, 200.0, nperseg=4096)
    aw_fmu = r["summary"]["comfort.seat.aw"]
    assert an.aw_psd(f, g) == pytest.approx(aw_fmu, rel=0.02)
    # and the time-domain Python Wk (resampled to 2 kHz) agrees much closer
    assert an.aw_time(r["series"]["seat.acceleration"], 200.0, settle=3.0) == pytest.approx(aw_fmu, rel=5e-3)


def test_failing_run_reports_fmu_message(fmu):
    r = run_one(RunSpec.make("bad", {"body.mass": -1.0}, duration=2.0), fmu)
    assert not r["ok"]
    assert "body.mass" in r["error"] and "-1" in r["error"]
    assert any("body.mass" in m for _, _, m in r["log"])


def test_parse_param_types(model_description):
    assert parse_param("road.class=C,F", model_description) == ("road.class", [3, 6])
    assert parse_param("road.seed=1,2", model_description) == ("road.seed", [1, 2])
    assert parse_param("vehicle.speed=13.9,16.7", model_description) == ("vehicle.speed", [13.9, 16.7])


# ---------------------------------------------------------------------------------------------------------------------
# every study end to end (CLI, serial), reports parse and reference existing images
# ---------------------------------------------------------------------------------------------------------------------

class _Refs(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.srcs, self.hrefs, self.tags = [], [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self.tags.append(tag)
        if tag == "img":
            self.srcs.append(a.get("src", ""))
        if tag == "a":
            self.hrefs.append(a.get("href", ""))


def _check_report(path: Path, min_images: int):
    assert path.is_file(), path
    p = _Refs()
    p.feed(path.read_text(encoding="utf-8"))
    p.close()
    assert "html" in p.tags and "table" in p.tags
    assert len(p.srcs) >= min_images
    for s in p.srcs:
        assert s.startswith("data:image/png;base64,")
        assert base64.b64decode(s.split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n"
    pngs = [h for h in p.hrefs if h.endswith(".png")]
    assert len(pngs) >= min_images
    for h in pngs:
        assert (path.parent / h).is_file(), h
    return p


def test_all_studies_end_to_end(fmu, tmp_path):
    out = tmp_path / "out"
    rc = cli.main(["all", "--out", str(out), "--fmu", str(fmu), "--serial", "--duration", "12", "--seeds", "1",
                   "--monte-carlo", "2", "--no-progress"])
    assert rc == 0
    _check_report(out / "psd" / "report.html", 2)
    _check_report(out / "parametric" / "report.html", 5)
    _check_report(out / "speed-sweep" / "report.html", 2)
    _check_report(out / "sweep" / "report.html", 1)
    _check_report(out / "pave" / "report.html", 4)
    idx = _Refs()
    index_html = (out / "index.html").read_text(encoding="utf-8")
    idx.feed(index_html)
    for h in idx.hrefs:
        assert (out / h).is_file()
    # an actionable summary: a thumbnail per study, the trend verdicts, headline figures
    assert len([s for s in idx.srcs if s.startswith("data:image/png;base64,")]) == 5
    assert "of 12</b> reproduced" in index_html and "of 6</b> places" in index_html
    assert "Default vehicle, class C, 60 km/h: seat a_w" in index_html and "against the record" in index_html
    assert "Pavé: the Belgian block" in index_html and "left track, TandemCam: seat a_w" in index_html
    assert "left track, PointContact: seat a_w" in index_html
    for name in ("psd/psd_peaks.csv", "psd/psd_spectra.csv", "parametric/parametric_table.csv",
                 "parametric/parametric_trends.csv", "speed-sweep/speed_sweep.csv", "sweep/sweep_points.csv",
                 "sweep/sweep_runs.csv"):
        assert (out / name).stat().st_size > 100, name
    peaks = (out / "psd" / "psd_peaks.csv").read_text()
    for place in ("driver-seat base", "front axle", "rear axle", "engine", "body CG"):
        assert place in peaks
    trends = (out / "parametric" / "parametric_trends.csv").read_text()
    assert "faster: more acceleration" in trends and "more damping: lower main resonance peak" in trends


# ---------------------------------------------------------------------------------------------------------------------
# Dask: same numbers as serial, bit for bit; a failing run does not abort the others
# ---------------------------------------------------------------------------------------------------------------------

def _strip(runs):
    return [{k: v for k, v in r.items() if k not in ("wall_s",)} for r in runs]


def test_dask_local_cluster_bitwise_and_failure_isolation(fmu, tmp_path):
    from distributed import LocalCluster

    st = Settings(duration=10.0)
    params = [("body.mass", [-1.0, 1013.0]), ("suspension.front.stiffness", [30000.0, 60000.0])]
    specs = [RunSpec.make(f"p{i}", {"road.seed": i, "suspension.front.damping": 3000.0 + 100 * i}, duration=10.0)
             for i in range(1, 5)]
    with Executor(fmu, serial=True, progress=False) as ex:
        serial = sweep_study(ex, tmp_path / "serial", st, params, monte_carlo=2)
        serial_runs = ex.map(specs)
    env = {"PYTHONPATH": os.pathsep.join([str(ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep)
                                                         if p])}
    with LocalCluster(n_workers=2, processes=True, host="127.0.0.1", threads_per_worker=1, dashboard_address=None,
                      env=env) as cluster:
        with Executor(fmu, scheduler=cluster.scheduler_address, progress=False) as ex:
            dist = sweep_study(ex, tmp_path / "dask", st, params, monte_carlo=2)
            dist_runs = ex.map(specs)
    # the failing points are reported with the FMU's message, the others ran
    runs = dist["runs"]
    bad = [r for r in runs if not r["ok"]]
    good = [r for r in runs if r["ok"]]
    assert len(bad) == 4 and len(good) == 4
    for r in bad:
        assert r["body.mass"] == -1.0
        assert "body.mass = -1 is invalid" in r["error"]
    assert all(r["aw"] > 0 for r in good)
    assert "body.mass = -1 is invalid" in (tmp_path / "dask" / "report.html").read_text(encoding="utf-8")
    # bit for bit: summaries and series
    assert _strip(serial["runs"]) == _strip(dist["runs"])
    assert serial["points"] == dist["points"]
    workers = {r["worker"] for r in dist_runs}
    for a, b in zip(serial_runs, dist_runs):
        assert a["summary"] == b["summary"]
        for k in a["series"]:
            assert np.array_equal(a["series"][k], b["series"][k]), k
    assert all(w != serial_runs[0]["worker"] for w in workers)  # really ran elsewhere


# ---------------------------------------------------------------------------------------------------------------------
# measured-record comparison
# ---------------------------------------------------------------------------------------------------------------------

def test_measured_comparison_reproduces_known_difference(fmu, tmp_path):
    """A record equal to the simulated one × 1.05 gives (1 − 1.05)/1.05 = −4.76 %; at another sampling rate too."""
    st = Settings(duration=20.0, seeds=1)
    base = {"road.class": 9, "road.roughness": 10000e-6, "road.generator": 2, "vehicle.speed": 20 / 3.6,
            "road.seed": 1}
    r = run_one(RunSpec.make("m", base, duration=20.0, interval=0.005, settle=st.settle), fmu)
    r4 = run_one(RunSpec.make("m4", base, duration=20.0, interval=0.004, settle=st.settle), fmu)
    assert r["ok"] and r4["ok"]
    csv = tmp_path / "rec.csv"
    with csv.open("w") as fh:
        fh.write("# synthetic: simulated x 1.05\ntime,acceleration\n")
        for t, a in zip(r["series"]["time"], 1.05 * r["series"]["seat.acceleration"]):
            fh.write(f"{float(t)!r},{float(a)!r}\n")
    rec = load_record(csv)
    assert rec.fs == pytest.approx(200.0)
    rec250 = Record(t=r4["series"]["time"], a=1.05 * r4["series"]["seat.acceleration"], fs=250.0, source="250 Hz")
    with Executor(fmu, serial=True, progress=False) as ex:
        out = speed_sweep_study(ex, tmp_path / "a", st, measured={20: csv}, speeds=(20,))
        out250 = speed_sweep_study(ex, tmp_path / "b", st, measured={20: rec250}, speeds=(20,))
    expected = 100 * (1 - 1.05) / 1.05
    assert out["rows"][0]["difference %"] == pytest.approx(expected, abs=1e-9)
    assert round(out["rows"][0]["difference %"], 2) == -4.76
    assert out250["rows"][0]["difference %"] == pytest.approx(expected, abs=0.3)


# ---------------------------------------------------------------------------------------------------------------------
# parametric table: airborne time per level, levels with lift-off marked
# ---------------------------------------------------------------------------------------------------------------------

def test_parametric_table_marks_lift_off_and_reports_airborne_time(fmu, model_description, tmp_path):
    """Each level says in how many runs a tyre left the road and marks its figures (†). With the contact model
    the airborne times are reported and agree with the marks: a marked level has airborne time and lift-offs, an
    unmarked one none."""
    from study.studies import parametric_study

    with Executor(fmu, serial=True, progress=False) as ex:
        d = parametric_study(ex, tmp_path, Settings(duration=12.0, seeds=2), road_class=4)
    names = {v.name for v in model_description.modelVariables}
    html_text = (tmp_path / "report.html").read_text(encoding="utf-8")
    for r in d["table"]:
        n_lift = int(r["runs with lift-off"].split(" of ")[0])
        assert ("†" in r["level shown"]) == (n_lift > 0)
    assert any("†" in r["level shown"] for r in d["table"]), "class D at 60 km/h lifts a tyre off in 12 s"
    assert "runs with lift-off" in html_text
    if "tire.front.airborneTime" not in names:
        assert all(r["airborne F, s"] is None for r in d["table"])
        assert "no tyre contact model" in html_text
        lacking("the FMU has no tire.front.airborneTime (marks checked, airborne times not)")
    for r in d["table"]:
        air = r["airborne F, s"] + r["airborne R, s"]
        n_lift = int(r["runs with lift-off"].split(" of ")[0])
        assert 0 <= air < 12.0
        assert (air > 0) == (n_lift > 0) == (r["lift-offs per run"] > 0), r
