"""Linear analysis: modes about the equilibrium and the critical (hunting) speed.

The equations of motion M q̈ = f(q, v, track) (model.py) are linearised about the static
(or steady-curving) equilibrium q₀ = model.equilibrium(track), v = 0:

    M δq̈ = J_q δq + J_v δv,    J_q = ∂f/∂q,  J_v = ∂f/∂v   (central differences of the
                                                              compiled model.forces)

The longitudinal coordinate x (index 0) is cyclic: no force depends on x or ẋ (J_q and J_v
have a zero column 0; linearise() checks it) and, on straight track, no force acts along it.
It is not simply deleted (that would hold the wagon longitudinally, as if tied to the ground):
it is condensed exactly. Its equation M_xx ẍ + M_xr q̈_r = f_x gives ẍ in terms of q̈_r, and
the remaining 43 coordinates r obey

    M_r q̈_r = J_q,r q_r + J_v,r q̇_r,   M_r = M_rr − M_rx M_xr / M_xx  (Schur complement)
    J_·,r = J_·[r, r] − M_rx J_·[x, r] / M_xx

(the free-rolling wagon: longitudinal momentum is conserved, so pitching of the cargo, which
sits high, drags the whole wagon back and forth and lowers the effective pitch inertia by
about 10 %). This removes the double zero eigenvalue of x without changing any other one.
In mode shapes x is reconstructed from ẍ = (f_x − M_xr q̈_r)/M_xx.

Dry friction (wedges, centre plate, axle boxes) is a pre-slip stiffness in series with a
Coulomb limit: piecewise linear, so two linear limits bracket it:

    friction="stuck"       every friction element below its limit: a spring of its pre-slip
                           stiffness (central.preslip_stiffness_*, centre_plate.preslip_stiffness,
                           axlebox.preslip_stiffness_*) in parallel with the suspension — the
                           small-amplitude behaviour, as long as no element reaches its limit.
    friction="sliding"     every friction element at its limit: a constant friction force adds
                           neither stiffness nor damping, so the friction drops out and the
                           √(k/m) estimates of the suspension hold. Without S_ψ the bogies are
                           free to yaw against the body: the hunting of this limit is the
                           hunting of an unrestrained three-piece bogie (large amplitudes).

Speed enters the linear system through the creep forces (lateral and yaw damping F/v, i.e.
the kinematic coupling of conicity): critical_speed() rebuilds the model per speed.

    sys = linearise(WagonModel(), friction="sliding")
    res = modes(sys)
    print(res.table())
    crit = critical_speed(Parameters(), 5, 60, friction="stuck")
    print(report(Parameters()))
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .model import TrackInput, WagonModel
from .parameters import Parameters
from .topology import THREE_PIECE_NAMES, X

FRICTION_PARAMETERS = ("central.friction_z", "central.friction_y", "central.friction_yaw",
                       "central.friction_coefficient_z", "central.friction_coefficient_y",
                       "centre_plate.friction_moment", "centre_plate.friction_coefficient",
                       "side_bearer.friction_coefficient", "axlebox.friction_z", "axlebox.friction_y",
                       "axlebox.friction_yaw")
FRICTION_CHOICES = ("stuck", "sliding")

# empty wagon: cargo.mass must be > 0 (the cargo stays a body with its securing elements), so
# the empty wagon carries a 1 kg "cargo" with the inertias of the 8 × 2.5 × 2 m box scaled to
# 1 kg. On its four securing elements (4 × 5 MN/m, 4 × 20 kN·s/m) it is heavily overdamped
# (real eigenvalues near −250 and −8·10⁴ 1/s), far from every wagon mode, and it adds 1e-5 to
# the sprung mass. Dry-friction parameters are left as they are: the wedge friction limits and
# the centre-plate moment follow the loads (central.friction_law, centre_plate.friction_law).
EMPTY_CARGO = {"cargo.mass": 1.0, "cargo.inertia_x": 0.86, "cargo.inertia_y": 5.7,
               "cargo.inertia_z": 5.9}


def frictionless(params: Parameters) -> Parameters:
    """The parameter set with every dry-friction force and moment set to 0."""
    return params.updated({k: 0.0 for k in FRICTION_PARAMETERS})


def empty(params: Parameters) -> Parameters:
    """The empty wagon (see EMPTY_CARGO), cargo at the body's centre line."""
    return params.updated({**EMPTY_CARGO, "cargo.shift_x": 0.0, "cargo.shift_y": 0.0})


@dataclass
class LinearSystem:
    """M δq̈ = Jq δq + Jv δv about (q0, v = 0), and its x-condensed 43-coordinate form."""
    model: WagonModel
    track: TrackInput
    friction: str
    q0: np.ndarray          # equilibrium (n = 44, or 48 with the three-piece bogie)
    f0: np.ndarray          # f(q0, 0): ≈ 0 except the x row in curves
    Jq: np.ndarray          # ∂f/∂q (n×n)
    Jv: np.ndarray          # ∂f/∂v (n×n)
    M_r: np.ndarray         # (n−1)×(n−1), x condensed (Schur complement)
    K_r: np.ndarray         # −∂f_r/∂q_r (with the x row folded in)
    C_r: np.ndarray         # −∂f_r/∂v_r
    free: np.ndarray        # the coordinates kept: all but x
    slip: np.ndarray | None = None  # friction slips held ("stuck"), None: relaxed ("sliding")

    @property
    def M(self):
        return self.model.M

    def force(self, dq, dv=None):
        """The linear model of f(q0 + dq, dv) (with the slips `slip`): f0 + Jq dq + Jv dv (44)."""
        dv = np.zeros(self.model.n) if dv is None else np.asarray(dv, float)
        return self.f0 + self.Jq @ np.asarray(dq, float) + self.Jv @ dv

    def state_matrix(self):
        """A (82×82) of d/dt (q_r, v_r) = A (q_r, v_r)."""
        n = len(self.free)
        Ki = np.linalg.solve(self.M_r, self.K_r)
        Ci = np.linalg.solve(self.M_r, self.C_r)
        return np.block([[np.zeros((n, n)), np.eye(n)], [-Ki, -Ci]])

    def full_shape(self, lam, x_r):
        """Mode shape in all coordinates: x from its (condensed) equation."""
        M, r = self.model.M, self.free
        q = np.zeros(self.model.n, complex)
        q[r] = x_r
        if lam != 0:
            # M_xx λ² x + M_xr λ² q_r = (Jq[x, r] + λ Jv[x, r]) q_r
            rhs = (self.Jq[X, r] + lam * self.Jv[X, r]) @ x_r - lam * lam * (M[X, r] @ x_r)
            q[X] = rhs / (lam * lam * M[X, X])
        return q


def _as_model(model, friction) -> WagonModel:
    if friction not in FRICTION_CHOICES:
        raise ValueError(f"friction must be one of {FRICTION_CHOICES}, not {friction!r}")
    if model is None:
        model = Parameters()
    return model if isinstance(model, WagonModel) else WagonModel(model)


def linearise(model=None, track: TrackInput | None = None, friction: str = "stuck") -> LinearSystem:
    """Linearise M q̈ = f(q, v, track) about model.equilibrium(track), v = 0.

    model: a WagonModel or Parameters (default: the default parameters). friction: see the
    module docstring: "stuck" holds the friction elements' slips at the equilibrium (they
    are relaxed there), "sliding" relaxes them at every displaced state (no friction force)."""
    m = _as_model(model, friction)
    track = track or TrackInput()
    q0 = m.equilibrium(track)
    v0 = np.zeros(m.n)
    slip = m.friction_deformation(q0, track) if friction == "stuck" else None
    f0 = m.forces(q0, v0, track, slip)
    Jq = m.force_jacobian(q0, v0, track, "q", slip=slip)
    Jv = m.force_jacobian(q0, v0, track, "v", slip=slip)
    scale_q, scale_v = max(1.0, np.abs(Jq).max()), max(1.0, np.abs(Jv).max())
    if np.abs(Jq[:, X]).max() > 1e-9 * scale_q or np.abs(Jv[:, X]).max() > 1e-9 * scale_v:
        raise RuntimeError("forces depend on the longitudinal coordinate x: it cannot be condensed")
    M, r = m.M, m.free     # x condensed; with an external track its held rail coordinates left out (a rail at rest)
    a = M[r, X] / M[X, X]                      # ẍ = (f_x − M_xr q̈_r)/M_xx
    M_r = M[np.ix_(r, r)] - np.outer(a, M[X, r])
    K_r = -(Jq[np.ix_(r, r)] - np.outer(a, Jq[X, r]))
    C_r = -(Jv[np.ix_(r, r)] - np.outer(a, Jv[X, r]))
    return LinearSystem(m, track, friction, q0, f0, Jq, Jv, 0.5 * (M_r + M_r.T), K_r, C_r, r, slip=slip)


@dataclass
class Mode:
    """One eigenvalue λ of the first-order system (for a complex pair, the one with Im λ > 0)."""
    eigenvalue: complex
    shape: np.ndarray        # complex, all 44 coordinates, largest kinetic-energy component real 1
    energy: np.ndarray       # kinetic-energy share of each coordinate (sums to 1)

    @property
    def frequency(self):
        """Undamped natural frequency |λ|/2π (Hz)."""
        return abs(self.eigenvalue) / (2 * math.pi)

    @property
    def damped_frequency(self):
        """Im λ/2π (Hz)."""
        return abs(self.eigenvalue.imag) / (2 * math.pi)

    @property
    def damping_ratio(self):
        lam = self.eigenvalue
        return -lam.real / abs(lam) if lam != 0 else 0.0

    @property
    def names(self) -> list[str]:
        """The coordinates' names (topology): the paper's 44, and the three-piece bogie's wheelset yaws."""
        return THREE_PIECE_NAMES[:len(self.energy)]

    @property
    def dominant(self) -> str:
        return self.names[int(np.argmax(self.energy))]

    def shares(self, n=3):
        """The n largest kinetic-energy shares as (coordinate, share)."""
        order = np.argsort(self.energy)[::-1][:n]
        return [(self.names[k], float(self.energy[k])) for k in order]

    def group_share(self, names):
        return float(sum(self.energy[self.names.index(n)] for n in names))

    def __str__(self):
        top = ", ".join(f"{n} {s:.0%}" for n, s in self.shares())
        return (f"{self.frequency:8.3f} Hz  ζ = {self.damping_ratio:6.3f}  "
                f"λ = {self.eigenvalue.real:.4g}{self.eigenvalue.imag:+.4g}j  [{top}]")


@dataclass
class ModalResult:
    system: LinearSystem
    eigenvalues: np.ndarray          # all 82, unsorted
    oscillatory: list                # Mode, one per complex pair, by natural frequency
    real: list                       # Mode for the real (overdamped) eigenvalues, by |λ|

    @property
    def max_real_part(self):
        return float(self.eigenvalues.real.max())

    def least_stable(self) -> Mode:
        return max(self.oscillatory + self.real, key=lambda m: m.eigenvalue.real)

    def find(self, coordinates, min_share=0.0) -> Mode | None:
        """The lowest oscillatory mode whose dominant coordinate is one of `coordinates` (and
        whose energy share in them together is at least min_share)."""
        coordinates = (coordinates,) if isinstance(coordinates, str) else tuple(coordinates)
        for m in self.oscillatory:
            if m.dominant in coordinates and m.group_share(coordinates) >= min_share:
                return m
        return None

    def table(self, max_frequency=np.inf) -> str:
        lines = [f"oscillatory modes ({self.system.friction} friction, v = {self.system.model.speed:g} m/s):"]
        lines += ["  " + str(m) for m in self.oscillatory if m.frequency <= max_frequency]
        lines.append("real eigenvalues (1/s):")
        lines += [f"  {m.eigenvalue.real:12.4g}  [{m.dominant}]" for m in self.real
                  if abs(m.eigenvalue) <= 2 * math.pi * max_frequency]
        return "\n".join(lines)


def _mode(system: LinearSystem, lam, x_r) -> Mode:
    q = system.full_shape(lam, x_r)
    Mq = system.model.M @ q
    e = np.real(np.conj(q) * Mq)
    tot = e.sum()
    e = e / tot if tot > 0 else np.abs(q) ** 2 / np.sum(np.abs(q) ** 2)
    k = int(np.argmax(e))
    q = q / q[k]
    return Mode(complex(lam), q, e)


def modes(system=None, track: TrackInput | None = None, friction: str = "stuck",
          imag_tol: float = 1e-3) -> ModalResult:
    """Eigenvalues and modes of the linearised system (a LinearSystem, or a model/Parameters
    to linearise with `track` and `friction`). Complex pairs become one Mode each, sorted by
    undamped natural frequency; real (overdamped) eigenvalues are reported separately."""
    if not isinstance(system, LinearSystem):
        system = linearise(system, track, friction)
    A = system.state_matrix()
    lam, V = np.linalg.eig(A)
    n = len(system.free)
    osc, real = [], []
    for k in range(len(lam)):
        l = lam[k]
        if abs(l.imag) <= imag_tol * max(1.0, abs(l)):
            real.append(_mode(system, complex(l.real, 0.0), np.real(V[:n, k])))
        elif l.imag > 0:
            osc.append(_mode(system, l, V[:n, k]))
    osc.sort(key=lambda m: m.frequency)
    real.sort(key=lambda m: abs(m.eigenvalue))
    return ModalResult(system, lam, osc, real)


# -- critical speed ------------------------------------------------------------------------
@dataclass
class CriticalSpeed:
    speed: float                 # m/s, lowest speed of instability (bisection midpoint)
    mode: Mode                   # the unstable mode just above it
    friction: str
    bracket: tuple               # (stable speed, unstable speed), m/s
    scan: list                   # (speed, max Re λ, dominant coordinate, frequency Hz)
    below_range: bool = False    # unstable already at v_min

    @property
    def frequency(self):
        return self.mode.damped_frequency

    @property
    def dominant(self):
        return self.mode.dominant

    def __str__(self):
        pre = "≤ " if self.below_range else ""
        return (f"critical speed {pre}{self.speed:.2f} m/s = {pre}{self.speed * 3.6:.1f} km/h "
                f"({self.friction} friction): unstable mode {self.frequency:.2f} Hz, dominated by "
                f"{self.dominant} ({', '.join(f'{n} {s:.0%}' for n, s in self.mode.shares())})")


def stability(params: Parameters, speed: float, friction: str = "stuck",
              track: TrackInput | None = None) -> ModalResult:
    """Modes at one speed (model rebuilt)."""
    return modes(WagonModel(params.replace(speed=speed)), track, friction)


def critical_speed(params: Parameters, v_min: float = 5.0, v_max: float = 60.0,
                   friction: str = "stuck", n_scan: int = 12, tol: float = 0.05,
                   threshold: float = 0.0, track: TrackInput | None = None) -> CriticalSpeed | None:
    """Lowest speed in [v_min, v_max] at which some eigenvalue has Re λ > threshold (1/s).

    A scan over n_scan + 1 equally spaced speeds finds the first unstable one; bisection then
    narrows the bracket to `tol` (m/s). The model is rebuilt per speed. Returns None if the
    wagon is stable over the whole range. (A scan can step over a stability window narrower
    than (v_max − v_min)/n_scan.)"""
    if not 0 < v_min < v_max:
        raise ValueError("need 0 < v_min < v_max")
    scan = []

    def alpha(v):
        res = stability(params, v, friction, track)
        m = res.least_stable()
        scan.append((v, m.eigenvalue.real, m.dominant, m.damped_frequency))
        return m.eigenvalue.real, m

    speeds = np.linspace(v_min, v_max, n_scan + 1)
    lo = None
    for v in speeds:
        a, m = alpha(v)
        if a > threshold:
            if lo is None:
                return CriticalSpeed(v, m, friction, (v, v), scan, below_range=True)
            hi, m_hi = v, m
            break
        lo = v
    else:
        return None
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        a, m = alpha(mid)
        if a > threshold:
            hi, m_hi = mid, m
        else:
            lo = mid
    scan.sort()
    return CriticalSpeed(0.5 * (lo + hi), m_hi, friction, (lo, hi), scan)


# -- report --------------------------------------------------------------------------------
BODY_MODES = (("bounce", ("z",)), ("pitch", ("pitch",)),
              ("lateral / roll", ("y", "roll", "cargo_y")), ("yaw", ("yaw", "cargo_yaw")))


def body_modes(result: ModalResult, max_frequency: float = 20.0, min_share: float = 0.5) -> dict:
    """The main body modes: for each of BODY_MODES the oscillatory modes below max_frequency
    (Hz) that are dominated by its coordinates, with at least min_share of the kinetic energy in
    them together. In the lateral and yaw groups these include the kinematic (hunting-type)
    modes, whose frequency grows with speed."""
    out = {}
    for name, coords in BODY_MODES:
        out[name] = [m for m in result.oscillatory if m.frequency <= max_frequency
                     and m.dominant in coords and m.group_share(coords) >= min_share]
    return out


def bogie_kinematic_wavelength(params: Parameters) -> float:
    """Kinematic wavelength (m) of a rigid two-axle bogie (Wickens):
    2π·√(r·b₂/λ · (1 + ℓ₁²/b₂²)); the free wheelset's Klingel wavelength times √(1 + ℓ₁²/b₂²)."""
    r, b2, l1 = params["wheel.radius"], params["wheel.half_contact_spacing"], params["bogie.half_wheelbase"]
    return 2 * math.pi * math.sqrt(r * b2 / params["wheel.conicity"] * (1 + (l1 / b2) ** 2))


def _shares(m: Mode) -> str:
    return ", ".join(f"{n} {s:.0%}" for n, s in m.shares())


def report(params: Parameters | None = None, v_min: float = 5.0, v_max: float = 60.0) -> str:
    """Natural frequencies of the main body modes (at params' speed) and the critical speeds in
    [v_min, v_max], for the loaded wagon (params) and the empty one (empty(params)), with both
    friction linearisations."""
    params = params or Parameters()
    cases = (("loaded", params), ("empty", empty(params)))
    v = params["speed"]
    Lk = bogie_kinematic_wavelength(params)
    out = [f"FlatWagon linear analysis: loaded = cargo {params['cargo.mass'] / 1000:g} t "
           f"(shift x {params['cargo.shift_x']:g} m, y {params['cargo.shift_y']:g} m); "
           f"empty = {EMPTY_CARGO['cargo.mass']:g} kg cargo",
           f"modes at v = {v:g} m/s ({v * 3.6:.0f} km/h); rigid-bogie kinematic wavelength "
           f"{Lk:.1f} m, i.e. v/L = {v / Lk:.2f} Hz"]
    for friction in FRICTION_CHOICES:
        out.append(f"\nbody modes, friction = {friction}:")
        for cname, p in cases:
            groups = body_modes(modes(WagonModel(p), friction=friction))
            for gname, _ in BODY_MODES:
                ms = groups[gname]
                if not ms:
                    out.append(f"  {cname:6s} {gname:15s} none below 20 Hz")
                for m in ms:
                    out.append(f"  {cname:6s} {gname:15s} {m.frequency:6.2f} Hz  ζ = {m.damping_ratio:5.3f}"
                               f"  [{_shares(m)}]")
    out.append(f"\ncritical speeds in [{v_min:g}, {v_max:g}] m/s:")
    for friction in FRICTION_CHOICES:
        for cname, p in cases:
            c = critical_speed(p, v_min, v_max, friction=friction)
            out.append(f"  {cname:6s} {friction:10s} " + (str(c) if c else "stable in the whole range"))
    return "\n".join(out) + "\n"
