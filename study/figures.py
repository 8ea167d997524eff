"""Every figure in docs/figures, from one command and one manifest.

    ./scripts/figures [--only NAME ...] [--fmu build/VehicleRide.fmu] [--out docs/figures] [--work DIR] [--list]

MANIFEST below is the one place that says which command writes which figure: each job is a command run once into
a fresh work folder, and each of its figures is a file that command writes there. The command runs every job (or
those of --only), copies each figure into docs/figures and stamps its PNG text chunks with its entry: Title = the
figure's file name, Description = the command that drew it and where in its output folder the figure lands,
Software = "vehicle-ride <version> (<git describe>)". tests/python/test_figures.py checks that every figure the docs
show is one of these, stamped so."""

from __future__ import annotations

import argparse
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FIGURES_DIR = ROOT / "docs" / "figures"


@dataclass(frozen=True)
class Job:
    """A command run once from the repository's root; `{out}` in it is its fresh work folder."""

    name: str
    command: tuple[str, ...]
    figures: dict[str, str]  # figure file in docs/figures → the file the command writes, relative to {out}
    needs: str = ""  # what the command needs besides the FMU and the venv, set up before it runs


MANIFEST: tuple[Job, ...] = (
    Job("psd", ("python", "-m", "study", "psd", "--serial", "--no-progress", "--out", "{out}"),
        {"psd_places.png": "psd/psd_places.png"}),
    Job("parametric", ("python", "-m", "study", "parametric", "--serial", "--no-progress", "--out", "{out}"),
        {"parametric_aw.png": "parametric/parametric_aw.png",
         "parametric_damping.png": "parametric/parametric_damping.png",
         "parametric_speed.png": "parametric/parametric_speed.png"}),
    Job("speed-sweep", ("python", "-m", "study", "speed-sweep", "--measured", "example", "--serial", "--no-progress",
                        "--out", "{out}"),
        {"speed_sweep_aw.png": "speed-sweep/speed_sweep_aw.png"}),
    Job("pave", ("python", "-m", "study", "pave", "--serial", "--no-progress", "--out", "{out}"),
        {"pave_tracks.png": "pave/pave_tracks.png", "pave_comfort.png": "pave/pave_comfort.png"}),
    Job("optimize", ("python", "-m", "study", "optimize", "--serial", "--no-progress", "--out", "{out}/opt"),
        {"pareto_front.png": "opt/pareto_front.png"}),
    Job("damper-curves", ("python", "-m", "study.damper_curves", "--no-runs", "--figure", "{out}/damper_curves.png"),
        {"damper_curves.png": "damper_curves.png"}),
    # The proving ground's page in Debian's Chromium, headless, as the browser tests drive it (vpg/tests/e2e).
    Job("vpg", ("node", "vpg/tests/e2e/figure.mjs", "{out}/vpg.png"), {"vpg.png": "vpg.png"}, needs="browser"),
)


def figures() -> dict[str, Job]:
    """Figure file name → the job that writes it."""
    out = {}
    for job in MANIFEST:
        for name in job.figures:
            if name in out:
                raise ValueError(f"{name} is written by both {out[name].name} and {job.name}")
            out[name] = job
    return out


def description(name: str) -> str:
    """The Description a figure carries: the command that drew it and where it lands in that command's folder."""
    job = figures()[name]
    command = " ".join(job.command).replace("{out}", "DIR")
    return f"{command} -> DIR/{job.figures[name]} (all figures: ./scripts/figures)"


def software() -> str:
    version = "unknown"
    for line in (ROOT / "Cargo.toml").read_text().splitlines():
        if line.startswith("version"):
            version = line.split("=", 1)[1].strip().strip('"')
            break
    git = ["git", "-C", str(ROOT)]
    try:
        rev = subprocess.run(git + ["describe", "--always"], capture_output=True, text=True, check=True).stdout.strip()
        # dirty when the code that draws is: the figures themselves, rewritten by this command, do not count
        changed = subprocess.run(git + ["status", "--porcelain", "--untracked-files=no", "--", ".",
                                        ":(exclude)docs/figures"], capture_output=True, text=True, check=True).stdout
        rev += "-dirty" if changed.strip() else ""
    except (OSError, subprocess.CalledProcessError):
        rev = "no git"
    return f"vehicle-ride {version} ({rev})"


# --- PNG text chunks (the PNG specification, section 11.3.4): keyword, NUL, Latin-1 text -------------------------

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _chunks(data: bytes):
    if not data.startswith(PNG_SIGNATURE):
        raise ValueError("not a PNG file")
    pos = len(PNG_SIGNATURE)
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        yield kind, data[pos:pos + 12 + length]
        pos += 12 + length


def _text_chunk(key: str, value: str) -> bytes:
    body = b"tEXt" + key.encode("latin-1") + b"\0" + value.encode("latin-1")
    return struct.pack(">I", len(body) - 4) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def stamp(path: Path, text: dict[str, str]):
    """Replace every text chunk of the PNG at `path` by `text` (placed after IHDR); the image data stay as they are."""
    data = path.read_bytes()
    out = [PNG_SIGNATURE]
    for kind, chunk in _chunks(data):
        if kind in (b"tEXt", b"zTXt", b"iTXt"):
            continue
        out.append(chunk)
        if kind == b"IHDR":
            out += [_text_chunk(k, v) for k, v in text.items()]
    path.write_bytes(b"".join(out))


def metadata(name: str, software_text: str) -> dict[str, str]:
    return {"Title": name, "Description": description(name), "Software": software_text}


# --- running the manifest --------------------------------------------------------------------------------------

def _prepare(needs: str):
    if needs == "browser":
        subprocess.run([str(ROOT / "scripts" / "setup-web")], check=True)
        subprocess.run([str(ROOT / "scripts" / "setup-browser")], check=True)


def run_job(job: Job, work: Path, fmu: Path) -> float:
    work.mkdir(parents=True, exist_ok=True)
    argv = [a.replace("{out}", str(work)) for a in job.command]
    if argv[0] == "python":
        argv[0] = sys.executable
        argv += ["--fmu", str(fmu)]
    env = dict(os.environ, VEHICLE_RIDE_FMU=str(fmu), PYTHONPATH=str(ROOT))
    _prepare(job.needs)
    t0 = time.perf_counter()
    print(f"figures: {job.name}: {' '.join(argv)}", file=sys.stderr, flush=True)
    subprocess.run(argv, cwd=ROOT, env=env, check=True)
    return time.perf_counter() - t0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="./scripts/figures", description=__doc__.split("\n\n")[0])
    ap.add_argument("--only", nargs="+", metavar="NAME", help="only these figures (file names) or jobs")
    ap.add_argument("--fmu", type=Path, default=ROOT / "build" / "VehicleRide.fmu")
    ap.add_argument("--out", type=Path, default=FIGURES_DIR, help="where the figures go (docs/figures)")
    ap.add_argument("--work", type=Path, help="keep the jobs' output folders here (default: a temporary folder)")
    ap.add_argument("--list", action="store_true", help="print the manifest and stop")
    a = ap.parse_args(argv)
    if a.list:
        for name in figures():
            print(f"{name}: {description(name)}")
        return 0
    jobs = list(MANIFEST)
    if a.only:
        known = set(figures()) | {j.name for j in MANIFEST}
        unknown = [n for n in a.only if n not in known]
        if unknown:
            raise SystemExit(f"figures: not in the manifest: {', '.join(unknown)} (see --list)")
        jobs = [j for j in MANIFEST if j.name in a.only or set(j.figures) & set(a.only)]
    fmu = a.fmu.resolve()
    if not fmu.is_file():
        raise SystemExit(f"{fmu} not found: run ./fmu-build first")
    software_text = software()
    a.out.mkdir(parents=True, exist_ok=True)
    tmp = None if a.work else tempfile.TemporaryDirectory(prefix="vehicle-ride-figures-")
    base = a.work.resolve() if a.work else Path(tmp.name)
    t0, walls = time.perf_counter(), []
    try:
        for job in jobs:
            work = base / job.name
            if work.exists():
                shutil.rmtree(work)  # a fresh folder: the optimiser would otherwise continue an old history
            walls.append((job.name, run_job(job, work, fmu)))
            for name, produced in job.figures.items():
                if a.only and name not in a.only and job.name not in a.only:
                    continue
                dst = a.out / name
                shutil.copyfile(work / produced, dst)
                stamp(dst, metadata(name, software_text))
                print(f"figures: wrote {dst}", file=sys.stderr)
    finally:
        if tmp:
            tmp.cleanup()
    print("figures: wall time " + ", ".join(f"{n} {w:.1f} s" for n, w in walls)
          + f"; total {time.perf_counter() - t0:.1f} s ({software_text})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
