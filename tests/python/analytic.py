"""Exact ride answers for the 5-DOF half vehicle, computed from the model equations.

Everything here follows the model as docs/model/ defines it:
  the equations (docs/model/vehicle.md)  M q'' + C q' + K q = Kq u + Cq u'  with q = [zb, theta, ze, zf, zr], u = [qf, qr];
  the default vehicle (docs/model/vehicle.md#default-vehicle), the tyre stiffness law (Rhyne 2005, docs/model/tyre.md),
  the road PSD (ISO 8608, docs/model/road.md), the exact answers (docs/model/verification.md#exact-answers).

Nothing in this module is a pasted result: the numbers printed in the documentation are only used by
`test_analytic.py` to check that this module reproduces the documented closed forms and eigenvalues.

Two independent routes to an output variance:
  * frequency domain: one-sided PSD  G_y(f) = |H_f(j2πf) + H_r(j2πf) e^{-j2πf L/v}|² G_q(f), integrated on a
    dense logarithmic grid (composite Simpson in ln f, with end corrections and a convergence check);
  * time domain (cut-off road only): road filter as a state, Lyapunov equations for front and rear,
    Sylvester equation for the cross covariance, X = expm(F_f L/v) Y.

Also: natural frequencies (undamped from eig(K, M), damped from the state matrix), the quarter-car closed forms,
and the statistical scatter of an RMS estimate from a finite record.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla

G0 = 9.80665  # m/s², standard gravity (kgf → N)
N0 = 0.1  # cycle/m, ISO 8608 reference spatial frequency

# ISO 8608 class means Gd(n0), m³ (docs/model/road.md): A = 16e-6, each class ×4.
ROAD_CLASSES = {c: 16e-6 * 4**i for i, c in enumerate("ABCDEFGH")}


# --------------------------------------------------------------------------------------------------------------------
# Vehicle (docs/model/vehicle.md#default-vehicle, docs/model/tyre.md)
# --------------------------------------------------------------------------------------------------------------------


def tire_stiffness(pressure: float = 250e3, width: float = 0.195, rim_diameter: float = 0.381) -> float:
    """Per-tyre vertical stiffness in N/m (Rhyne 2005, docs/model/tyre.md).

    k [kgf/mm] = 0.00028 · p[kPa] · sqrt(W[mm] · D_rim[mm]) + 3.45
    """
    k_kgf_mm = 0.00028 * (pressure / 1e3) * math.sqrt((width * 1e3) * (rim_diameter * 1e3)) + 3.45
    return k_kgf_mm * G0 * 1e3  # kgf/mm → N/m


@dataclass
class Vehicle:
    """Half-vehicle parameters, SI units; axle values lump both wheels of the axle (docs/model/vehicle.md#default-vehicle)."""

    mb: float = 1013.0
    Iy: float = 1670.0
    me: float = 160.0
    mf: float = 85.0
    mr: float = 75.0
    a: float = 1.19
    b: float = 1.41
    e: float = 1.29
    s: float = -0.15
    kf: float = 45.0e3
    kr: float = 36.0e3
    cf: float = 3.4e3
    cr: float = 2.5e3
    km: float = 510.0e3
    cm: float = 1.5e3
    tire_pressure: float = 250e3
    tire_width: float = 0.195
    tire_rim: float = 0.381
    ctf: float = 0.0
    ctr: float = 0.0
    # None: two tyres per axle at the pressure law's stiffness (docs/model/vehicle.md#default-vehicle: ktf = ktr = 2 × tyre stiffness)
    ktf: float | None = None
    ktr: float | None = None

    def __post_init__(self):
        kt = 2.0 * tire_stiffness(self.tire_pressure, self.tire_width, self.tire_rim)
        if self.ktf is None:
            self.ktf = kt
        if self.ktr is None:
            self.ktr = kt

    def replace(self, **changes) -> "Vehicle":
        """A copy with some parameters changed; tyre stiffness re-derived unless given explicitly."""
        d = dataclasses.asdict(self)
        tyre_law_inputs = {"tire_pressure", "tire_width", "tire_rim"}
        if tyre_law_inputs & changes.keys():
            d["ktf"] = d["ktr"] = None
        d.update(changes)
        return Vehicle(**d)

    @property
    def L(self) -> float:
        return self.a + self.b

    # --- matrices (docs/model/vehicle.md) ---------------------------------------------------------------------------------------

    def _pattern(self, kf, kr, km, ktf, ktr) -> np.ndarray:
        a, b, e = self.a, self.b, self.e
        K = np.zeros((5, 5))
        K[0, 0] = kf + kr + km
        K[0, 1] = kf * a - kr * b + km * e
        K[0, 2] = -km
        K[0, 3] = -kf
        K[0, 4] = -kr
        K[1, 1] = kf * a**2 + kr * b**2 + km * e**2
        K[1, 2] = -km * e
        K[1, 3] = -kf * a
        K[1, 4] = +kr * b
        K[2, 2] = km
        K[3, 3] = kf + ktf
        K[4, 4] = kr + ktr
        return np.triu(K) + np.triu(K, 1).T

    def M(self) -> np.ndarray:
        return np.diag([self.mb, self.Iy, self.me, self.mf, self.mr])

    def K(self) -> np.ndarray:
        return self._pattern(self.kf, self.kr, self.km, self.ktf, self.ktr)

    def C(self) -> np.ndarray:
        return self._pattern(self.cf, self.cr, self.cm, self.ctf, self.ctr)

    def Kq(self) -> np.ndarray:
        Kq = np.zeros((5, 2))
        Kq[3, 0] = self.ktf
        Kq[4, 1] = self.ktr
        return Kq

    def Cq(self) -> np.ndarray:
        Cq = np.zeros((5, 2))
        Cq[3, 0] = self.ctf
        Cq[4, 1] = self.ctr
        return Cq

    def static_axle_loads(self) -> tuple[float, float]:
        """Static axle loads in kg (front, rear): body on a/b, engine at e ahead, unsprung masses directly."""
        L = self.L
        body_front = self.mb * self.b / L
        eng_front = self.me * (self.b + self.e) / L
        front = body_front + eng_front + self.mf
        rear = self.mb + self.me + self.mf + self.mr - front
        return front, rear

    # --- state space ------------------------------------------------------------------------------------------------

    def state_space(self):
        """A, B (10×10, 10×2) for x = [q; q' − M⁻¹Cq u]: x' = A x + B u (valid for any tyre damping)."""
        M, C, K, Kq, Cq = self.M(), self.C(), self.K(), self.Kq(), self.Cq()
        Mi = np.linalg.inv(M)
        A = np.block([[np.zeros((5, 5)), np.eye(5)], [-Mi @ K, -Mi @ C]])
        B = np.vstack([Mi @ Cq, Mi @ (Kq - C @ Mi @ Cq)])
        return A, B


# --------------------------------------------------------------------------------------------------------------------
# Outputs: y = Pq·q + Pv·q' + Pa·q'' + Du·u + Dd·u'   (rows; u = [qf, qr])
# --------------------------------------------------------------------------------------------------------------------


@dataclass
class OutputRow:
    q: np.ndarray = field(default_factory=lambda: np.zeros(5))
    v: np.ndarray = field(default_factory=lambda: np.zeros(5))
    acc: np.ndarray = field(default_factory=lambda: np.zeros(5))
    u: np.ndarray = field(default_factory=lambda: np.zeros(2))
    du: np.ndarray = field(default_factory=lambda: np.zeros(2))


def _unit(i, n=5):
    x = np.zeros(n)
    x[i] = 1.0
    return x


def outputs(veh: Vehicle) -> dict[str, OutputRow]:
    """The FMU's outputs (names of docs/variables.md) as linear combinations of q, q', q'', u, u'."""
    a, b, e, s = veh.a, veh.b, veh.e, veh.s
    zb, th, ze, zf, zr = (_unit(i) for i in range(5))
    out = {
        "body.heave": OutputRow(q=zb),
        "body.heaveVelocity": OutputRow(v=zb),
        "body.heaveAcceleration": OutputRow(acc=zb),
        "body.pitch": OutputRow(q=th),
        "body.pitchRate": OutputRow(v=th),
        "body.pitchAcceleration": OutputRow(acc=th),
        "seat.acceleration": OutputRow(acc=zb + s * th),
        "engine.heave": OutputRow(q=ze),
        "engine.acceleration": OutputRow(acc=ze),
        # mount travel, compression + : −Δm = −(ze − zb − e θ)
        "engine.mountTravel": OutputRow(q=-(ze - zb - e * th)),
        "axle.front.heave": OutputRow(q=zf),
        "axle.front.acceleration": OutputRow(acc=zf),
        "axle.rear.heave": OutputRow(q=zr),
        "axle.rear.acceleration": OutputRow(acc=zr),
        # suspension travel, compression + : −Δf = −(zb + aθ − zf), −Δr = −(zb − bθ − zr)
        "suspension.front.travel": OutputRow(q=-(zb + a * th - zf)),
        "suspension.rear.travel": OutputRow(q=-(zb - b * th - zr)),
        # dynamic tyre load, compression + : ktf (qf − zf) + ctf (qf' − zf')
        "tire.front.load": OutputRow(q=-veh.ktf * zf, v=-veh.ctf * zf,
                                     u=np.array([veh.ktf, 0.0]), du=np.array([veh.ctf, 0.0])),
        "tire.rear.load": OutputRow(q=-veh.ktr * zr, v=-veh.ctr * zr,
                                    u=np.array([0.0, veh.ktr]), du=np.array([0.0, veh.ctr])),
    }
    return out


OUTPUT_NAMES = tuple(outputs(Vehicle()).keys())


def frequency_response(veh: Vehicle, f, names=None) -> dict[str, np.ndarray]:
    """H[name] with shape (len(f), 2): complex response of each output to qf (column 0) and qr (column 1)."""
    f = np.atleast_1d(np.asarray(f, dtype=float))
    w = 2 * np.pi * f
    jw = 1j * w
    M, C, K, Kq, Cq = veh.M(), veh.C(), veh.K(), veh.Kq(), veh.Cq()
    Z = K[None] + jw[:, None, None] * C[None] - (w**2)[:, None, None] * M[None]
    R = Kq[None] + jw[:, None, None] * Cq[None]
    Q = np.linalg.solve(Z, R)  # (nf, 5, 2): q per unit road input
    rows = outputs(veh)
    names = rows.keys() if names is None else names
    H = {}
    for n in names:
        r = rows[n]
        P = r.q[None, :] + jw[:, None] * r.v[None, :] - (w**2)[:, None] * r.acc[None, :]  # (nf, 5)
        H[n] = np.einsum("fi,fij->fj", P, Q) + r.u[None, :] + jw[:, None] * r.du[None, :]
    return H


# --------------------------------------------------------------------------------------------------------------------
# Road (docs/model/road.md) and output PSD (docs/model/verification.md#exact-answers)
# --------------------------------------------------------------------------------------------------------------------


@dataclass
class Road:
    """A road PSD in time at speed v.

    kind = "band":   Gq(f) = Gd n0² v / f²  (waviness 2; general: Gd (n/n0)^-w / v) for n in [n_min, n_max], else 0
                     — the default Spectral generator (random phase, hard band).
    kind = "cutoff": Gq(f) = Gd n0² v / (f² + (n_c v)²) — the stationary Wiener process, continuous in distance
                     (waviness 2 only); the spec's reference values are for this one.
    kind = "ar1":    the Wiener generator as realised on a distance grid Δx = `dx`: AR(1) samples
                     q_{i+1} = φ q_i + σ sqrt(1 − φ²) ξ, φ = exp(−2π n_c Δx), σ² = π n0² Gd / (2 n_c), linearly
                     interpolated in between. Its (phase-averaged) one-sided PSD in distance is
                     2 Δx σ² (1 − φ²) sinc⁴(nΔx) / (1 − 2φ cos 2πnΔx + φ²) (images above 1/(2Δx) included):
                     ≈ the cut-off PSD × sinc²(nΔx) at low n.
    """

    Gd: float = ROAD_CLASSES["C"]
    v: float = 60 / 3.6
    kind: str = "band"
    n_min: float = 0.011
    n_max: float = 2.83
    n_c: float = 0.011
    waviness: float = 2.0
    dx: float = 0.01

    def Gq(self, f):
        f = np.asarray(f, dtype=float)
        v = self.v
        if self.kind == "cutoff":
            if self.waviness != 2.0:
                raise ValueError("the cut-off road is defined for waviness 2 only")
            return self.Gd * N0**2 * v / (f**2 + (self.n_c * v) ** 2)
        if self.kind == "ar1":
            if self.waviness != 2.0:
                raise ValueError("the Wiener road is defined for waviness 2 only")
            dx, n = self.dx, f / v
            phi = math.exp(-2 * math.pi * self.n_c * dx)
            sig2 = math.pi * N0**2 * self.Gd / (2 * self.n_c)
            Gn = 2 * dx * sig2 * (1 - phi**2) * np.sinc(n * dx) ** 4 / (1 - 2 * phi * np.cos(2 * np.pi * n * dx)
                                                                         + phi**2)
            return Gn / v
        if self.kind == "band":
            n = f / v
            inside = (n >= self.n_min) & (n <= self.n_max)
            with np.errstate(divide="ignore"):
                g = self.Gd * (np.where(n > 0, n, 1.0) / N0) ** (-self.waviness) / v
            return np.where(inside, g, 0.0)
        raise ValueError(self.kind)

    def band_hz(self):
        """(f_lo, f_hi) where Gq is nonzero; None for unbounded."""
        if self.kind == "band":
            return self.n_min * self.v, self.n_max * self.v
        return None, None

    def variance(self) -> float:
        """var(q) of the road itself."""
        if self.kind == "ar1":
            # linear interpolation between unit-variance AR(1) samples: mean over a cell of
            # E[((1−t) q0 + t q1)²] = σ² (2/3 + φ/3)
            phi = math.exp(-2 * math.pi * self.n_c * self.dx)
            return math.pi * self.Gd * N0**2 / (2 * self.n_c) * (2 + phi) / 3
        if self.kind == "cutoff":
            return math.pi * self.Gd * N0**2 / (2 * self.n_c)
        if self.waviness == 2.0:
            return self.Gd * N0**2 * (1 / self.n_min - 1 / self.n_max)
        w = self.waviness
        return self.Gd * N0**w * (self.n_max ** (1 - w) - self.n_min ** (1 - w)) / (1 - w)


def output_psd(veh: Vehicle, road: Road, f, names=None) -> dict[str, np.ndarray]:
    """One-sided PSD of each output: |H_f + H_r e^{-j2πf L/v}|² G_q(f) (front and rear fully coherent)."""
    f = np.atleast_1d(np.asarray(f, dtype=float))
    H = frequency_response(veh, f, names)
    lag = np.exp(-2j * np.pi * f * veh.L / road.v) if road.v > 0 else np.zeros_like(f)
    Gq = road.Gq(f)
    return {n: np.abs(h[:, 0] + h[:, 1] * lag) ** 2 * Gq for n, h in H.items()}


def _simpson_log(fun, f_lo, f_hi, n):
    """∫_{f_lo}^{f_hi} fun(f) df with composite Simpson in x = ln f (n even intervals). fun returns a dict of arrays."""
    n += n % 2
    x = np.linspace(math.log(f_lo), math.log(f_hi), n + 1)
    f = np.exp(x)
    wts = np.ones(n + 1)
    wts[1:-1:2] = 4
    wts[2:-1:2] = 2
    wts *= (x[1] - x[0]) / 3
    vals = fun(f)
    return {k: float(np.sum(wts * g * f)) for k, g in vals.items()}, f, vals


def variance_freq(veh: Vehicle, road: Road, names=None, points_per_decade: int = 4000,
                  f_floor: float = 1e-5, f_ceil: float = 1e5, check: bool = True, rtol: float = 1e-7,
                  return_error: bool = False, psd=None):
    """Variance of each output by integrating its one-sided PSD.

    Grid: logarithmic, Simpson in ln f, `points_per_decade` (the lightest modal damping ζ ≈ 0.09 gives a
    half-power width of ~2 Hz at 10 Hz, i.e. ~0.09 decade, covered by hundreds of points). Hard band: exactly
    [n_min v, n_max v] (the integrand jumps at the edges, so the edges are the grid ends). Cut-off road: [f_floor,
    f_ceil] plus end corrections — below f_floor the integrand is at most constant (∫ ≈ G(f_floor) f_floor) and above
    f_ceil it decays at least as f⁻² (∫ ≈ G(f_ceil) f_ceil). With `check`, the integral is repeated with half the
    points; the relative difference must be below `rtol`, else the grid is refined (up to 4 times).
    `psd(veh, road, f, names)` replaces `output_psd` (e.g. `comfort_psd` for the weighted signals).
    """
    psd = output_psd if psd is None else psd
    if names is None:
        names = OUTPUT_NAMES if psd is output_psd else None
    names = None if names is None else list(names)
    lo, hi = road.band_hz()
    if lo is None:
        lo, hi, ends = f_floor, f_ceil, True
    else:
        ends = False
    decades = math.log10(hi / lo)

    def integrate(ppd):
        res, f, vals = _simpson_log(lambda ff: psd(veh, road, ff, names), lo, hi,
                                    max(64, int(ppd * decades)))
        if ends:
            for k in res:
                res[k] += vals[k][0] * f[0] + vals[k][-1] * f[-1]
        return res

    ppd = points_per_decade
    res = integrate(ppd)
    err = {k: 0.0 for k in res}
    if check:
        for _ in range(5):
            coarse = integrate(ppd / 2)
            err = {k: abs(res[k] - coarse[k]) / max(abs(res[k]), 1e-300) for k in res}
            if max(err.values()) < rtol:
                break
            ppd *= 2
            res = integrate(ppd)
        else:
            raise RuntimeError(f"frequency integration did not converge: {err}")
    if return_error:
        return res, err
    return res


def rms_freq(veh: Vehicle, road: Road, names=None, **kw) -> dict[str, float]:
    return {k: math.sqrt(v) for k, v in variance_freq(veh, road, names, **kw).items()}


# --------------------------------------------------------------------------------------------------------------------
# Lyapunov / Sylvester route (docs/model/verification.md#exact-answers), cut-off road
# --------------------------------------------------------------------------------------------------------------------


def variance_lyapunov(veh: Vehicle, road: Road, names=None) -> dict[str, float]:
    """Exact stationary variance for the cut-off road via Lyapunov/Sylvester equations.

    Road filter per wheel: q' = −α q + g w, α = 2π n_c v, g = π n0 sqrt(2 Gd v), E[w(t) w(t+τ)] = δ(τ) (W = 1):
    one-sided PSD 2 g²/(α² + ω²) = Gd n0² v / (f² + (n_c v)²). Wheel i has the augmented state ξ_i = [x_i; q_i]
    (x_i = response of the vehicle to that wheel alone), ξ_i' = F_i ξ_i + G w_i, with w_r(t) = w_f(t − L/v).
    Σ_i: F_i Σ_i + Σ_i F_iᵀ + G Gᵀ = 0;  Y: F_f Y + Y F_rᵀ + G Gᵀ = 0;  X = E[ξ_f(t) ξ_r(t)ᵀ] = expm(F_f L/v) Y;
    var(y) = c_f Σ_f c_fᵀ + c_r Σ_r c_rᵀ + 2 c_f X c_rᵀ.
    """
    if road.kind != "cutoff":
        raise ValueError("the Lyapunov route needs a rational road PSD (cut-off road)")
    if veh.ctf != 0 or veh.ctr != 0:
        # u' = −α q + g w has a white part: accelerations and tyre loads would have infinite variance.
        raise ValueError("tyre damping with a white road velocity gives unbounded variances (docs/model/verification.md#exact-answers)")
    if road.v <= 0:
        raise ValueError("speed must be positive")
    names = list(OUTPUT_NAMES if names is None else names)
    A, B = veh.state_space()  # x = [q; q'] since Cq = 0
    M, C, K, Kq = veh.M(), veh.C(), veh.K(), veh.Kq()
    Mi = np.linalg.inv(M)
    alpha = 2 * np.pi * road.n_c * road.v
    g = np.pi * N0 * math.sqrt(2 * road.Gd * road.v)
    n = A.shape[0]
    F, c = [], {}
    for i in range(2):
        Fi = np.zeros((n + 1, n + 1))
        Fi[:n, :n] = A
        Fi[:n, n] = B[:, i]
        Fi[n, n] = -alpha
        F.append(Fi)
    G = np.zeros((n + 1, 1))
    G[n, 0] = g
    GG = G @ G.T
    Sf = sla.solve_continuous_lyapunov(F[0], -GG)
    Sr = sla.solve_continuous_lyapunov(F[1], -GG)
    Y = sla.solve_sylvester(F[0], F[1].T, -GG)
    X = sla.expm(F[0] * veh.L / road.v) @ Y
    rows = outputs(veh)
    # q'' = M⁻¹(−K q − C q' + Kq u)
    acc_q, acc_v, acc_u = -Mi @ K, -Mi @ C, Mi @ Kq
    res = {}
    for name in names:
        r = rows[name]
        cq = r.q + r.acc @ acc_q
        cv = r.v + r.acc @ acc_v
        cu = r.u + r.acc @ acc_u
        cf = np.concatenate([cq, cv, [cu[0]]])
        cr = np.concatenate([cq, cv, [cu[1]]])
        res[name] = float(cf @ Sf @ cf + cr @ Sr @ cr + 2 * cf @ X @ cr)
    return res


def rms_lyapunov(veh: Vehicle, road: Road, names=None) -> dict[str, float]:
    return {k: math.sqrt(v) for k, v in variance_lyapunov(veh, road, names).items()}


# --------------------------------------------------------------------------------------------------------------------
# Modes
# --------------------------------------------------------------------------------------------------------------------


def undamped_frequencies(veh: Vehicle) -> np.ndarray:
    """Undamped natural frequencies in Hz, ascending (generalized eigenproblem K φ = ω² M φ)."""
    w2 = sla.eigh(veh.K(), veh.M(), eigvals_only=True)
    return np.sort(np.sqrt(w2)) / (2 * np.pi)


def damped_modes(veh: Vehicle) -> list[tuple[float, float]]:
    """(|λ|/2π in Hz, ζ = −Re λ/|λ|) for each complex-conjugate pair of the state matrix, ascending in frequency."""
    A, _ = veh.state_space()
    lam = np.linalg.eigvals(A)
    lam = lam[lam.imag > 0]
    modes = sorted((abs(l) / (2 * np.pi), -l.real / abs(l)) for l in lam)
    return modes


# --------------------------------------------------------------------------------------------------------------------
# Quarter car closed forms (docs/model/verification.md#exact-answers)
# --------------------------------------------------------------------------------------------------------------------


def quarter_car_closed_form(ms, mu, ks, cs, kt, Gd, v):
    """(var(zs''), var(zs − zu)) for a white road velocity of two-sided intensity W = 2π² Gd n0² v
    (one-sided G_q' = 4π² Gd n0² v = 2W, docs/model/road.md/docs/model/verification.md#exact-answers)."""
    W = 2 * np.pi**2 * Gd * N0**2 * v
    var_acc = (W / 2) * (kt * cs / ms**2 + (ms + mu) * ks**2 / (cs * ms**2))
    var_travel = (W / 2) * (ms + mu) / cs
    return var_acc, var_travel


def quarter_car_lyapunov(ms, mu, ks, cs, kt, Gd, v):
    """The same two variances from a Lyapunov equation (road velocity white, x = [zs, zu, zs', zu', q])."""
    W = 2 * np.pi**2 * Gd * N0**2 * v  # two-sided intensity of q'
    # q is a pure integrator (not stationary): use coordinates relative to the road, r = [zs − q, zu − q, zs', zu'],
    # driven by −q' (white).
    Fr = np.zeros((4, 4))
    Fr[0, 2] = Fr[1, 3] = 1
    Fr[2, :] = np.array([-ks, ks, -cs, cs]) / ms
    Fr[3, :] = np.array([ks, -ks - kt, cs, -cs]) / mu
    Gr = np.array([[-1.0], [-1.0], [0.0], [0.0]])
    S = sla.solve_continuous_lyapunov(Fr, -W * Gr @ Gr.T)
    c_acc = Fr[2, :]
    c_tr = np.array([1.0, -1.0, 0, 0])
    return float(c_acc @ S @ c_acc), float(c_tr @ S @ c_tr)


# --------------------------------------------------------------------------------------------------------------------
# Statistics of a finite record
# --------------------------------------------------------------------------------------------------------------------


def rms_relative_std(f, G, T: float, dt: float | None = None) -> float:
    """Relative standard deviation of an RMS estimate from a record of length T of a zero-mean Gaussian process
    with one-sided PSD G on the (increasing) frequency grid f.

    Variance estimate: rel. std ≈ sqrt(∫G² df / (T (∫G df)²)) (Bendat & Piersol, effective bandwidth
    B_e = (∫G)²/∫G²); RMS: half of that. With `dt` (a sampled record), the PSD is first folded into
    [0, 1/(2 dt)] (aliasing), which is the exact discrete-time counterpart of the formula.

    The default road generator (random phase, fixed amplitudes) has a smaller scatter than a Gaussian process of the
    same PSD (no amplitude fluctuation), so this bound is conservative for it; the Wiener generator is Gaussian and
    the bound applies as is.
    """
    f = np.asarray(f, float)
    G = np.asarray(G, float)
    if dt is not None:
        fs = 1.0 / dt
        fn = fs / 2
        # folded PSD on [0, fn]: Ga(x) = Σ_k≥0 G(k fs + x) + Σ_k≥1 G(k fs − x)
        x = np.union1d(f[f <= fn], np.linspace(0.0, fn, 20001))
        Ga = np.zeros_like(x)
        kmax = int(np.ceil(f[-1] / fs)) + 1
        for k in range(kmax + 1):
            Ga += np.interp(k * fs + x, f, G, left=0.0, right=0.0)
            if k >= 1:
                Ga += np.interp(k * fs - x, f, G, left=0.0, right=0.0)
        var_rel = np.trapezoid(Ga**2, x) / (T * np.trapezoid(Ga, x) ** 2)
    else:
        var_rel = np.trapezoid(G**2, f) / (T * np.trapezoid(G, f) ** 2)
    return 0.5 * math.sqrt(var_rel)


def psd_grid(road: Road, points_per_decade=2000, f_floor=1e-4, f_ceil=1e4):
    lo, hi = road.band_hz()
    if lo is None:
        lo, hi = f_floor, f_ceil
    return np.logspace(math.log10(lo), math.log10(hi), int(points_per_decade * math.log10(hi / lo)) + 1)


def expected_rms_and_sigma(veh: Vehicle, road: Road, names, T: float, dt: float | None = None):
    """{name: (rms, relative std of the RMS estimate)} for a record of length T (sampled at dt)."""
    rms = rms_freq(veh, road, names)
    f = psd_grid(road)
    psd = output_psd(veh, road, f, names)
    return {n: (rms[n], rms_relative_std(f, psd[n], T, dt)) for n in names}


# --------------------------------------------------------------------------------------------------------------------


def default_vehicle() -> Vehicle:
    return Vehicle()


if __name__ == "__main__":
    veh = Vehicle()
    print("undamped Hz:", np.round(undamped_frequencies(veh), 3))
    print("damped (Hz, zeta):", [(round(a, 3), round(b, 3)) for a, b in damped_modes(veh)])
    for kind in ("cutoff", "band"):
        r = rms_freq(veh, Road(kind=kind))
        print(kind, {k: f"{v:.5g}" for k, v in r.items()})


# --------------------------------------------------------------------------------------------------------------------
# ISO 2631-1:1997 frequency weightings (docs/model/comfort.md), written from the formulas of the spec, not from the Rust code
# --------------------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class WeightingParams:
    """Band-limiting (f1, f2), a-v transition (f3, f4, Q4) and upward step (f5, Q5, f6, Q6; None = no step)."""

    f1: float
    f2: float
    f3: float
    f4: float
    Q4: float
    f5: float | None = None
    Q5: float | None = None
    f6: float | None = None
    Q6: float | None = None


WK = WeightingParams(0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91)  # vertical (z), seat
WD = WeightingParams(0.4, 100.0, 2.0, 2.0, 0.63)  # horizontal (x, y)
WE = WeightingParams(0.4, 100.0, 1.0, 1.0, 0.63)  # rotational (rx, ry, rz)
WEIGHTINGS = {"Wk": WK, "Wd": WD, "We": WE}

# The standard's table, factor × 1000 at the nominal 1/3-octave frequencies 0.1 … 400 Hz (docs/model/comfort.md).
ISO2631_NOMINAL_HZ = (0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8, 1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3,
                      8, 10, 12.5, 16, 20, 25, 31.5, 40, 50, 63, 80, 100, 125, 160, 200, 250, 315, 400)
ISO2631_TABLE = {
    "Wk": (31.2, 48.6, 79.0, 121, 182, 263, 352, 418, 459, 477, 482, 484, 494, 531, 631, 804, 967, 1039, 1054, 1036,
           988, 902, 768, 636, 513, 405, 314, 246, 186, 132, 88.7, 54.0, 28.5, 15.2, 7.90, 3.98, 1.95),
    "Wd": (62.4, 97.3, 158, 243, 365, 530, 713, 853, 944, 992, 1011, 1008, 968, 890, 776, 642, 512, 409, 323, 253,
           202, 161, 125, 100, 80.0, 63.2, 49.4, 38.8, 29.5, 21.1, 14.1, 8.63, 4.55, 2.43, 1.26, 0.64, 0.31),
}


def weighting_response(w: WeightingParams, f) -> np.ndarray:
    """Complex H(j2πf) = Hh·Hl·Ht·Hs, term by term as printed in docs/model/comfort.md (p = j2πf, ωi = 2π fi)."""
    f = np.atleast_1d(np.asarray(f, dtype=float))
    p = 2j * np.pi * f
    w1, w2, w3, w4 = (2 * np.pi * x for x in (w.f1, w.f2, w.f3, w.f4))
    with np.errstate(divide="ignore", invalid="ignore"):
        r = w1 / p
        Hh = np.where(f > 0, 1.0 / (1.0 + math.sqrt(2) * r + r**2), 0.0)
    Hl = 1.0 / (1.0 + math.sqrt(2) * p / w2 + (p / w2) ** 2)
    Ht = (1.0 + p / w3) / (1.0 + p / (w.Q4 * w4) + (p / w4) ** 2)
    if w.f5 is None:
        Hs = 1.0
    else:
        w5, w6 = 2 * np.pi * w.f5, 2 * np.pi * w.f6
        Hs = (w5 / w6) ** 2 * (1.0 + p / (w.Q5 * w5) + (p / w5) ** 2) / (1.0 + p / (w.Q6 * w6) + (p / w6) ** 2)
    return Hh * Hl * Ht * Hs


def weighting_gain(w: WeightingParams, f) -> np.ndarray:
    return np.abs(weighting_response(w, f))


def weighting_sections(w: WeightingParams) -> list[tuple[np.ndarray, np.ndarray]]:
    """The same filter as second-order sections (num, den) in s, highest power first, each den monic."""
    w1, w2, w3, w4 = (2 * np.pi * x for x in (w.f1, w.f2, w.f3, w.f4))
    sec = [
        (np.array([1.0, 0.0, 0.0]), np.array([1.0, math.sqrt(2) * w1, w1**2])),  # Hh = s²/(s² + √2 ω1 s + ω1²)
        (np.array([0.0, 0.0, w2**2]), np.array([1.0, math.sqrt(2) * w2, w2**2])),  # Hl
        (np.array([0.0, w4**2 / w3, w4**2]), np.array([1.0, w4 / w.Q4, w4**2])),  # Ht = ω4²/ω3 (s + ω3)/(…)
    ]
    if w.f5 is not None:
        w5, w6 = 2 * np.pi * w.f5, 2 * np.pi * w.f6
        # (ω5/ω6)² (1 + s/(Q5ω5) + s²/ω5²)/(1 + s/(Q6ω6) + s²/ω6²)
        #   = (s² + ω5/Q5 s + ω5²)/(s² + ω6/Q6 s + ω6²)
        sec.append((np.array([1.0, w5 / w.Q5, w5**2]), np.array([1.0, w6 / w.Q6, w6**2])))
    return sec


def weighting_state_space(w: WeightingParams):
    """(A, B, C, D) of the cascade of `weighting_sections` (controllable canonical form per section)."""
    A = np.zeros((0, 0))
    B = np.zeros((0, 1))
    C = np.zeros((1, 0))
    D = np.ones((1, 1))
    for num, den in weighting_sections(w):
        # section: x' = As x + Bs u, y = Cs x + Ds u; den = s² + a1 s + a0, num = b2 s² + b1 s + b0
        a1, a0 = den[1], den[2]
        b2, b1, b0 = num
        As = np.array([[0.0, 1.0], [-a0, -a1]])
        Bs = np.array([[0.0], [1.0]])
        Cs = np.array([[b0 - b2 * a0, b1 - b2 * a1]])
        Ds = np.array([[b2]])
        # series: previous (A, B, C, D) feeds this section
        n = A.shape[0]
        A = np.block([[A, np.zeros((n, 2))], [Bs @ C, As]])
        B = np.vstack([B, Bs @ D])
        C = np.hstack([Ds @ C, Cs])
        D = Ds @ D
    return A, B, C, D


# The weighted comfort outputs: (FMU output name, weighting, underlying unweighted output of `outputs`)
COMFORT_SIGNALS = {
    "comfort.seat.aw": (WK, "seat.acceleration"),
    "comfort.pitch.aw": (WE, "body.pitchAcceleration"),
}
PITCH_K = 0.4  # m/rad, ISO 2631-1 comfort factor for ry on the seat (docs/model/comfort.md)


def comfort_psd(veh: Vehicle, road: Road, f, names=None) -> dict[str, np.ndarray]:
    """One-sided PSD of the weighted signals: |W(f)|² G_y(f), G_y the coherent front/rear PSD of `output_psd`."""
    names = list(COMFORT_SIGNALS if names is None else names)
    f = np.atleast_1d(np.asarray(f, dtype=float))
    base = output_psd(veh, road, f, [COMFORT_SIGNALS[n][1] for n in names])
    return {n: weighting_gain(COMFORT_SIGNALS[n][0], f) ** 2 * base[COMFORT_SIGNALS[n][1]] for n in names}


def comfort_aw_freq(veh: Vehicle, road: Road, names=None, **kw) -> dict[str, float]:
    """a_w of the weighted signals by the variance integral of |W|² G_y (same grid and convergence check as
    `variance_freq`)."""
    names = list(COMFORT_SIGNALS if names is None else names)
    var = variance_freq(veh, road, names, psd=comfort_psd, **kw)
    return {k: math.sqrt(v) for k, v in var.items()}


def comfort_aw_lyapunov(veh: Vehicle, road: Road, names=None) -> dict[str, float]:
    """a_w for the cut-off road in the time domain: each wheel's augmented state [x; q] extended by the weighting
    filter driven by the unweighted output (seat and pitch accelerations have no road feedthrough), then the
    Lyapunov/Sylvester route of `variance_lyapunov`."""
    if road.kind != "cutoff":
        raise ValueError("the Lyapunov route needs a rational road PSD (cut-off road)")
    names = list(COMFORT_SIGNALS if names is None else names)
    A, B = veh.state_space()
    M, C, K = veh.M(), veh.C(), veh.K()
    Mi = np.linalg.inv(M)
    alpha = 2 * np.pi * road.n_c * road.v
    g = np.pi * N0 * math.sqrt(2 * road.Gd * road.v)
    n = A.shape[0]
    rows = outputs(veh)
    res = {}
    for name in names:
        wpar, base = COMFORT_SIGNALS[name]
        r = rows[base]
        if np.any(r.u) or np.any(r.du) or np.any(r.acc @ Mi @ veh.Kq()):
            raise ValueError(f"{base} has road feedthrough; not supported here")
        cy = np.concatenate([r.q + r.acc @ (-Mi @ K), r.v + r.acc @ (-Mi @ C)])  # y = cy x
        Aw, Bw, Cw, Dw = weighting_state_space(wpar)
        if abs(Dw[0, 0]) > 0:
            raise ValueError("weighting with feedthrough")
        m = Aw.shape[0]
        F = []
        for i in range(2):
            Fi = np.zeros((n + 1 + m, n + 1 + m))
            Fi[:n, :n] = A
            Fi[:n, n] = B[:, i]
            Fi[n, n] = -alpha
            Fi[n + 1:, :n] = Bw @ cy[None, :]
            Fi[n + 1:, n + 1:] = Aw
            F.append(Fi)
        G = np.zeros((n + 1 + m, 1))
        G[n, 0] = g
        GG = G @ G.T
        Sf = sla.solve_continuous_lyapunov(F[0], -GG)
        Sr = sla.solve_continuous_lyapunov(F[1], -GG)
        Y = sla.solve_sylvester(F[0], F[1].T, -GG)
        X = sla.expm(F[0] * veh.L / road.v) @ Y
        c = np.concatenate([np.zeros(n + 1), Cw[0]])
        res[name] = math.sqrt(float(c @ Sf @ c + c @ Sr @ c + 2 * c @ X @ c))
    return res


def expected_comfort_aw_and_sigma(veh: Vehicle, road: Road, T: float, dt: float | None = None, names=None):
    """{name: (a_w exact, relative std of the a_w estimate from a record of length T sampled at dt)}: the scatter
    helper `rms_relative_std` applied to the weighted PSD."""
    names = list(COMFORT_SIGNALS if names is None else names)
    aw = comfort_aw_freq(veh, road, names)
    f = psd_grid(road)
    psd = comfort_psd(veh, road, f, names)
    return {n: (aw[n], rms_relative_std(f, psd[n], T, dt)) for n in names}


def engine_frequency_response(veh: Vehicle, f, names=None) -> dict[str, np.ndarray]:
    """Complex response of each output (of `outputs`, road held at zero) to a unit engine force P = e^{jωt} on the
    engine mass (docs/model/vehicle.md: e₃ P)."""
    f = np.atleast_1d(np.asarray(f, dtype=float))
    w = 2 * np.pi * f
    M, C, K = veh.M(), veh.C(), veh.K()
    Z = K[None] + 1j * w[:, None, None] * C[None] - (w**2)[:, None, None] * M[None]
    e3 = np.zeros((5, 1))
    e3[2, 0] = 1.0
    Q = np.linalg.solve(Z, np.broadcast_to(e3, (len(f), 5, 1)))[:, :, 0]
    rows = outputs(veh)
    names = rows.keys() if names is None else names
    H = {}
    for n in names:
        r = rows[n]
        P = r.q[None, :] + 1j * w[:, None] * r.v[None, :] - (w**2)[:, None] * r.acc[None, :]
        H[n] = np.einsum("fi,fi->f", P, Q)
    return H


def engine_sine_amplitudes(veh: Vehicle, f, unbalance: float) -> dict[str, np.ndarray]:
    """Steady-state amplitudes for the engine force U ω² cos ωt (order and speed folded into f, Hz), road at zero:
    seat acceleration, Wk-weighted seat acceleration, pitch acceleration, We-weighted pitch acceleration."""
    f = np.atleast_1d(np.asarray(f, dtype=float))
    force = unbalance * (2 * np.pi * f) ** 2
    H = engine_frequency_response(veh, f, ["seat.acceleration", "body.pitchAcceleration"])
    seat = np.abs(H["seat.acceleration"]) * force
    pitch = np.abs(H["body.pitchAcceleration"]) * force
    return {"seat": seat, "seat_weighted": seat * weighting_gain(WK, f),
            "pitch": pitch, "pitch_weighted": pitch * weighting_gain(WE, f)}
