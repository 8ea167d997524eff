"""Exact ride answers for the 5-DOF half vehicle, computed from the model equations.

Everything here follows `../shared/spec/ride-model.md`:
  §1 equations  M q'' + C q' + K q = Kq u + Cq u'  with q = [zb, theta, ze, zf, zr], u = [qf, qr]
  §2 default vehicle, §3 tyre stiffness law (Rhyne 2005), §4 road PSD (ISO 8608), §7 verification.

Nothing in this module is a pasted result: the numbers printed in the spec are only used by
`test_analytic.py` to check that this module reproduces the spec's own closed forms and eigenvalues.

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

# ISO 8608 class means Gd(n0), m³ (spec §4): A = 16e-6, each class ×4.
ROAD_CLASSES = {c: 16e-6 * 4**i for i, c in enumerate("ABCDEFGH")}


# --------------------------------------------------------------------------------------------------------------------
# Vehicle (spec §2, §3)
# --------------------------------------------------------------------------------------------------------------------


def tire_stiffness(pressure: float = 250e3, width: float = 0.195, rim_diameter: float = 0.381) -> float:
    """Per-tyre vertical stiffness in N/m (Rhyne 2005, spec §3).

    k [kgf/mm] = 0.00028 · p[kPa] · sqrt(W[mm] · D_rim[mm]) + 3.45
    """
    k_kgf_mm = 0.00028 * (pressure / 1e3) * math.sqrt((width * 1e3) * (rim_diameter * 1e3)) + 3.45
    return k_kgf_mm * G0 * 1e3  # kgf/mm → N/m


@dataclass
class Vehicle:
    """Half-vehicle parameters, SI units; axle values lump both wheels of the axle (spec §2)."""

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
    # None: two tyres per axle at the pressure law's stiffness (spec §2: ktf = ktr = 2 × tyre stiffness)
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

    # --- matrices (spec §1) ---------------------------------------------------------------------------------------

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
    """The FMU's outputs (names of `fmu-interface.md`) as linear combinations of q, q', q'', u, u'."""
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
# Road (spec §4) and output PSD (spec §7)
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
                  return_error: bool = False):
    """Variance of each output by integrating its one-sided PSD.

    Grid: logarithmic, Simpson in ln f, `points_per_decade` (the lightest modal damping ζ ≈ 0.09 gives a
    half-power width of ~2 Hz at 10 Hz, i.e. ~0.09 decade, covered by hundreds of points). Hard band: exactly
    [n_min v, n_max v] (the integrand jumps at the edges, so the edges are the grid ends). Cut-off road: [f_floor,
    f_ceil] plus end corrections — below f_floor the integrand is at most constant (∫ ≈ G(f_floor) f_floor) and above
    f_ceil it decays at least as f⁻² (∫ ≈ G(f_ceil) f_ceil). With `check`, the integral is repeated with half the
    points; the relative difference must be below `rtol`, else the grid is refined (up to 4 times).
    """
    names = list(OUTPUT_NAMES if names is None else names)
    lo, hi = road.band_hz()
    if lo is None:
        lo, hi, ends = f_floor, f_ceil, True
    else:
        ends = False
    decades = math.log10(hi / lo)

    def integrate(ppd):
        res, f, vals = _simpson_log(lambda ff: output_psd(veh, road, ff, names), lo, hi,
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
# Lyapunov / Sylvester route (spec §7), cut-off road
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
        raise ValueError("tyre damping with a white road velocity gives unbounded variances (spec §7)")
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
# Quarter car closed forms (spec §7)
# --------------------------------------------------------------------------------------------------------------------


def quarter_car_closed_form(ms, mu, ks, cs, kt, Gd, v):
    """(var(zs''), var(zs − zu)) for a white road velocity of two-sided intensity W = 2π² Gd n0² v
    (one-sided G_q' = 4π² Gd n0² v = 2W, spec §4/§7)."""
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
