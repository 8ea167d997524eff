"""VehicleRide studies: drive build/VehicleRide.fmu through fmpy, serially or on Dask.

python -m study psd|parametric|speed-sweep|sweep|all|optimize --out DIR   (see study/cli.py)

Modules: runner (RunSpec, run_one, Executor), analysis (Welch PSD, ISO 2631-1 Wk, a_w), modes (natural
frequencies), studies (the four studies), measured (records from CSV, the synthetic example), report (HTML/CSV/PNG),
index (the summary page of `all`), optimize (NSGA-II over FMU runs) and optimize_report (fresh-seed
re-evaluation, compromise, outputs).
"""

__version__ = "0.1.0"
