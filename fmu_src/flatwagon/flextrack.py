"""FlexTrack: the two rails of a 1520 mm track as Euler–Bernoulli beams on discrete supports.

Pure numpy/numba, no FMI (docs/flextrack.md has the equations, sources and validation).
Each rail bends vertically (about its horizontal axis, E·I_z) and laterally (about its
vertical axis, E·I_y). At every sleeper a rail pad (spring and dashpot) ties the rail to the
sleeper and the ballast/subgrade (spring and dashpot) ties the sleeper to the ground:

    vertical   each rail on its own half sleeper (mass m_s/2) on the vertical ballast spring;
    lateral    both rails on the whole sleeper (mass m_s) on the lateral ballast spring.

The rails are meshed with cubic Hermite beam elements (consistent mass), several per sleeper
bay; the mass, damping and stiffness matrices are assembled once, from a declared list of
elements, into symmetric band matrices. Time integration: Newmark's average acceleration
(trapezoidal) rule, unconditionally stable for this linear system, second order, without
numerical damping; its effective matrix K + (2/h)C + (4/h²)M is factored once per step size
(band Cholesky). The wheel forces are held constant over one `advance` call (zero-order hold,
as a Co-Simulation master does) and enter as consistent nodal loads at the wheels' positions;
at each change of the held load the acceleration is made consistent with it (M Δa = ΔF), which
keeps the rule second order for a piecewise-constant load.

Conventions (topology.py): x along the track, y left, z up; wheel (w, j) in order 2w + j,
w = 0..3 wheelsets front to rear, j = 0 left, 1 right. Inputs per wheel: the wheel load
Q (N, the vertical force the wheel puts on the rail, positive downward) and the lateral
force Y (N, on the rail, positive toward +y). Outputs per wheel: the rail's vertical
displacement z (m, up) and lateral displacement y (m, left) at the contact point and their
rates. Displacements are measured from the unloaded track (the rails' own weight excluded).
"""
from __future__ import annotations

import math

import numpy as np

from .kernels import kernel
from .parameters import N_WHEELS, N_WHEELSETS, ParameterError, _p

VERTICAL_LEFT, VERTICAL_RIGHT, LATERAL_LEFT, LATERAL_RIGHT = range(4)  # the four beams

TABLE = (
    _p("rail.youngs_modulus", "E", "Pa", 2.1e11, "S", 1.5e11, 2.5e11, "Young's modulus of rail steel"),
    _p("rail.second_moment_z", "I_z", "m4", 3540e-8, "S", 1e-6, 1e-4,
       "R65 second moment of area for vertical bending (about the horizontal axis)"),
    _p("rail.second_moment_y", "I_y", "m4", 569e-8, "S", 1e-7, 1e-4,
       "R65 second moment of area for lateral bending (about the vertical axis)"),
    _p("rail.mass_per_length", "m", "kg/m", 64.72, "S", 10, 200, "R65 rail mass per metre"),
    _p("sleeper.spacing", "L", "m", 1 / 1.84, "S", 0.3, 1.0, "sleeper spacing (1840 sleepers per km)"),
    _p("sleeper.mass", "m_s", "kg", 340, "S", 10, 1000, "sleeper mass (each rail carries half vertically)"),
    _p("pad.stiffness_z", "k_p", "N/m", 225e6, "S", 1e6, 5e9, "vertical rail-pad stiffness per rail seat"),
    _p("pad.damping_z", "c_p", "N s/m", 5e4, "S", 0, 1e7, "vertical rail-pad damping per rail seat"),
    _p("pad.stiffness_y", "k_py", "N/m", 15e6, "S", 1e6, 5e9, "lateral rail-pad (fastening) stiffness per rail seat"),
    _p("pad.damping_y", "c_py", "N s/m", 5e4, "S", 0, 1e7, "lateral rail-pad (fastening) damping per rail seat"),
    _p("ballast.stiffness_z", "k_b", "N/m", 20e6, "S", 1e6, 5e9,
       "vertical ballast/subgrade stiffness under one half sleeper"),
    _p("ballast.damping_z", "c_b", "N s/m", 5.83e4, "D", 0, 1e7,
       "vertical ballast/subgrade damping under one half sleeper (loss factor 1 at sqrt(k_b/(m_s/2)))"),
    _p("ballast.stiffness_y", "k_by", "N/m", 40e6, "E", 1e6, 5e9, "lateral ballast resistance stiffness per sleeper"),
    _p("ballast.damping_y", "c_by", "N s/m", 1.17e5, "E", 0, 1e7,
       "lateral ballast damping per sleeper (loss factor 1 at sqrt(k_by/m_s))"),
    _p("segment.start", "", "m", -20.0, "N", -1e6, 1e6, "track position of the segment's first sleeper"),
    _p("segment.length", "", "m", 300.0, "N", 20, 5000, "segment length (rounded up to whole sleeper bays)"),
    _p("segment.margin", "", "m", 8.0, "N", 2, 100,
       "closest approach of a wheel to a segment end (the deflection's decay length is a few metres)"),
    _p("mesh.elements_per_bay", "", "1", 2, "N", 1, 16, "beam elements per sleeper bay (integer)"),
    _p("solver.step", "h", "s", 5e-4, "N", 1e-6, 1e-2, "Newmark time step (the largest; a call's interval is split evenly)"),
    _p("coupling.contact_stiffness", "k_c", "N/m", 0.0, "N", 0.0, 1e11,
       "the wheel's normal contact stiffness, treated implicitly over a call: the held wheel load follows "
       "the rail's own vertical displacement at the wheel with it, from the displacement the wagon held "
       "when it computed the load (the wheel held where it was); 0: the load held. Any value converges "
       "to the same coupled solution as the step shrinks; the wagon's Hertz stiffness keeps the coupling "
       "stable at far longer steps (docs/ssp.md)"),
) + tuple(
    _p(f"reference.Q[{w}].{side}", "", "N", 0.0, "N", 0.0, 1e6,
       f"static load of wheel {w} {side} that `start_coupled` puts the track under (at the first step), the "
       "vertical outputs then measured from that static state: a wagon in equilibrium on rails at zero starts "
       "in equilibrium on the loaded track whatever a master passes at initialisation; all 0: the loads given "
       "at the start")
    for w in range(1, 5) for side in ("left", "right"))
BY_NAME = {p.name: p for p in TABLE}


def flextrack_parameters(values: dict | None = None) -> dict[str, float]:
    """The defaults updated by `values` (dotted names), every value checked against its range."""
    values = dict(values or {})
    unknown = sorted(set(values) - set(BY_NAME))
    if unknown:
        raise ParameterError(f"unknown FlexTrack parameter(s) {', '.join(unknown)}; known: {', '.join(BY_NAME)}")
    out = {p.name: p.check(values.get(p.name, p.default)) for p in TABLE}
    if out["mesh.elements_per_bay"] != int(out["mesh.elements_per_bay"]):
        raise ParameterError(f"mesh.elements_per_bay = {out['mesh.elements_per_bay']!r} must be an integer in "
                             f"{BY_NAME['mesh.elements_per_bay'].range_text()}")
    return out


def smeared_foundation(pad_stiffness, ballast_stiffness, spacing):
    """Winkler modulus k (N/m²) of discrete supports smeared over their spacing: the pad and the
    ballast in series, per metre of rail."""
    return pad_stiffness * ballast_stiffness / (pad_stiffness + ballast_stiffness) / spacing


def beam_element(EI, m, le):
    """Stiffness and consistent mass (4×4) of a cubic Hermite beam element, dofs (w1, θ1, w2, θ2)."""
    k = EI / le**3 * np.array([[12, 6 * le, -12, 6 * le],
                               [6 * le, 4 * le**2, -6 * le, 2 * le**2],
                               [-12, -6 * le, 12, -6 * le],
                               [6 * le, 2 * le**2, -6 * le, 4 * le**2]])
    mm = m * le / 420 * np.array([[156, 22 * le, 54, -13 * le],
                                  [22 * le, 4 * le**2, 13 * le, -3 * le**2],
                                  [54, 13 * le, 156, -22 * le],
                                  [-13 * le, -3 * le**2, -22 * le, 4 * le**2]])
    return k, mm


# ---------------------------------------------------------------------------------------------
# compiled kernels: symmetric band matrices stored as lower bands, A[d, j] = A(j + d, j)

@kernel
def band_cholesky(A, L):
    """L (lower band, same storage) with L Lᵀ = A, its diagonal stored inverted (1/L_jj: the
    solves multiply); False if A is not positive definite."""
    bw = A.shape[0] - 1
    n = A.shape[1]
    for j in range(n):
        s = A[0, j]
        for k in range(max(0, j - bw), j):
            s -= L[j - k, k] * L[j - k, k]
        if not s > 0.0:
            return False
        inv = 1.0 / math.sqrt(s)
        L[0, j] = inv
        for i in range(j + 1, min(n, j + bw + 1)):
            s = A[i - j, j]
            for k in range(max(0, i - bw), j):
                s -= L[i - k, k] * L[j - k, k]
            L[i - j, j] = s * inv
    return True


@kernel
def band_solve(L, b):
    """b := A⁻¹ b in place with the band Cholesky factor L of A (band_cholesky)."""
    bw = L.shape[0] - 1
    n = L.shape[1]
    for i in range(n):
        s = b[i]
        for k in range(max(0, i - bw), i):
            s -= L[i - k, k] * b[k]
        b[i] = s * L[0, i]
    for i in range(n - 1, -1, -1):
        s = b[i]
        for k in range(i + 1, min(n, i + bw + 1)):
            s -= L[k - i, i] * b[k]
        b[i] = s * L[0, i]


@kernel
def band_matvec2_add(A, x, B, y, out):
    """out += A x + B y for symmetric band matrices A, B of the same band (one pass)."""
    bw = A.shape[0] - 1
    n = A.shape[1]
    for j in range(n):
        out[j] += A[0, j] * x[j] + B[0, j] * y[j]
        for d in range(1, min(bw, n - 1 - j) + 1):
            out[j + d] += A[d, j] * x[j] + B[d, j] * y[j]
            out[j] += A[d, j] * x[j + d] + B[d, j] * y[j + d]


@kernel
def hermite(xi, le, N):
    """Cubic Hermite shape functions at ξ ∈ [0, 1] of an element of length le."""
    N[0] = 1.0 - 3.0 * xi * xi + 2.0 * xi * xi * xi
    N[1] = le * (xi - 2.0 * xi * xi + xi * xi * xi)
    N[2] = 3.0 * xi * xi - 2.0 * xi * xi * xi
    N[3] = le * (xi * xi * xi - xi * xi)


@kernel
def locate(x, x0, le, n_el):
    """Element index and local coordinate ξ of track position x."""
    e = int(math.floor((x - x0) / le))
    e = min(max(e, 0), n_el - 1)
    return e, (x - x0) / le - e


@kernel
def wheel_loads(positions, Q, Y, x0, le, dof_w, dof_t, N, F):
    """F := consistent nodal loads of the wheel forces (Q down, Y toward +y) at the wheelsets' positions."""
    for i in range(F.shape[0]):
        F[i] = 0.0
    n_el = dof_w.shape[1] - 1
    for w in range(positions.shape[0]):
        e, xi = locate(positions[w], x0, le, n_el)
        hermite(xi, le, N)
        for j in range(2):
            for beam, f in ((j, -Q[2 * w + j]), (2 + j, Y[2 * w + j])):
                F[dof_w[beam, e]] += N[0] * f
                F[dof_t[beam, e]] += N[1] * f
                F[dof_w[beam, e + 1]] += N[2] * f
                F[dof_t[beam, e + 1]] += N[3] * f


@kernel
def rail_motion(positions, u, v, x0, le, dof_w, dof_t, N, z, dz, y, dy):
    """Rail displacement and velocity at every wheel: z, dz vertical (up), y, dy lateral (left)."""
    n_el = dof_w.shape[1] - 1
    for w in range(positions.shape[0]):
        e, xi = locate(positions[w], x0, le, n_el)
        hermite(xi, le, N)
        for j in range(2):
            for beam in (j, 2 + j):
                a, b, c, d = dof_w[beam, e], dof_t[beam, e], dof_w[beam, e + 1], dof_t[beam, e + 1]
                disp = N[0] * u[a] + N[1] * u[b] + N[2] * u[c] + N[3] * u[d]
                rate = N[0] * v[a] + N[1] * v[b] + N[2] * v[c] + N[3] * v[d]
                if beam < 2:
                    z[2 * w + j] = disp
                    dz[2 * w + j] = rate
                else:
                    y[2 * w + j] = disp
                    dy[2 * w + j] = rate


@kernel
def load_jump(F_before, F, M_factor, a, tmp):
    """a += M⁻¹ (F − F_before): the acceleration consistent with a new held load, so that the
    trapezoidal rule stays second order across the jumps of a piecewise-constant load."""
    jump = False
    for i in range(F.shape[0]):
        tmp[i] = F[i] - F_before[i]
        jump = jump or tmp[i] != 0.0
    if jump:
        band_solve(M_factor, tmp)
        for i in range(F.shape[0]):
            a[i] += tmp[i]


@kernel
def contact_shapes(positions, x0, le, dof_w, dof_t, N, idx, val):
    """idx, val (8×4): the dofs and Hermite weights of the vertical rail displacement at each wheel
    (z_k = Σ val[k] u[idx[k]]): the contact springs' vectors U_k."""
    n_el = dof_w.shape[1] - 1
    for w in range(positions.shape[0]):
        e, xi = locate(positions[w], x0, le, n_el)
        hermite(xi, le, N)
        for j in range(2):
            k = 2 * w + j
            idx[k, 0], idx[k, 1], idx[k, 2], idx[k, 3] = dof_w[j, e], dof_t[j, e], dof_w[j, e + 1], dof_t[j, e + 1]
            for m in range(4):
                val[k, m] = N[m]


@kernel
def contact_matvec_sub(k_c, idx, val, u, out):
    """out −= K_c u, K_c = k_c Σ U_k U_kᵀ (contact_shapes)."""
    for k in range(idx.shape[0]):
        z = 0.0
        for m in range(4):
            z += val[k, m] * u[idx[k, m]]
        for m in range(4):
            out[idx[k, m]] -= k_c * val[k, m] * z


@kernel
def newmark_steps(n_steps, h, S_factor, Mb, Cb, F, u, v, a, rhs, tmp, tmp2, idx, val, Z, G):
    """n_steps of Newmark's average-acceleration rule under the constant load F; S_factor is the
    band Cholesky factor of S = K + (2/h)C + (4/h²)M. u, v, a updated in place. With contact
    springs K_c = k_c Σ U_k U_kᵀ (idx, val of contact_shapes; none when idx has no rows) the
    stiffness is K + K_c: (S + K_c)⁻¹ by Woodbury's identity, Z = S⁻¹U and G = (I/k_c + UᵀZ)⁻¹."""
    n = u.shape[0]
    c0, c1, c2 = 4.0 / (h * h), 4.0 / h, 2.0 / h
    nc = idx.shape[0]
    for _ in range(n_steps):
        for i in range(n):
            rhs[i] = F[i]
            tmp[i] = c0 * u[i] + c1 * v[i] + a[i]
            tmp2[i] = c2 * u[i] + v[i]
        band_matvec2_add(Mb, tmp, Cb, tmp2, rhs)
        band_solve(S_factor, rhs)
        for k in range(nc):              # rhs −= Z G Uᵀ rhs
            z = 0.0
            for m in range(4):
                z += val[k, m] * rhs[idx[k, m]]
            tmp[k] = z
        for k in range(nc):
            c = 0.0
            for m in range(nc):
                c += G[k, m] * tmp[m]
            for i in range(n):
                rhs[i] -= Z[i, k] * c
        for i in range(n):
            du = rhs[i] - u[i]
            a_new = c0 * du - c1 * v[i] - a[i]
            v[i] = c2 * du - v[i]
            a[i] = a_new
            u[i] = rhs[i]


# ---------------------------------------------------------------------------------------------

class FlexTrack:
    """The two rails on discrete supports over a fixed segment; a small step API.

    `FlexTrack(values)` assembles the matrices (values: dotted names of TABLE). Then
    `set_static(positions, Q, Y)` puts the track in static equilibrium under the wheel forces,
    `advance(t_end, positions, Q, Y)` integrates to t_end with the forces held, and
    `motion(positions)` returns the rail motion at the wheels. positions: the four wheelsets'
    track positions (m); Q, Y: eight wheel forces (N) in wheel order 2w + j.
    """

    def __init__(self, values: dict | None = None):
        self.params = p = flextrack_parameters(values)
        self.spacing = p["sleeper.spacing"]
        self.n_bays = int(math.ceil(p["segment.length"] / self.spacing - 1e-9))
        self.elements_per_bay = int(p["mesh.elements_per_bay"])
        self.n_elements = self.n_bays * self.elements_per_bay
        self.element_length = self.spacing / self.elements_per_bay
        self.start = p["segment.start"]
        self.end = self.start + self.n_bays * self.spacing
        self.margin = p["segment.margin"]
        if self.end - self.start < 2 * self.margin + self.spacing:
            raise ParameterError(f"segment.length = {p['segment.length']!r} m leaves no room between the margins "
                                 f"(segment.margin = {self.margin!r} m at each end)")
        self._number_dofs()
        self.M, self.C, self.K = self._assemble()
        self.n = self.K.shape[1]
        self.max_step = p["solver.step"]
        self.contact = p["coupling.contact_stiffness"]
        n_contacts = N_WHEELS if self.contact > 0 else 0
        self._idx, self._val = np.zeros((n_contacts, 4), np.int64), np.zeros((n_contacts, 4))
        self._z_held = np.zeros(N_WHEELS)     # the rail (from the unloaded track) at the wheels the wagon held
        self.reference = np.array([p[f"reference.Q[{w}].{side}"] for w in range(1, 5) for side in ("left", "right")])
        self._z_offset = np.zeros(N_WHEELS)   # what motion's z is measured from (start_coupled)
        self._pending_start = False
        self._factors: dict = {}
        self._shape = np.zeros(4)
        self.F, self._F_before = np.zeros(self.n), np.zeros(self.n)
        self._factors["mass"] = self._factor(self.M)
        self.u, self.v, self.a = np.zeros(self.n), np.zeros(self.n), np.zeros(self.n)
        self._rhs, self._tmp, self._tmp2 = np.zeros(self.n), np.zeros(self.n), np.zeros(self.n)
        self.t = 0.0

    # -- numbering and assembly, once ----------------------------------------------------------
    def _number_dofs(self):
        """Dof indices ordered along the track within three uncoupled blocks (vertical left,
        vertical right, lateral both rails with their sleepers), which keeps the band narrow."""
        n_nodes = self.n_elements + 1
        sleeper_node = np.arange(n_nodes) % self.elements_per_bay == 0
        self.dof_w = np.zeros((4, n_nodes), np.int64)
        self.dof_t = np.zeros((4, n_nodes), np.int64)
        self.dof_sleeper_z = np.zeros((2, self.n_bays + 1), np.int64)
        self.dof_sleeper_y = np.zeros(self.n_bays + 1, np.int64)
        k = 0
        for side in (0, 1):
            for i in range(n_nodes):
                self.dof_w[side, i], self.dof_t[side, i] = k, k + 1
                k += 2
                if sleeper_node[i]:
                    self.dof_sleeper_z[side, i // self.elements_per_bay] = k
                    k += 1
        for i in range(n_nodes):
            for side in (0, 1):
                self.dof_w[2 + side, i], self.dof_t[2 + side, i] = k, k + 1
                k += 2
            if sleeper_node[i]:
                self.dof_sleeper_y[i // self.elements_per_bay] = k
                k += 1
        self.n_dofs = k

    def elements(self):
        """The declared elements: (kind, dofs, K, C, M) with dofs −1 for the ground.

        kind "beam": one rail element (4 dofs); "support": a spring-dashpot between two dofs;
        "mass": a point mass on one dof."""
        p = self.params
        E, m = p["rail.youngs_modulus"], p["rail.mass_per_length"]
        zero4 = np.zeros((4, 4))
        out = []
        for beam, inertia in ((VERTICAL_LEFT, "rail.second_moment_z"), (VERTICAL_RIGHT, "rail.second_moment_z"),
                              (LATERAL_LEFT, "rail.second_moment_y"), (LATERAL_RIGHT, "rail.second_moment_y")):
            ke, me = beam_element(E * p[inertia], m, self.element_length)
            for e in range(self.n_elements):
                dofs = (self.dof_w[beam, e], self.dof_t[beam, e], self.dof_w[beam, e + 1], self.dof_t[beam, e + 1])
                out.append(("beam", dofs, ke, zero4, me))
        for s in range(self.n_bays + 1):
            node = s * self.elements_per_bay
            # every sleeper, the two at the ends included, has the full pad and ballast
            for side in (0, 1):
                out.append(("support", (self.dof_w[side, node], self.dof_sleeper_z[side, s]),
                            p["pad.stiffness_z"], p["pad.damping_z"], 0.0))
                out.append(("support", (self.dof_sleeper_z[side, s], -1),
                            p["ballast.stiffness_z"], p["ballast.damping_z"], 0.0))
                out.append(("mass", (self.dof_sleeper_z[side, s],), 0.0, 0.0, p["sleeper.mass"] / 2))
                out.append(("support", (self.dof_w[2 + side, node], self.dof_sleeper_y[s]),
                            p["pad.stiffness_y"], p["pad.damping_y"], 0.0))
            out.append(("support", (self.dof_sleeper_y[s], -1), p["ballast.stiffness_y"], p["ballast.damping_y"], 0.0))
            out.append(("mass", (self.dof_sleeper_y[s],), 0.0, 0.0, p["sleeper.mass"]))
        return out

    def _assemble(self):
        """M, C, K as symmetric lower band matrices from `elements()`."""
        rows, cols, vals = {"M": [], "C": [], "K": []}, {"M": [], "C": [], "K": []}, {"M": [], "C": [], "K": []}

        def add(which, dofs, mat):
            for a, i in enumerate(dofs):
                for b, j in enumerate(dofs):
                    if i >= 0 and j >= 0 and i >= j and mat[a, b] != 0.0:
                        rows[which].append(i), cols[which].append(j), vals[which].append(mat[a, b])

        for kind, dofs, k, c, m in self.elements():
            if kind == "beam":
                add("K", dofs, k), add("M", dofs, m)
            elif kind == "support":
                pair = np.array([[1.0, -1.0], [-1.0, 1.0]])
                add("K", dofs, k * pair), add("C", dofs, c * pair)
            else:
                add("M", dofs, np.array([[m]]))
        bw = max(max(np.subtract(rows[w], cols[w]), default=0) for w in rows)
        self.bandwidth = int(bw)
        bands = []
        for which in ("M", "C", "K"):
            A = np.zeros((self.bandwidth + 1, self.n_dofs))
            np.add.at(A, (np.subtract(rows[which], cols[which]), np.asarray(cols[which], np.int64)), vals[which])
            bands.append(A)
        return bands

    # -- step API --------------------------------------------------------------------------------
    def _loads(self, positions, Q, Y):
        positions = np.ascontiguousarray(positions, float)
        Q, Y = np.ascontiguousarray(Q, float), np.ascontiguousarray(Y, float)
        if positions.shape != (N_WHEELSETS,) or Q.shape != (N_WHEELS,) or Y.shape != (N_WHEELS,):
            raise ValueError(f"FlexTrack needs 4 wheelset positions and 8 wheel forces Q and Y; got shapes "
                             f"{positions.shape}, {Q.shape}, {Y.shape}")
        self._check_positions(positions)
        for name, f in (("Q", Q), ("Y", Y)):
            if not np.all(np.isfinite(f)):
                raise ValueError(f"wheel force {name} = {f.tolist()} is not finite")
        wheel_loads(positions, Q, Y, self.start, self.element_length, self.dof_w, self.dof_t, self._shape, self.F)
        return positions

    def _check_positions(self, positions):
        lo, hi = self.start + self.margin, self.end - self.margin
        for w, x in enumerate(positions):
            if not lo <= x <= hi:
                raise ValueError(f"wheelset position[{w}] = {x!r} m is outside the segment's allowed range "
                                 f"[{lo:g}, {hi:g}] m (segment.start, segment.length, segment.margin)")

    def _factor(self, A):
        L = np.zeros_like(A)
        if not band_cholesky(A, L):
            raise ParameterError("FlexTrack matrix is not positive definite: check the stiffness parameters")
        return L

    def set_static(self, positions, Q, Y):
        """Static equilibrium K u = F under the wheel forces, at rest (v = a = 0)."""
        self._loads(positions, Q, Y)
        if "static" not in self._factors:
            self._factors["static"] = self._factor(self.K)
        self.u[:] = self.F
        band_solve(self._factors["static"], self.u)
        self.v[:] = 0.0
        self.a[:] = 0.0
        self._z_held = self._rail_z(positions)

    def start_coupled(self, positions, Q, Y):
        """The start of a coupled run: with reference loads (reference.Q...) the track is put
        under them statically at the first advance that brings wheel loads, at the wheelsets'
        positions then (a master may pass no inputs at initialisation, or zeros over its first
        step), and the rail's vertical displacement at the wheels is measured from there
        (motion: zero until then); without, set_static under Q, Y (from the unloaded track)."""
        if self.reference.any():
            self._pending_start = True
        else:
            self.set_static(positions, Q, Y)

    def _start_under_reference(self, positions):
        self._pending_start = False
        self.set_static(positions, self.reference, np.zeros(N_WHEELS))
        self._z_offset = self._rail_z(positions)

    def advance(self, t_end, positions, Q, Y):
        """Integrate from self.t to t_end (s) with the wheel forces held at their values at the
        wheelsets' positions; the interval is split into equal steps no longer than `solver.step`."""
        interval = t_end - self.t
        if not (math.isfinite(interval) and interval >= 0):
            raise ValueError(f"advance: t_end = {t_end!r} s must be finite and not before t = {self.t!r} s")
        if self._pending_start:
            if not np.any(np.asarray(Q, float)):
                # no wheel loads yet (fmpy's simulate_ssp sets every input to 0 for its first
                # step): the track waits at its reference state, its outputs zero
                self.t = t_end
                return
            self._start_under_reference(positions)
        self._F_before[:] = self.F
        contact_matvec_sub(self.contact, self._idx, self._val, self.u, self._F_before)   # the load at u now
        z_held = self._z_held
        self._z_held = self._rail_z(positions)            # what the wagon holds from now on
        self._loads(positions, np.asarray(Q, float) - self.contact * z_held, Y)
        if self.contact > 0:
            contact_shapes(positions, self.start, self.element_length, self.dof_w, self.dof_t, self._shape,
                           self._idx, self._val)
        F_now = self.F.copy()
        contact_matvec_sub(self.contact, self._idx, self._val, self.u, F_now)
        load_jump(self._F_before, F_now, self._factors["mass"], self.a, self._tmp)
        if interval == 0:
            return
        n_steps = int(math.ceil(interval / self.max_step * (1 - 1e-12)))
        h = interval / n_steps
        key = round(h, 15)
        if key not in self._factors:
            self._factors[key] = self._factor(self.K + 2 / h * self.C + 4 / h**2 * self.M)
        Z, G = self._woodbury(self._factors[key])
        newmark_steps(n_steps, h, self._factors[key], self.M, self.C, self.F, self.u, self.v, self.a,
                      self._rhs, self._tmp, self._tmp2, self._idx, self._val, Z, G)
        if not np.all(np.isfinite(self.u)):
            raise FloatingPointError(f"FlexTrack state not finite at t = {t_end!r} s")
        self.t = t_end

    def _rail_z(self, positions):
        """The rail's vertical displacement at the wheels from the unloaded track (m)."""
        return self.motion(positions)[0] + self._z_offset

    def _woodbury(self, S_factor):
        """(Z, G) of newmark_steps for the contact springs at the wheels now: Z = S⁻¹U (a band
        solve per wheel), G = (I/k_c + UᵀZ)⁻¹; empty without contact springs."""
        nc = self._idx.shape[0]
        Z = np.zeros((self.n, nc))
        for k in range(nc):
            col = np.zeros(self.n)
            col[self._idx[k]] = self._val[k]
            band_solve(S_factor, col)
            Z[:, k] = col
        G = np.linalg.inv(np.eye(nc) / self.contact + np.array([[self._val[k] @ Z[self._idx[k], m] for m in range(nc)]
                                                                for k in range(nc)])) if nc else np.zeros((0, 0))
        return np.ascontiguousarray(Z), G

    def motion(self, positions):
        """(z, dz, y, dy): rail vertical displacement (m, up; from the static state of `start_coupled`
        under reference loads, else from the unloaded track) and velocity, lateral displacement
        (m, left) and velocity at the eight wheels."""
        positions = np.ascontiguousarray(positions, float)
        if positions.shape != (N_WHEELSETS,):
            raise ValueError(f"FlexTrack needs 4 wheelset positions; got shape {positions.shape}")
        z, dz, y, dy = (np.zeros(N_WHEELS) for _ in range(4))
        if self._pending_start:       # the static state under the reference loads: zero from there
            return z, dz, y, dy
        self._check_positions(positions)
        rail_motion(positions, self.u, self.v, self.start, self.element_length, self.dof_w, self.dof_t,
                    self._shape, z, dz, y, dy)
        return z - self._z_offset, dz, y, dy

    def rail_profile(self, beam):
        """Node positions (m) and the displacement of one beam (VERTICAL_LEFT..LATERAL_RIGHT) there."""
        x = self.start + self.element_length * np.arange(self.n_elements + 1)
        return x, self.u[self.dof_w[beam]]
