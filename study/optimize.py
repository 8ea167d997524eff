"""Assessment module: find the suspension and tyre pressure that trade ride comfort against road holding
and rattle space, by NSGA-II (pymoo) over FMU runs on Dask.

A *design* is one value per design variable (any Real FMU parameter, with bounds). It is evaluated at every
operating point (road class × speed × generator) on the same road seeds (common random numbers: every design drives
the same roads, so differences between designs are not road noise and the objectives are smooth in the design).
Per operating point a metric is the mean over the seeds; an objective is the mean over the operating points, a
constraint the worst (largest) operating point. A failed FMU run fails its design: it is recorded with the FMU's
message and told to the optimiser as infeasible, and the search goes on.

Resume: every finished design is appended to DIR/history/evaluations.jsonl at once. NSGA-II with a fixed seed asks
the same designs again when it is told the same answers, so a second run with the same options replays the recorded
designs from the file (no FMU run) and continues where the first one stopped (more --generations continue further).
"""

from __future__ import annotations

import hashlib
import json
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from . import modes
from .runner import RunSpec

KMH = 1 / 3.6
CLASSES = "ABCDEFGH"
GENERATORS = {"spectral": 1, "harmonic": 2, "wiener": 3}
OP_OWNED = ("vehicle.speed", "road.class", "road.generator", "road.seed")  # set by the operating point and the seed
LINEAR_MODEL = {"tire.unilateralContact": False, "suspension.stops": False}


class OptionError(ValueError):
    """A bad option: the message is one line naming the problem."""


# ---------------------------------------------------------------------------------------------------------------------
# metrics: what an objective or a constraint can be
# ---------------------------------------------------------------------------------------------------------------------

def _worse(s, a, b):
    return max(s[a], s[b])


@dataclass(frozen=True)
class Metric:
    name: str
    label: str
    unit: str
    needs: tuple  # FMU outputs the metric is computed from
    final: tuple = ()  # of those, the ones read at the end of the run (not as RMS)

    def value(self, summary: dict, values: dict, duration: float) -> float:
        s = summary
        if self.name == "aw":
            return s["comfort.seat.aw"]
        if self.name == "vdv":
            return s["comfort.seat.vdv"]
        if self.name == "overall":
            return s["comfort.overall"]
        if self.name == "pitch_aw":
            return s["comfort.pitch.aw"]
        if self.name == "tyre_load":
            front, rear = modes.static_axle_loads(values)
            return max(s["rms:tire.front.load"] / front, s["rms:tire.rear.load"] / rear)
        if self.name == "travel":
            return 1e3 * _worse(s, "rms:suspension.front.travel", "rms:suspension.rear.travel")
        if self.name == "airborne":
            return 100.0 * (s["tire.front.airborneTime"] + s["tire.rear.airborneTime"]) / duration
        if self.name == "stop_contacts":
            return s["suspension.stopContactCount"] * 60.0 / duration
        if self.name == "liftoffs":
            return s["tire.liftOffCount"] * 60.0 / duration
        raise KeyError(self.name)


METRICS = {m.name: m for m in [
    Metric("aw", "seat a_w (ISO 2631-1 Wk)", "m/s²", ("comfort.seat.aw",)),
    Metric("vdv", "seat VDV", "m/s^1.75", ("comfort.seat.vdv",)),
    Metric("overall", "overall a_v (seat + pitch)", "m/s²", ("comfort.overall",)),
    Metric("pitch_aw", "pitch a_w (We)", "rad/s²", ("comfort.pitch.aw",)),
    Metric("tyre_load", "RMS dynamic tyre load / static (worse axle)", "1", ("tire.front.load", "tire.rear.load")),
    Metric("travel", "suspension travel RMS (worse axle)", "mm", ("suspension.front.travel", "suspension.rear.travel")),
    Metric("airborne", "airborne time, both tyres, % of the drive", "%",
           ("tire.front.airborneTime", "tire.rear.airborneTime"),
           ("tire.front.airborneTime", "tire.rear.airborneTime")),
    Metric("stop_contacts", "suspension stop contacts per minute", "1/min", ("suspension.stopContactCount",),
           ("suspension.stopContactCount",)),
    Metric("liftoffs", "tyre lift-offs per minute", "1/min", ("tire.liftOffCount",), ("tire.liftOffCount",)),
]}
RUN_OUTPUTS = ("suspension.front.travel", "suspension.rear.travel", "tire.front.load", "tire.rear.load")

# ---------------------------------------------------------------------------------------------------------------------
# the problem
# ---------------------------------------------------------------------------------------------------------------------

DEFAULT_VARIABLES = [  # name, lower, upper (defaults of the FMU inside: 45000, 36000, 3400, 2500, 250000)
    ("suspension.front.stiffness", 25000.0, 70000.0),
    ("suspension.rear.stiffness", 20000.0, 56000.0),
    ("suspension.front.damping", 1500.0, 6000.0),
    ("suspension.rear.damping", 1000.0, 4500.0),
    ("tire.pressure", 180000.0, 320000.0),
]
# Bounds a damper-curve variable takes when --var names it without any (docs/model/dampers.md; FMU defaults r = 1, vk = 0.1,
# h = 1): rebound from linear to 3.5× compression, the knee over the usual valving range, digressive to linear.
CURVE_BOUNDS = {f"suspension.{a}.{p}": b for a in ("front", "rear") for p, b in
                (("reboundRatio", (1.0, 3.5)), ("kneeVelocity", (0.03, 0.3)), ("highSpeedRatio", (0.2, 1.0)))}
DEFAULT_OBJECTIVES = ("aw", "tyre_load")
# travel RMS 20 mm leaves 4 σ to the 80 mm bump stop; no stop contact; tyres off the road at most 0.1 % of the time
DEFAULT_CONSTRAINTS = (("travel", 20.0), ("stop_contacts", 0.0), ("airborne", 0.1))


@dataclass(frozen=True)
class Variable:
    name: str
    lower: float
    upper: float
    default: float | None = None  # the FMU's start value


@dataclass(frozen=True)
class OperatingPoint:
    road_class: int  # 1 … 8 (A … H)
    speed_kmh: float
    generator: int = 1

    @property
    def label(self) -> str:
        gen = next(k for k, v in GENERATORS.items() if v == self.generator).capitalize()
        return f"class {CLASSES[self.road_class - 1]}, {self.speed_kmh:g} km/h" + (
            f", {gen}" if self.generator != 1 else "")

    def values(self) -> dict:
        return {"road.class": self.road_class, "vehicle.speed": self.speed_kmh * KMH, "road.generator": self.generator}


@dataclass
class Problem:
    variables: list
    points: list
    objectives: tuple
    constraints: tuple  # ((metric, limit), ...): metric ≤ limit at every operating point
    fixed: dict = field(default_factory=dict)
    seeds: tuple = (1, 2)  # common random numbers: the same roads for every design
    fresh_seeds: tuple = tuple(range(1001, 1009))  # for the final re-evaluation, never seen by the optimiser
    duration: float = 40.0
    settle: float = 3.0
    # only for an FMU without run statistics: each run is otherwise one fmi2DoStep, every figure the FMU's own at 1 ms
    interval: float = 0.02
    pop_size: int = 24
    generations: int = 30
    algorithm_seed: int = 1
    notes: list = field(default_factory=list)  # what was adapted to the FMU (said in the report)

    @property
    def metrics(self) -> list:
        return list(dict.fromkeys(list(self.objectives) + [c for c, _ in self.constraints]))

    def identity(self, fmu_sha256: str) -> dict:
        """Everything the recorded evaluations depend on (resume refuses a history made with other values)."""
        d = {"fmu_sha256": fmu_sha256, "variables": [[v.name, v.lower, v.upper] for v in self.variables],
             "points": [asdict(p) for p in self.points], "objectives": list(self.objectives),
             "constraints": [list(c) for c in self.constraints], "fixed": sorted(self.fixed.items()),
             "seeds": list(self.seeds), "duration": self.duration, "settle": self.settle,
             "interval": self.interval, "pop_size": self.pop_size, "algorithm_seed": self.algorithm_seed}
        return json.loads(json.dumps(d))

    # runs of one design
    def specs(self, tag: str, x: dict, seeds, prefix="opt") -> list:
        need = [METRICS[m] for m in self.metrics]
        final = tuple(dict.fromkeys(n for m in need for n in m.final))
        out = []
        for pi, p in enumerate(self.points):
            for s in seeds:
                vals = dict(self.fixed, **p.values(), **x, **{"road.seed": int(s)})
                out.append(RunSpec.make(f"{prefix}-{tag}-p{pi}-s{s}", vals, meta={"point": pi, "seed": int(s)},
                                        duration=self.duration, interval=self.interval, settle=self.settle,
                                        outputs=RUN_OUTPUTS, keep_series=False, final=final))
        return out

    def metric_table(self, specs, results) -> dict:
        """{metric: array[point, seed]} of one design's runs (all ok)."""
        npts = len(self.points)
        seeds = sorted({sp.tags["seed"] for sp in specs})
        out = {m: np.full((npts, len(seeds)), np.nan) for m in self.metrics}
        for sp, r in zip(specs, results):
            i, j = sp.tags["point"], seeds.index(sp.tags["seed"])
            for m in self.metrics:
                out[m][i, j] = METRICS[m].value(r["summary"], sp.values, self.duration)
        return out

    def aggregate(self, table: dict) -> tuple[dict, dict]:
        """Per-point means over seeds, and the design's objectives (mean over points) and constraints (worst)."""
        per_point = {m: np.nanmean(v, axis=1) for m, v in table.items()}
        obj = {m: float(np.mean(per_point[m])) for m in self.objectives}
        con = {m: float(np.max(per_point[m])) for m, _ in self.constraints}
        return per_point, obj, con


def fmu_variables(md) -> dict:
    return {v.name: v for v in md.modelVariables}


def _float(text, what):
    try:
        v = float(text)
    except ValueError:
        raise OptionError(f"{what}: {text!r} is not a number") from None
    if not math.isfinite(v):
        raise OptionError(f"{what}: {text!r} is not a finite number")
    return v


def parse_variable(text: str, fmuvars: dict) -> Variable:
    """'NAME=LO:HI' → Variable, checked against the model description (exists, Real parameter, within min/max);
    a damper-curve parameter may come as NAME alone, with its CURVE_BOUNDS."""
    if text.strip() in CURVE_BOUNDS:
        lo, hi = CURVE_BOUNDS[text.strip()]
        text = f"{text.strip()}={lo!r}:{hi!r}"
    if "=" not in text or ":" not in text.split("=", 1)[1]:
        raise OptionError(f"--var {text!r}: expected NAME=LOWER:UPPER")
    name, b = (s.strip() for s in text.split("=", 1))
    lo_s, hi_s = b.split(":", 1)
    v = fmuvars.get(name)
    if v is None:
        raise OptionError(f"--var {name}: the FMU has no variable of that name")
    if v.causality != "parameter":
        raise OptionError(f"--var {name}: not a parameter of the FMU (causality {v.causality})")
    if v.type != "Real":
        raise OptionError(f"--var {name}: a {v.type} parameter; only Real parameters can be design variables")
    if name in OP_OWNED:
        raise OptionError(f"--var {name}: set by the operating points and seeds; use --speeds/--classes instead")
    lo, hi = _float(lo_s, f"--var {name} lower bound"), _float(hi_s, f"--var {name} upper bound")
    if not lo < hi:
        raise OptionError(f"--var {name}: empty bounds {lo:g}:{hi:g} (the lower bound must be below the upper)")
    fmin = float(v.min) if v.min is not None else -math.inf
    fmax = float(v.max) if v.max is not None else math.inf
    if lo < fmin or hi > fmax:
        raise OptionError(f"--var {name}: bounds {lo:g}:{hi:g} outside the FMU's range {fmin:g} … {fmax:g}")
    start = float(v.start) if v.start is not None else None
    return Variable(name, lo, hi, start)


def parse_points(classes: str, speeds: str, generators: str) -> list:
    cls = []
    for c in (s.strip() for s in classes.split(",") if s.strip()):
        if c.upper() not in CLASSES or len(c) != 1:
            raise OptionError(f"--classes: {c!r} is not an ISO 8608 road class (A … H)")
        cls.append(CLASSES.index(c.upper()) + 1)
    spd = []
    for s in (s.strip() for s in speeds.split(",") if s.strip()):
        v = _float(s, "--speeds")
        if not 0 < v <= 540:
            raise OptionError(f"--speeds: {s} km/h is outside 0 … 540 km/h (the FMU's 150 m/s)")
        spd.append(v)
    gens = []
    for g in (s.strip() for s in generators.split(",") if s.strip()):
        if g.lower() not in GENERATORS:
            raise OptionError(f"--generators: {g!r} is not one of Spectral, Harmonic, Wiener")
        gens.append(GENERATORS[g.lower()])
    if not cls or not spd or not gens:
        raise OptionError("--classes, --speeds and --generators each need at least one value")
    return [OperatingPoint(c, s, g) for g in gens for c in cls for s in spd]


def parse_constraint(text: str):
    if "<=" not in text:
        raise OptionError(f"--constraint {text!r}: expected METRIC<=LIMIT, e.g. travel<=20")
    m, lim = (s.strip() for s in text.split("<=", 1))
    if m not in METRICS:
        raise OptionError(f"--constraint {m}: unknown metric (one of {', '.join(METRICS)})")
    return m, _float(lim, f"--constraint {m}")


def build_problem(md, variables=None, classes="C", speeds="40,60,80", generators="Spectral", objectives=None,
                  constraints=None, fixed=None, linear=False, **kw) -> Problem:
    """Check every option against the FMU's model description; raise OptionError (one line) on the first problem.

    variables / constraints: None = the defaults (a default constraint whose outputs this FMU lacks is dropped and
    said so); given explicitly, every one must work."""
    fv = fmu_variables(md)
    notes = []
    if variables:
        vs = [parse_variable(t, fv) for t in variables]
    else:
        vs = [parse_variable(f"{n}={lo!r}:{hi!r}", fv) for n, lo, hi in DEFAULT_VARIABLES]
    names = [v.name for v in vs]
    if len(set(names)) != len(names):
        raise OptionError(f"--var: {sorted(n for n in names if names.count(n) > 1)[0]} given twice")
    objs = tuple(objectives) if objectives else DEFAULT_OBJECTIVES
    for o in objs:
        if o not in METRICS:
            raise OptionError(f"--objectives {o}: unknown metric (one of {', '.join(METRICS)})")
    if len(set(objs)) != len(objs):
        raise OptionError("--objectives: a metric given twice")
    missing = lambda m: [n for n in METRICS[m].needs if n not in fv]
    for o in objs:
        if missing(o):
            raise OptionError(f"--objectives {o}: this FMU has no {missing(o)[0]} (built before that output existed)")
    if constraints is None:
        cons = []
        for m, lim in DEFAULT_CONSTRAINTS:
            if missing(m):
                notes.append(f"default constraint {m} ≤ {lim:g} left out: this FMU has no {missing(m)[0]} "
                             "(built without tyre contact and suspension stops)")
            else:
                cons.append((m, lim))
    else:
        cons = [parse_constraint(c) for c in constraints]
        for m, _ in cons:
            if missing(m):
                raise OptionError(f"--constraint {m}: this FMU has no {missing(m)[0]} (built without tyre contact "
                                  "and suspension stops)")
    fixed = dict(fixed or {})
    for n in fixed:
        if n not in fv:
            raise OptionError(f"--set {n}: the FMU has no variable of that name")
        if n in names:
            raise OptionError(f"--set {n}: also a design variable")
    if linear:
        for n, v in LINEAR_MODEL.items():
            if n in fv:
                fixed[n] = v
        if not all(n in fv for n in LINEAR_MODEL):
            notes.append("--linear: this FMU has no contact or stop switches; it is the linear model already")
    pts = parse_points(classes, speeds, generators)
    p = Problem(variables=vs, points=pts, objectives=objs, constraints=tuple(cons), fixed=fixed, notes=notes, **kw)
    if p.pop_size < 4 or p.generations < 1:
        raise OptionError("--pop must be at least 4 and --generations at least 1")
    if not p.seeds or not p.fresh_seeds or set(p.seeds) & set(p.fresh_seeds):
        raise OptionError("--road-seeds and --fresh-seeds must be non-empty and must not overlap")
    if p.duration <= p.settle:
        raise OptionError(f"--duration {p.duration:g} s must exceed --settle {p.settle:g} s")
    return p


# ---------------------------------------------------------------------------------------------------------------------
# evaluation of many designs at once (one Executor.map per generation), with the history file
# ---------------------------------------------------------------------------------------------------------------------

FAILED_VALUE = 1e9  # objectives and constraint violation told to the optimiser for a design whose run failed


def design_key(x) -> str:
    return json.dumps([float(v) for v in x])


class History:
    """DIR/history/: config.json (the problem's identity) and evaluations.jsonl (one line per finished design)."""

    def __init__(self, folder: Path, identity: dict):
        self.folder = Path(folder)
        self.identity = identity
        self.records: dict = {}  # design key -> record
        self.order: list = []
        self.resumed = 0  # designs found in the file when opened

    def open(self, restart=False):
        cfg, ev = self.folder / "config.json", self.folder / "evaluations.jsonl"
        if cfg.is_file() and not restart:
            old = json.loads(cfg.read_text())
            if old != self.identity:
                diff = sorted(k for k in set(old) | set(self.identity) if old.get(k) != self.identity.get(k))
                raise OptionError(f"{self.folder} holds an optimisation with other {', '.join(diff)}: use another "
                                  "--out, the same options, or --restart")
            if ev.is_file():
                text = ev.read_text()
                good = []
                for line in text.splitlines():
                    try:
                        self._add(json.loads(line))
                        good.append(line)
                    except json.JSONDecodeError:
                        continue  # a line cut off by a kill
                if text and (not text.endswith("\n") or len(good) != len(text.splitlines())):
                    ev.write_text("".join(g + "\n" for g in good))  # so that appends start on a line of their own
        else:
            self.folder.mkdir(parents=True, exist_ok=True)
            ev.unlink(missing_ok=True)
            cfg.write_text(json.dumps(self.identity, indent=1))
        self._fh = ev.open("a")
        return self

    def _add(self, rec):
        k = design_key(rec["x"])
        if k not in self.records:
            self.order.append(k)
        self.records[k] = rec

    def append(self, rec):
        self._add(rec)
        self._fh.write(json.dumps(rec) + "\n")
        self._fh.flush()

    def close(self):
        self._fh.close()


def evaluate_designs(problem: Problem, ex, designs: list, seeds, tag_prefix: str, on_design=None, progress=False):
    """Run every design (list of {name: value}) at every point × seed in one map. Returns one dict per design:
    ok, error, table ({metric: [point, seed]}), per_point, objectives, constraints, wall."""
    specs, owner = [], []
    for di, x in enumerate(designs):
        sp = problem.specs(f"{tag_prefix}{di}", x, seeds)
        specs += sp
        owner += [di] * len(sp)
    per_design = [[] for _ in designs]
    done = [0] * len(designs)
    n_runs = [owner.count(i) for i in range(len(designs))]
    out = [None] * len(designs)

    def finish(di):
        items = per_design[di]
        items.sort(key=lambda t: t[0])
        sps = [specs[i] for i, _ in items]
        rs = [r for _, r in items]
        bad = [r for r in rs if not r["ok"]]
        rec = {"ok": not bad, "error": bad[0]["error"] if bad else "", "wall": float(sum(r["wall"] for r in rs)),
               "failed_runs": [r["key"] for r in bad]}
        if not bad:
            try:
                table = problem.metric_table(sps, rs)
                per_point, obj, con = problem.aggregate(table)
                rec.update(table={m: v.tolist() for m, v in table.items()},
                           per_point={m: v.tolist() for m, v in per_point.items()}, objectives=obj, constraints=con)
            except (KeyError, ZeroDivisionError) as e:  # an output missing from a run
                rec.update(ok=False, error=f"metric not computable: {type(e).__name__}: {e}")
        out[di] = rec
        if on_design is not None:
            on_design(di, rec)

    def got(i, r):
        di = owner[i]
        per_design[di].append((i, r))
        done[di] += 1
        if done[di] == n_runs[di]:
            finish(di)

    ex.map(specs, desc=f"FMU runs ({tag_prefix.rstrip('d')})", on_result=got, progress=progress,
           chunk=max(1, len(problem.points) * len(seeds)) * designs_per_task(len(designs), ex.threads))
    return out


def designs_per_task(designs: int, threads: int, tasks_per_thread: int = 2) -> int:
    """Designs in one Dask task: a task costs Dask about 8 ms of CPU (scheduler, client, worker), a design of 6
    drives of 40 s about 72 ms, so whole designs go in few tasks, `tasks_per_thread` per worker thread, of equal
    size so that the threads finish a generation together."""
    return max(1, -(-designs // (tasks_per_thread * max(1, threads))))


def _violation(problem, con: dict) -> np.ndarray:
    """pymoo's G ≤ 0: (value − limit) / scale, scale = |limit| or 1 (so that each constraint counts about alike)."""
    return np.array([(con[m] - lim) / (abs(lim) if lim else 1.0) for m, lim in problem.constraints])


def optimise(problem: Problem, ex, out: Path, fmu_sha256: str, restart=False, progress=True, log=print):
    """NSGA-II over the problem; every design recorded in out/history. Returns (history, generation_log)."""
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.core.evaluator import Evaluator
    from pymoo.core.problem import Problem as PymooProblem
    from pymoo.operators.sampling.lhs import LHS
    from pymoo.problems.static import StaticProblem
    from tqdm import tqdm

    hist = History(Path(out) / "history", problem.identity(fmu_sha256)).open(restart=restart)
    resumed = hist.resumed = len(hist.records)
    if resumed:
        log(f"resuming: {resumed} designs recorded in {hist.folder}")
    names = [v.name for v in problem.variables]
    n_con = len(problem.constraints)
    pp = PymooProblem(n_var=len(names), n_obj=len(problem.objectives), n_ieq_constr=n_con,
                      xl=np.array([v.lower for v in problem.variables]),
                      xu=np.array([v.upper for v in problem.variables]))
    algo = NSGA2(pop_size=problem.pop_size, sampling=LHS(), eliminate_duplicates=True)
    algo.setup(pp, termination=("n_gen", problem.generations), seed=problem.algorithm_seed, verbose=False)
    total = problem.pop_size * problem.generations
    bar = tqdm(total=total, desc="designs", unit="design", disable=not progress, dynamic_ncols=True)
    gen_log = []
    best = {m: math.inf for m in problem.objectives}  # best feasible value of each objective so far
    t0 = time.perf_counter()
    try:
        gen = 0
        while algo.has_next():
            gen += 1
            pop = algo.ask()
            X = pop.get("X")
            keys = [design_key(x) for x in X]
            todo = [i for i, k in enumerate(keys) if k not in hist.records]
            bar.update(len(X) - len(todo))
            base_id = 1 + max((r["id"] for r in hist.records.values()), default=-1)  # unique after a resume

            def on_design(j, rec, todo=todo, X=X, gen=gen, base_id=base_id):
                i = todo[j]
                rec = dict(rec, id=base_id + j, generation=gen, x=[float(v) for v in X[i]])
                rec.pop("table", None) if not rec["ok"] else None
                hist.append(rec)
                bar.update()

            if todo:
                evaluate_designs(problem, ex, [dict(zip(names, map(float, X[i]))) for i in todo], problem.seeds,
                                 f"g{gen}d", on_design=on_design)
            F = np.empty((len(X), pp.n_obj))
            G = np.empty((len(X), n_con))
            for i, k in enumerate(keys):
                rec = hist.records[k]
                if rec["ok"]:
                    F[i] = [rec["objectives"][m] for m in problem.objectives]
                    G[i] = _violation(problem, rec["constraints"])
                else:
                    F[i], G[i] = FAILED_VALUE, FAILED_VALUE
            kw = {"F": F}
            if n_con:
                kw["G"] = G
            Evaluator().eval(StaticProblem(pp, **kw), pop)
            algo.tell(infills=pop)
            ok = [hist.records[k] for k in keys if hist.records[k]["ok"]]
            feas = [r for r in ok if np.all(_violation(problem, r["constraints"]) <= 0)]
            for r in feas:
                for m in problem.objectives:
                    best[m] = min(best[m], r["objectives"][m])
            gen_log.append({"generation": gen, "designs": len(X), "failed": len(X) - len(ok), "feasible": len(feas),
                            "wall_s": time.perf_counter() - t0,
                            **{f"best {m}": (v if v < math.inf else float("nan")) for m, v in best.items()}})
            bar.set_postfix_str(f"gen {gen}/{problem.generations}, feasible {len(feas)}/{len(X)}, " + ", ".join(
                f"best {m} {v:.4g}" for m, v in best.items()))
    finally:
        bar.close()
        hist.close()
    return hist, gen_log


def fmu_sha256(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()
