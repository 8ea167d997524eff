"""Acceleration records from CSV files (measured, or the project's synthetic example), and the example's maker.

A record is a CSV with a time column (s) and an acceleration column (m/s²), any constant sampling rate. Lines starting
with `#` are comments; an optional header row names the columns. Columns are chosen by name when the header has
`time`/`t` and `acc…`/`a…`/`seat…`, otherwise the first two numeric columns are taken. A record whose time steps
vary by more than 1 % is linearly interpolated onto a uniform grid at its median step.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
EXAMPLE_DIR = HERE / "data"
EXAMPLE_SPEEDS = (20, 30, 40)

# How the shipped example records were made (study/data/example_seat_*kmh.csv): see make_example_records.
EXAMPLE = dict(seed=1001, gain=0.95, noise_rms=0.10, noise_seed=2631, fs=250.0, duration=25.0)


@dataclass
class Record:
    t: np.ndarray
    a: np.ndarray
    fs: float
    source: str

    @property
    def duration(self) -> float:
        return float(len(self.a) / self.fs)


def load_record(path) -> Record:
    path = Path(path)
    rows, header = [], None
    with path.open(newline="") as fh:
        for row in csv.reader(line for line in fh if line.strip() and not line.lstrip().startswith("#")):
            try:
                rows.append([float(c) for c in row])
            except ValueError:
                if header is None and not rows:
                    header = [c.strip().lower() for c in row]
                    continue
                raise ValueError(f"{path}: non-numeric row {row!r}") from None
    if not rows:
        raise ValueError(f"{path}: no data rows")
    data = np.asarray(rows, float)
    if data.ndim != 2 or data.shape[1] < 2:
        raise ValueError(f"{path}: need a time and an acceleration column")
    it, ia = 0, 1
    if header:
        names = header
        t_cands = [i for i, n in enumerate(names) if n in ("time", "t", "time_s", "t_s", "time [s]")]
        a_cands = [i for i, n in enumerate(names) if n.startswith(("acc", "a_", "a ", "seat")) or n == "a"]
        if t_cands:
            it = t_cands[0]
        if a_cands:
            ia = a_cands[0]
    t, a = data[:, it], data[:, ia]
    dt = np.diff(t)
    if np.any(dt <= 0):
        raise ValueError(f"{path}: time must increase")
    step = float(np.median(dt))
    if np.max(np.abs(dt - step)) > 0.01 * step:
        tu = t[0] + step * np.arange(int(np.floor((t[-1] - t[0]) / step)) + 1)
        a, t = np.interp(tu, t, a), tu
    return Record(t=t, a=a, fs=1.0 / step, source=str(path))


def write_record(path, t, a, comment: str = ""):
    path = Path(path)
    with path.open("w") as fh:
        for line in comment.strip().splitlines():
            fh.write(f"# {line}\n")
        fh.write("time,acceleration\n")
        for ti, ai in zip(t, a):
            fh.write(f"{ti:.4f},{ai:.5f}\n")
    return path


def example_paths(folder=EXAMPLE_DIR) -> dict[int, Path]:
    return {v: Path(folder) / f"example_seat_{v}kmh.csv" for v in EXAMPLE_SPEEDS}


def make_example_records(executor, folder=EXAMPLE_DIR, base_values: dict | None = None) -> dict[int, Path]:
    """The project's SYNTHETIC example 'measured' records (not measurements).

    For each speed: an FMU run of the speed-sweep vehicle and road on another road seed (1001 instead of 1…N), seat
    acceleration sampled at 250 Hz (output interval 4 ms) for 25 s, scaled by 0.95 (a sensor gain error), plus
    Gaussian white noise of 0.10 m/s² RMS (seed 2631). Written with a comment header saying so."""
    from .runner import RunSpec

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    e = EXAMPLE
    specs = [RunSpec.make(f"example-{v}", dict(base_values or {}, **{"vehicle.speed": v / 3.6, "road.seed": e["seed"]}),
                          duration=e["duration"], interval=1.0 / e["fs"], settle=0.0,
                          outputs=("seat.acceleration",)) for v in EXAMPLE_SPEEDS]
    res = executor.map(specs, desc="example records")
    rng = np.random.default_rng(e["noise_seed"])
    out = {}
    for v, r in zip(EXAMPLE_SPEEDS, res):
        if not r["ok"]:
            raise RuntimeError(f"example record at {v} km/h failed: {r['error']}")
        t = r["series"]["time"]
        a = e["gain"] * r["series"]["seat.acceleration"] + rng.normal(0.0, e["noise_rms"], len(t))
        bv = ", ".join(f"{k}={val:g}" for k, val in sorted((base_values or {}).items()))
        out[v] = write_record(folder / f"example_seat_{v}kmh.csv", t, a, comment=f"""
SYNTHETIC EXAMPLE RECORD made by the VehicleRide project (python -m study make-example). NOT A MEASUREMENT.
Driver-seat-base vertical acceleration, m/s^2, at {v} km/h: VehicleRide.fmu run with road.seed={e['seed']}
({bv}), sampled at {e['fs']:g} Hz for {e['duration']:g} s, scaled by {e['gain']:g} (a sensor gain error) plus
Gaussian white noise of {e['noise_rms']:g} m/s^2 RMS (numpy default_rng seed {e['noise_seed']}).""")
    return out
