"""Wheel–rail contact geometry of a profile pair, computed once before a run (pure numpy/scipy).

Frames: the track frame of the LEFT rail, Y (m) lateral from the track centre line, positive
outward (to the left), Z (m) up; the right side is its mirror image. The wheel profile is
placed by the pair's back-to-back distance (flange backs at ±back_to_back/2), the rail by the
cant (rotated about its crown so that the head faces the track centre) and the gauge (the
gauge face at gauge_depth below the rail top at Y = gauge/2).

Rigid contact of one wheel: the wheel, at lateral shift y and roll φ of its wheelset, must be
lifted by h = max over the wheel's points s of [Z_rail(Y(s)) − Z_wheel(s)] to touch; the
maximising s is the contact point (where the two profiles have the same slope). The maximum
is found on the profile's own points and refined by a bounded Brent search on the cubic
splines through them (the profiles' interpolant: a natural choice for points 0.1 mm apart).

Two tables are built (docs/model.md, "Contact geometry tables"):
* `wheel_table`: per wheel over u, the wheel's outward shift relative to its rail at zero roll
  (the quantities the compiled step interpolates), one set per contact CANDIDATE: the wheel
  profile is cut where the contact point jumps (tread → flange root → flange), so each
  candidate varies smoothly with u and two-point contact is where two candidates touch;
* `wheelset_table`: over the wheelset's lateral displacement y with the roll solved so that
  both wheels touch (the Manchester benchmark's quantities, and the input of the equivalent
  conicity).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline, PchipInterpolator
from scipy.optimize import brentq, minimize_scalar

from .profiles import ProfileError, ProfilePair, load, pair as named_pair

MAX_RAIL_SLOPE_DEG = 85.0  # the rail is kept up to this inclination (the flank below never bears)
JUMP = 1e-3  # m: a contact point moving this far between neighbouring grid points may have jumped
VALLEY = 1e-7  # m: ... if the gap function dips and rises again this much between them
NO_CONTACT_LIFT = -1.0  # m: a candidate's lift where it is no contact (see wheel_table)


class NoRail(ProfileError):
    """The wheel (or the part of it searched) is over no rail."""


class NoOscillation(ValueError):
    """No kinematic oscillation about y = 0 at the amplitude asked (equivalent_conicity)."""


@dataclass(frozen=True)
class Contact:
    """One wheel's rigid contact: lift h (m), wheel point s (m from the taping line, field
    side +), track point Y (m from the track centre, outward +), contact angle tan γ (slope of
    the rail at the point in the track frame, > 0 rising outward), the wheel curve's σ."""
    lift: float
    s: float
    y: float
    tan_gamma: float
    sigma: float   # the wheel curve's parameter at the point
    at_edge: bool = False


def _arc_spline(x, z):
    """Cubic spline of the points (x, z) over their chord length σ (m) (a parametric curve:
    its derivatives stay bounded where the profile is steep, unlike z(x))."""
    sigma = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(z)))])
    return sigma, CubicSpline(sigma, np.column_stack([x, z]))


class PairGeometry:
    """The smooth surfaces of a profile pair placed on the track (left side)."""

    def __init__(self, profile_pair: ProfilePair | str):
        p = named_pair(profile_pair) if isinstance(profile_pair, str) else profile_pair
        self.pair = p
        wheel, rail = load(p.wheel), load(p.rail)
        if wheel.kind != "wheel" or rail.kind != "rail":
            raise ProfileError(f"pair needs a wheel and a rail profile, got {wheel.kind} "
                               f"{p.wheel!r} and {rail.kind} {p.rail!r}")
        if "flange_back_mm" not in wheel.header:
            raise ProfileError(f"wheel profile {p.wheel!r} has no header 'flange_back_mm' (the "
                               "flange back's lateral coordinate, which the back-to-back places)")
        self.r0 = p.nominal_radius
        self.taping = p.back_to_back / 2 - float(wheel.header["flange_back_mm"]) * 1e-3
        self.wheel_sigma, self.wheel = _arc_spline(wheel.y, wheel.value)   # σ → (s, ρ)
        # rail: cant about the crown (field side up), the part below MAX_RAIL_SLOPE_DEG kept
        a = math.atan(p.cant)
        Y = math.cos(a) * rail.y - math.sin(a) * rail.value
        Z = math.sin(a) * rail.y + math.cos(a) * rail.value
        top = int(np.argmax(Z))
        slope = np.degrees(np.arctan2(np.diff(Z), np.diff(Y)))
        steep = np.abs(slope) > MAX_RAIL_SLOPE_DEG
        lo = max((k + 1 for k in range(top) if steep[k]), default=0)
        hi = min((k for k in range(top, steep.size) if steep[k]), default=steep.size)
        sigma, curve = _arc_spline(Y, Z)
        # the rail top (its highest point) and the gauge face (gauge side, gauge_depth below)
        res = minimize_scalar(lambda t: -curve(t)[1], bounds=(sigma[max(top - 1, 0)], sigma[top + 1]),
                              method="bounded", options={"xatol": 1e-12})
        z_top = float(curve(res.x)[1])
        g = np.nonzero(Z[:top + 1] - z_top <= -p.gauge_depth)[0]
        if g.size == 0:
            raise ProfileError(f"rail {p.rail!r} does not reach gauge_depth = {p.gauge_depth} m "
                               "below its top on the gauge side")
        t = brentq(lambda t: curve(t)[1] - z_top + p.gauge_depth, sigma[g[-1]], sigma[g[-1] + 1],
                   xtol=1e-14)
        y_gauge = float(curve(t)[0])
        self.rail_points = np.column_stack([Y[lo:hi + 1] + p.gauge / 2 - y_gauge, Z[lo:hi + 1] - z_top])
        self.rail_sigma, self.rail = _arc_spline(*self.rail_points.T)      # τ → (Y, Z)
        self.rail_d = (self.rail, self.rail.derivative(), self.rail.derivative(2))
        self.wheel_d = (self.wheel, self.wheel.derivative(), self.wheel.derivative(2))
        self.wheel_s = self.wheel(self.wheel_sigma)[:, 0]

    def rail_at(self, Y):
        """Rail height Z (m), slope dZ/dY, curvature d²Z/dY² and curve parameter τ at track
        abscissae Y (Z nan where the rail does not reach): τ(Y) by Newton from the chord-wise
        guess (3 steps: quadratic convergence from an error of (0.1 mm)²·κ)."""
        Y = np.asarray(Y, dtype=float)
        P = self.rail_points
        c0, c1, c2 = self.rail_d
        tau = np.interp(Y, P[:, 0], self.rail_sigma)
        for _ in range(3):
            tau = np.clip(tau - (c0(tau)[..., 0] - Y) / c1(tau)[..., 0], 0.0, self.rail_sigma[-1])
        p0, p1, p2 = c0(tau), c1(tau), c2(tau)
        zr = np.where((Y >= P[0, 0]) & (Y <= P[-1, 0]), p0[..., 1], np.nan)
        slope = p1[..., 1] / p1[..., 0]
        curv = (p2[..., 1] * p1[..., 0] - p1[..., 1] * p2[..., 0]) / p1[..., 0] ** 3
        return zr, slope, curv, tau

    def wheel_point(self, sigma, y, roll, order=0):
        """Track-frame point (Y, Z) of the left wheel's point σ (its lift not included) for a
        wheelset shifted by y (to the left) and rolled by φ (left side up); order 1, 2: the
        derivatives dY/dσ, dZ/dσ (or the second ones) instead."""
        sr = self.wheel_d[order](sigma)
        c, sn = math.cos(roll), math.sin(roll)
        if order:
            return c * sr[..., 0] + sn * sr[..., 1], sn * sr[..., 0] - c * sr[..., 1]
        Yw = self.taping + sr[..., 0]
        Zw = -(self.r0 + sr[..., 1])
        return y + c * Yw - sn * Zw, sn * Yw + c * Zw

    def gap_gain(self, sigma, y, roll):
        """Z_rail − Z_wheel under the wheel's point σ (NO_CONTACT_LIFT where no rail lies
        under it)."""
        Y, Z = self.wheel_point(sigma, y, roll)
        zr = self.rail_at(Y)[0]
        return np.where(np.isfinite(zr), zr - Z, NO_CONTACT_LIFT)

    def contact(self, y, roll=0.0, s_range=(-np.inf, np.inf)) -> Contact:
        """Rigid contact of the left wheel (wheelset shift y outward, roll φ, left side up),
        restricted to wheel points s in s_range: the best of the profile's points, refined by
        safeguarded Newton on the gap function's slope between its neighbours. at_edge: the
        highest point is the end of the part searched (not a contact of two tangent surfaces)."""
        sig = self.wheel_sigma
        inside = np.nonzero((self.wheel_s >= s_range[0]) & (self.wheel_s <= s_range[1]))[0]
        if inside.size == 0:
            raise NoRail(f"no wheel point in s_range {s_range}")
        f = self.gap_gain(sig[inside], y, roll)
        i = int(np.argmax(f))
        if f[i] <= NO_CONTACT_LIFT:
            raise NoRail(f"no rail under the wheel's part s in {s_range} m at y = {y} m")
        lo = sig[inside[max(i - 1, 0)]]
        hi = sig[inside[min(i + 1, inside.size - 1)]]
        t = sig[inside[i]]
        for _ in range(60):
            Y, _ = self.wheel_point(t, y, roll)
            _, zy, zyy, _ = self.rail_at(Y)
            Y1, Z1 = self.wheel_point(t, y, roll, 1)
            Y2, Z2 = self.wheel_point(t, y, roll, 2)
            d1 = zy * Y1 - Z1                      # df/dσ
            d2 = zyy * Y1 * Y1 + zy * Y2 - Z2      # d²f/dσ²
            if d1 > 0:
                lo = t
            else:
                hi = t
            step = -d1 / d2 if d2 < 0 else np.inf
            t_new = t + step if lo < t + step < hi else 0.5 * (lo + hi)
            if abs(t_new - t) < 1e-14 or hi - lo < 1e-14:
                t = t_new
                break
            t = t_new
        t = float(t)
        edge = ((i == 0 and inside[0] > 0) or (i == inside.size - 1 and inside[-1] < sig.size - 1)) \
            and min(t - sig[inside[0]], sig[inside[-1]] - t) < 1e-12
        Y, Z = self.wheel_point(t, y, roll)
        zr, slope, _, _ = self.rail_at(Y)
        return Contact(float(zr - Z), float(self.wheel(t)[0]), float(Y), float(slope), t, bool(edge))

    def contact_right(self, y, roll=0.0, s_range=(-np.inf, np.inf)) -> Contact:
        """The right wheel by mirror symmetry (Y of the result is the mirror image's)."""
        return self.contact(-y, -roll, s_range)

    def wheelset(self, y):
        """Rigid wheelset at lateral displacement y (to the left): the roll φ (left side up)
        that lets both wheels touch, and both contacts (the right one in its mirror frame)."""
        miss = lambda phi: self.contact(y, phi).lift - self.contact_right(y, phi).lift
        bound = 0.05
        phi = brentq(miss, -bound, bound, xtol=1e-14)
        return phi, self.contact(y, phi), self.contact_right(y, phi)

    def radius_gain(self, c: Contact):
        return float(self.wheel(c.sigma)[1])

    def curvatures(self, c: Contact):
        """Lateral curvatures (1/m) at a contact, convex positive: of the wheel's surface
        (Z = −(r0 + ρ) curving up away from the rail) and of the rail head."""
        d1, d2 = self.wheel.derivative()(c.sigma), self.wheel.derivative(2)(c.sigma)
        kw = (d1[1] * d2[0] - d1[0] * d2[1]) / math.hypot(d1[0], d1[1]) ** 3
        tau = self.rail_at(c.y)[3]
        r1, r2 = self.rail.derivative()(tau), self.rail.derivative(2)(tau)
        kr = -(r1[0] * r2[1] - r1[1] * r2[0]) / math.hypot(r1[0], r1[1]) ** 3
        return float(kw), float(kr)


def _cuts(geom: PairGeometry, u, contacts):
    """Where the contact point (of the whole wheel or of a part) jumps between neighbouring
    u's: it moves continuously while the gap function along the wheel falls monotonically from
    it towards the next u's point; where it dips and rises again by more than VALLEY (a second
    hump), the profile is cut at the bottom of the dip. contacts: None where there is none."""
    cuts = []
    for k in range(len(u) - 1):
        a, b = contacts[k], contacts[k + 1]
        if a is None or b is None or abs(a.s - b.s) < JUMP / 10:
            continue
        for here, there, x in ((a, b, u[k]), (b, a, u[k + 1])):
            sig = np.linspace(here.sigma, there.sigma, 201)
            f = geom.gap_gain(sig, x, 0.0)
            m = int(np.argmin(f))
            if f[-1] - f[m] > VALLEY:
                cuts.append(float(geom.wheel(sig[m])[0]))
                break
    return cuts


def _part_contacts(geom, u, rng, roll=0.0, keep_edge=False):
    """The part's contacts over u (None: over no rail, or, unless keep_edge, its highest point
    is its cut), the wheel rolled by `roll` about the wheelset centre, which is shifted by
    u − r₀·roll so that u stays the contact point's shift (as in the step's y_rel = y_k + rθ_k − y_p)."""
    out = []
    for x in u:
        try:
            c = geom.contact(x - geom.r0 * roll, roll, rng)
        except NoRail:
            c = None
        out.append(None if c is None or (c.at_edge and not keep_edge) else c)
    return out


def _candidates(geom: PairGeometry, u):
    """The candidates' wheel parts (s ranges, in order of s) and their contacts over u: the
    profile is cut where the whole wheel's contact point jumps, then where a part's own
    highest point jumps (a hump that the whole wheel's never showed), until no part jumps."""
    cuts = sorted(_cuts(geom, u, [geom.contact(x) for x in u]))
    for _ in range(8):
        edges = [-np.inf] + cuts + [np.inf]
        ranges = [(edges[j], edges[j + 1]) for j in range(len(edges) - 1)]
        contacts = [_part_contacts(geom, u, r) for r in ranges]
        new = [c for cs in contacts for c in _cuts(geom, u, cs)]
        if not new:
            return ranges, contacts
        cuts = sorted(cuts + new)
    raise ProfileError(f"contact candidates of pair {geom.pair.wheel}/{geom.pair.rail} do not settle")


QUANTITIES = ("lift", "tan_gamma", "d_radius", "s_wheel", "y_rail", "curv_wheel", "curv_rail",
              "d_tan_gamma")


@dataclass(frozen=True)
class WheelTable:
    """Per-wheel tables over u (uniform grid u0 + j du): arrays[k, q, j] for candidate k and
    quantity q in QUANTITIES (m, 1, m, m, m, 1/m, 1/m, 1/m); s_ranges: the candidates' wheel
    parts; lift is measured from the centred wheel's (u = 0) global contact. Where a
    candidate is no contact (its part over no rail, or, unless the table keeps edges, its
    part's highest point at the cut, in the valley towards the neighbouring candidate) its
    lift is NO_CONTACT_LIFT and the rest 0: an interpolation interval touching such a node is
    no contact. With edges kept (the step's tables) a part whose highest point is its cut
    keeps that point's lift, tan γ (the rail's slope under it) and the rest: its lift, the
    maximum over a closed part, is continuous in u and roll, so that a candidate still
    pressing never vanishes from one node to the next (a jump of its load)."""
    u0: float
    du: float
    arrays: np.ndarray
    s_ranges: list
    roll: float = 0.0

    @property
    def u(self):
        return self.u0 + self.du * np.arange(self.arrays.shape[2])

    def quantity(self, name, k=None):
        """One quantity over u: of candidate k, or (k None) of the candidate with the largest lift."""
        q = self.arrays[:, QUANTITIES.index(name)]
        if k is not None:
            return q[k]
        return q[np.argmax(self.arrays[:, 0], axis=0), np.arange(q.shape[1])]


def wheel_table(geom: PairGeometry, u_max=0.02, du=1e-4, roll=0.0, s_ranges=None, keep_edge=False) -> WheelTable:
    """The step's tables for u in [−u_max, u_max] at a roll ϑ of the wheel relative to the track
    (rad, the wheel's own side: ϑ = s·θ_k, left side up for the left wheel). The lift then
    excludes the rigid rotation's part b_t·ϑ (b_t the taping lines' half spacing: the step's
    −s b₂θ with b₂ = b_t), so that lift(u, 0) is the zero-roll table and lift(u, ϑ) − lift(u, 0)
    is what the profiles' relative rotation adds. s_ranges: the candidates' parts (default:
    found at this roll); keep_edge: see WheelTable."""
    n = int(round(2 * u_max / du)) + 1
    u = -u_max + du * np.arange(n)
    if s_ranges is None:
        ranges, contacts = _candidates(geom, u)
        if roll != 0.0 or keep_edge:
            contacts = [_part_contacts(geom, u, r, roll, keep_edge) for r in ranges]
    else:
        ranges = s_ranges
        contacts = [_part_contacts(geom, u, r, roll, keep_edge) for r in ranges]
    h0 = geom.contact(0.0).lift - geom.taping * roll
    out = np.full((len(ranges), len(QUANTITIES), n), np.nan)
    for k, rng in enumerate(ranges):
        for j, c in enumerate(contacts[k]):
            if c is None:
                out[k, :, j] = 0.0
                out[k, 0, j] = NO_CONTACT_LIFT
                continue
            out[k, 0, j] = c.lift - h0
            out[k, 1, j] = c.tan_gamma
            out[k, 2, j] = geom.radius_gain(c)
            out[k, 3, j] = c.s
            out[k, 4, j] = c.y
            out[k, 5, j], out[k, 6, j] = geom.curvatures(c)
        # d tan γ/du of a candidate (where it and its neighbours are contacts)
        valid = out[k, 0] > NO_CONTACT_LIFT
        out[k, 7] = np.where(valid, np.gradient(out[k, 1], du), 0.0)
    return WheelTable(-u_max, du, out, ranges, roll)


def wheel_tables(geom: PairGeometry, rolls, u_max=0.02, du=1e-4, keep_edge=False):
    """wheel_table at each roll ϑ of `rolls` (rad), with the candidates' parts found at zero roll."""
    ranges = _candidates(geom, -u_max + du * np.arange(int(round(2 * u_max / du)) + 1))[0]
    return [wheel_table(geom, u_max, du, float(r), ranges, keep_edge) for r in rolls]


@dataclass(frozen=True)
class WheelsetTable:
    """Over the wheelset's lateral displacement y (m, to the left): roll φ (rad, left side up),
    rolling-radius difference Δr = r_left − r_right (m), contact angles tan γ (left, right; each
    in its own side's outward frame), contact points on the wheels s (m) and rails Y (m)."""
    y: np.ndarray
    roll: np.ndarray
    d_radius: np.ndarray
    tan_gamma: np.ndarray   # (2, n)
    s_wheel: np.ndarray     # (2, n)
    y_rail: np.ndarray      # (2, n)


def wheelset_table(geom: PairGeometry, y) -> WheelsetTable:
    y = np.asarray(y, dtype=float)
    roll = np.empty_like(y)
    dr = np.empty_like(y)
    tg, sw, yr = (np.empty((2, y.size)) for _ in range(3))
    for j, x in enumerate(y):
        phi, cl, cr = geom.wheelset(x)
        roll[j] = phi
        dr[j] = geom.radius_gain(cl) - geom.radius_gain(cr)
        tg[:, j] = cl.tan_gamma, cr.tan_gamma
        sw[:, j] = cl.s, cr.s
        yr[:, j] = cl.y, cr.y
    return WheelsetTable(y, roll, dr, tg, sw, yr)


def paper_wheel_table(mu0, delta, alpha1, u_max=0.02, du=1e-4) -> WheelTable:
    """Today's formula Δr = μ₀u + α₁(u − δ)³H(u − δ) on the table interface: one candidate,
    lift = d_radius = Δr, tan_gamma = dΔr/du, d_tan_gamma = d²Δr/du², the contact points at
    the nominal ones (0) and no curvatures (the paper's creep law does not use them)."""
    n = int(round(2 * u_max / du)) + 1
    u = -u_max + du * np.arange(n)
    e = np.maximum(u - delta, 0.0)
    out = np.zeros((1, len(QUANTITIES), n))
    out[0, 0] = out[0, 2] = mu0 * u + alpha1 * e ** 3
    out[0, 1] = mu0 + 3.0 * alpha1 * e ** 2
    out[0, 7] = 6.0 * alpha1 * e
    out[0, 5:7] = np.nan
    return WheelTable(-u_max, du, out, [(-np.inf, np.inf)])


def hermite_lookup(table: WheelTable, k, u):
    """Candidate k's lift and tan γ at u by cubic Hermite on (lift, tan_gamma), as the compiled
    step will interpolate them (tan γ is the derivative of the interpolated lift)."""
    x = (np.asarray(u, dtype=float) - table.u0) / table.du
    j = np.clip(np.floor(x).astype(int), 0, table.arrays.shape[2] - 2)
    t = x - j
    h, g = table.arrays[k, 0], table.arrays[k, 1] * table.du
    h00, h10, h01, h11 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t, -2 * t**3 + 3 * t**2, t**3 - t**2
    lift = h00 * h[j] + h10 * g[j] + h01 * h[j + 1] + h11 * g[j + 1]
    d = (6 * t**2 - 6 * t) * h[j] + (3 * t**2 - 4 * t + 1) * g[j] + (-6 * t**2 + 6 * t) * h[j + 1] \
        + (3 * t**2 - 2 * t) * g[j + 1]
    return lift, d / table.du


def equivalent_conicity(y, d_radius, amplitudes, half_spacing, radius, method="wavelength"):
    """Equivalent conicity tan γ_e (1) of a rolling-radius difference Δr(y) (tabulated on y, m,
    e.g. a WheelsetTable's) for each lateral amplitude ŷ (m), per EN 15302: the conicity of the
    coned wheelset whose kinematic (Klingel) oscillation has the same wavelength λ,
    tan γ_e = (2π/λ)² e₀ r₀ (e₀ = half_spacing: half the distance of the contact points,
    r₀ = radius; the result does not depend on them: λ scales with √(e₀r₀)). For a
    symmetric pair (Δr(0) = 0) only: an offset Δr (wheels of different radii or profiles, EN
    15302's asymmetric cases) moves the oscillation's centre, which this does not handle.

    method "wavelength": λ of the nonlinear kinematic equation y'' = −Δr(y)/(2 e₀ r₀) (in
    distance along the track) started at rest at ŷ, by integrating it over one period (the
    standard's integration of the equation of motion); "harmonic": the harmonic linearisation
    (UIC 519), tan γ_e = (1/2ŷ)·(1/π)∫₀^{2π} Δr(ŷ sin φ) sin φ dφ. Δr between the table's nodes
    is the shape-preserving cubic (PCHIP: no overshoot at the jump to flange contact); ŷ must lie
    within the table (for "wavelength" also the swing to the other side)."""
    from scipy.integrate import solve_ivp

    y = np.asarray(y, dtype=float)
    dr = PchipInterpolator(y, np.asarray(d_radius, dtype=float))
    if abs(float(dr(0.0))) > 1e-7:
        raise ValueError(f"Δr(0) = {float(dr(0.0))} m: an asymmetric pair, not handled "
                         "(the oscillation's centre moves off y = 0)")
    out = []
    for amp in np.atleast_1d(amplitudes):
        if not 0.0 < amp <= y[-1] or -amp < y[0]:
            raise ValueError(f"amplitude {amp} m outside the table's y in [{y[0]}, {y[-1]}] m")
        if method == "harmonic":
            phi = np.linspace(0.0, 2.0 * np.pi, 4097)[:-1]
            out.append(float(np.mean(dr(amp * np.sin(phi)) * np.sin(phi)) / amp))
            continue
        if method != "wavelength":
            raise ValueError(f"method {method!r}: 'wavelength' or 'harmonic'")
        if float(dr(amp)) <= 0.0:   # started at rest at ŷ it moves outward: ŷ is no crest
            raise NoOscillation(f"no kinematic oscillation about y = 0 at amplitude {amp} m (Δr({amp} m) = "
                                f"{float(dr(amp)):.3g} m does not restore: negative conicity); use method='harmonic'")
        k = 1.0 / (2.0 * half_spacing * radius)
        rhs = lambda x, v: (v[1], -k * float(dr(min(max(v[0], y[0]), y[-1]))))
        rise = lambda x, v: v[0]                          # y crossing 0 upwards
        rise.direction, rise.terminal = 1.0, True
        crest = lambda x, v: v[1]                         # y' crossing 0 downwards: a crest
        crest.direction, crest.terminal = -1.0, True
        span = 2000.0                                     # m: a conicity of 1e-4 still turns
        first = solve_ivp(rhs, (0.0, span), (amp, 0.0), events=rise, rtol=1e-11, atol=1e-14)
        if first.t_events[0].size == 0:
            raise NoOscillation(f"no kinematic oscillation about y = 0 at amplitude {amp} m "
                                "(Δr does not restore: negative conicity); use method='harmonic'")
        x0, v0 = first.t_events[0][0], first.y_events[0][0]
        second = solve_ivp(rhs, (x0, x0 + span), v0, events=crest, rtol=1e-11, atol=1e-14)
        wavelength = second.t_events[0][0]     # back at the crest ŷ: one period
        out.append((2.0 * np.pi / wavelength) ** 2 * half_spacing * radius)
    return np.array(out)
