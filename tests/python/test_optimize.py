"""`python -m study optimize`: known answers (a 1-D scan, a brute-force Pareto grid), the recommended
design re-simulated with fmpy on unseen seeds, resume, failure isolation, Dask parity and bad options.

Quick profiles: short drives (10–20 s), one operating point where the answer does not need more; the whole file takes
about a minute on 2 cores."""

from __future__ import annotations

import json
import math
import os
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from checks import external_fmu, require_variables  # noqa: E402
from study import cli, modes  # noqa: E402
from study.optimize import build_problem, evaluate_designs, fmu_sha256, optimise  # noqa: E402
from study.optimize_report import ci95, finalise  # noqa: E402
from study.runner import Executor  # noqa: E402

KMH = 1 / 3.6


@pytest.fixture(scope="module")
def fmu(fmu_path):
    return fmu_path


@pytest.fixture(scope="module")
def has_contact(variables):
    """The in-tree FMU must have the contact and stop switches (a missing one fails, naming it); only an external
    FMU given on purpose may lack them, and the tests then check the linear-only branch."""
    switches = ("tire.unilateralContact", "suspension.stops")
    if external_fmu():
        return all(n in variables for n in switches)
    require_variables(variables, *switches)
    return True


def _search(problem, fmu, out, **kw):
    with Executor(fmu, serial=True, progress=False) as ex:
        hist, log = optimise(problem, ex, out, fmu_sha256(fmu), progress=False, log=lambda m: None, **kw)
    return hist, log


def _records(hist):
    return [hist.records[k] for k in hist.order]


# ---------------------------------------------------------------------------------------------------------------------
# known answers
# ---------------------------------------------------------------------------------------------------------------------

def test_single_damper_rate_matches_fine_scan(fmu, model_description, has_contact, tmp_path):
    """Linear model, one speed: the rear damper rate that minimises seat a_w. The optimiser's best design equals the
    minimum of a 1-D scan (step 25 N·s/m over 200 … 2000) within one scan step. Same seed for both: the same
    objective function (common random numbers), so the comparison has no noise."""
    problem = build_problem(model_description, variables=["suspension.rear.damping=200:2000"], speeds="60",
                            objectives=["aw"], constraints=[], linear=True, seeds=(1,), fresh_seeds=(1001,),
                            duration=15.0, pop_size=10, generations=10)
    if has_contact:
        assert problem.fixed == {"tire.unilateralContact": False, "suspension.stops": False}
    step = 25.0
    grid = np.arange(200.0, 2000.0 + step / 2, step)
    with Executor(fmu, serial=True, progress=False) as ex:
        scan = evaluate_designs(problem, ex, [{"suspension.rear.damping": x} for x in grid], problem.seeds, "scan")
    aw = np.array([r["objectives"]["aw"] for r in scan])
    x_scan = grid[int(np.argmin(aw))]
    assert 300 < x_scan < 1900, "the scan's minimum must be interior for this to be a test"
    hist, _ = _search(problem, fmu, tmp_path)
    best = min(_records(hist), key=lambda r: r["objectives"]["aw"])
    assert abs(best["x"][0] - x_scan) <= step, (best["x"][0], x_scan)
    i = int(np.argmin(aw))
    assert best["objectives"]["aw"] <= max(aw[max(i - 1, 0)], aw[min(i + 1, len(aw) - 1)])  # within a step's change


def _front(F):
    """Indices of the non-dominated rows of F (minimisation), by brute force."""
    idx = []
    for i, f in enumerate(F):
        if not any(np.all(g <= f) and np.any(g < f) for g in F):
            idx.append(i)
    return idx


def test_two_variable_pareto_set_matches_brute_force_grid(fmu, model_description, tmp_path):
    """Front × rear damper rate against seat a_w and RMS tyre load / static, one speed. With both fronts
    normalised by the grid front's ranges: no grid design dominates an optimiser Pareto design by more than ε, and
    every grid Pareto design is ε-covered by the optimiser's front (additive ε indicator), ε = the largest objective
    change between neighbouring grid points on the grid front (the grid's own resolution)."""
    v = ["suspension.front.damping=400:5000", "suspension.rear.damping=400:4000"]
    problem = build_problem(model_description, variables=v, speeds="60", constraints=[], linear=True, seeds=(1,),
                            fresh_seeds=(1001,), duration=15.0, pop_size=16, generations=14)
    nx = 13
    g1 = np.linspace(400.0, 5000.0, nx)
    g2 = np.linspace(400.0, 4000.0, nx)
    pts = [(a, b) for a in g1 for b in g2]
    with Executor(fmu, serial=True, progress=False) as ex:
        grid = evaluate_designs(problem, ex, [{"suspension.front.damping": a, "suspension.rear.damping": b}
                                              for a, b in pts], problem.seeds, "grid")
    Fg = np.array([[r["objectives"]["aw"], r["objectives"]["tyre_load"]] for r in grid])
    gf = _front(Fg)
    lo, hi = Fg[gf].min(axis=0), Fg[gf].max(axis=0)
    norm = lambda F: (np.asarray(F) - lo) / (hi - lo)
    Fgn = norm(Fg)
    eps = 0.0
    for i in gf:
        a, b = divmod(i, nx)
        for da, db in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            if 0 <= a + da < nx and 0 <= b + db < nx:
                eps = max(eps, float(np.max(np.abs(Fgn[(a + da) * nx + b + db] - Fgn[i]))))
    assert len(gf) >= 4
    hist, _ = _search(problem, fmu, tmp_path)
    recs = [r for r in _records(hist) if r["ok"]]
    Fo = np.array([[r["objectives"]["aw"], r["objectives"]["tyre_load"]] for r in recs])
    of = _front(Fo)
    Fon = norm(Fo[of])
    # no grid point dominates an optimiser Pareto point by more than eps
    for f in Fon:
        assert not np.any(np.all(Fgn <= f - eps, axis=1)), f
    # every grid Pareto point is within eps of the optimiser's front
    cover = max(min(float(np.max(fo - Fgn[i])) for fo in Fon) for i in gf)
    assert cover <= eps, (cover, eps)


# ---------------------------------------------------------------------------------------------------------------------
# the recommended design on seeds the optimiser never saw, with fmpy
# ---------------------------------------------------------------------------------------------------------------------

def _fmpy_runs(unzipdir, model_description, values, seeds, duration, settle):
    import fmpy

    out = []
    for s in seeds:
        sv = dict(values, **{"road.seed": s, "comfort.startTime": settle, "solver.internalStep": 0.001})
        r = fmpy.simulate_fmu(str(unzipdir), model_description=model_description, fmi_type="CoSimulation",
                              stop_time=duration, output_interval=0.005, start_values=sv, validate=False,
                              output=["comfort.seat.aw", "suspension.front.travel", "suspension.rear.travel"])
        after = r["time"] >= settle - 1e-9
        rms = lambda n: float(np.sqrt(np.mean(np.asarray(r[n], float)[after] ** 2)))
        out.append((float(r["comfort.seat.aw"][-1]),
                    1e3 * max(rms("suspension.front.travel"), rms("suspension.rear.travel"))))
    return np.array(out)


def test_recommended_design_holds_on_unseen_seeds(fmu, model_description, unzipdir, tmp_path):
    """CLI end to end (two points, default objectives, a travel constraint that binds): outputs exist; the
    recommended design re-simulated with fmpy on 6 road seeds the optimiser never saw has a mean a_w that agrees with
    the reported one within the two 95 % intervals combined (the reported one and that of the new seeds), and meets
    the travel constraint within its own interval."""
    out = tmp_path / "opt"
    limit = 11.0
    args = ["optimize", "--out", str(out), "--fmu", str(fmu), "--serial", "--no-progress", "--linear",
            "--var", "suspension.front.damping=1500:6000", "--var", "suspension.rear.damping=800:4500",
            "--var", "tire.pressure=180000:320000", "--speeds", "60,80", "--constraint", f"travel<={limit}",
            "--pop", "12", "--generations", "5", "--seeds", "2", "--fresh-seeds", "6", "--duration", "20",
            "--max-pareto", "6"]
    assert cli.main(args) == 0
    for f in ("pareto.csv", "history.csv", "convergence.csv", "pareto_front.png", "pareto_variables.png",
              "convergence.png", "report.html", "history/evaluations.jsonl"):
        assert (out / f).stat().st_size > 100, f
    import csv

    rows = list(csv.DictReader((out / "pareto.csv").open()))
    rec = [r for r in rows if r["recommended"] == "True"]
    assert len(rec) == 3  # two points and "all points"
    assert len(list(csv.DictReader((out / "history.csv").open()))) == 60
    html = (out / "report.html").read_text(encoding="utf-8")
    assert "Recommendation" in html and "default vehicle" in html
    fixed = {"tire.unilateralContact": False, "suspension.stops": False}
    fixed = {k: v for k, v in fixed.items() if k in {x.name for x in model_description.modelVariables}}
    names = ["suspension.front.damping", "suspension.rear.damping", "tire.pressure"]
    for r in rec[:2]:
        kmh = float(r["operating point"].split(",")[1].split("km/h")[0])
        vals = dict(fixed, **{n: float(r[n]) for n in names}, **{"vehicle.speed": kmh * KMH, "road.class": 3})
        new = _fmpy_runs(unzipdir, model_description, vals, range(5001, 5007), 20.0, 3.0)
        aw_new, hw_new = ci95(new[:, 0])
        aw_rep, hw_rep = float(r["aw"]), float(r["aw ±95%"])
        assert abs(aw_new - aw_rep) <= math.hypot(hw_rep, hw_new), (r["operating point"], aw_new, aw_rep)
        tr_new, tr_hw = ci95(new[:, 1])
        assert tr_new <= limit + tr_hw, (r["operating point"], tr_new)
        assert float(r["travel"]) <= limit


# ---------------------------------------------------------------------------------------------------------------------
# resume, failures, Dask
# ---------------------------------------------------------------------------------------------------------------------

def _small(md, **kw):
    base = dict(variables=["suspension.front.damping=1500:6000", "tire.pressure=180000:320000"], speeds="60",
                constraints=[], seeds=(1,), fresh_seeds=(1001, 1002), duration=8.0, pop_size=6, generations=3)
    base.update(kw)
    return build_problem(md, **base)


def test_resume_after_a_kill_gives_the_uninterrupted_history(fmu, model_description, tmp_path):
    """A history cut in the middle of generation 2 (and with a half-written last line) continues to exactly the
    designs and figures of an uninterrupted run; a second call replays everything and runs no FMU."""
    p = _small(model_description)
    full, _ = _search(p, fmu, tmp_path / "full")
    ev = tmp_path / "full" / "history" / "evaluations.jsonl"
    lines = ev.read_text().splitlines()
    assert len(lines) == 18
    cut = tmp_path / "cut"
    (cut / "history").mkdir(parents=True)
    (cut / "history" / "config.json").write_text((tmp_path / "full" / "history" / "config.json").read_text())
    (cut / "history" / "evaluations.jsonl").write_text("\n".join(lines[:8]) + "\n" + lines[8][:40])
    resumed, _ = _search(p, fmu, cut)
    strip = lambda recs: [{k: v for k, v in r.items() if k not in ("wall", "id")} for r in recs]
    assert strip(_records(resumed)) == strip(_records(full))
    assert len({r["id"] for r in _records(resumed)}) == 18

    class NoRuns(Executor):
        def map(self, specs, **kw):
            assert not list(specs), "a replay must not run the FMU"
            return []

    with NoRuns(fmu, serial=True, progress=False) as ex:
        again, _ = optimise(p, ex, cut, fmu_sha256(fmu), progress=False, log=lambda m: None)
    assert strip(_records(again)) == strip(_records(full))
    # other options on the same folder: refused, nothing changed
    with pytest.raises(SystemExit, match="other .*pop_size"):
        cli.main(["optimize", "--out", str(cut), "--fmu", str(fmu), "--serial", "--no-progress", "--pop", "8",
                  "--var", "suspension.front.damping=1500:6000", "--var", "tire.pressure=180000:320000",
                  "--speeds", "60", "--no-constraints", "--seeds", "1", "--duration", "8", "--generations", "3"])


def test_failed_runs_are_recorded_and_the_search_goes_on(fmu, model_description, tmp_path):
    """road.maxFrequency below road.minFrequency (0.011) is rejected by the FMU: those designs are recorded with the
    FMU's sentence, told to NSGA-II as infeasible, and the others run and form the front."""
    p = _small(model_description, variables=["road.maxFrequency=0.002:0.5"], objectives=["aw"], generations=3)
    hist, _ = _search(p, fmu, tmp_path)
    recs = _records(hist)
    bad = [r for r in recs if not r["ok"]]
    good = [r for r in recs if r["ok"]]
    assert bad and good and len(recs) == 18
    for r in bad:
        assert r["x"][0] <= 0.011 and "road.minFrequency" in r["error"]
    assert all(r["x"][0] > 0.011 for r in good)
    with Executor(fmu, serial=True, progress=False) as ex:
        done = finalise(p, ex, hist, [], tmp_path, cap=5)
    assert done["failed"] and done["recommended"] is not None
    assert "Failed designs" in done["report"].read_text(encoding="utf-8")


def test_local_cluster_gives_the_serial_history_bit_for_bit(fmu, model_description, tmp_path):
    p = _small(model_description, generations=2)
    serial, _ = _search(p, fmu, tmp_path / "s")
    env = {"PYTHONPATH": os.pathsep.join([str(ROOT)] + [x for x in os.environ.get("PYTHONPATH", "").split(os.pathsep)
                                                         if x])}
    from distributed import LocalCluster

    with LocalCluster(n_workers=2, processes=True, host="127.0.0.1", threads_per_worker=1, dashboard_address=None,
                      env=env) as cluster:
        with Executor(fmu, scheduler=cluster.scheduler_address, progress=False) as ex:
            dist, _ = optimise(p, ex, tmp_path / "d", fmu_sha256(fmu), progress=False, log=lambda m: None)
    strip = lambda recs: sorted(json.dumps({k: v for k, v in r.items() if k not in ("wall", "id")}, sort_keys=True)
                                for r in recs)
    assert strip(_records(dist)) == strip(_records(serial))


# ---------------------------------------------------------------------------------------------------------------------
# bad options: one line naming the problem, nothing written
# ---------------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("extra, words", [
    (["--var", "suspension.front.dampning=1000:4000"], ["suspension.front.dampning", "no variable"]),
    (["--var", "suspension.front.damping=4000:4000"], ["suspension.front.damping", "empty bounds"]),
    (["--var", "suspension.front.damping=5000:1000"], ["suspension.front.damping", "empty bounds"]),
    (["--var", "suspension.front.damping=-100:4000"], ["suspension.front.damping", "outside the FMU's range"]),
    (["--var", "solver.internalStep=0.0005:0.5"], ["solver.internalStep", "outside the FMU's range", "0.1"]),
    (["--var", "seat.acceleration=0:1"], ["seat.acceleration", "not a parameter"]),
    (["--var", "road.seed=1:5"], ["road.seed", "Integer"]),
    (["--var", "suspension.front.damping"], ["NAME=LOWER:UPPER"]),
    (["--objectives", "aw,comfort"], ["comfort", "unknown metric"]),
    (["--constraint", "travel<20"], ["travel<20", "METRIC<=LIMIT"]),
    (["--classes", "Q"], ["'Q'", "road class"]),
])
def test_bad_options_give_one_line_and_write_nothing(fmu, tmp_path, extra, words):
    out = tmp_path / "never"
    with pytest.raises(SystemExit) as e:
        cli.main(["optimize", "--out", str(out), "--fmu", str(fmu), "--serial", "--no-progress"] + extra)
    msg = str(e.value.code)
    assert "\n" not in msg and msg.startswith("optimize: ")
    for w in words:
        assert w in msg, (w, msg)
    assert not out.exists()


def test_damper_curve_variables_take_their_default_bounds(model_description, variables):
    """A damper-curve parameter (docs/model/dampers.md) may be named without bounds and gets CURVE_BOUNDS, inside the FMU's
    range; explicit bounds still win; any other parameter still needs its bounds."""
    from study.optimize import CURVE_BOUNDS
    require_variables(variables, "suspension.front.reboundRatio", "suspension.rear.kneeVelocity")
    p = build_problem(model_description, variables=["suspension.front.reboundRatio",
                                                    "suspension.rear.kneeVelocity=0.05:0.2"])
    got = {v.name: (v.lower, v.upper) for v in p.variables}
    assert got == {"suspension.front.reboundRatio": CURVE_BOUNDS["suspension.front.reboundRatio"],
                   "suspension.rear.kneeVelocity": (0.05, 0.2)}
    assert all(0 < lo < hi for lo, hi in CURVE_BOUNDS.values())


def test_missing_contact_outputs_are_named(fmu, model_description, has_contact, tmp_path):
    """Without the contact outputs the default airborne and stop constraints are left out with a note, and asking
    for one explicitly is a one-line error; with them, they are in the problem."""
    p = build_problem(model_description)
    names = [m for m, _ in p.constraints]
    if has_contact:
        assert names == ["travel", "stop_contacts", "airborne"] and not p.notes
    else:
        assert names == ["travel"] and any("airborne" in n for n in p.notes)
        with pytest.raises(SystemExit, match="tire.front.airborneTime"):
            cli.main(["optimize", "--out", str(tmp_path / "x"), "--fmu", str(fmu), "--constraint", "airborne<=0.1"])
        assert not (tmp_path / "x").exists()


def test_static_axle_loads_match_the_fmu(simulate):
    """The tyre-load objective divides by the static axle load computed in Python: it must be the FMU's split."""
    vals = {"body.mass": 900.0, "engine.mass": 200.0, "geometry.engineMount": 1.0, "axle.front.mass": 70.0}
    r = simulate(start_values=vals, output=["vehicle.frontAxleLoadShare"], stop_time=0.01)
    f, rear = modes.static_axle_loads(vals)
    assert float(r["vehicle.frontAxleLoadShare"][-1]) == pytest.approx(f / (f + rear), rel=1e-12)


def test_contact_metrics_agree_with_a_direct_fmpy_run(fmu, model_description, unzipdir, has_contact):
    """With tyre contact and stops: airborne % and stop contacts per minute of one design on a rough road (class E,
    80 km/h) equal the FMU's own outputs of the same drive run directly through fmpy."""
    names = {v.name for v in model_description.modelVariables}
    need = ("tire.front.airborneTime", "tire.rear.airborneTime", "suspension.stopContactCount", "tire.liftOffCount")
    require_variables(names, "tire.unilateralContact", "suspension.stops", *need)
    import fmpy

    p = build_problem(model_description, variables=["suspension.front.damping=1000:6000"], classes="E",
                      speeds="80", objectives=["aw", "airborne"], constraints=["stop_contacts<=0", "liftoffs<=0"],
                      seeds=(3,), fresh_seeds=(1001,), duration=10.0)
    with Executor(fmu, serial=True, progress=False) as ex:
        rec = evaluate_designs(p, ex, [{"suspension.front.damping": 1200.0}], p.seeds, "c")[0]
    assert rec["ok"], rec["error"]
    sv = {"suspension.front.damping": 1200.0, "road.class": 5, "vehicle.speed": 80 * KMH, "road.seed": 3,
          "comfort.startTime": 3.0}
    r = fmpy.simulate_fmu(str(unzipdir), model_description=model_description, stop_time=10.0, output_interval=0.02,
                          start_values=sv, output=list(need), validate=False)
    air = 100 * (r["tire.front.airborneTime"][-1] + r["tire.rear.airborneTime"][-1]) / 10.0
    assert rec["objectives"]["airborne"] == pytest.approx(air, rel=1e-12, abs=1e-12)
    assert rec["constraints"]["stop_contacts"] == pytest.approx(6.0 * r["suspension.stopContactCount"][-1])
    assert rec["constraints"]["liftoffs"] == pytest.approx(6.0 * r["tire.liftOffCount"][-1])
    assert air > 0, "class E at 80 km/h with soft front dampers lifts a wheel within 10 s"
