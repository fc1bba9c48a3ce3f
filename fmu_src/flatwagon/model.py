"""The assembled wagon–cargo–track model: matrices once, nonlinear elements on top.

Equations of motion (small motions in the track-following frames):

    M q̈ = f0 + Pc c − K q − C v − Σ Bdᵀ S_f(Bd q + Ed c, slip) + f_contact(q, v, track)

S_f the dry friction with memory (kernels.friction_force): a pre-slip stiffness in series with
a Coulomb limit, the slip of every friction element being part of the state.

M from the kinetic energy of every body (J_bᵀ diag(m, I) J_b, wheelset spin, rail masses);
K, C from the linear elements (Bᵀ diag(k) B, Bᵀ diag(β) B) plus the geometric stiffness of
gravity and of the static vertical preloads; Pc maps curvature and superelevation to the
element pre-deformations, their rates and the transport (centripetal, cant) forces.
"""
from __future__ import annotations

import math

import numpy as np

from . import kernels as kn
from .contact_tables import E_STEEL, NU_STEEL, pair_parameters, profile_name, step_arrays
from .contact_patch import hertz_stiffness
from .parameters import Parameters
from .topology import (N_THREE_PIECE, NC, SIDES, X, Y, Z, ROLL, YAW, PITCH, Layout, bogie_yaw, bolster_roll, frame_pitch,
                       frame_z, rail_y, tilt_terms, wheelset_roll, wheelset_y, wheelset_yaw, wheelset_z)

assert (kn.ROLL_BODY, kn.ROLL_BOLSTER, kn.N_Q) == (ROLL, bolster_roll(0), N_THREE_PIECE)
VERTICAL = np.array([Z, ROLL, PITCH, bolster_roll(0), bolster_roll(1)] + [frame_z(i, j) for i in range(2) for j in range(2)]
                    + [frame_pitch(i, j) for i in range(2) for j in range(2)]
                    + [wheelset_z(w) for w in range(4)] + [wheelset_roll(w) for w in range(4)])


class TrackInput:
    """Track inputs at one instant, stored as one flat array of 40 values:

    curvature[w] (1/m) and superelevation[w] (m) per wheelset w = 0..3 from the front;
    eta_v[w, j], eta_h[w, j] (m) per wheel (j = 0 left, 1 right); eta_v_rate, eta_h_rate (m/s).
    Rates left out (None) are estimated by the Simulator from successive inputs."""

    # name, first index, shape, size, |limit| beyond which an input is refused
    FIELDS = (("curvature", 0, (4,), 4, 0.02), ("superelevation", 4, (4,), 4, 0.25),
              ("eta_v", 8, (4, 2), 8, 0.05), ("eta_h", 16, (4, 2), 8, 0.05),
              ("eta_v_rate", 24, (4, 2), 8, 50.0), ("eta_h_rate", 32, (4, 2), 8, 50.0))
    # an external track's rail at the contact points (kernels.external_rail), after the 24
    # track inputs: displacement up and its rate, displacement left and its rate (m, m/s);
    # their limits follow the 40 of the layout in LIMITS
    RAIL_FIELDS = (("rail.z", 40, (4, 2), 8, 0.05), ("rail.vz", 48, (4, 2), 8, 50.0),
                   ("rail.y", 56, (4, 2), 8, 0.05), ("rail.vy", 64, (4, 2), 8, 50.0))
    LIMITS = np.concatenate([np.full(size, lim) for _, _, _, size, lim in FIELDS + RAIL_FIELDS])

    def __init__(self, curvature=None, superelevation=None, eta_v=None, eta_h=None,
                 eta_v_rate=None, eta_h_rate=None, values=None, rates_given=None):
        self.rates_given = (eta_v_rate is not None or eta_h_rate is not None) if rates_given is None else rates_given
        if values is not None:
            self.values = np.array(values, float).reshape(40)
            return
        self.values = np.zeros(40)
        given = (curvature, superelevation, eta_v, eta_h, eta_v_rate, eta_h_rate)
        for (name, start, shape, size, _), x in zip(self.FIELDS, given):
            if x is not None:
                self.values[start:start + size] = np.ravel(x)

    curvature = property(lambda self: self.values[0:4])
    superelevation = property(lambda self: self.values[4:8])
    eta_v = property(lambda self: self.values[8:16].reshape(4, 2))
    eta_h = property(lambda self: self.values[16:24].reshape(4, 2))
    eta_v_rate = property(lambda self: self.values[24:32].reshape(4, 2))
    eta_h_rate = property(lambda self: self.values[32:40].reshape(4, 2))

    def kernel_args(self):
        """(c, ev, eh, dev, deh) as the kernels take them (views)."""
        v = self.values
        return v[0:8], v[8:16], v[16:24], v[24:32], v[32:40]

    @classmethod
    def external(cls, values) -> "TrackInput":
        """The inputs held with an external track from its 56 values (kernels.external_rail: the
        24 track inputs, then the rail's z, vz, y, vy at the eight wheels)."""
        track = cls(rates_given=True)
        kn.external_rail(np.asarray(values, float).reshape(kn.N_EXTERNAL_INPUTS), track.values)
        return track

    @classmethod
    def describe(cls, k: int, value: float) -> str:
        """The message for an input refused at index k of the flat layout (the rail's from 40 on)."""
        for name, start, shape, size, lim in cls.FIELDS + cls.RAIL_FIELDS:
            if start <= k < start + size:
                idx = np.unravel_index(k - start, shape)   # the FMU's names: eta_v[2].left
                label = f"{name}[{idx[0] + 1}]" + (f".{('left', 'right')[idx[1]]}" if len(shape) == 2 else "")
                return f"track input {label} = {value!r} is outside [-{lim:g}, {lim:g}]"
        raise IndexError(k)


class NoEquilibrium(RuntimeError):
    """Newton's method for the equilibrium failed; `q` is where it stopped."""

    def __init__(self, message, q):
        super().__init__(message)
        self.q = q


class WagonModel:
    """The 44-DOF model (48 with the three-piece bogie) for one parameter set. Pure numerics;
    knows nothing of FMI."""

    def __init__(self, params: Parameters | None = None):
        # with a profile pair, its wheel radius and contact spacing (contact_tables)
        self.params = p = pair_parameters(params if params is not None else Parameters())
        self.layout = lay = Layout(p)
        self.n = lay.n      # coordinates: 44, or 48 with the three-piece bogie's wheelset yaws
        self.speed = v = p["speed"]
        g = p["gravity"]
        self.M = self._mass_matrix()
        # coordinates no body moves with (the rail masses with an external track): held at zero
        self.held = np.flatnonzero(~self.M.any(axis=1))
        self.free = np.setdiff1d(np.arange(1, self.n), self.held)   # what an equilibrium solves for
        # linear elements: Δ = B q + E c, S = kΔ + βΔ̇ + dry friction
        self.element_names = [e.name for e in lay.elements]
        B = np.zeros((len(lay.elements), self.n))
        E = np.zeros((len(lay.elements), NC))
        for k, el in enumerate(lay.elements):
            B[k], E[k] = lay.deformation(el)
        self.B, self.E = B, E
        self.k_el = k_el = np.array([e.stiffness for e in lay.elements])
        self.c_el = c_el = np.array([e.damping for e in lay.elements])
        self.F_el = F_el = np.array([e.friction for e in lay.elements])
        self.kps_el = np.array([e.preslip for e in lay.elements])
        phi_el = np.array([e.load_coefficient for e in lay.elements])
        bearer_el = np.array([e.bearer_friction for e in lay.elements])
        stop_el = np.array([e.stop for e in lay.elements])
        # deformation rates from the curve inputs: ċ = v · (along-track slope of c)
        self.c_rate = v * self._slope_matrix()
        E_rate = E @ self.c_rate
        self.K_el = B.T @ (k_el[:, None] * B)
        self.C = B.T @ (c_el[:, None] * B)
        Pc = -B.T @ (k_el[:, None] * E) - B.T @ (c_el[:, None] * E_rate)
        f0 = np.zeros(self.n)
        for body in lay.bodies:
            Jt = body.motion.J
            if body.feels_transport:
                # transport: lateral −m a_q, a_q = v²κ − g h/(2b₀); yaw −I_z v² dκ/ds
                st = body.station
                a_q = v * v * st.kappa - g * st.cant / (2 * lay.half_rail)
                Pc -= np.outer(Jt[Y], body.mass * a_q)
                Pc -= np.outer(Jt[YAW], body.inertia[2] * v * v * st.slope)
                f0 -= body.mass * g * Jt[Z]
        self.Pc, self.f0 = Pc, f0
        fric = (F_el > 0) | (phi_el > 0) | (bearer_el > 0) | (stop_el > 0)
        self.friction_rows = np.flatnonzero(fric)
        self.friction_names = [self.element_names[k] for k in self.friction_rows]
        self.Bd = np.ascontiguousarray(B[fric])
        self.Ed = np.ascontiguousarray(E[fric])
        self.Fd = F_el[fric].copy()
        self.kd = self.kps_el[fric].copy()
        # stops beyond a clearance, on the friction rows (kernels.stop_force)
        self.stop_d = stop_el[fric].copy()
        self.clearance_d = np.array([e.clearance for e in lay.elements])[fric]
        # load-proportional limits: φ times the pressing force, the compressive force −k Δ of
        # the pressing springs plus a constant, less what the side bearers take over; a
        # closed side bearer's own friction (topology.Element)
        nd = len(self.Fd)
        self.Ld, self.Lc, self.L0 = np.zeros((nd, self.n)), np.zeros((nd, NC)), np.zeros(nd)
        self.Lb = np.zeros((nd, 4))   # per bogie's bearers: coefficient inside the max, outside
        for r, k in enumerate(self.friction_rows):
            el = lay.elements[k]
            for name in el.load_of:
                s = self.element_names.index(name)
                self.Ld[r] -= el.load_coefficient * k_el[s] * B[s]
                self.Lc[r] -= el.load_coefficient * k_el[s] * E[s]
            self.L0[r] = el.load_coefficient * el.load_offset
            if el.bearer is not None:
                self.Lb[r, el.bearer] = -el.load_coefficient
                self.Lb[r, 2 + el.bearer] = el.bearer_friction
        yaw = [wheelset_yaw(w) if lay.three_piece else bogie_yaw(w // 2) for w in range(4)]
        self.widx = np.array([[wheelset_y(w), wheelset_z(w), wheelset_roll(w), yaw[w],
                               rail_y(w, 0), rail_y(w, 1)] for w in range(4)], dtype=np.int64)
        self.wyaw = np.array([lay.wheelsets[w].motion.T[YAW] for w in range(4)])
        cp = np.zeros(kn.N_CP)
        cp[kn.CP_MU0] = p["wheel.conicity"]
        cp[kn.CP_DELTA] = p["wheel.flange_clearance"]
        cp[kn.CP_ALPHA1] = p["wheel.flange_coefficient"]
        cp[kn.CP_B2] = p["wheel.half_contact_spacing"]
        cp[kn.CP_R] = p["wheel.radius"]
        cp[kn.CP_V] = v
        if lay.external_track:
            # the wheel on the external rail: Hertz's normal stiffness at the mean static wheel
            # load, A from the wheel's rolling radius, B from the rail's crown (a conical tread
            # is straight across); no damping, the rail's inertia and the track's with the track model
            cp[kn.CP_KZ] = self.hertz_stiffness()
            cp[kn.CP_RAIL_VELOCITY] = 1.0
        else:
            cp[kn.CP_KZ] = p["track.stiffness_z"]
            cp[kn.CP_CZ] = p["track.dissipation"] * p["track.stiffness_z"]
            cp[kn.CP_APZ] = p["track.inertia_z"]
        cp[kn.CP_FFR] = p["contact.friction"]
        cp[kn.CP_CREEP] = p["contact.creep_scale"]
        cp[kn.CP_CLIMB] = p["wheel.flange_height"]
        cp[kn.CP_TABLE] = 0.0 if profile_name(p) == "paper" else 1.0
        cp[kn.CP_CREEP_LAW] = p["contact.creep_law"]
        cp[kn.CP_SHEAR] = E_STEEL / (2.0 * (1.0 + NU_STEEL))
        self.contact_table, self.contact_header = step_arrays(p)
        cp[kn.CP_SB_GAP] = p["side_bearer.gap"]
        cp[kn.CP_SB_K] = p["side_bearer.stiffness"]
        cp[kn.CP_SB_B] = p["side_bearer.half_spacing"]
        cp[kn.CP_CP_K] = p["centre_plate.roll_stiffness"]
        cp[kn.CP_CP_R] = p["centre_plate.radius"]
        cp[kn.CP_CP_LOAD:kn.CP_CP_LOAD + 2] = math.inf   # no tipping until the loads are known
        for i in range(2):
            row = self.element_names.index(f"centre_plate_roll[{i + 1}]")
            cp[kn.CP_CP_ROLL_C + 8 * i:kn.CP_CP_ROLL_C + 8 * (i + 1)] = E[row]
        self.cp = cp
        st = lay.body_station
        self.fc = np.concatenate([[g], v * v * st.kappa - g * st.cant / (2 * lay.half_rail)])
        # geometric stiffness of gravity and of the static vertical preloads, about the
        # static equilibrium on straight track (two passes: preloads need the equilibrium)
        self.K = self.K_el.copy()
        self._pack()
        q0 = self.equilibrium(TrackInput())
        S0 = self.element_forces(q0, np.zeros(self.n), TrackInput())
        # static centre-plate load per bogie: what its spring sets carry, less the bolster
        for i in range(2):
            springs = [self.element_names.index(f"central_z[{i + 1},{j + 1}]") for j in range(2)]
            cp[kn.CP_CP_LOAD + i] = -S0[springs].sum() - p["bolster.mass"] * g
        Kg = np.zeros((self.n, self.n))
        for body in lay.bodies:
            Kg += body.mass * g * body.z_hessian
        # P-Δ: a load displaced across a tilted joint (cargo on the floor, body on its spring
        # sets, side frames on the axle boxes) rises by z₂ = (ω × d)_z; potential P z₂, P the
        # carried load (the vertical preload S0 is a tension, so P = −S0)
        H, G = tilt_terms(*lay.cargo_tilt_rows())
        Kg += p["cargo.mass"] * g * H
        Pc_tilt = -p["cargo.mass"] * g * G
        for k, el in enumerate(lay.elements):
            if el.axis == Z and S0[k] != 0.0:
                Kg += S0[k] * (lay.point_hessian(el.A, el.point) - lay.point_hessian(el.B, el.point))
                H, G = tilt_terms(*lay.tilt_rows(el))
                Kg -= S0[k] * H
                Pc_tilt += S0[k] * G
        self.K_geometric = 0.5 * (Kg + Kg.T)
        self.K = self.K_el + self.K_geometric
        self.Pc = self.Pc + Pc_tilt
        self._pack()
        self.Minv = np.zeros((self.n, self.n))    # M⁻¹ of the coordinates with mass, zero rows of the held
        moving = np.setdiff1d(np.arange(self.n), self.held)
        self.Minv[np.ix_(moving, moving)] = np.linalg.inv(self.M[np.ix_(moving, moving)])

    # -- assembly helpers ------------------------------------------------------------------
    def _mass_matrix(self):
        lay, p = self.layout, self.params
        M = np.zeros((self.n, self.n))
        for body in lay.bodies:
            J = body.motion.J
            diag = np.array([body.mass] * 3 + list(body.inertia))
            M += J.T @ (diag[:, None] * J)
        # wheelset spin φ_k = x/r (eq. 8) with the spin inertia I_yk (departure 4)
        M[X, X] += 4 * p["wheelset.inertia_y"] / p["wheel.radius"] ** 2
        # vertical rail inertia a_pz through constraint (10) (departure 6): ẅ ≈ −(z̈_k + s b₂ θ̈_k);
        # an external track has it
        b2 = p["wheel.half_contact_spacing"]
        for w in range(0 if lay.external_track else 4):
            for j in range(2):
                e = np.zeros(self.n)
                e[wheelset_z(w)] = 1.0
                e[wheelset_roll(w)] = SIDES[j] * b2
                M += p["track.inertia_z"] * np.outer(e, e)
        return M

    def _slope_matrix(self):
        """dc/ds ≈ D c: along-track slopes of curvature and cant at each wheelset, from the
        wheelset pair of its bogie."""
        l1 = self.params["bogie.half_wheelbase"]
        D = np.zeros((NC, NC))
        for base in (0, 4):
            for w in range(4):
                i = w // 2
                D[base + w, base + 2 * i] = 1 / (2 * l1)
                D[base + w, base + 2 * i + 1] = -1 / (2 * l1)
        return D

    def _pack(self):
        """The tuple of arrays the kernels take (see kernels.py)."""
        self.mats = (*_csr(self.M), *_csr(self.K), *_csr(self.C), self.f0, np.ascontiguousarray(self.Pc),
                     *_csr(self.Bd), self.Ed, self.Fd, self.kd, self.widx, self.wyaw, self.cp,
                     *self.elimination_pattern(), *_csr(self.Ld), self.Lc, self.fc, self.L0, self.Lb,
                     self.stop_d, self.clearance_d, self.contact_table, self.contact_header)
        self.packed = _pack_buffers(self.mats)

    def elimination_pattern(self):
        """(order, nb_ptr, nb_idx) for kernels.lu_factor: greedy minimum-degree elimination of
        the structural pattern of M + C + K + friction + contact blocks, with its fill-in.
        Computed once per pattern (models of one sweep share it)."""
        G = (self.M != 0) | (self.K != 0) | (self.C != 0) | ((np.abs(self.Bd.T) @ np.abs(self.Bd)) != 0)
        for w in range(4):
            G[np.ix_(self.widx[w], self.widx[w])] = True
        G = G | G.T
        np.fill_diagonal(G, False)
        key = np.packbits(G).tobytes()
        if key not in _ELIMINATION:
            _ELIMINATION[key] = _min_degree_order(G)
        return _ELIMINATION[key]

    # -- evaluation ---------------------------------------------------------------------------
    def _state(self, q, v):
        """q and v as float arrays of the model's n coordinates: the kernels do not check bounds,
        so a vector of another model (44 coordinates for the square bogie, 48 for the
        three-piece one) would be read past its end."""
        q, v = np.asarray(q, float), np.asarray(v, float)
        if q.shape != (self.n,) or v.shape != (self.n,):
            raise ValueError(f"q and v must have the model's {self.n} coordinates (bogie.model = "
                             f"{self.params['bogie.model']:g}), not the shapes {q.shape} and {v.shape}")
        return q, v

    def friction_deformation(self, q, track: TrackInput):
        """Δ = Bd q + Ed c of the friction elements (m or rad), in the order of friction_names:
        the slip at which they carry no force."""
        c = np.concatenate([track.curvature, track.superelevation])
        return self.Bd @ np.asarray(q, float) + self.Ed @ c

    def friction_limits(self, q, track: TrackInput):
        """Coulomb limits of the friction elements (N or N·m) at q, in the order of friction_names."""
        out = np.empty(len(self.Fd))
        kn.friction_limits(np.asarray(q, float), track.kernel_args()[0], self.mats, out)
        return out

    def friction_forces(self, q, track: TrackInput, slip):
        """Dry-friction forces (N or N·m) with the given slips, in the order of friction_names."""
        d, lim = self.friction_deformation(q, track), self.friction_limits(q, track)
        return np.clip(self.kd * (d - np.asarray(slip, float)), -lim, lim)

    def forces(self, q, v, track: TrackInput, slip=None):
        """Generalised forces f(q, v) (N, N·m): M q̈ = f. slip: of the friction elements (default:
        relaxed at q, i.e. no friction force)."""
        q, v = self._state(q, v)
        out = np.empty(self.n)
        c, ev, eh, dev, deh = track.kernel_args()
        slip = self.friction_deformation(q, track) if slip is None else np.asarray(slip, float)
        kn.forces(q, v, c, ev, eh, dev, deh, slip, self.mats, out)
        return out

    def accelerations(self, q, v, track: TrackInput, slip=None):
        return self.Minv @ self.forces(q, v, track, slip)

    def element_forces(self, q, v, track: TrackInput, slip=None):
        """Force S of every linear element (N or N·m), in the order of element_names, dry friction
        with the given slips (default: relaxed, no friction force)."""
        c = np.concatenate([track.curvature, track.superelevation])
        d = self.B @ q + self.E @ c
        rate = self.B @ v + self.E @ (self.c_rate @ c)
        S = self.k_el * d + self.c_el * rate
        if slip is not None:
            S[self.friction_rows] += self.friction_forces(q, track, slip)
        d = self.friction_deformation(q, track)
        # the stops (kernels.stop_force) in numpy: a call of the kernel from Python here, at
        # every model's construction, left a numba cache whose step ran ≈ 2× slower
        S[self.friction_rows] += self.stop_d * (d - np.clip(d, -self.clearance_d, self.clearance_d))
        return S

    def wheel_loads(self, q, v, track: TrackInput, acc=None, slip=None):
        """Q (N, +compression), Y (N, rail on wheel, + left) and T_x per wheel, shape (4, 2)."""
        if acc is None:
            acc = self.accelerations(q, v, track, slip)
        Q, Yl, Tx = np.empty(8), np.empty(8), np.empty(8)
        c, ev, eh, dev, deh = track.kernel_args()
        kn.wheel_loads(*self._state(q, v), acc, c, ev, eh, dev, deh, self.mats, Q, Yl, Tx)
        return Q.reshape(4, 2), Yl.reshape(4, 2), Tx.reshape(4, 2)

    def equilibrium(self, track: TrackInput | None = None, q0=None, tol=1e-9, max_iter=100):
        """Static (or steady-curving) equilibrium f(q, 0) = 0 by Newton's method.

        The longitudinal coordinate x has no restoring force; it is held at its start value
        (0) and its equation (the curving resistance) is left out. Without a wheel load the
        creep forces, and with them the lateral stiffness of the contact, vanish: the vertical
        coordinates are therefore settled first, then all of them.

        Where Newton's method from there does not converge (irregularities that differ from
        wheel to wheel press flanges and open or close contacts: the residual is far from
        linear, and following the inputs up from zero can stall where a contact changes
        state), the wagon is relaxed onto the track from its equilibrium on perfect track by
        pseudo-transient continuation (_relaxed_equilibrium). On perfect track the relaxation
        starts where Newton's method stalled: on a hollow-worn pair with Polach's law and the
        shifted cargo (gost_hollow4_r65, A_x = 0.77 m, A_y = 0.1 m) the line search found no
        descent along Newton's step at a residual of 83 N·m in a bogie's yaw."""
        track = track or TrackInput()
        q = np.zeros(self.n) if q0 is None else np.array(q0, float)
        try:
            return self._settle(q, q0, track, tol, max_iter)
        except NoEquilibrium as exc:
            if q0 is not None:
                raise
            if not np.any(track.values):
                return self._relaxed_equilibrium(exc.q, track, tol)
        return self._relaxed_equilibrium(self.equilibrium(TrackInput(), tol=tol, max_iter=max_iter),
                                         track, tol)

    def settled(self, q, track: TrackInput | None = None, tol=1e-9, max_iter=100):
        """q with its vertical coordinates (every body's z, roll and pitch) in static balance
        for its lateral and longitudinal ones as they are, the friction relaxed: a displaced
        state (a kick) that the springs and the wheels carry, no wheel lifted by an axle box
        compressed or stretched by the displacement."""
        return self._newton(np.array(q, float), VERTICAL, track or TrackInput(), tol, max_iter)

    def _settle(self, q, q0, track, tol, max_iter):
        """Newton from q: without a start q0 the vertical coordinates first, then all of them."""
        for free in ([VERTICAL] if q0 is None else []) + [self.free]:
            try:
                q = self._newton(q, free, track, tol, max_iter)
            except NoEquilibrium as exc:
                # a body tipping off a centre plate has no equilibrium until a side bearer
                # catches it (the weight's roll moment grows as it tips): start again there
                q = self._newton(self._onto_side_bearers(exc.q, track, exc), free, track, tol, max_iter)
        return q

    def _relative_roll(self, q, c, i):
        """α = θ − θ_bl,i of the body on bolster i (kernels.bolster_roll_contact); c: curvature and cant."""
        return q[ROLL] - q[bolster_roll(i)] + self.cp[kn.CP_CP_ROLL_C + 8 * i:kn.CP_CP_ROLL_C + 8 * (i + 1)] @ c

    def _onto_side_bearers(self, q, track, exc):
        """q with every body tipped off its centre plate put onto the side bearer it tips to."""
        p, cp = self.params, self.cp
        c = np.concatenate([track.curvature, track.superelevation])
        q = q.copy()
        tipped = False
        for i in range(2):
            alpha = self._relative_roll(q, c, i)
            if p["centre_plate.roll_stiffness"] * abs(alpha) > cp[kn.CP_CP_LOAD + i] * p["centre_plate.radius"]:
                q[bolster_roll(i)] += alpha - math.copysign(1.01 * p["side_bearer.gap"] / p["side_bearer.half_spacing"], alpha)
                tipped = True
        if not tipped:
            raise exc
        return q

    def _relaxed_equilibrium(self, q, track, tol, max_iter=3000, tau0=1e-3, tau_max=1e3, tau_kink=0.1):
        """Pseudo-transient continuation (Kelley & Keyes 1998) from q: implicit Euler steps of
        M q̈ = f(q, 0) from rest with the velocity dropped after each step, a dynamic relaxation
        damped to the limit: (M/τ² − ∂f/∂q) Δq = f(q). Small τ first, so the wagon moves as
        its masses let it through the contact changes where Newton's method jumps or stalls;
        τ grows as the residual falls (switched evolution relaxation), so the last steps are
        Newton's. A step whose residual is not finite or more than doubles is retried with
        τ/4. A step that would carry a body across a centre-plate or side-bearer kink stops just
        past it, so that the next step sees the new contact state, and τ drops to tau_kink
        (s): there Newton's steps can point back across the kink from both sides (a body tipped
        on its plate's edge has a negative roll stiffness) and cycle, the relaxation does not."""
        free = self.free
        v0 = np.zeros(self.n)
        scale = max(1.0, np.max(np.abs(self.f0)))
        mass = self.M[np.ix_(free, free)]
        q = np.array(q, float)
        f = self.forces(q, v0, track)[free]
        norm, tau = np.max(np.abs(f)), tau0
        for _ in range(max_iter):
            if norm < tol * scale:
                return q
            J = self.force_jacobian(q, v0, track)[np.ix_(free, free)]
            dq = np.zeros(self.n)
            dq[free] = np.linalg.solve(mass / tau ** 2 - J, f)
            kink = self._kink_fraction(q, dq, track)
            trial = q + dq * min(1.0, kink + 1e-3)
            f_trial = self.forces(trial, v0, track)[free]
            norm_trial = np.max(np.abs(f_trial))
            if np.isfinite(norm_trial) and norm_trial < 2.0 * norm:
                tau = min(tau * min(2.0, max(1.0, norm / max(norm_trial, 1e-300))), tau_max)
                if kink < 1.0:
                    tau = min(tau, tau_kink)
                q, f, norm = trial, f_trial, norm_trial
            else:
                tau /= 4.0
        raise NoEquilibrium(f"static equilibrium not reached: residual {norm:.3g} N after {max_iter} "
                            "steps of pseudo-transient continuation from the perfect track", q)

    def _kink_fraction(self, q, dq, track):
        """The fraction of the step dq at which the first body crosses a kink of its roll on a
        bolster (kernels.bolster_roll_contact: where its plate's face starts to lift, a side bearer's gap), or 1."""
        cp = self.cp
        c = np.concatenate([track.curvature, track.superelevation])
        s = 1.0
        for i in range(2):
            alpha = self._relative_roll(q, c, i)
            d_alpha = self._relative_roll(q + dq, c, i) - alpha
            for kink in (cp[kn.CP_CP_LOAD + i] * cp[kn.CP_CP_R] / (3.0 * cp[kn.CP_CP_K]), cp[kn.CP_SB_GAP] / cp[kn.CP_SB_B]):
                for a in (kink, -kink):
                    if (alpha - a) * (alpha + d_alpha - a) < 0.0:
                        s = min(s, (a - alpha) / d_alpha)
        return s

    def _newton(self, q, free, track, tol, max_iter, max_step=2e-3):
        """Damped Newton: steps capped at max_step (m or rad) and halved until the residual
        falls, since the flange and the creep saturation make the residual far from linear."""
        v0 = np.zeros(self.n)
        scale = max(1.0, np.max(np.abs(self.f0)))

        def residual(x):
            return self.forces(x, v0, track)[free]

        f = residual(q)
        for _ in range(max_iter):
            norm = np.max(np.abs(f))
            if norm < tol * scale:
                return q
            Jm = self.force_jacobian(q, v0, track)[np.ix_(free, free)]
            dq = np.linalg.solve(Jm, -f)
            dq *= min(1.0, max_step / np.max(np.abs(dq)))
            for _ in range(30):
                trial = q.copy()
                trial[free] += dq
                f_trial = residual(trial)
                if np.all(np.isfinite(f_trial)) and np.max(np.abs(f_trial)) < norm:
                    break
                dq *= 0.5
            q, f = trial, f_trial
        raise NoEquilibrium(f"static equilibrium did not converge: residual {np.max(np.abs(f)):.3g} N "
                            f"after {max_iter} Newton iterations", q)

    def tangent(self, q, v, track: TrackInput):
        """(Kt, Ct) = (−∂f/∂q, −∂f/∂v) as the stepper uses them (creep coefficients frozen,
        friction elements stuck: with their pre-slip stiffness)."""
        Kt, Ct = np.empty((self.n, self.n)), np.empty((self.n, self.n))
        c, ev, eh, dev, deh = track.kernel_args()
        kn.tangent_dense(*self._state(q, v), c, ev, eh, dev, deh, self.mats, Kt, Ct)
        return Kt, Ct

    def force_jacobian(self, q, v, track: TrackInput, wrt: str = "q", h: float | None = None, slip=None):
        """∂f/∂q or ∂f/∂v (n×n) by central differences of the compiled force function, steps
        h = 1e-7 m (rad) in q and 1e-6 m/s (rad/s) in v by default. slip: held fixed (the friction
        elements stick with their pre-slip stiffness); default None: relaxed at every q, so
        the friction carries no force (the sliding limit)."""
        if wrt not in ("q", "v"):
            raise ValueError(f"wrt must be 'q' or 'v', not {wrt!r}")
        if h is None:
            h = 1e-7 if wrt == "q" else 1e-6
        q, v = self._state(q, v)
        relaxed = slip is None
        slip = self.friction_deformation(q, track) if relaxed else np.asarray(slip, float)
        J = np.empty((self.n, self.n))
        c, ev, eh, dev, deh = track.kernel_args()
        kn.force_jacobian_fd(q, v, c, ev, eh, dev, deh, slip, relaxed, self.mats,
                             float(h), wrt == "v", J)
        return J

    def total_mass(self):
        """Mass of everything that rides on the rails (kg)."""
        return sum(b.mass for b in self.layout.bodies if b.feels_transport)

    def hertz_stiffness(self):
        """Normal stiffness (N/m) of the wheel on the rail at the mean static wheel load (Hertz,
        contact_patch): relative curvatures A = 1/(2r) along the track (the wheel's rolling
        radius), B = 1/(2R_r) across (the rail's crown; a conical tread is straight across)."""
        p = self.params
        load = self.total_mass() * p["gravity"] / 8
        return hertz_stiffness(load, 0.5 / p["wheel.radius"], 0.5 / p["contact.rail_crown_radius"])


_ELIMINATION = {}      # structural pattern -> (order, nb_ptr, nb_idx)


def _min_degree_order(G):
    """Greedy minimum-degree elimination of the symmetric pattern G (modified: fill-in added)."""
    G = G.copy()
    alive = set(range(G.shape[0]))
    order, ptr, idx = [], [0], []
    while alive:
        k = min(alive, key=lambda a: (int(G[a, list(alive)].sum()), a))
        alive.remove(k)
        nb = sorted(b for b in alive if G[k, b])
        for a in nb:
            G[a, nb] = True
            G[a, a] = False
        order.append(k)
        idx += nb
        ptr.append(len(idx))
    return np.array(order, np.int64), np.array(ptr, np.int64), np.array(idx, np.int64)


def _csr(A):
    """(indptr, indices, data) of a dense matrix's nonzeros, row by row."""
    A = np.asarray(A, float)
    rows, cols = np.nonzero(A)
    ptr = np.zeros(A.shape[0] + 1, dtype=np.int64)
    np.add.at(ptr, rows + 1, 1)
    return np.cumsum(ptr), cols.astype(np.int64), A[rows, cols].copy()


def _pack_buffers(mats):
    """(float buffer, int buffer, spec) holding the arrays of `mats`; spec rows are
    (offset, size, rows, columns), read back by kernels.unpack_mats."""
    floats, ints, spec = [], [], []
    sizes = {"f": 0, "i": 0}
    for kind, a in zip(kn.MAT_KINDS, mats):
        a = np.ascontiguousarray(a)
        rows, cols = a.shape if a.ndim == 2 else (a.size, 1)
        key = "f" if kind in (kn.F1, kn.F2) else "i"
        spec.append((sizes[key], a.size, rows, cols))
        (floats if key == "f" else ints).append(a.ravel().astype(float if key == "f" else np.int64))
        sizes[key] += a.size
    return (np.concatenate(floats), np.concatenate(ints), np.array(spec, np.int64))
