"""The contact patch: Hertz's ellipse, Kalker's linear creep coefficients and Polach's creep
force law, as pure functions (SI units; numpy, no FMI).

Conventions: x the rolling direction, y lateral. A, B (1/m) are Hertz's relative curvatures,
A = ½(1/R_wheel,x + 1/R_rail,x) along x and B = ½(κ_wheel,y + κ_rail,y) across (convex
positive, as `contact_geometry.WheelTable`'s curv_wheel and curv_rail); a and b (m) the
ellipse's semi-axes along x and y. Both bodies steel with the same E and ν unless given.
No scipy: the FMU's model imports this module (the Hertz stiffness of the external track).
"""
from __future__ import annotations

import math

import numpy as np

E_STEEL = 2.1e11   # Pa
NU_STEEL = 0.28    # the Manchester benchmark's and CONTACT's value for wheel and rail steel


def complete_elliptic(m):
    """(K(m), E(m)), the complete elliptic integrals of the first and second kind of parameter
    m = e² in [0, 1), by the arithmetic-geometric mean (Abramowitz & Stegun 17.6):
    K = π/(2 a_∞), E = K (1 − Σ 2ⁿ⁻¹ c_n²), c_0² = m."""
    a, b, c2 = 1.0, math.sqrt(1.0 - m), m
    total, weight = 0.5 * c2, 0.5
    while True:
        c = 0.5 * (a - b)
        a, b = 0.5 * (a + b), math.sqrt(a * b)
        weight *= 2.0
        total += weight * c * c
        if abs(c) <= 1e-9 * a:     # quadratic convergence: the next c² is below 1e-32
            break
    K = math.pi / (2.0 * a)
    return K, K * (1.0 - total)


def _curvature_ratio(e2):
    """B/A of an ellipse with a ≥ b, e² = 1 − (b/a)² (Johnson, Contact Mechanics, eq. 4.39):
    [(a/b)² E(e) − K(e)] / [K(e) − E(e)]."""
    K, E = complete_elliptic(e2)
    return (E / (1.0 - e2) - K) / (K - E)


def _ellipse(A, B):
    """(e², smaller, larger curvature) of the Hertz ellipse of relative curvatures A, B > 0;
    e² = 0 for a circle (to 1e-7: the elliptic branch loses digits there). e² by bisection
    of the increasing _curvature_ratio to the last bit."""
    if A <= 0.0 or B <= 0.0:
        raise ValueError(f"Hertz contact needs A, B > 0 (convex relative curvatures), got A = {A} 1/m, B = {B} 1/m")
    small, large = min(A, B), max(A, B)
    ratio = large / small
    if ratio - 1.0 < 1e-6:
        return 0.0, small, large
    lo, hi = 1e-8, 1.0 - 1e-12
    while True:
        mid = 0.5 * (lo + hi)
        if not lo < mid < hi:
            return mid, small, large
        if _curvature_ratio(mid) < ratio:
            lo = mid
        else:
            hi = mid


def hertz_semi_axes(normal_force, A, B, youngs_modulus=E_STEEL, poisson=NU_STEEL):
    """Semi-axes a (along x) and b (along y) in m of the Hertz ellipse under normal_force (N)
    for relative curvatures A, B > 0 (1/m). The major axis lies along the direction of the
    smaller relative curvature. E* = E/(2(1 − ν²)) for two equal bodies; with e the
    eccentricity (from B/A), a_major³ = 3N(K − E)/(2π e² E* C_minor) (Johnson §4.2), C_minor
    the smaller of A and B; circular contact (A = B) a³ = 3NR/(4E*), R = 1/(A + B)."""
    if normal_force < 0.0:
        raise ValueError(f"Hertz contact needs normal_force >= 0, got N = {normal_force} N")
    e2, small, large = _ellipse(A, B)
    e_star = youngs_modulus / (2.0 * (1.0 - poisson * poisson))
    if e2 == 0.0:
        c = (3.0 * normal_force / (4.0 * e_star * (A + B))) ** (1.0 / 3.0)
        return c, c
    K, E = complete_elliptic(e2)
    major = (3.0 * normal_force * (K - E) / (2.0 * math.pi * e2 * e_star * small)) ** (1.0 / 3.0)
    minor = major * math.sqrt(1.0 - e2)
    # the major axis lies along the smaller relative curvature
    return (major, minor) if A <= B else (minor, major)


def hertz_approach(normal_force, A, B, youngs_modulus=E_STEEL, poisson=NU_STEEL):
    """Mutual approach δ (m) of the two bodies under normal_force (N): δ = 3N K(e)/(2π a E*),
    a the major semi-axis (Johnson eq. 4.37 with p₀ = 3N/(2πab)); δ = a²/R for a circle."""
    a, b = hertz_semi_axes(normal_force, A, B, youngs_modulus, poisson)
    e2, _, _ = _ellipse(A, B)
    e_star = youngs_modulus / (2.0 * (1.0 - poisson * poisson))
    return 3.0 * normal_force * complete_elliptic(e2)[0] / (2.0 * math.pi * max(a, b) * e_star)


def hertz_stiffness(normal_force, A, B, youngs_modulus=E_STEEL, poisson=NU_STEEL):
    """Normal contact stiffness dN/dδ (N/m) at normal_force (N): δ ∝ N^(2/3), so 3N/(2δ)."""
    return 1.5 * normal_force / hertz_approach(normal_force, A, B, youngs_modulus, poisson)


# Kalker's linear creep coefficients (Kalker, Three-dimensional elastic bodies in rolling
# contact, 1990, Table E.3; the same table as in his 1967 thesis), for ν = 0, 0.25, 0.5, on
# g = a/b for a ≤ b and g = b/a for a ≥ b.
_G = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
_NU = (0.0, 0.25, 0.5)
# rows: a/b = 0.1 .. 1.0, then b/a = 0.9 .. 0.1 (the 19 ellipses of the table)
_C11 = ((2.51, 3.31, 4.85), (2.59, 3.37, 4.81), (2.68, 3.44, 4.80), (2.78, 3.53, 4.82),
        (2.88, 3.62, 4.83), (2.98, 3.72, 4.91), (3.09, 3.81, 4.97), (3.19, 3.91, 5.05),
        (3.29, 4.01, 5.12), (3.40, 4.12, 5.20), (3.51, 4.22, 5.30), (3.65, 4.36, 5.42),
        (3.82, 4.54, 5.58), (4.06, 4.78, 5.80), (4.37, 5.10, 6.11), (4.84, 5.57, 6.57),
        (5.57, 6.34, 7.34), (6.96, 7.78, 8.82), (10.7, 11.7, 12.9))
_C22 = ((2.51, 2.52, 2.53), (2.59, 2.63, 2.66), (2.68, 2.75, 2.81), (2.78, 2.88, 2.98),
        (2.88, 3.01, 3.14), (2.98, 3.14, 3.31), (3.09, 3.28, 3.48), (3.19, 3.41, 3.65),
        (3.29, 3.54, 3.82), (3.40, 3.67, 3.98), (3.51, 3.81, 4.16), (3.65, 3.99, 4.39),
        (3.82, 4.21, 4.67), (4.06, 4.50, 5.04), (4.37, 4.90, 5.56), (4.84, 5.48, 6.31),
        (5.57, 6.40, 7.51), (6.96, 8.14, 9.79), (10.7, 12.8, 16.0))
_C23 = ((0.334, 0.473, 0.731), (0.483, 0.603, 0.809), (0.607, 0.715, 0.889), (0.720, 0.823, 0.977),
        (0.827, 0.929, 1.07), (0.930, 1.03, 1.18), (1.03, 1.14, 1.29), (1.13, 1.25, 1.40),
        (1.23, 1.36, 1.51), (1.33, 1.47, 1.63), (1.44, 1.59, 1.77), (1.58, 1.75, 1.94),
        (1.76, 1.95, 2.18), (2.01, 2.23, 2.50), (2.35, 2.62, 2.96), (2.88, 3.24, 3.70),
        (3.79, 4.32, 5.01), (5.72, 6.63, 7.89), (12.2, 14.6, 18.0))


A_B_MAX = 20.0  # the extrapolation's end (a/b)
_ROWS = np.log(  # the rows' log(a/b): a/b = 0.1 … 1 … 10
    np.array(list(_G) + [1.0 / g for g in reversed(_G[:-1])]))


def kalker_coefficients(a, b, poisson=NU_STEEL):
    """Kalker's C11, C22, C23 (dimensionless) for semi-axes a (along x), b (m) and Poisson's
    ratio ν in [0, 0.5]: interpolated linearly in log(a/b) and in ν. Below a/b = 0.1 the first
    row (the coefficients tend to finite limits there, within 3 %); above a/b = 10 (flange
    contacts reach 15) linear in log(a/b) from the last two rows, up to A_B_MAX, then constant.
    T_x = −G a b C11 ξ_x, T_y = −G a b (C22 ξ_y + √(ab) C23 φ)."""
    if not 0.0 <= poisson <= 0.5:
        raise ValueError(f"poisson = {poisson} outside [0, 0.5]")
    x = min(max(math.log(a / b), _ROWS[0]), math.log(A_B_MAX))
    out = []
    for tab in (_C11, _C22, _C23):
        col = np.array(tab)
        if x <= _ROWS[-1]:
            at_nu = np.array([np.interp(x, _ROWS, col[:, j]) for j in range(3)])
        else:
            slope = (col[-1] - col[-2]) / (_ROWS[-1] - _ROWS[-2])
            at_nu = col[-1] + slope * (x - _ROWS[-1])
        out.append(float(np.interp(poisson, _NU, at_nu)))
    return tuple(out)


def polach_force(creep_x, creep_y, normal_force, a, b, friction, shear_modulus,
                 poisson=NU_STEEL):
    """Creep forces (T_x, T_y) in N of Polach's method (Polach, A fast wheel–rail forces
    calculation computer code, VSD 33 Suppl., 1999/2000), without spin:
        F = 2Qμ/π (ε/(1 + ε²) + arctan ε),  ε = (2/3) C π a² b s/(Q μ),
        C = (3/8) (G/a) √((C11 s_x/s)² + (C22 s_y/s)²),  s = √(s_x² + s_y²),
    T = −F s/|s| along the creep direction. Small creep: T = −G a b C11 s_x (Kalker's linear
    theory); large creep: |T| → μQ."""
    s = math.hypot(creep_x, creep_y)
    if normal_force <= 0.0 or s == 0.0:
        return 0.0, 0.0
    c11, c22, _ = kalker_coefficients(a, b, poisson)
    C = 3.0 / 8.0 * shear_modulus / a * math.hypot(c11 * creep_x / s, c22 * creep_y / s)
    eps = 2.0 / 3.0 * C * math.pi * a * a * b * s / (normal_force * friction)
    F = 2.0 * normal_force * friction / math.pi * (eps / (1.0 + eps * eps) + math.atan(eps))
    return -F * creep_x / s, -F * creep_y / s
