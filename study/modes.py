"""Natural frequencies of the 5-DOF half vehicle (docs/model/vehicle.md–docs/model/tyre.md), to explain the PSD peaks.

Computed here from the same parameter names as the FMU's start values (defaults of the interface), so a study can
say where each mode moved when a factor changed. Undamped: eig(K, M); damped: |λ|/2π and ζ of the state matrix.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg as sla

G0 = 9.80665

DEFAULTS = {
    "body.mass": 1013.0, "body.pitchInertia": 1670.0, "engine.mass": 160.0,
    "axle.front.mass": 85.0, "axle.rear.mass": 75.0,
    "geometry.frontAxle": 1.19, "geometry.rearAxle": 1.41, "geometry.engineMount": 1.29, "geometry.seat": -0.15,
    "suspension.front.stiffness": 45000.0, "suspension.rear.stiffness": 36000.0,
    "suspension.front.damping": 3400.0, "suspension.rear.damping": 2500.0,
    "engine.mountStiffness": 510000.0, "engine.mountDamping": 1500.0,
    "tire.pressure": 250000.0, "tire.width": 0.195, "tire.rimDiameter": 0.381, "tire.damping": 0.0,
    "engine.speed": 750.0, "engine.order": 2,
}
MODE_NAMES = ("front-end bounce", "rear-end / pitch", "engine on mounts", "front wheel hop", "rear wheel hop")


def tire_stiffness(pressure=250e3, width=0.195, rim_diameter=0.381) -> float:
    """Rhyne (2005): k[kgf/mm] = 0.00028 p[kPa] √(W[mm] D[mm]) + 3.45, returned in N/m per tyre."""
    k = 0.00028 * (pressure / 1e3) * math.sqrt(width * 1e3 * rim_diameter * 1e3) + 3.45
    return k * G0 * 1e3


def matrices(values: dict | None = None):
    p = dict(DEFAULTS, **(values or {}))
    a, b, e = p["geometry.frontAxle"], p["geometry.rearAxle"], p["geometry.engineMount"]
    kt = 2 * tire_stiffness(p["tire.pressure"], p["tire.width"], p["tire.rimDiameter"])
    ct = p["tire.damping"]

    def pattern(kf, kr, km, ktf, ktr):
        m = np.zeros((5, 5))
        m[0, 0] = kf + kr + km
        m[0, 1] = kf * a - kr * b + km * e
        m[0, 2], m[0, 3], m[0, 4] = -km, -kf, -kr
        m[1, 1] = kf * a * a + kr * b * b + km * e * e
        m[1, 2], m[1, 3], m[1, 4] = -km * e, -kf * a, kr * b
        m[2, 2], m[3, 3], m[4, 4] = km, kf + ktf, kr + ktr
        return np.triu(m) + np.triu(m, 1).T

    M = np.diag([p["body.mass"], p["body.pitchInertia"], p["engine.mass"], p["axle.front.mass"], p["axle.rear.mass"]])
    K = pattern(p["suspension.front.stiffness"], p["suspension.rear.stiffness"], p["engine.mountStiffness"], kt, kt)
    C = pattern(p["suspension.front.damping"], p["suspension.rear.damping"], p["engine.mountDamping"], ct, ct)
    return M, C, K


def undamped_frequencies(values: dict | None = None) -> np.ndarray:
    M, _, K = matrices(values)
    return np.sort(np.sqrt(sla.eigh(K, M, eigvals_only=True))) / (2 * math.pi)


def damped_modes(values: dict | None = None) -> list[tuple[float, float]]:
    """[(|λ|/2π, ζ)] of the five modes, in the order of the undamped frequencies."""
    M, C, K = matrices(values)
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((5, 5)), np.eye(5)], [-Mi @ K, -Mi @ C]])
    lam = np.linalg.eigvals(A)
    lam = lam[lam.imag > 0]
    modes = sorted((abs(l) / (2 * math.pi), -l.real / abs(l)) for l in lam)
    return [(float(f), float(z)) for f, z in modes]


def engine_frequency(values: dict | None = None) -> float:
    p = dict(DEFAULTS, **(values or {}))
    return p["engine.order"] * p["engine.speed"] / 60.0


def static_axle_loads(values: dict | None = None) -> tuple[float, float]:
    """Static tyre loads (N) of the front and rear axle: body and engine weight shared by their lever arms, plus the
    axle's own weight (the defaults give 800.5 / 532.5 kg, docs/model/vehicle.md#default-vehicle)."""
    p = dict(DEFAULTS, **(values or {}))
    a, b, e = p["geometry.frontAxle"], p["geometry.rearAxle"], p["geometry.engineMount"]
    L = a + b
    mb, me = p["body.mass"], p["engine.mass"]
    front = mb * b / L + me * (b + e) / L + p["axle.front.mass"]
    rear = mb * a / L + me * (a - e) / L + p["axle.rear.mass"]
    return G0 * front, G0 * rear
