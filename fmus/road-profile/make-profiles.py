"""Writes the profiles in resources/: run once, the CSVs are committed (python3 make-profiles.py, numpy).

iso8608-class-c.csv: 800 m of an ISO 8608 class C road (Gd(n0) = 256e-6 m^3 at n0 = 0.1 cycles/m, waviness 2,
band 0.011 ... 2.83 cycles/m, VehicleRide's defaults) by harmonic superposition, 400 cosines at log-spaced
frequencies with amplitudes sqrt(2 Gd(n) dn) and phases from numpy's PCG64 with seed 2631, every 5 cm. It stands in
for a measured profile (none may be shipped here); any CSV of the same two columns plays the same way.
bump.csv: flat, then a 40 mm high, 2 m long cosine bump at 50 m, every 5 cm over the bump.
"""

from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent / "resources"


def class_c(length=800.0, dx=0.05, seed=2631):
    n0, gd0, w = 0.1, 256e-6, 2.0
    edges = np.geomspace(0.011, 2.83, 401)
    n = np.sqrt(edges[:-1] * edges[1:])
    amp = np.sqrt(2.0 * gd0 * (n / n0) ** -w * np.diff(edges))
    phase = np.random.Generator(np.random.PCG64(seed)).uniform(0.0, 2.0 * np.pi, n.size)
    x = np.round(np.arange(0.0, length + dx / 2, dx), 10)
    h = (amp[None, :] * np.cos(2.0 * np.pi * n[None, :] * x[:, None] + phase[None, :])).sum(axis=1)
    return x, h - h[0]


def bump(at=50.0, length=2.0, height=0.04, dx=0.05):
    xb = at + np.arange(0.0, length + dx / 2, dx)
    hb = 0.5 * height * (1.0 - np.cos(2.0 * np.pi * (xb - at) / length))
    return np.concatenate([[0.0], xb, [200.0]]), np.concatenate([[0.0], hb, [0.0]])


def write(name, x, h, header):
    lines = [header] + [f"{a:.2f},{b:.7f}" for a, b in zip(x, h)]
    (HERE / name).write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    write("iso8608-class-c.csv", *class_c(), "distance_m,height_m")
    write("bump.csv", *bump(), "distance_m,height_m")
