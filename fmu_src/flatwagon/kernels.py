"""Compiled kernels: generalised forces, their Jacobian and the ROS2 time stepper.

Everything the kernels need is passed as arguments (no module-level arrays: numba's cache
would bake them in). `mats` is the tuple of a model's arrays (model.WagonModel.mats):

    M, K, C        mass, stiffness (with gravity/preload geometric terms), damping: each as
                   CSR (indptr, indices, data)
    f0, Pc         constant generalised force (gravity) and curve-input force map (42×8)
    Bd, Ed, Fd, kd dry-friction rows: deformation Δ = Bd q + Ed c (Bd as CSR), constant part
                   of the Coulomb limit Fd and pre-slip stiffness kd (see friction_force)
    widx           per wheelset (4): coordinate indices (y_k, z_k, θ_k, ψ_i, y_p left, y_p right)
    wyaw           per wheelset: yaw transport row (ψ_w = ψ_i + wyaw·c)
    cp             contact parameters (see CP_* below)
    order, nb_ptr, nb_idx  elimination order and pattern of the sparse LU
    Ld, Lc         load-proportional part of the Coulomb limits: max(Ld q + Lc c + L0 + ..., 0)
                   (Ld as CSR; see friction_state)
    fc             [g, body a_q row (8)]: what the body-acceleration filters need
    L0, Lb         constant part of the load-proportional limits, and per friction row the
                   coefficients of the side bearers' loads of bogie 1, 2 inside the max, then
                   outside it (4)
    ks, cl         per friction row the stiffness of a stop beyond ± its clearance (0: none)
                   and that clearance (stop_force)
    table, header  the contact tables of a profile pair (contact_lookup; used when
                   cp[CP_TABLE] = 1): the (K, 8, n_u, n_ϑ) array flattened in C order, and
                   the header HDR_* (grids, geometry, the contact patch's tables)

Dry friction has memory: `slip` (one value per friction row, m or rad) is the slip of each
element, the part of its deformation not carried by its pre-slip stiffness.

Track inputs: c (8: κ_1..4 in 1/m, h_1..4 in m), and per wheel (w, j) in order 2w+j the
vertical and lateral irregularities ev, eh (m) with their time rates dev, deh (m/s).
"""
import math
import os
import threading

import numpy as np

# One machine code on every x86-64 CPU: the kernels are compiled for numba's generic x86-64
# target (no instruction beyond the baseline), never for the CPU at hand. numba keys its cache
# on the CPU's name and features, so the cache an FMU ships is found on any x86-64 CPU, and
# no result depends on the CPU that compiled it. Process-wide (numba has one CPU target),
# set before numba's CPU target is first used; a process that compiled numba code before
# importing this module keeps its CPU (the kernels then compile for it).
os.environ["NUMBA_CPU_NAME"] = "generic"
os.environ.pop("NUMBA_CPU_FEATURES", None)

from numba import carray, cfunc, njit, types  # noqa: E402 (after the target is chosen)
from numba.core import config as numba_config  # noqa: E402
from numba.core import cgutils  # noqa: E402
from numba.extending import intrinsic  # noqa: E402

numba_config.reload_config()       # a numba imported before this module reads the choice now

CP_MU0, CP_DELTA, CP_ALPHA1, CP_B2, CP_R, CP_V, CP_KZ, CP_CZ, CP_FFR, CP_CREEP, CP_APZ, CP_CLIMB = range(12)
# body on the bolsters in roll (bolster_roll_contact): side-bearer gap, stiffness, half spacing,
# seated centre-plate stiffness and radius, centre-plate load per bogie (2), and per bogie the
# 8 curve-input coefficients of the relative roll (2 × 8)
CP_SB_GAP, CP_SB_K, CP_SB_B, CP_CP_K, CP_CP_R, CP_CP_LOAD, CP_CP_ROLL_C = 12, 13, 14, 15, 16, 17, 19
# the wheel–rail contact from profile tables (after the 35 above): the profile kind (0 the
# paper's formula `profile`, 1 the tables mats[32], mats[33]), the creep law (0 Carter / eq.
# (29), 1 Hertz + Kalker + Polach: creep_secant) and the steel's shear modulus (Pa)
CP_TABLE, CP_CREEP_LAW, CP_SHEAR = 35, 36, 37
# 1 with an external track: the lateral rate channel deh is the rail's own (material) velocity,
# which the lateral creepage sees as it sees the internal rail mass's; 0: an irregularity's rate
CP_RAIL_VELOCITY = 38
N_CP = 39
ROLL_BODY, ROLL_BOLSTER = 3, 42   # topology.ROLL, topology.bolster_roll(0)

STATUS_OK, STATUS_NONFINITE, STATUS_CLIMB, STATUS_BLOWUP, STATUS_LIFT = 0, 1, 2, 3, 4
STATUS_INPUT = 5  # shared_step: an input refused (detail: its index in the 40-value layout)
STATUS_REFUSED = 6  # communication_step: the step itself refused (detail: one of REFUSE_*)
STATUS_UNFINISHED = 7  # the C step callback (c_callbacks): no result (an exception in compiled code)
# why communication_step refuses a step: the host's time is not finite, the step is not a
# finite number >= 0, it is longer than the maximum, the host's time is not the FMU's
REFUSE_TIME, REFUSE_STEP, REFUSE_LONG, REFUSE_ELSEWHERE = range(4)
BLOWUP_LIMIT = 1.0  # m or rad: no coordinate of this model may legitimately get near it

# The step's kernels neither allocate nor return arrays, so they are compiled without numba's
# reference counting: its increments and decrements of every array argument and tuple item
# took 17 % of a step (perf). The helpers that return views (unpack_*) are inlined into their
# callers instead, so that each caller counts references as it is compiled to. No fast-math
# licence, not even fusing a·b + c: where LLVM fuses depends on what it inlined, which differs
# between call paths (and between a cold compile and one that links cached callees), and the
# FMU's step must equal the Python API's bit for bit.
kernel = njit(cache=True, _nrt=False)
# the contact tables' functions, inlined into their callers: a call passes each array as its
# seven fields (a tuple of arrays as all of theirs) and the results through memory, which cost
# more than a lookup's arithmetic
inline_kernel = njit(cache=True, _nrt=False, inline='always')


@kernel
def put(dst, lo, src):
    """dst[lo:lo + len(src)] = src (an array assignment needs numba's runtime)."""
    for k in range(src.shape[0]):
        dst[lo + k] = src[k]


@kernel
def take(dst, src, lo):
    """dst[:] = src[lo:lo + len(dst)]."""
    for k in range(dst.shape[0]):
        dst[k] = src[lo + k]


@kernel
def profile(u, cp):
    """Rolling radius gain Δr (m), its slope dΔr/du and curvature, eq. (24) with flange stiffening."""
    mu0, delta, a1 = cp[CP_MU0], cp[CP_DELTA], cp[CP_ALPHA1]
    if u > delta:
        e = u - delta
        return mu0 * u + a1 * e * e * e, mu0 + 3.0 * a1 * e * e, 6.0 * a1 * e
    return mu0 * u, mu0, 0.0


@kernel
def creep_coefficient(P, cp):
    """Creep coefficient f (N) of eq. (29) at wheel load P (N): P in kN gives f in kN."""
    if P <= 0.0:
        return 0.0
    pk = P * 1e-3
    return cp[CP_CREEP] * 1e3 * (235.0 * pk - 2.4 * pk * pk + 0.01 * pk * pk * pk)


@kernel
def carter_secant(P, ex, ey, cp):
    """The saturated creep coefficient F (N) of eqs. (27)-(29) at load P ≥ 0 (N) and creepages
    ε_x, ε_y: T = −F ε, |T| → f_fr P."""
    f = creep_coefficient(P, cp)
    F = 0.0
    if P > 0.0:
        h = f / (P * cp[CP_FFR])
        F = f / math.sqrt(1.0 + h * h * (ex * ex + ey * ey))   # (27)-(28)
    return F


# header of the contact tables (mats[33]): the u grid (u0, du, n_u), the candidates K, the
# roll grid (ϑ0, dϑ, n_ϑ), the pair (r0, taping-line half spacing b_t, gauge, back-to-back,
# cant); then the contact patch's tables on uniform grids: Hertz's semi-axes
# a, b = (α, β)(x)·(N/(A + B))^(1/3) over x = ln(B/A), Kalker's C11, C22 over x = ln(a/b)
# (each: x0, dx, then N_PATCH values of each of the two)
HDR_U0, HDR_DU, HDR_NU, HDR_K, HDR_TH0, HDR_DTH, HDR_NTH, HDR_R0, HDR_BT, HDR_GAUGE, HDR_B2B, HDR_CANT = range(12)
N_PATCH = 161
HDR_HERTZ = 12
HDR_KALKER = HDR_HERTZ + 2 + 2 * N_PATCH
HEADER_SIZE = HDR_KALKER + 2 + 2 * N_PATCH
N_TABLE_Q = 8   # quantities per candidate (contact_geometry.QUANTITIES)
NO_CONTACT = -0.5  # m: a tabulated lift below it marks "no contact" (the tables write −1 m)


@inline_kernel
def table_position(header, u, th):
    """Where (u, ϑ) falls on a table's grids: (status 1 above u_max else 0, index j·n_ϑ + m of
    the interval's lower nodes, t = (u − u_j)/du, wt = (ϑ − ϑ_m)/dϑ)."""
    nu, nth = int(header[HDR_NU]), int(header[HDR_NTH])
    x = (u - header[HDR_U0]) / header[HDR_DU]
    j = min(max(int(x), 0), nu - 2)     # int(x) is floor(x) where x ≥ 0, and clamped to 0 below
    y = (th - header[HDR_TH0]) / header[HDR_DTH]
    m = min(max(int(y), 0), nth - 2)
    return (1 if x > nu - 1 else 0), j * nth + m, x - j, y - m


@kernel
def contact_lookup(table, header, k, u, th):
    """Candidate k's contact at the wheel's outward shift u (m) and roll ϑ (rad, own side):
    (status, lift h (m), tan γ = ∂h/∂u, ∂²h/∂u² (1/m), Δr (m), ∂Δr/∂u, s_wheel (m), wheel and
    rail lateral curvatures (1/m)). Lift and tan γ by cubic Hermite on (lift, tan_gamma) in u
    (tan γ is exactly the slope of the interpolated lift: the normal force stays conservative),
    the rest linear in u; everything linear in ϑ. Beyond the u grid linear extrapolation from
    its end node; status 1 above u_max (the flange climbed past the table), 2 if candidate k is
    no contact on the interval (a node's lift −1 m), else 0. A tuple rather than an output
    array: no scratch to pass down through the contact functions."""
    status, at, t, wt = table_position(header, u, th)
    return candidate_at(table, header, k, status, at, t, wt)


@inline_kernel
def _node(header, k, at):
    """Offset in the table of candidate k's quantities at node `at` (j·n_ϑ + m), and the
    strides to the node at m + 1 and at j + 1 (the table's layout: contact_tables.pack)."""
    K = int(header[HDR_K])
    sm = K * N_TABLE_Q
    return (at * K + k) * N_TABLE_Q, sm, int(header[HDR_NTH]) * sm


@inline_kernel
def _hermite_lift(table, header, base, sm, sj, t, wt):
    """The lift at (t, wt) of the candidate whose node (j, m) is at `base` (contact_lookup's
    Hermite), with the nodes' lifts and slopes interpolated in ϑ: (lift, p0, p1, g0, g1)."""
    du = header[HDR_DU]
    g0 = (1.0 - wt) * table[base + 1] + wt * table[base + sm + 1]
    g1 = (1.0 - wt) * table[base + sj + 1] + wt * table[base + sj + sm + 1]
    p0 = (1.0 - wt) * table[base] + wt * table[base + sm]
    p1 = (1.0 - wt) * table[base + sj] + wt * table[base + sj + sm]
    if t < 0.0:                          # below u0: straight on from node 0
        lift = p0 + g0 * t * du
    elif t > 1.0:                        # above u_max: straight on from the last node
        lift = p1 + g1 * (t - 1.0) * du
    else:
        t2 = t * t
        t3 = t2 * t
        lift = ((2.0 * t3 - 3.0 * t2 + 1.0) * p0 + (t3 - 2.0 * t2 + t) * du * g0
                + (3.0 * t2 - 2.0 * t3) * p1 + (t3 - t2) * du * g1)
    return lift, p0, p1, g0, g1


@inline_kernel
def candidate_at(table, header, k, status, at, t, wt):
    """contact_lookup of candidate k at a table_position (the grid position is the same for
    every candidate of a wheel)."""
    base, sm, sj = _node(header, k, at)
    if table[_interval_cells(header, at) + int(header[HDR_K]) + k] == CELL_NONE:
        return 2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    du = header[HDR_DU]
    lift, p0, p1, g0, g1 = _hermite_lift(table, header, base, sm, sj, t, wt)
    if t < 0.0:
        tg, d2 = g0, 0.0
    elif t > 1.0:
        tg, d2 = g1, 0.0
    else:
        t2 = t * t
        dp = (p0 - p1) / du
        tg = (6.0 * t2 - 6.0 * t) * dp + (3.0 * t2 - 4.0 * t + 1.0) * g0 + (3.0 * t2 - 2.0 * t) * g1
        d2 = ((12.0 * t - 6.0) * dp + (6.0 * t - 4.0) * g0 + (6.0 * t - 2.0) * g1) / du
    c = base + 2
    ddr = ((1.0 - wt) * (table[c + sj] - table[c]) + wt * (table[c + sj + sm] - table[c + sm])) / du
    return (status, lift, tg, d2, _bilinear(table, c, sm, sj, t, wt), ddr, _bilinear(table, base + 3, sm, sj, t, wt),
            _bilinear(table, base + 5, sm, sj, t, wt), _bilinear(table, base + 6, sm, sj, t, wt))


@inline_kernel
def _bilinear(table, c, sm, sj, t, wt):
    """Linear in u (weight t) and ϑ (weight wt) between the nodes at table[c] (j, m),
    c + sj (j + 1, m), c + sm (j, m + 1) and c + sj + sm."""
    return ((1.0 - wt) * ((1.0 - t) * table[c] + t * table[c + sj])
            + wt * ((1.0 - t) * table[c + sm] + t * table[c + sj + sm]))


# per interval (its lower nodes' index j·n_ϑ + m) and candidate, after the nodes' quantities
# (contact_tables.pack): an upper bound of the candidate's interpolated lift over the interval
# (0 ≤ t, wt ≤ 1), then its kind: no contact there (contact_lookup's status 2), never the
# highest candidate there (its bound below another's lower bound), or possibly the highest
CELL_NONE, CELL_LOW, CELL_TOP = 2.0, 0.0, 1.0


@inline_kernel
def _cells(header):
    """Offset of the intervals' bounds and kinds in the table."""
    return int(header[HDR_NU]) * int(header[HDR_NTH]) * int(header[HDR_K]) * N_TABLE_Q


@inline_kernel
def _interval_cells(header, at):
    """Where table interval `at`'s cells start (contact_tables.pack): the K candidates' lift
    bounds, then their K kinds."""
    return _cells(header) + at * 2 * int(header[HDR_K])


@inline_kernel
def _may_be_highest(kind, inside):
    """Whether a candidate of this interval kind can be the highest at a position (inside: within
    the grids, where CELL_LOW marks a candidate that never is)."""
    return kind != CELL_NONE and not (inside and kind == CELL_LOW)


@inline_kernel
def candidate_idle(table, header, k, pos, w0):
    """Whether candidate k of a wheel at table_position `pos` adds nothing to the wheel's
    forces, known without looking it up: no contact on the interval, or (inside the grids)
    never the highest candidate there and its lift bound short of penetrating (w0 + h ≤ 0,
    w0 as in table_candidate)."""
    K = int(header[HDR_K])
    c = _interval_cells(header, pos[1]) + k
    kind = table[c + K]
    if kind == CELL_NONE:
        return True
    t, wt = pos[2], pos[3]
    return kind == CELL_LOW and w0 + table[c] <= 0.0 and 0.0 <= t <= 1.0 and 0.0 <= wt <= 1.0


@inline_kernel
def _uniform(header, at, x):
    """Linear interpolation at x (clamped to the grid) of the two N_PATCH-value tables that
    follow header[at] = x0, header[at + 1] = dx."""
    y = (x - header[at]) / header[at + 1]
    y = min(max(y, 0.0), N_PATCH - 1.0)
    j = min(int(y), N_PATCH - 2)
    w = y - j
    lo = at + 2 + j
    return ((1.0 - w) * header[lo] + w * header[lo + 1],
            (1.0 - w) * header[lo + N_PATCH] + w * header[lo + N_PATCH + 1])


@inline_kernel
def creep_secant(P, ex, ey, radius, tan_g, curv_w, curv_r, cp, header):
    """Polach's creep force law (Polach, VSD 33 Suppl., 1999/2000, without spin) on the Hertz
    ellipse of the contact point, as a secant coefficient F (N): T = −F ε along the creepage.
    Relative curvatures A = ½ cos γ/r (the wheel's rolling direction, Meusnier; the rail
    straight) and B = ½(κ_wheel + κ_rail) (1/m), B held at or above A·e^x_min of the Hertz
    table (a conformal point is no Hertz contact); semi-axes from the tabulated Hertz
    solution, Kalker's C11, C22 at a/b; small creep F → G a b √((C11 ε_x)² + (C22 ε_y)²)/|ε|,
    large creep F|ε| → μP."""
    if P <= 0.0:
        return 0.0
    A = 0.5 / (radius * math.sqrt(1.0 + tan_g * tan_g))
    B = 0.5 * (curv_w + curv_r)
    x0 = header[HDR_HERTZ]
    ratio = B / A
    x = math.log(ratio) if ratio > 0.0 else x0
    if x <= x0:                 # B held at A e^x0: the exponential only where it holds
        x = x0
        B = A * math.exp(x0)
    alpha, beta = _uniform(header, HDR_HERTZ, x)
    c11, c22 = _uniform(header, HDR_KALKER, math.log(alpha / beta))   # a/b, not waiting for the cube root
    # a b = αβ (P/(A + B))^(2/3): the law needs the semi-axes' product only
    ab = alpha * beta * (P / (A + B)) ** (2.0 / 3.0)
    G = cp[CP_SHEAR]
    s = math.sqrt(ex * ex + ey * ey)
    if s == 0.0:
        return G * ab * 0.5 * (c11 + c22)
    # Polach's ε = 2/3 C π a² b |ε|/(μP) with C = 3/8 G/a √((C11 ε_x)² + (C22 ε_y)²)/|ε|: |ε| cancels
    cx, cy = c11 * ex, c22 * ey
    limit = P * cp[CP_FFR]
    eps = 0.25 * math.pi * G * ab * math.sqrt(cx * cx + cy * cy) / limit
    return 2.0 * limit / (math.pi * s) * (eps / (1.0 + eps * eps) + math.atan(eps))


@inline_kernel
def table_candidate(table, header, cp, k, pos, w0, dw0, du, dth, s):
    """Candidate k of a wheel on the tables at its table_position `pos`: (status of
    contact_lookup, its penalty force kz w + cz ẇ before clipping (N), lift, tan γ, ∂²h/∂u², Δr,
    ∂Δr/∂u, arm, curvatures). w = w0 + h(u, ϑ) with w0 = η_v − z_k − s b₂θ_k, ẇ = dw0 +
    tan γ·du − s·arm·θ̇; arm = b₂ + s_wheel − tan γ Δr is the lever of the vertical force about
    the wheelset centre that makes the moment the contact point's (the lateral part acts at r₀
    in the step; by the envelope theorem arm = b₂ − ∂h/∂ϑ, the tables' roll axis: the force
    stays conservative)."""
    st, lift, tg, d2, dr, ddr, sw, cw, cr = candidate_at(table, header, k, pos[0], pos[1], pos[2], pos[3])
    arm = cp[CP_B2] + sw - tg * dr
    pen = cp[CP_KZ] * (w0 + lift) + cp[CP_CZ] * (dw0 + tg * du - s * arm * dth)
    return st, pen, lift, tg, d2, dr, ddr, arm, cw, cr


@inline_kernel
def principal_candidate(table, header, pos):
    """The candidate with the highest lift at the table_position `pos` (the one that holds the
    wheel on its rail bilaterally, wheel_contact_tables), or −1 where none is a contact. Inside
    the grids only the interval's possible highest candidates are looked at (their lifts only),
    none when there is one."""
    K = int(header[HDR_K])
    kinds = _interval_cells(header, pos[1]) + K
    t, wt = pos[2], pos[3]
    inside = 0.0 <= t <= 1.0 and 0.0 <= wt <= 1.0
    best, top, n_top = -1, NO_CONTACT, 0
    for k in range(K):
        if _may_be_highest(table[kinds + k], inside):
            n_top += 1
            best = k
    if n_top < 2 and inside:
        return best
    best = -1
    for k in range(K):
        if not _may_be_highest(table[kinds + k], inside):
            continue
        base, sm, sj = _node(header, k, pos[1])
        lift = _hermite_lift(table, header, base, sm, sj, t, wt)[0]
        if lift > top:
            best, top = k, lift
    return best


@kernel
def wheel_contact(yk, zk, th, psw, yp, dyk, dzk, dth, dps, dyp, kappa, ev, eh, dev, deh, s, cp):
    """Wheel–rail contact of one wheel (side s = +1 left, -1 right) with the paper's profile.

    Returns N (vertical rail force on the wheel without the rail inertia, N), the creepages
    ε_x (before the spin correction) and ε_y, the saturated creep coefficient F (N), Δr, dΔr/du
    and d²Δr/du² (u = s·y_rel)."""
    r, b2, v = cp[CP_R], cp[CP_B2], cp[CP_V]
    y_rel = yk + r * th - yp - eh          # contact point relative to the rail (21)
    moving = cp[CP_RAIL_VELOCITY]
    dy_rel = dyk + r * dth - dyp - moving * deh    # material lateral velocity relative to the rail
    u = s * y_rel
    dr, drp, drpp = profile(u, cp)
    w = ev + dr - zk - s * b2 * th          # rail deflection, downward (10)
    dw = dev + drp * s * (dy_rel - (1.0 - moving) * deh) - dzk - s * b2 * dth
    N = cp[CP_KZ] * w + cp[CP_CZ] * dw      # (31) without a_pz, which is in the mass matrix
    P = N if N > 0.0 else 0.0
    ex = -s * b2 * (dps / v + kappa) - dr / r   # (22) with the curve term
    ey = dy_rel / v - psw                        # (23) corrected
    return N, ex, ey, carter_secant(P, ex, ey, cp), dr, drp, drpp


@inline_kernel
def wheel_contact_tables(yk, zk, th, psw, yp, dyk, dzk, dth, dps, dyp, kappa, ev, eh, dev, deh, s, cp, table,
                         header):
    """wheel_contact on a profile pair's tables; returns also the vertical force's arm about
    the wheelset centre (m), and for Δr, dΔr/du, d²Δr/du² the candidates' mean Δr, tan γ (the
    lateral normal force is −s N tan γ) and ∂tan γ/∂u.

    Every candidate k presses with its own penetration w_k, N_k = kz w_k + cz ẇ_k
    (table_candidate) where w_k > 0 and N_k > 0, with its own creep coefficient F_k at its own
    ε_x (its rolling radius); the principal candidate (highest lift) counts also when it does
    not press, bilaterally as the paper's (10), so that a wheel's vertical stiffness never
    vanishes and a lifting wheel is detected as with the paper's (check_state). The wheel's N,
    F are the sums, tan γ and the arm N-weighted, Δr and ε_x F-weighted (F ε_x = Σ F_k ε_x,k)."""
    r, b2, v = cp[CP_R], cp[CP_B2], cp[CP_V]
    y_rel = yk + r * th - yp - eh
    moving = cp[CP_RAIL_VELOCITY]                  # as in wheel_contact
    dy_rel = dyk + r * dth - dyp - moving * deh
    ey = dy_rel / v - psw
    ex0 = -s * b2 * (dps / v + kappa)
    w0 = ev - zk - s * b2 * th
    du = s * (dy_rel - (1.0 - moving) * deh)
    pos = table_position(header, s * y_rel, s * th)
    N, F, Fdr, Ntg, Nd2, Narm = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    top, top_in, top_pen, top_tg, top_d2, top_arm = NO_CONTACT, True, 0.0, 0.0, 0.0, b2
    for k in range(int(header[HDR_K])):
        if candidate_idle(table, header, k, pos, w0):
            continue
        st, pen, lift, tg, d2, dr, _, arm, cw, cr = table_candidate(table, header, cp, k, pos, w0, dev - dzk, du,
                                                                    dth, s)
        pressing = w0 + lift > 0.0 and pen > 0.0
        if lift > top:
            top, top_in, top_pen, top_tg, top_d2, top_arm = lift, pressing, pen, tg, d2, arm
        if not pressing:
            continue
        exk = ex0 - dr / r
        if cp[CP_CREEP_LAW] == 0.0:
            Fk = carter_secant(pen, exk, ey, cp)
        else:
            Fk = creep_secant(pen, exk, ey, r + dr, tg, cw, cr, cp, header)
        N += pen
        F += Fk
        Fdr += Fk * dr
        Ntg += pen * tg
        Nd2 += pen * d2
        Narm += pen * arm
    if not top_in:     # the principal candidate holds the wheel on its rail bilaterally, as (10)
        N += top_pen
        Ntg += top_pen * top_tg
        Nd2 += top_pen * top_d2
        Narm += top_pen * top_arm
    if N == 0.0:
        return 0.0, ex0, ey, 0.0, 0.0, top_tg, top_d2, top_arm
    dr = Fdr / F if F > 0.0 else 0.0
    return N, ex0 - dr / r, ey, F, dr, Ntg / N, Nd2 / N, Narm / N


@kernel
def wheels_on_tables(q, v, psw, kappa, ev, eh, dev, deh, widx, cp, w, table, header):
    """wheel_contact_tables of both wheels of wheelset w (for wheelset_contact: a function of
    its own, so that the paper's step does not carry the tables' code inlined)."""
    iy, iz, it, ip = widx[w, 0], widx[w, 1], widx[w, 2], widx[w, 3]
    kl, kr = 2 * w, 2 * w + 1
    Nl, exl, eyl, Fl, _, drpl, drppl, arml = wheel_contact_tables(
        q[iy], q[iz], q[it], psw, q[widx[w, 4]], v[iy], v[iz], v[it], v[ip], v[widx[w, 4]], kappa, ev[kl], eh[kl],
        dev[kl], deh[kl], 1.0, cp, table, header)
    Nr, exr, eyr, Fr, _, drpr, drppr, armr = wheel_contact_tables(
        q[iy], q[iz], q[it], psw, q[widx[w, 5]], v[iy], v[iz], v[it], v[ip], v[widx[w, 5]], kappa, ev[kr], eh[kr],
        dev[kr], deh[kr], -1.0, cp, table, header)
    return Nl, exl, eyl, Fl, drpl, drppl, arml, Nr, exr, eyr, Fr, drpr, drppr, armr


@kernel
def wheelset_contact(q, v, c, ev, eh, dev, deh, widx, wyaw, cp, w, table, header):
    """Both wheels of wheelset w. The spin settles quasi-statically (no traction or braking
    torque): longitudinal creepages are measured from their F-weighted mean, so that
    T_x,left = −T_x,right = −F_eff (ε_x,left − ε_x,right), F_eff = F_l F_r/(F_l + F_r).

    Returns per wheel (left, right) N, T_x, T_y, tan γ (dΔr/du), ∂tan γ/∂u, F, then F_eff and
    the vertical forces' arms (b₂ with the paper's profile, wheel_contact_tables' on a pair)."""
    iy, iz, it, ip = widx[w, 0], widx[w, 1], widx[w, 2], widx[w, 3]
    psw = q[ip]
    for m in range(c.shape[0]):
        psw += wyaw[w, m] * c[m]
    kappa = c[w]
    kl, kr = 2 * w, 2 * w + 1
    yl, yr, dyl, dyr = q[widx[w, 4]], q[widx[w, 5]], v[widx[w, 4]], v[widx[w, 5]]
    if cp[CP_TABLE] == 0.0:
        arml = armr = cp[CP_B2]
        Nl, exl, eyl, Fl, _, drpl, drppl = wheel_contact(
            q[iy], q[iz], q[it], psw, yl, v[iy], v[iz], v[it], v[ip], dyl, kappa, ev[kl], eh[kl], dev[kl], deh[kl],
            1.0, cp)
        Nr, exr, eyr, Fr, _, drpr, drppr = wheel_contact(
            q[iy], q[iz], q[it], psw, yr, v[iy], v[iz], v[it], v[ip], dyr, kappa, ev[kr], eh[kr], dev[kr], deh[kr],
            -1.0, cp)
    else:
        (Nl, exl, eyl, Fl, drpl, drppl, arml, Nr, exr, eyr, Fr, drpr, drppr,
         armr) = wheels_on_tables(q, v, psw, kappa, ev, eh, dev, deh, widx, cp, w, table, header)
    Feff = Fl * Fr / (Fl + Fr) if Fl + Fr > 0.0 else 0.0
    Txl = -Feff * (exl - exr)
    return (Nl, Nr, Txl, -Txl, -Fl * eyl, -Fr * eyr, drpl, drpr, drppl, drppr, Fl, Fr, Feff,
            arml, armr)


@kernel
def csr_matvec_sub(ptr, idx, val, x, out):
    """out −= A x for A in CSR form (indices unsigned, as in lu_solve)."""
    for a in range(ptr.shape[0] - 1):
        acc = 0.0
        for k in range(ptr[a], ptr[a + 1]):
            acc += val[k] * x[np.uint64(idx[k])]
        out[a] -= acc


@kernel
def friction_force(delta, slip, k, limit):
    """Elasto-plastic dry friction: the pre-slip stiffness k (N/m or N·m/rad) in series with the
    Coulomb limit (N or N·m). Force k·(Δ − slip) clipped to ±limit."""
    S = k * (delta - slip)
    if S > limit:
        return limit
    if S < -limit:
        return -limit
    return S


@kernel
def friction_slip(delta, slip, k, limit):
    """The slip after the deformation reached Δ (return mapping): unchanged while the element
    sticks, dragged along so that the force stays at ±limit while it slides."""
    S = k * (delta - slip)
    if S > limit:
        return delta - limit / k
    if S < -limit:
        return delta + limit / k
    return slip


@kernel
def stop_force(delta, k, clearance):
    """Force (N or N·m) of a stop of stiffness k met beyond ±clearance of the deformation Δ
    (a pedestal jaw closing its clearance): k (Δ ∓ clearance) beyond it, 0 within."""
    if delta > clearance:
        return k * (delta - clearance)
    if delta < -clearance:
        return k * (delta + clearance)
    return 0.0


@njit(cache=True, _nrt=False, inline='always')   # per friction row, several times a step
def friction_state(e, q, c, mats):
    """(Δ, Coulomb limit) of friction row e. The limit is Fd + max(Ld q + Lc c + L0 − ..., 0)
    + ...: the load-proportional part follows the pressing springs' force, and with the
    side bearers' loads N_sb of a bogie (side_bearer_load) what they take off the pressing
    force (Lb's first two columns) and their own friction (the last two)."""
    Bp, Bi, Bv, Ed, Fd, cp = mats[11], mats[12], mats[13], mats[14], mats[15], mats[19]
    Lp, Li, Lv, Lc, L0, Lb = mats[23], mats[24], mats[25], mats[26], mats[28], mats[29]
    delta = 0.0
    for k in range(Bp[e], Bp[e + 1]):
        delta += Bv[k] * q[Bi[k]]
    load = L0[e]
    for k in range(Lp[e], Lp[e + 1]):
        load += Lv[k] * q[Li[k]]
    for k in range(c.shape[0]):
        delta += Ed[e, k] * c[k]
        load += Lc[e, k] * c[k]
    bearers = 0.0
    for i in range(2):
        if Lb[e, i] != 0.0 or Lb[e, 2 + i] != 0.0:
            n_sb = side_bearer_load(relative_roll(q, c, cp, i), cp)
            load += Lb[e, i] * n_sb
            bearers += Lb[e, 2 + i] * n_sb
    return delta, Fd[e] + max(load, 0.0) + bearers


@njit(cache=True)
def friction_limits(q, c, mats, out):
    """The Coulomb limit of every friction row (N or N·m) at q into `out` (friction_state)."""
    for e in range(out.shape[0]):
        out[e] = friction_state(e, q, c, mats)[1]


@kernel
def update_slip(q, c, mats, slip):
    """Return mapping of every friction element at the end of a step."""
    kd = mats[16]
    for e in range(kd.shape[0]):
        delta, limit = friction_state(e, q, c, mats)
        slip[e] = friction_slip(delta, slip[e], kd[e], limit)


@kernel
def relative_roll(q, c, cp, i):
    """α = θ − θ_bl,i (rad): the body's roll on bolster i, with the curve inputs' part."""
    alpha = q[ROLL_BODY] - q[ROLL_BOLSTER + i]
    for k in range(c.shape[0]):
        alpha += cp[CP_CP_ROLL_C + 8 * i + k] * c[k]
    return alpha


@kernel
def side_bearer_closure(alpha, cp):
    """b_sb|α| − gap (m): the side bearer on the side the body rolls to (relative roll α, rad)
    is closed when it is positive (the other one is open)."""
    return cp[CP_SB_B] * abs(alpha) - cp[CP_SB_GAP]


@kernel
def side_bearer_load(alpha, cp):
    """Vertical load (N) of the side bearers of a bogie at the relative roll α (rad): a closed
    bearer carries k_sb (b_sb|α| − gap)."""
    closure = side_bearer_closure(alpha, cp)
    return cp[CP_SB_K] * closure if closure > 0.0 else 0.0


@kernel
def bolster_roll_contact(q, c, cp, i):
    """Body on bolster i in roll, beyond the seated centre plate (k_cp, in K): relative roll
    α = θ − θ_bl,i. The plate (half width r_cp in the roll plane, load P_i) presses on its bowl
    as on an elastic (Winkler) bed: the seated plate's moment k_cp α holds while the whole face
    is in contact, up to α₀ = P_i r_cp / (3 k_cp) where the pressure at one edge reaches zero;
    beyond, the face lifts off progressively and the moment P_i r_cp (1 − ⅔ √(α₀/|α|)) tends to
    the tipping moment P_i r_cp about the bowl's edge, with its slope k_cp (α₀/|α|)^{3/2}
    continuous at α₀ (no kink for the integrator to step across). A side bearer closes when
    b_sb|α| exceeds the gap and then pushes with k_sb (b_sb|α| − gap). Returns the moment on α
    that adds to −k_cp α (N·m) and its slope −dM/dα (N·m/rad)."""
    alpha = relative_roll(q, c, cp, i)
    kcp = cp[CP_CP_K]
    a0 = cp[CP_CP_LOAD + i] * cp[CP_CP_R] / (3.0 * kcp)
    m, slope = 0.0, 0.0
    if abs(alpha) > a0:
        r = math.sqrt(a0 / abs(alpha))
        m = kcp * (alpha - math.copysign(3.0 * a0 * (1.0 - 2.0 / 3.0 * r), alpha))
        slope = -kcp * (1.0 - r * r * r)
    b, ksb = cp[CP_SB_B], cp[CP_SB_K]
    closure = side_bearer_closure(alpha, cp)   # the body's bearer comes down on the side it rolls to
    if closure > 0.0:
        m -= math.copysign(b * ksb * closure, alpha)
        slope += ksb * b * b
    return m, slope


@njit(cache=True)
def forces(q, v, c, ev, eh, dev, deh, slip, mats, out):
    """Generalised forces f(q, v) (N, N·m) into `out`: M q̈ = f, friction with the slip held."""
    input_forces(c, mats, out)
    state_forces(q, v, c, ev, eh, dev, deh, slip, mats, out, np.empty((8, 3)))


@kernel
def input_forces(c, mats, out):
    """The part of the generalised forces that depends on the track inputs alone, f0 + Pc c
    (N, N·m), into `out`: constant while the inputs are held (ros2_advance computes it once)."""
    f0, Pc = mats[9], mats[10]
    for a in range(f0.shape[0]):
        acc = f0[a]
        for k in range(c.shape[0]):
            acc += Pc[a, k] * c[k]
        out[a] = acc


@kernel
def state_forces(q, v, c, ev, eh, dev, deh, slip, mats, out, wheels):
    """Adds the rest of f(q, v) to `out`, which holds input_forces (forces = both); the wheel
    forces into `wheels` (see contact_forces)."""
    csr_matvec_sub(mats[3], mats[4], mats[5], q, out)
    csr_matvec_sub(mats[6], mats[7], mats[8], v, out)
    nonlinear_forces(q, v, c, ev, eh, dev, deh, slip, mats, out, wheels)


@kernel
def stage_forces(q, v, gq, c, ev, eh, dev, deh, slip, mats, Kc, x, out, wheels):
    """Adds state_forces(q, v) − K_t·gq to `out` (the state part of a ROS2 stage's right-hand
    side; K_t as in assemble), with K·(q + gq) as one product (x: scratch of len(q))."""
    for a in range(q.shape[0]):
        x[a] = q[a] + gq[a]
    csr_matvec_sub(mats[3], mats[4], mats[5], x, out)
    csr_matvec_sub(mats[6], mats[7], mats[8], v, out)
    nonlinear_forces(q, v, c, ev, eh, dev, deh, slip, mats, out, wheels)
    pre_slip_contact_matvec_sub(mats, Kc, gq, out)


@kernel
def nonlinear_forces(q, v, c, ev, eh, dev, deh, slip, mats, out, wheels):
    """Adds the forces of the dry-friction elements, the body's roll on the bolsters and the
    wheel–rail contact (contact_forces, which fills `wheels`) to `out`."""
    Bp, Bi, Bv, Fd, kd, cp, ks, cl = mats[11], mats[12], mats[13], mats[15], mats[16], mats[19], mats[30], mats[31]
    for e in range(Fd.shape[0]):
        delta, limit = friction_state(e, q, c, mats)
        S = friction_force(delta, slip[e], kd[e], limit) + stop_force(delta, ks[e], cl[e])
        for k in range(Bp[e], Bp[e + 1]):
            out[Bi[k]] -= Bv[k] * S
    for i in range(2):
        m, _ = bolster_roll_contact(q, c, cp, i)
        out[ROLL_BODY] += m
        out[ROLL_BOLSTER + i] -= m
    contact_forces(q, v, c, ev, eh, dev, deh, mats, out, wheels)


@kernel
def contact_forces(q, v, c, ev, eh, dev, deh, mats, out, wheels):
    """Adds the wheel–rail contact forces to `out`; per wheel k = 2w + j into wheels[k]: the
    vertical force N without the rail inertia, the lateral force Y of the rail on the wheel
    (creep plus the lateral part of the normal force, + left) and T_x (N)."""
    cp = mats[19]
    # the paper's profile reads no table: cp in their place keeps its step as fast as before
    # the tables (two more distinct arrays through wheelset_contact cost 10 % of a step)
    if cp[CP_TABLE] == 0.0:
        wheel_forces(q, v, c, ev, eh, dev, deh, mats, out, wheels, cp, cp)
    else:
        wheel_forces(q, v, c, ev, eh, dev, deh, mats, out, wheels, mats[32], mats[33])


@kernel
def wheel_forces(q, v, c, ev, eh, dev, deh, mats, out, wheels, table, header):
    """contact_forces with the tables given."""
    widx, wyaw, cp = mats[17], mats[18], mats[19]
    r, b2 = cp[CP_R], cp[CP_B2]
    for w in range(4):
        Nl, Nr, Txl, Txr, Tyl, Tyr, drpl, drpr, _, _, _, _, _, arml, armr = wheelset_contact(
            q, v, c, ev, eh, dev, deh, widx, wyaw, cp, w, table, header)
        iy, iz, it, ip = widx[w, 0], widx[w, 1], widx[w, 2], widx[w, 3]
        for j, s, N, Ty, drp, T, arm in ((0, 1.0, Nl, Tyl, drpl, Txl, arml), (1, -1.0, Nr, Tyr, drpr, Txr, armr)):
            lat = -N * s * drp + Ty     # lateral force of the rail on the wheel
            out[iy] += lat
            out[iz] += N
            out[it] += r * lat + N * s * arm
            out[widx[w, 4 + j]] -= lat
            wheels[2 * w + j, 0], wheels[2 * w + j, 1], wheels[2 * w + j, 2] = N, lat, T
        out[ip] -= b2 * (Txl - Txr)      # yaw moment of the longitudinal creep forces


@kernel
def contact_tangent(q, v, c, ev, eh, dev, deh, widx, wyaw, cp, Kc, Cc, tmp, table, header):
    """Per wheelset the 6×6 blocks (on y_k, z_k, θ_k, ψ_i, y_p,l, y_p,r) of −∂f/∂q and −∂f/∂v of
    the contact forces, with the creep coefficients frozen (enough for a W-method); tmp:
    scratch of 18. On the tables, each pressing candidate adds its own normal stiffness
    (its penetration's gradient with its own tan γ and arm)."""
    r, b2, vv = cp[CP_R], cp[CP_B2], cp[CP_V]
    kz, cz = cp[CP_KZ], cp[CP_CZ]
    av, gw, dex = tmp[0:6], tmp[6:12], tmp[12:18]   # dex: ∂(ε_x,left − ε_x,right)/∂q
    tables = cp[CP_TABLE] != 0.0
    for w in range(4):
        Nl, Nr, Txl, Txr, Tyl, Tyr, drpl, drpr, drppl, drppr, Fl, Fr, Feff, _, _ = wheelset_contact(
            q, v, c, ev, eh, dev, deh, widx, wyaw, cp, w, table, header)
        Kc[w, :, :] = 0.0
        Cc[w, :, :] = 0.0
        dex[:] = 0.0
        for s, N, drp, drpp, F, jr in ((1.0, Nl, drpl, drppl, Fl, 4), (-1.0, Nr, drpr, drppr, Fr, 5)):
            av[:] = 0.0
            av[0], av[2], av[jr] = 1.0, r, -1.0          # ∂y_rel/∂q
            if tables:
                normal_tangent_tables(q, v, ev, eh, dev, deh, widx, cp, table, header, w, s, jr, Kc, Cc, av, gw,
                                      dex)
                for a in range(6):
                    for b in range(6):
                        Cc[w, a, b] += F / vv * av[a] * av[b]
                    Kc[w, a, 3] -= F * av[a]
                continue
            for m in range(6):
                gw[m] = s * drp * av[m]                    # ∂w/∂q
                dex[m] -= drp / r * av[m]
            gw[1] -= 1.0
            gw[2] -= s * b2
            for a in range(6):
                for b in range(6):
                    Kc[w, a, b] += kz * gw[a] * gw[b] + N * drpp * av[a] * av[b]   # g_N = −N ∂w/∂q
                    Cc[w, a, b] += cz * gw[a] * gw[b] + F / vv * av[a] * av[b]     # and T_y damping
                Kc[w, a, 3] -= F * av[a]                                           # T_y = F ψ_w ...
        # yaw moment −2 b2 T_x,left = 2 b2 F_eff (ε_x,l − ε_x,r), ε_x,l − ε_x,r = −2 b2 ψ̇/v − ...
        for b in range(6):
            Kc[w, 3, b] -= 2.0 * b2 * Feff * dex[b]
        Cc[w, 3, 3] += 4.0 * b2 * b2 * Feff / vv


@kernel
def normal_tangent_tables(q, v, ev, eh, dev, deh, widx, cp, table, header, w, s, jr, Kc, Cc, av, gw, dex):
    """contact_tangent's normal-force part of one wheel (side s, rail coordinate jr) on the
    tables: Σ over the pressing candidates and the principal one of kz ∇w_k ∇w_kᵀ (and cz for
    Cc), ∇w_k = s tan γ_k ∇y_rel − ∇z − s arm_k ∇θ; the rolling radius's part of ε_x through
    the candidates' ∂Δr_k/∂u weighted by their loads (ε_x is F-weighted; the loads stand in
    for F, and a candidate starting to press enters with weight 0; summed unweighted, a flange
    candidate's steep Δr doubled the yaw coupling). The normal force's curvature term
    N_k ∂²h_k/∂u² ∇u∇uᵀ is left out: at the flange root of a real pair ∂²h/∂u² jumps between
    table nodes (5800 1/m to 0 on gost_new_r65 at u = 7.4 mm) and changes within a reused
    matrix's steps, so the results depended on the reuse (4 % of a guiding force's peak);
    the W-method takes any matrix."""
    r, b2, kz, cz = cp[CP_R], cp[CP_B2], cp[CP_KZ], cp[CP_CZ]
    iy, iz, it = widx[w, 0], widx[w, 1], widx[w, 2]
    j = 2 * w + (0 if s > 0.0 else 1)
    ir = widx[w, jr]
    u = s * (q[iy] + r * q[it] - q[ir] - eh[j])
    du = s * (v[iy] + r * v[it] - v[ir] - deh[j])
    w0 = ev[j] - q[iz] - s * b2 * q[it]
    pos = table_position(header, u, s * q[it])
    top = principal_candidate(table, header, pos)
    n_sum, n_ddr, top_ddr = 0.0, 0.0, 0.0
    for k in range(int(header[HDR_K])):
        if k != top and candidate_idle(table, header, k, pos, w0):
            continue
        st, pen, lift, tg, _, _, ddr, arm, _, _ = table_candidate(table, header, cp, k, pos, w0, dev[j] - v[iz], du,
                                                                  v[it], s)
        if st == 2 or (k != top and (w0 + lift <= 0.0 or pen <= 0.0)):
            continue
        if k == top:
            top_ddr = ddr
        if pen > 0.0:
            n_sum += pen
            n_ddr += pen * ddr
        for m in range(6):
            gw[m] = s * tg * av[m]
        gw[1] -= 1.0
        gw[2] -= s * arm
        for a in range(6):
            for b in range(6):
                Kc[w, a, b] += kz * gw[a] * gw[b]
                Cc[w, a, b] += cz * gw[a] * gw[b]
    ddr = n_ddr / n_sum if n_sum > 0.0 else top_ddr
    for m in range(6):
        dex[m] -= ddr / r * av[m]   # ∂(ε_x,l − ε_x,r): s² = 1


@njit(cache=True)
def tangent_dense(q, v, c, ev, eh, dev, deh, mats, Kt, Ct):
    """Dense Kt and Ct of the stepper's iteration matrix (tests): −∂f/∂q, −∂f/∂v with the
    friction elements stuck."""
    Kc = np.zeros((4, 6, 6))
    Cc = np.zeros((4, 6, 6))
    contact_tangent(q, v, c, ev, eh, dev, deh, mats[17], mats[18], mats[19], Kc, Cc, np.empty(18), mats[32],
                    mats[33])
    assemble(0.0, 1.0, mats, Kc, Cc, Kt, False)
    assemble(1.0, 0.0, mats, Kc, Cc, Ct, False)
    cp = mats[19]
    for i in range(2):
        _, slope = bolster_roll_contact(q, c, cp, i)
        a, b = ROLL_BODY, ROLL_BOLSTER + i
        Kt[a, a] += slope
        Kt[b, b] += slope
        Kt[a, b] -= slope
        Kt[b, a] -= slope


@njit(cache=True)
def force_jacobian_fd(q, v, c, ev, eh, dev, deh, slip, relaxed, mats, h, wrt_v, J):
    """J = ∂f/∂q (wrt_v False) or ∂f/∂v by central differences of step h, column by column
    (model.WagonModel.force_jacobian: the same arithmetic, without a Python call per column).
    The friction slips are held at `slip`, or with `relaxed` set to Δ at every q (no friction
    force)."""
    n = q.shape[0]
    fp = np.empty(n)
    fm = np.empty(n)
    x = (v if wrt_v else q).copy()
    s = slip.copy()
    for b in range(n):
        x0 = x[b]
        for sign, f in ((1.0, fp), (-1.0, fm)):
            x[b] = x0 + sign * h
            if wrt_v:
                forces(q, x, c, ev, eh, dev, deh, s, mats, f)
            else:
                if relaxed:
                    for e in range(s.shape[0]):
                        s[e] = friction_state(e, x, c, mats)[0]
                forces(x, v, c, ev, eh, dev, deh, s, mats, f)
        x[b] = x0
        for a in range(n):
            J[a, b] = (fp[a] - fm[a]) / (2.0 * h)


@kernel
def assemble(a_c, a_k, mats, Kc, Cc, S, with_mass):
    """S = [M] + a_c·Ct + a_k·Kt, dense; the friction elements with their pre-slip stiffness
    (stuck), whatever their state: the Jacobian then depends continuously on the state, and
    a W-method keeps its order with it while they slide."""
    (Mp, Mi, Mv, Kp, Ki, Kv, Cp, Ci, Cv, f0, Pc, Bp, Bi, Bv, Ed, Fd, kd, widx, wyaw, cp) = mats[:20]
    S[:, :] = 0.0
    n = Mp.shape[0] - 1     # S may be larger than the model (unpack_work)
    for a in range(n):
        if with_mass:
            for k in range(Mp[a], Mp[a + 1]):
                S[a, Mi[k]] += Mv[k]
        for k in range(Kp[a], Kp[a + 1]):
            S[a, Ki[k]] += a_k * Kv[k]
        for k in range(Cp[a], Cp[a + 1]):
            S[a, Ci[k]] += a_c * Cv[k]
    for e in range(Fd.shape[0]):
        g = a_k * kd[e]
        for k in range(Bp[e], Bp[e + 1]):
            for l in range(Bp[e], Bp[e + 1]):
                S[Bi[k], Bi[l]] += g * Bv[k] * Bv[l]
    for w in range(4):
        for a in range(6):
            for b in range(6):
                S[widx[w, a], widx[w, b]] += a_c * Cc[w, a, b] + a_k * Kc[w, a, b]
    if with_mass:
        for a in range(n):
            if Mp[a] == Mp[a + 1]:    # no mass: a held coordinate (held_rows), its row the identity
                for b in range(n):
                    S[a, b] = 0.0
                S[a, a] = 1.0


@kernel
def held_rows(Mp, rhs):
    """Zero the right-hand side of every coordinate without mass (an empty row of M): such a
    coordinate (the lateral rail masses with an external track, model.py) does not move, and
    with assemble's identity row its increment is zero."""
    for a in range(Mp.shape[0] - 1):
        if Mp[a] == Mp[a + 1]:
            rhs[a] = 0.0


@kernel
def pre_slip_contact_matvec_sub(mats, Kc, x, out):
    """out −= (Kt − K) x: the friction elements' pre-slip stiffnesses and the contact blocks."""
    Bp, Bi, Bv, kd, widx = mats[11], mats[12], mats[13], mats[16], mats[17]
    for e in range(kd.shape[0]):
        acc = 0.0
        for k in range(Bp[e], Bp[e + 1]):
            acc += Bv[k] * x[Bi[k]]
        acc *= kd[e]
        for k in range(Bp[e], Bp[e + 1]):
            out[Bi[k]] -= Bv[k] * acc
    for w in range(4):
        for a in range(6):
            acc = 0.0
            for b in range(6):
                acc += Kc[w, a, b] * x[widx[w, b]]
            out[widx[w, a]] -= acc


@kernel
def lu_factor(A, order, nb_ptr, nb_idx):
    """In-place sparse LU without pivoting, eliminating in `order`; nb_idx[nb_ptr[t]:nb_ptr[t+1]]
    are the coordinates coupled to the t-th pivot (fill included) that are eliminated after it.
    The pattern comes from model.elimination_pattern (minimum degree, computed once). The
    iteration matrix M + γτC + γ²τ²K is dominated by the positive definite mass matrix, so
    no pivoting is needed. The diagonal keeps the pivots' reciprocals (lu_solve multiplies)."""
    for t in range(order.shape[0]):
        k = order[t]
        d = 1.0 / A[k, k]
        A[k, k] = d
        for a in range(nb_ptr[t], nb_ptr[t + 1]):
            i = nb_idx[a]
            lik = A[i, k] * d
            A[i, k] = lik
            if lik != 0.0:
                for b in range(nb_ptr[t], nb_ptr[t + 1]):
                    j = nb_idx[b]
                    A[i, j] -= lik * A[k, j]


@kernel
def lu_solve(LU, order, nb_ptr, nb_idx, b):
    """Solve with the factors of lu_factor, in place. The indices are taken as unsigned: a
    signed one costs a test for a negative index (Python's wraparound) at every access."""
    n = order.shape[0]
    for t in range(n):
        k = np.uint64(order[t])
        bk = b[k]
        for a in range(nb_ptr[t], nb_ptr[t + 1]):
            i = np.uint64(nb_idx[a])
            b[i] -= LU[i, k] * bk
    for t in range(n - 1, -1, -1):
        k = np.uint64(order[t])
        acc = b[k]
        for a in range(nb_ptr[t], nb_ptr[t + 1]):
            j = np.uint64(nb_idx[a])
            acc -= LU[k, j] * b[j]
        b[k] = acc * LU[k, k]


@kernel
def check_state(q, v, ev, eh, dev, deh, mats):
    """Status code and detail (wheel k = 2w + j or coordinate index) of a state after a step:
    non-finite or runaway coordinates, a wheel climbing beyond its flange height, or a wheel
    lifting off (vertical force below zero: the no-separation constraint (10) fails)."""
    widx, cp = mats[17], mats[19]
    n = q.shape[0]
    for a in range(n):
        if not (math.isfinite(q[a]) and math.isfinite(v[a])):
            return STATUS_NONFINITE, a
    for a in range(1, n):
        if abs(q[a]) > BLOWUP_LIMIT:
            return STATUS_BLOWUP, a
    r, b2 = cp[CP_R], cp[CP_B2]
    for k in range(8):
        w, j = k // 2, k % 2
        s = 1.0 - 2.0 * j
        iy, iz, it, ir = widx[w, 0], widx[w, 1], widx[w, 2], widx[w, 4 + j]
        u = s * (q[iy] + r * q[it] - q[ir] - eh[k])
        if cp[CP_TABLE] != 0.0:
            status = table_state(q, v, ev, dev, deh, mats, k, u)
            if status != STATUS_OK:
                return status, k
            continue
        dr, drp, drpp = profile(u, cp)
        if u > cp[CP_DELTA]:
            e = u - cp[CP_DELTA]
            if cp[CP_ALPHA1] * e * e * e > cp[CP_CLIMB]:
                return STATUS_CLIMB, k
        w_def = ev[k] + dr - q[iz] - s * b2 * q[it]
        dw = dev[k] + drp * s * (v[iy] + r * v[it] - v[ir] - deh[k]) - v[iz] - s * b2 * v[it]
        if cp[CP_KZ] * w_def + cp[CP_CZ] * dw < 0.0:
            return STATUS_LIFT, k
    return STATUS_OK, 0


@inline_kernel
def table_state(q, v, ev, dev, deh, mats, k, u):
    """check_state of wheel k on the tables (u its outward shift): STATUS_CLIMB beyond the
    table's u_max (the flange contact has moved past the tabulated flange), STATUS_LIFT when
    the principal candidate pulls (kz w + cz ẇ < 0: the constraint (10) fails), else OK."""
    widx, cp, table, header = mats[17], mats[19], mats[32], mats[33]
    w, s = k // 2, 1.0 - 2.0 * (k % 2)
    iy, iz, it, ir = widx[w, 0], widx[w, 1], widx[w, 2], widx[w, 4 + k % 2]
    if u > header[HDR_U0] + (header[HDR_NU] - 1.0) * header[HDR_DU]:
        return STATUS_CLIMB
    w0 = ev[k] - q[iz] - s * cp[CP_B2] * q[it]
    du = s * (v[iy] + cp[CP_R] * v[it] - v[ir] - deh[k])
    pos = table_position(header, u, s * q[it])
    top = principal_candidate(table, header, pos)
    if top < 0:
        return STATUS_LIFT
    _, pen, _, _, _, _, _, _, _, _ = table_candidate(table, header, cp, top, pos, w0, dev[k] - v[iz], du, v[it], s)
    return STATUS_LIFT if pen < 0.0 else STATUS_OK


GAMMA = 1.0 + 1.0 / math.sqrt(2.0)


FILTER_BAND = 20.0  # Hz: −3 dB point of the band-limited body accelerations
# two equal first-order low-pass stages have |H| = 1/(1 + (f/f_s)²): −3 dB at f_s·√(√2 − 1)
FILTER_OMEGA = 2.0 * math.pi * FILTER_BAND / math.sqrt(math.sqrt(2.0) - 1.0)
N_FILTER = 6  # ẏ → (w1, w2), a_q + gθ → (u1, u2), ż → (w1, w2) of the body


@kernel
def low_pass(w, x0, x1, decay, ramp):
    """One first-order low-pass stage w' = ω(x − w) over a step, exact for x linear in time
    from x0 to x1: decay = e^(−ωτ), ramp = (1 − decay)/(ωτ)."""
    return decay * w + x1 - decay * x0 - (x1 - x0) * ramp


@kernel
def filter_inputs(q, v, c, mats, x):
    """The signals the body-acceleration filters take: ẏ, a_q + gθ, ż."""
    fc = mats[27]
    a = fc[0] * q[3]
    for k in range(c.shape[0]):
        a += fc[1 + k] * c[k]
    x[0], x[1], x[2] = v[1], a, v[2]


@kernel
def filter_step(x0, x1, tau, filt):
    """Advance the two-stage filters of the three signals over a step of τ."""
    wt = FILTER_OMEGA * tau
    decay = math.exp(-wt)
    ramp = (1.0 - decay) / wt if wt > 1e-12 else 1.0 - 0.5 * wt
    for s in range(3):
        w1 = low_pass(filt[2 * s], x0[s], x1[s], decay, ramp)
        filt[2 * s + 1] = low_pass(filt[2 * s + 1], filt[2 * s], w1, decay, ramp)
        filt[2 * s] = w1


@kernel
def ros2_advance(q, v, t, t_end, h, reuse, c, ev, eh, dev, deh, slip, filt, mats, work):
    """Advance (q, v, slip, filt) in place from t to t_end with the two-stage L-stable
    Rosenbrock W-method ROS2 (Verwer et al. 1999), n = max(1, ceil((t_end − t)/h)) equal
    steps, inputs held constant; after every step the friction slips are updated (return
    mapping) and the body-acceleration filters advanced.

    The 88-state stage systems reduce to 44×44: (M + γτ'C_t + γ²τ'²K_t) k_v = rhs, τ' the step
    the LU was built for (a W-method may use any matrix, so (τ'/τ)·J is as good as J).
    C_t, K_t and the LU are renewed every `reuse` steps, and earlier only when the step changes
    by more than a relative 1e-6: the schedule depends on no state (no threshold that a
    last-bit difference of the inputs or of a host's time arithmetic could cross), and the
    matrix depends continuously on the state (the friction elements always with their
    pre-slip stiffness). Any t_end > t works: a remainder below 1e-6 h is one exact small
    step. `work` = (S, Kc, Cc, info, scratch); info = [steps since renewal, τ' of the LU].
    Returns (t reached, status, detail)."""
    S, Kc, Cc, info, scratch = work
    n = q.shape[0]
    rhs, gq, m2 = scratch[0:n], scratch[n:2 * n], scratch[2 * n:3 * n]
    k1q, k1v, q2 = scratch[3 * n:4 * n], scratch[4 * n:5 * n], scratch[5 * n:6 * n]
    v2, rq, f_in = scratch[6 * n:7 * n], scratch[7 * n:8 * n], scratch[8 * n:9 * n]
    x0, x1, x = scratch[9 * n:9 * n + 3], scratch[9 * n + 3:9 * n + 6], scratch[9 * n + 6:10 * n + 6]
    wheels = scratch[10 * n + 6:10 * n + 30].reshape((8, 3))
    tmp = scratch[10 * n + 30:ROS2_SCRATCH]
    Mp, Mi, Mv = mats[0], mats[1], mats[2]
    order, nb_ptr, nb_idx = mats[20], mats[21], mats[22]
    g = GAMMA
    span = t_end - t
    if span <= 0.0:
        return t, STATUS_OK, 0
    nsteps = max(1, int(math.ceil(span / h - 1e-9)))
    tau = span / nsteps
    t0 = t
    # a step below 1e-6 of the nominal one (a host's rounding remainder) is taken with the
    # current matrix and leaves the renewal schedule as it is
    tiny = tau < 1e-6 * h and info[0] >= 0
    input_forces(c, mats, f_in)      # the inputs are held over the whole span
    for step in range(nsteps):
        renew = False
        if not tiny:
            renew = info[0] < 0 or info[0] >= reuse or abs(info[1] - tau) > 1e-6 * tau
            info[0] += 1
        if renew:
            gt = g * tau
            if mats[19][CP_TABLE] == 0.0:   # as contact_forces: no table arrays on the paper's path
                contact_tangent(q, v, c, ev, eh, dev, deh, mats[17], mats[18], mats[19], Kc, Cc, tmp, mats[19],
                                mats[19])
            else:
                contact_tangent(q, v, c, ev, eh, dev, deh, mats[17], mats[18], mats[19], Kc, Cc, tmp, mats[32],
                                mats[33])
            assemble(gt, gt * gt, mats, Kc, Cc, S, True)
            lu_factor(S, order, nb_ptr, nb_idx)
            info[0] = 1
            info[1] = tau
        gt = g * info[1]
        filter_inputs(q, v, c, mats, x0)
        # stage 1: (I − γτJ) k1 = F(y):  S k1v = f(q, v) − γτ Kt v,  k1q = v + γτ k1v
        for a in range(n):
            gq[a] = gt * v[a]
        put(rhs, 0, f_in)
        stage_forces(q, v, gq, c, ev, eh, dev, deh, slip, mats, Kc, x, rhs, wheels)
        held_rows(Mp, rhs)
        lu_solve(S, order, nb_ptr, nb_idx, rhs)
        for a in range(n):
            k1v[a] = rhs[a]
            k1q[a] = v[a] + gt * rhs[a]
        # stage 2: (I − γτJ) k2 = F(y + τ k1) − 2 k1:
        #   S k2v = f(q2, v2) − 2 M k1v − γτ Kt rq,  rq = v2 − 2 k1q,  k2q = rq + γτ k2v
        for a in range(n):
            q2[a] = q[a] + tau * k1q[a]
            v2[a] = v[a] + tau * k1v[a]
            rq[a] = v2[a] - 2.0 * k1q[a]
            gq[a] = gt * rq[a]
            m2[a] = 2.0 * k1v[a]
        put(rhs, 0, f_in)
        stage_forces(q2, v2, gq, c, ev, eh, dev, deh, slip, mats, Kc, x, rhs, wheels)
        csr_matvec_sub(Mp, Mi, Mv, m2, rhs)
        held_rows(Mp, rhs)
        lu_solve(S, order, nb_ptr, nb_idx, rhs)
        for a in range(n):
            k2q = rq[a] + gt * rhs[a]
            q[a] += tau * (1.5 * k1q[a] + 0.5 * k2q)
            v[a] += tau * (1.5 * k1v[a] + 0.5 * rhs[a])
        update_slip(q, c, mats, slip)
        filter_inputs(q, v, c, mats, x1)
        filter_step(x0, x1, tau, filt)
        t = t0 + (step + 1) * tau
        status, detail = check_state(q, v, ev, eh, dev, deh, mats)
        if status != STATUS_OK:
            return t, status, detail
    return t_end, STATUS_OK, 0


@njit(cache=True)
def wheel_loads(q, v, acc, c, ev, eh, dev, deh, mats, Q, Yl, Tx):
    """Per wheel k = 2w + j: vertical force Q (with the rail inertia a_pz·ẅ), lateral force Y of
    the rail on the wheel (creep plus the lateral part of the normal force, + left) and T_x (N)."""
    wheels = np.empty((8, 3))
    contact_forces(q, v, c, ev, eh, dev, deh, mats, np.zeros(q.shape[0]), wheels)
    loads_of_wheels(wheels, acc, mats, Q, Yl, Tx)


@kernel
def loads_of_wheels(wheels, acc, mats, Q, Yl, Tx):
    """wheel_loads from the wheel forces of contact_forces and the accelerations."""
    widx, cp = mats[17], mats[19]
    b2 = cp[CP_B2]
    for k in range(8):
        w, s = k // 2, 1.0 - 2.0 * (k % 2)
        Q[k] = wheels[k, 0] - cp[CP_APZ] * (acc[widx[w, 1]] + s * b2 * acc[widx[w, 2]])
        Yl[k] = wheels[k, 1]
        Tx[k] = wheels[k, 2]


K_CAP = 100.0  # derailment coefficient reported when no wheel presses a flange


@kernel
def derailment(Q, Y, nadal):
    """(min K, max flange-ward Y/Q) over the 8 wheels k = 2w + j. The flange of the left wheel
    faces right, so its flanging force is −Y. K = nadal·Q/Y_f for a wheel pressed against its
    flange (Y_f > 0), 0 for an unloaded wheel (Q ≤ 0), K_CAP when no wheel flanges;
    nadal = (tan β − f)/(1 + f tan β)."""
    K = K_CAP
    max_yq = 0.0
    for k in range(8):
        yf = -Y[k] if k % 2 == 0 else Y[k]
        if Q[k] <= 0.0:
            K = 0.0
            continue
        ratio = yf / Q[k]
        if ratio > max_yq:
            max_yq = ratio
        if yf > 0.0 and nadal / ratio < K:
            K = nadal / ratio
    return K, max_yq


N_OUTPUTS = 87
N_REPORTED = 12  # element forces the outputs need: securing 1-4, then axle box lateral (w, j)


@kernel
def output_vector(q, v, t, c, ev, eh, dev, deh, slip, filt, mats, aux, out):
    """All outputs, in the order of simulator.OUTPUT_NAMES, into `out` (SI units).

    aux = (Minv, acc_rows, body a_q row (8), reported-element rows B (12×N_Q), E (12×8),
    E_rate (12×8), k, β, friction element of the row or −1 (12 each), [speed, g, nadal, ℓ, ℓ₁],
    scratch (N_Q + N_Q + 24 + 12 + 24)); only the rows acc_rows of M⁻¹ are used: the accelerations
    the outputs need."""
    Minv, acc_rows, aq_row, Bs, Es, Ers, ks, cs, fr, sc, scratch = aux
    widx, wyaw = mats[17], mats[18]
    n = q.shape[0]
    f = scratch[0:n]
    acc = scratch[n:2 * n]
    Q = scratch[2 * n:2 * n + 8]
    Yl = scratch[2 * n + 8:2 * n + 16]
    Tx = scratch[2 * n + 16:2 * n + 24]
    wheels = scratch[2 * n + 24 + N_REPORTED:2 * n + 48 + N_REPORTED].reshape((8, 3))
    input_forces(c, mats, f)
    state_forces(q, v, c, ev, eh, dev, deh, slip, mats, f, wheels)
    # M⁻¹ and the element rows are mostly zeros: skipping them adds the same terms in the same order
    for r in acc_rows:
        a = 0.0
        for b in range(n):
            m = Minv[r, b]
            if m != 0.0:
                a += m * f[b]
        acc[r] = a
    loads_of_wheels(wheels, acc, mats, Q, Yl, Tx)
    speed, g, nadal, half_base = sc[0], sc[1], sc[2], sc[3]   # sc[4]: the bogie's half wheelbase
    a_q = 0.0
    for k in range(c.shape[0]):
        a_q += aq_row[k] * c[k]
    out[0], out[1], out[2], out[3], out[4], out[5] = q[0], q[1], q[2], q[3], q[4], q[5]
    # accelerometer on the body: track-frame acceleration, the unbalanced a_q, and gravity
    # tilted by the roll
    out[6] = acc[1] + a_q + g * q[3]
    out[7] = acc[2] + g
    out[8], out[9] = q[6], q[7]
    out[10] = speed * t + q[0]
    S = scratch[2 * n + 24:2 * n + 24 + N_REPORTED]
    for e in range(N_REPORTED):
        d = 0.0
        r = 0.0
        for b in range(n):
            x = Bs[e, b]
            if x != 0.0:
                d += x * q[b]
                r += x * v[b]
        for k in range(c.shape[0]):
            d += Es[e, k] * c[k]
            r += Ers[e, k] * c[k]
        S[e] = ks[e] * d + cs[e] * r
        j = int(fr[e])
        if j >= 0:
            delta, limit = friction_state(j, q, c, mats)
            S[e] += friction_force(delta, slip[j], mats[16][j], limit) + stop_force(delta, mats[30][j], mats[31][j])
    for e in range(4):
        out[11 + e] = S[e]
    for i in range(2):
        out[15 + 2 * i] = q[8 + i]     # topology.bogie_yaw(i), frame_yaw(i)
        out[16 + 2 * i] = q[12 + i]
    for w in range(4):
        yaw = q[widx[w, 3]]
        for k in range(c.shape[0]):
            yaw += wyaw[w, k] * c[k]
        out[19 + 3 * w] = q[widx[w, 0]]
        out[20 + 3 * w] = yaw
        out[21 + 3 * w] = q[widx[w, 2]]
    for k in range(8):
        out[31 + 3 * k] = Q[k]
        out[32 + 3 * k] = Yl[k]
        out[33 + 3 * k] = Yl[k] / max(Q[k], 1.0)
        # what the wheel puts on the rail, for a track model: Q down, −Y
        out[67 + k] = Q[k]
        out[75 + k] = -Yl[k]
    # the wheelsets' track positions, x = ±ℓ ± ℓ₁ from the wagon centre
    for w in range(4):
        out[83 + w] = out[10] + (half_base if w < 2 else -half_base) + (sc[4] if w % 2 == 0 else -sc[4])
    K, max_yq = derailment(Q, Yl, nadal)
    out[55] = K
    out[56] = max_yq
    # accelerometers on the body over the bogie pivots (x = ±ℓ, centre-of-mass height):
    # a point at x moves by y + xψ laterally and z − xφ vertically
    for i in range(2):
        x = half_base if i == 0 else -half_base
        out[57 + 2 * i] = acc[1] + x * acc[5] + a_q + g * q[3]
        out[58 + 2 * i] = acc[2] - x * acc[4] + g
    # frame force: the element force S acts on the wheelset (end B), the frame takes −S
    for w in range(4):
        out[61 + w] = -(S[4 + 2 * w] + S[5 + 2 * w])
    # band-limited accelerometer: the filtered ẏ differentiated (= the filtered ÿ), plus the
    # filtered a_q + gθ; vertically the filtered z̈ plus g
    out[65] = FILTER_OMEGA * (filt[0] - filt[1]) + filt[3]
    out[66] = FILTER_OMEGA * (filt[4] - filt[5]) + g


N_EXTERNAL_INPUTS = 56   # the 24 track inputs, then the external rail's z, vz, y, vy per wheel (8 each)


@kernel
def external_rail(new, inputs):
    """The held inputs (40, TrackInput layout) of an external track's 56 (N_EXTERNAL_INPUTS):
    the rail's displacement at the contact point adds to the irregularity (the wheel meets the
    rail where it is), and the rates are the rail's velocities (deh: its material velocity,
    CP_RAIL_VELOCITY; the irregularities' own rates have no role: the Hertz contact has no damping)."""
    for k in range(24):
        inputs[k] = new[k]
    for k in range(8):
        inputs[8 + k] += new[24 + k]
        inputs[16 + k] += new[40 + k]
        inputs[24 + k] = new[32 + k]
        inputs[32 + k] = new[48 + k]


@kernel
def accept_inputs(new, inputs, previous, t, t_inputs, limits):
    """Take new track inputs: 40 values (rates given), 24 (curvature, superelevation, eta_v,
    eta_h; the rates are the backward difference from the inputs held so far over the time
    since they were set, or kept when no time has passed) or N_EXTERNAL_INPUTS (external_rail;
    `limits` then has 72 values, the rail's from 40 on). Returns −1, or the index (in the
    40-value layout, the rail's from 40 on) of the first non-finite or out-of-limit value,
    leaving the inputs unchanged."""
    n_new = new.shape[0]
    for k in range(n_new):
        at = k if k < 24 or n_new != N_EXTERNAL_INPUTS else k + 16
        if not abs(new[k]) <= limits[at]:
            return at
    put(previous, 0, inputs)
    if n_new == N_EXTERNAL_INPUTS:
        external_rail(new, inputs)
        t_inputs[0] = t
        return -1
    for k in range(n_new):
        inputs[k] = new[k]
    if n_new == 24:
        dt = t - t_inputs[0]
        if dt > 0.0:
            for k in range(16):
                inputs[24 + k] = (new[8 + k] - previous[8 + k]) / dt
            for k in range(24, 40):
                if not abs(inputs[k]) <= limits[k]:
                    put(inputs, 0, previous)
                    return k
    t_inputs[0] = t
    return -1


@kernel
def advance_state(q, v, t, t_end, h, reuse, inputs, slip, filt, mats, work):
    """ros2_advance with the held inputs. On a failure q, v, slip and filt are put back as
    they were at t (the caller keeps the last good state without copying it)."""
    c, ev, eh, dev, deh = inputs[0:8], inputs[8:16], inputs[16:24], inputs[24:32], inputs[32:40]
    n, m = q.shape[0], slip.shape[0]
    saved = work[4][ROS2_SCRATCH:]  # past ros2_advance's scratch
    put(saved, 0, q)
    put(saved, n, v)
    put(saved, 2 * n, slip)
    put(saved, 2 * n + m, filt)
    t_reached, status, detail = ros2_advance(q, v, t, t_end, h, reuse, c, ev, eh, dev, deh, slip, filt,
                                             mats, work)
    if status != STATUS_OK:
        take(q, saved, 0)
        take(v, saved, n)
        take(slip, saved, 2 * n)
        take(filt, saved, 2 * n + m)
    return t_reached, status, detail


@kernel
def advance_with_outputs(q, v, t, t_end, h, reuse, inputs, slip, filt, mats, work, aux, out):
    """advance_state, then the outputs at t_end into `out` (left alone on a failure)."""
    t_reached, status, detail = advance_state(q, v, t, t_end, h, reuse, inputs, slip, filt, mats, work)
    if status == STATUS_OK:
        output_vector(q, v, t_reached, inputs[0:8], inputs[8:16], inputs[16:24], inputs[24:32], inputs[32:40],
                      slip, filt, mats, aux, out)
    return t_reached, status, detail


# -- flat arguments for the hot entry points: numba unboxes every array of a tuple argument
# one by one (≈ 0.13 µs each, ≈ 5 µs for the 40 arrays of mats, work and aux); these entry
# points take a few flat buffers and build the same tuples (views) inside.
F1, F2, I1, I2 = 0, 1, 2, 3
MAT_KINDS = (I1, I1, F1, I1, I1, F1, I1, I1, F1, F1, F2, I1, I1, F1, F2, F1, F1, I2, F2, F1, I1, I1, I1,
             I1, I1, F1, F2, F1, F1, F2, F1, F1, F1, F1)


@njit(cache=True, inline='always')
def _view(buf, sp, k):
    return buf[sp[k, 0]:sp[k, 0] + sp[k, 1]]


@njit(cache=True, inline='always')
def _view2(buf, sp, k):
    return buf[sp[k, 0]:sp[k, 0] + sp[k, 1]].reshape((sp[k, 2], sp[k, 3]))


@njit(cache=True, inline='always')
def unpack_mats(fb, ib, sp):
    """The `mats` tuple (see the module docstring) from the buffers of model.WagonModel.packed."""
    return (_view(ib, sp, 0), _view(ib, sp, 1), _view(fb, sp, 2), _view(ib, sp, 3), _view(ib, sp, 4),
            _view(fb, sp, 5), _view(ib, sp, 6), _view(ib, sp, 7), _view(fb, sp, 8), _view(fb, sp, 9),
            _view2(fb, sp, 10), _view(ib, sp, 11), _view(ib, sp, 12), _view(fb, sp, 13), _view2(fb, sp, 14),
            _view(fb, sp, 15), _view(fb, sp, 16), _view2(ib, sp, 17), _view2(fb, sp, 18), _view(fb, sp, 19),
            _view(ib, sp, 20), _view(ib, sp, 21), _view(ib, sp, 22), _view(ib, sp, 23), _view(ib, sp, 24),
            _view(fb, sp, 25), _view2(fb, sp, 26), _view(fb, sp, 27), _view(fb, sp, 28), _view2(fb, sp, 29),
            _view(fb, sp, 30), _view(fb, sp, 31), _view(fb, sp, 32), _view(fb, sp, 33))


N_Q = 48  # the most coordinates a model has (topology.N_THREE_PIECE); a model has n ≤ N_Q
# the stepper's work buffer: its state S (N_Q×N_Q, of which a model of n coordinates uses the
# leading n×n as its matrix), Kc, Cc (4×6×6), info, then scratch that is not state
# (ros2_advance's vectors, advance_state's copy of the state: friction elements ≤ N_Q)
WORK_STATE = N_Q * N_Q + 2 * 144 + 2
ROS2_SCRATCH = 10 * N_Q + 48   # ros2_advance's part of the scratch (n = N_Q)
WORK_SIZE = WORK_STATE + ROS2_SCRATCH + 3 * N_Q + N_FILTER
N_ACC_ROWS = 12  # accelerations the outputs need (simulator.output_aux)


@njit(cache=True, inline='always')
def unpack_work(wb):
    """The stepper's work tuple (S, Kc, Cc, info, scratch) as views of its buffer; S is N_Q×N_Q,
    a model of n < N_Q coordinates leaves its last rows and columns alone."""
    n = N_Q
    o = n * n
    S = wb[0:o].reshape((n, n))
    Kc = wb[o:o + 144].reshape((4, 6, 6))
    Cc = wb[o + 144:o + 288].reshape((4, 6, 6))
    info = wb[o + 288:o + 290]
    return S, Kc, Cc, info, wb[WORK_STATE:]


AUX_SIZE = N_Q * N_Q + 8 + N_REPORTED * (N_Q + 8 + 8 + 3) + 5 + 2 * N_Q + 48 + N_REPORTED


@njit(cache=True, inline='always')
def unpack_aux(ab, acc_rows):
    """The output_vector aux tuple as views of its buffer (layout of simulator.output_aux: M⁻¹ and
    the element rows padded to N_Q columns)."""
    n, m = N_Q, N_REPORTED
    o = n * n
    Minv = ab[0:o].reshape((n, n))
    aq_row = ab[o:o + 8]
    o += 8
    Bs = ab[o:o + m * n].reshape((m, n))
    o += m * n
    Es = ab[o:o + 8 * m].reshape((m, 8))
    Ers = ab[o + 8 * m:o + 16 * m].reshape((m, 8))
    o += 16 * m
    ks, cs, fr = ab[o:o + m], ab[o + m:o + 2 * m], ab[o + 2 * m:o + 3 * m]
    o += 3 * m
    sc = ab[o:o + 5]
    o += 5
    return Minv, acc_rows, aq_row, Bs, Es, Ers, ks, cs, fr, sc, ab[o:o + 2 * n + 48 + m]


@kernel
def state_sizes_match(q, v, inputs, slip, filt, fb, ib, sp):
    """Whether the state's arrays have the size the packed model implies (the kernels index
    them without bounds checks): q, v of n = len(M.indptr) − 1, 40 inputs, a slip per friction
    element, the filters, and every span of sp inside its buffer."""
    if sp.shape[0] != len(MAT_KINDS) or sp.shape[1] != 4:
        return False
    for k in range(sp.shape[0]):
        size = ib.shape[0] if MAT_KINDS[k] >= I1 else fb.shape[0]
        if sp[k, 0] < 0 or sp[k, 1] < 0 or sp[k, 0] + sp[k, 1] > size:
            return False
    n = sp[0, 1] - 1
    return (0 < n <= N_Q and q.shape[0] == n and v.shape[0] == n and inputs.shape[0] == 40
            and slip.shape[0] == sp[15, 1] and slip.shape[0] <= N_Q and filt.shape[0] == N_FILTER)


@kernel
def sizes_match(q, v, inputs, slip, filt, fb, ib, sp, ab, acc_rows, out):
    """state_sizes_match, and the aux buffer, its acceleration rows and the outputs as well."""
    if not state_sizes_match(q, v, inputs, slip, filt, fb, ib, sp):
        return False
    n = q.shape[0]
    if ab.shape[0] != AUX_SIZE or out.shape[0] != N_OUTPUTS or acc_rows.shape[0] != N_ACC_ROWS:
        return False
    for k in range(acc_rows.shape[0]):
        if acc_rows[k] < 0 or acc_rows[k] >= n:
            return False
    return True


@kernel
def step_packed(q, v, t, t_end, h, reuse, inputs, slip, filt, fb, ib, sp, wb, ab, acc_rows, out):
    """advance_with_outputs on the flat buffers; ValueError when a size does not match."""
    if not sizes_match(q, v, inputs, slip, filt, fb, ib, sp, ab, acc_rows, out) or wb.shape[0] != WORK_SIZE:
        raise ValueError("step_packed: an array's size does not match the model")
    return advance_with_outputs(q, v, t, t_end, h, reuse, inputs, slip, filt, unpack_mats(fb, ib, sp),
                                unpack_work(wb), unpack_aux(ab, acc_rows), out)


@kernel
def outputs_packed(q, v, t, inputs, slip, filt, fb, ib, sp, ab, acc_rows, out):
    """output_vector at the held inputs, on the flat buffers; ValueError when a size does not match."""
    if not sizes_match(q, v, inputs, slip, filt, fb, ib, sp, ab, acc_rows, out):
        raise ValueError("outputs_packed: an array's size does not match the model")
    output_vector(q, v, t, inputs[0:8], inputs[8:16], inputs[16:24], inputs[24:32], inputs[32:40],
                  slip, filt, unpack_mats(fb, ib, sp), unpack_aux(ab, acc_rows), out)


@kernel
def advance_rows_packed(rows, t_ends, ctl, clock, q, v, inputs, previous, t_inputs, limits, slip, filt, fb, ib, sp,
                        wb, ab, acc_rows, out):
    """Simulator.advance_rows: for each row k of `rows` (40 track input values, TrackInput
    layout) accept_inputs at clock[0], then advance_state to t_ends[k] (s), as set_input_values
    and advance would, the outputs only after the last row (they depend on the state alone, so
    skipping them in between changes nothing else). Stops at the first refused row or failed
    step: returns (k, refused input or −1); the outcome in ctl as _advance_c writes it."""
    if not sizes_match(q, v, inputs, slip, filt, fb, ib, sp, ab, acc_rows, out) or wb.shape[0] != WORK_SIZE:
        raise ValueError("advance_rows_packed: an array's size does not match the model")
    mats, work, aux = unpack_mats(fb, ib, sp), unpack_work(wb), unpack_aux(ab, acc_rows)
    for k in range(rows.shape[0]):
        bad = accept_inputs(rows[k], inputs, previous, clock[0], t_inputs, limits)
        if bad >= 0:
            return k, bad
        t, status, detail = advance_state(q, v, clock[0], t_ends[k], ctl[CTL_STEP], int(ctl[CTL_REUSE]), inputs,
                                          slip, filt, mats, work)
        ctl[CTL_STATUS], ctl[CTL_DETAIL], ctl[CTL_TIME] = status, detail, t
        if status != STATUS_OK:
            return k, -1
        clock[0] = t
    output_vector(q, v, clock[0], inputs[0:8], inputs[8:16], inputs[16:24], inputs[24:32], inputs[32:40],
                  slip, filt, mats, aux, out)
    return rows.shape[0], -1


@kernel
def publish(out, index, values, lo, flags):
    """The outputs into an FMU's shared value buffer, values[lo + k] = out[index[k]], and
    flags[0] (ready) = 1 when they are all finite, else 0 (status_bridge.c then asks Python);
    flags[4] (stale) = 0: the buffer's outputs are those of the state."""
    ready = 1
    for k in range(index.shape[0]):
        x = out[index[k]]
        values[lo + k] = x
        if not math.isfinite(x):
            ready = 0
    flags[0] = ready
    flags[4] = 0


@kernel
def shared_step(q, v, t, t_end, h, reuse, inputs, previous, t_inputs, limits, slip, filt, fb, ib, sp, wb, values,
                n_in, flags):
    """One FMU communication step on the slave's shared value buffer: when flags[1] (inputs
    set) is up, the inputs values[0:n_in] are taken (accept_inputs) and the flag lowered;
    then advance_state; if it succeeded, the buffer's outputs are marked stale (flags[0] = 0,
    flags[4] = 1: publish_outputs computes them when they are asked for). Returns (t reached,
    status, detail); STATUS_INPUT (detail: the refused input's index) changes nothing."""
    if flags[1]:
        bad = accept_inputs(values[0:n_in], inputs, previous, t, t_inputs, limits)
        if bad >= 0:
            return t, STATUS_INPUT, bad
        flags[1] = 0
    if not state_sizes_match(q, v, inputs, slip, filt, fb, ib, sp) or wb.shape[0] != WORK_SIZE:
        raise ValueError("shared_step: an array's size does not match the model")
    t_reached, status, detail = advance_state(q, v, t, t_end, h, reuse, inputs, slip, filt, unpack_mats(fb, ib, sp),
                                              unpack_work(wb))
    if status == STATUS_OK:
        flags[0] = 0
        flags[4] = 1
    return t_reached, status, detail


# -- the FMU's communication step, callable from C ----------------------------------------
# The C callbacks (c_callbacks: communication step, publish) take the address of a table of
# (address, size) pairs of the arrays of communication_step, in this order and with these
# dtypes (fill_table writes it), so that the FMU's C layer (status_bridge.c) steps, and
# computes the outputs when they are asked for, without calling Python.
CTL_T0, CTL_MAX_STEP, CTL_STEP, CTL_REUSE, CTL_N_IN, CTL_LO, CTL_STATUS, CTL_DETAIL, CTL_TIME = range(9)
TABLE_DTYPES = (np.float64, np.float64, np.float64, np.float64, np.float64, np.float64, np.float64,
                np.float64, np.float64, np.float64, np.float64, np.int64, np.int64, np.float64, np.float64,
                np.int64, np.float64, np.float64, np.int64, np.int32)
TABLE_SIZE = 2 * len(TABLE_DTYPES)


@kernel
def communication_step(current_time, h, ctl, clock, q, v, inputs, previous, t_inputs, limits, slip, filt, fb,
                       ib, sp, wb, ab, acc_rows, out, values, index, flags):
    """One FMU communication step from the host's time current_time (s) over h (s), on the
    slave's shared value buffer: the step refused (nothing changed) when current_time is not
    finite, h is not a finite number >= 0 or above ctl[CTL_MAX_STEP], or current_time − t0
    (ctl[CTL_T0]: the host's time of model time 0) differs from the model's time clock[0]
    by more than 1e-9·max(1, |t|); else shared_step to t + h (the host's time arithmetic:
    the model's time becomes exactly t + h) with the solver step and Jacobian reuse of ctl.
    When the step fails, inputs it took are put back (the kernel put the state back): the
    FMU stays at its last good communication point, with the inputs held there.
    Writes status, detail and the time reached into ctl and returns the status."""
    status, detail, t_reached = STATUS_REFUSED, 0, clock[0]
    t = current_time - ctl[CTL_T0]
    if not math.isfinite(current_time):
        detail = REFUSE_TIME
    elif not (math.isfinite(h) and h >= 0.0):
        detail = REFUSE_STEP
    elif h > ctl[CTL_MAX_STEP]:
        detail = REFUSE_LONG
    elif abs(t - clock[0]) > 1e-9 * max(1.0, abs(t)):
        detail = REFUSE_ELSEWHERE
    else:
        taken = flags[1] != 0
        # within the tolerance a zero step may end before the model's time: it then stays
        t_reached, status, detail = shared_step(q, v, clock[0], max(t + h, clock[0]), ctl[CTL_STEP],
                                                int(ctl[CTL_REUSE]), inputs, previous, t_inputs, limits, slip,
                                                filt, fb, ib, sp, wb, values, int(ctl[CTL_N_IN]), flags)
        if status == STATUS_OK:
            clock[0] = t_reached
        elif status != STATUS_INPUT and taken:
            put(inputs, 0, previous)
    ctl[CTL_STATUS], ctl[CTL_DETAIL], ctl[CTL_TIME] = status, detail, t_reached
    return status


@kernel
def publish_outputs(ctl, clock, q, v, inputs, previous, t_inputs, limits, slip, filt, fb, ib, sp, wb, ab, acc_rows,
                    out, values, index, flags):
    """The outputs of the state now (output_vector at the held inputs) into `out` and
    published into the value buffer (publish: flags[0] = all finite, flags[4] = 0); returns
    flags[0]. The arguments are those of communication_step after h."""
    outputs_packed(q, v, clock[0], inputs, slip, filt, fb, ib, sp, ab, acc_rows, out)
    publish(out, index, values, int(ctl[CTL_LO]), flags)
    return flags[0]


@intrinsic
def _address(typingctx, value):
    """An integer as a void pointer (an address fill_table wrote)."""
    if not isinstance(value, types.Integer):
        return None

    def codegen(context, builder, signature, args):
        return builder.inttoptr(args[0], cgutils.voidptr_t)
    return types.voidptr(value), codegen


@njit(cache=True)
def _entry(table, k, dtype):
    return carray(_address(table[2 * k]), (table[2 * k + 1],), dtype)


@njit(cache=True)
def _table_arrays(table_address):
    """The arrays of a table that fill_table wrote, in communication_step's order from ctl on."""
    t = carray(table_address, (TABLE_SIZE,), np.int64)
    f, i = np.float64, np.int64
    sp = _entry(t, 12, i)
    return (_entry(t, 0, f), _entry(t, 1, f), _entry(t, 2, f), _entry(t, 3, f), _entry(t, 4, f), _entry(t, 5, f),
            _entry(t, 6, f), _entry(t, 7, f), _entry(t, 8, f), _entry(t, 9, f), _entry(t, 10, f), _entry(t, 11, i),
            sp.reshape((sp.shape[0] // 4, 4)), _entry(t, 13, f), _entry(t, 14, f), _entry(t, 15, i),
            _entry(t, 16, f), _entry(t, 17, f), _entry(t, 18, i), _entry(t, 19, np.int32))


def _communication_step_c(current_time, h, table_address):
    """communication_step on the arrays of a table (fill_table); 1 when the step was taken,
    else 0 (the outcome is in ctl; STATUS_UNFINISHED there if the compiled code raised, which
    numba reports on stderr). The C signature: int32_t (double, double, void*)."""
    arrays = _table_arrays(table_address)
    arrays[0][CTL_STATUS] = STATUS_UNFINISHED
    return 1 if communication_step(current_time, h, *arrays) == STATUS_OK else 0


def _publish_outputs_c(table_address):
    """publish_outputs on the arrays of a table; returns flags[0] (1: all outputs finite; 0
    also when the compiled code raised). The C signature: int32_t (void*)."""
    return publish_outputs(*_table_arrays(table_address))


def _advance_c(t_end, table_address):
    """Simulator.advance on the arrays of a table (the Simulator's own): step_packed from
    clock[0] to t_end (s) with the solver step and Jacobian reuse of ctl, the outputs there
    into `out`; on success clock[0] = the time reached. Writes status, detail and that time
    into ctl (STATUS_UNFINISHED if the compiled code raised); 1 when the step succeeded.
    The C signature: int32_t (double, void*)."""
    ctl, clock, q, v, inputs, _, _, _, slip, filt, fb, ib, sp, wb, ab, acc_rows, out, _, _, _ = \
        _table_arrays(table_address)
    ctl[CTL_STATUS] = STATUS_UNFINISHED
    t, status, detail = step_packed(q, v, clock[0], t_end, ctl[CTL_STEP], int(ctl[CTL_REUSE]), inputs, slip, filt,
                                    fb, ib, sp, wb, ab, acc_rows, out)
    if status == STATUS_OK:
        clock[0] = t
    ctl[CTL_STATUS], ctl[CTL_DETAIL], ctl[CTL_TIME] = status, detail, t
    return 1 if status == STATUS_OK else 0


def _accept_c(n, table_address):
    """Simulator.set_input_values on the arrays of a table: accept_inputs of values[0:n] (n is
    24 or 40) at the time clock[0]; returns its result (−1, or the refused input's index).
    The C signature: int32_t (int32_t, void*)."""
    _, clock, _, _, inputs, previous, t_inputs, limits, _, _, _, _, _, _, _, _, _, values, _, _ = \
        _table_arrays(table_address)
    return accept_inputs(values[0:n], inputs, previous, clock[0], t_inputs, limits)


_CALLBACKS = []
# the callbacks are made once: FMU instances that a host initialises on several threads at
# once would otherwise each compile and append them (the lists then hold four)
_CALLBACKS_LOCK = threading.Lock()
_SIMULATOR_CALLBACKS = []


def c_callbacks():
    """(communication step, publish): numba C callbacks (CFunc: .address, .ctypes) of the
    two functions above, compiled or loaded from numba's cache at the first call, not at
    import: a program that never steps an FMU does not pay for compiling them."""
    with _CALLBACKS_LOCK:
        if not _CALLBACKS:
            _CALLBACKS.extend((cfunc(types.int32(types.float64, types.float64, types.voidptr), cache=True)(
                _communication_step_c), cfunc(types.int32(types.voidptr), cache=True)(_publish_outputs_c)))
    return tuple(_CALLBACKS)


def simulator_callbacks():
    """(advance, accept): numba C callbacks (CFunc) of _advance_c and _accept_c, compiled or
    loaded at the first call, through which the Simulator steps and takes inputs in one
    ctypes call each (a dispatcher call unboxes every array argument: step_packed's 16 cost
    ≈ 3 µs of Python per step)."""
    with _CALLBACKS_LOCK:
        if not _SIMULATOR_CALLBACKS:
            _SIMULATOR_CALLBACKS.extend((cfunc(types.int32(types.float64, types.voidptr), cache=True)(_advance_c),
                                         cfunc(types.int32(types.int32, types.voidptr), cache=True)(_accept_c)))
    return tuple(_SIMULATOR_CALLBACKS)


def fill_table(table, arrays):
    """Write the (address, size) table of `arrays` (communication_step's arrays from ctl on, in
    its order) into the int64 array `table` of TABLE_SIZE; TypeError unless each is a
    C-contiguous array of the dtype TABLE_DTYPES gives (the compiled step trusts the table).
    The caller keeps the arrays alive as long as the table is used."""
    if len(arrays) != len(TABLE_DTYPES) or table.dtype != np.int64 or table.shape != (TABLE_SIZE,):
        raise TypeError("fill_table: wrong number of arrays or table")
    for k, (a, dtype) in enumerate(zip(arrays, TABLE_DTYPES)):
        if not (isinstance(a, np.ndarray) and a.dtype == dtype and a.flags.c_contiguous):
            raise TypeError(f"fill_table: array {k} is not a C-contiguous {np.dtype(dtype)} array")
        table[2 * k], table[2 * k + 1] = a.ctypes.data, a.size
