"""The 44 coordinates, the bodies and the force elements, declared once and assembled into matrices.

Conventions (one for the whole project): x forward, y left, z up; roll θ about x, pitch φ about
y, yaw ψ about z, all right-handed. Every coordinate is measured in the track-following frame
at its body's station along the track (paper eq. 54). Small rotations: a point at offset r on a
body with translation u and rotation ω moves by u + ω × r.

Symbols of the paper and the indices used here (i bogie 1 front / 2 rear, m wheelset 1 leading /
2 trailing in its bogie, j side 1 left / 2 right, w = 2(i-1)+m wheelset from the front):

    index   paper     meaning
    0       x         longitudinal deviation of the whole wagon from v·t
    1..5    y z θ φ ψ body lateral, vertical, roll, pitch, yaw
    6, 7    y_g ψ_g   cargo lateral, yaw
    8, 9    ψ_ki      bogie yaw i (bolster and both wheelsets, eq. 9)
    10, 11  y_fi      side frame pair lateral i (eq. 7)
    12, 13  ψ_fi      side frame pair yaw i
    14..17  z_fij     side frame vertical (i, j) = (1,1) (1,2) (2,1) (2,2)
    18..21  φ_fij     side frame pitch (i, j)
    22..25  y_kim     wheelset lateral w
    26..29  z_kim     wheelset vertical w
    30..33  θ_kim     wheelset roll w
    34..41  y_pimj    lateral rail mass under wheel (w, j), index 34 + 2(w-1) + (j-1); with an
                      external track (track.model = 1) no body moves with it: the coordinate
                      has no mass and is held at zero (kernels.held_rows), the rail's motion
                      coming from the track model through the contact's rail inputs
    42, 43  θ_bl,i    bolster roll i (the body rocks on its centre plate; not in the paper)
    44..47  ψ_kim     wheelset yaw w, three-piece bogie only (bogie.model = 1): the wheelset
                      yaws in its pedestals instead of with the bolster (eq. 9)

A body's motion is a 6-vector (x, y, z, θ, φ, ψ) of its centre of mass in its own frame,
affine in the coordinates q and the curve inputs c = (κ_1..κ_4, h_1..h_4):
motion = J q + T c. A force element is a deformation Δ = e·(ũ_A(P) − ũ_B(P)) at a point P,
both ends expressed in the element's frame; its generalised force follows by virtual work,
Q = −Bᵀ S with Δ = B q + E c.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .parameters import ParameterError, Parameters

N = 44           # the paper's bogie; the three-piece bogie has N_THREE_PIECE
N_THREE_PIECE = 48
NC = 8  # curve inputs: curvature κ_w (1/m) and superelevation h_w (m) per wheelset
SIDES = (1.0, -1.0)  # s_j: +1 left (j = 1), -1 right (j = 2)
AXES = {"x": 0, "y": 1, "z": 2, "roll": 3, "pitch": 4, "yaw": 5}

X, Y, Z, ROLL, PITCH, YAW = range(6)
CARGO_Y, CARGO_YAW = 6, 7


def bogie_yaw(i): return 8 + i
def frame_y(i): return 10 + i
def frame_yaw(i): return 12 + i
def frame_z(i, j): return 14 + 2 * i + j
def frame_pitch(i, j): return 18 + 2 * i + j
def wheelset_y(w): return 22 + w
def wheelset_z(w): return 26 + w
def wheelset_roll(w): return 30 + w
def rail_y(w, j): return 34 + 2 * w + j
def bolster_roll(i): return 42 + i
def wheelset_yaw(w): return 44 + w   # three-piece bogie only


# zero-based indices throughout the code: i, j in {0, 1}, w in {0..3}
COORDINATE_NAMES = (["x", "y", "z", "roll", "pitch", "yaw", "cargo_y", "cargo_yaw"]
                    + [f"bogie_yaw[{i + 1}]" for i in range(2)]
                    + [f"frame_y[{i + 1}]" for i in range(2)]
                    + [f"frame_yaw[{i + 1}]" for i in range(2)]
                    + [f"frame_z[{i + 1},{j + 1}]" for i in range(2) for j in range(2)]
                    + [f"frame_pitch[{i + 1},{j + 1}]" for i in range(2) for j in range(2)]
                    + [f"wheelset_y[{w + 1}]" for w in range(4)]
                    + [f"wheelset_z[{w + 1}]" for w in range(4)]
                    + [f"wheelset_roll[{w + 1}]" for w in range(4)]
                    + [f"rail_y[{w + 1},{j + 1}]" for w in range(4) for j in range(2)]
                    + [f"bolster_roll[{i + 1}]" for i in range(2)])
assert len(COORDINATE_NAMES) == N
THREE_PIECE_NAMES = COORDINATE_NAMES + [f"wheelset_yaw[{w + 1}]" for w in range(4)]
assert len(THREE_PIECE_NAMES) == N_THREE_PIECE


def skew(r):
    """skew(r) @ w == cross(r, w)."""
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


def unit(k, n=N):
    e = np.zeros(n)
    e[k] = 1.0
    return e


@dataclass
class Motion:
    """Affine small motion of a body's centre of mass: J (6×n) q + T (6×8) c."""
    J: np.ndarray
    T: np.ndarray

    @classmethod
    def zero(cls, n):
        """No motion, in n coordinates."""
        return cls(np.zeros((6, n)), np.zeros((6, NC)))

    def at(self, r):
        """Motion (translation and rotation) of the point at offset r from the centre of mass."""
        S = skew(np.asarray(r, float))
        J, T = self.J.copy(), self.T.copy()
        J[:3] -= S @ self.J[3:]
        T[:3] -= S @ self.T[3:]
        return Motion(J, T)


@dataclass
class Body:
    name: str
    mass: float
    inertia: tuple  # (I_x, I_y, I_z) about the centre of mass, kg·m²
    position: np.ndarray  # nominal centre of mass (x from the wagon centre, y, z above rail), m
    station: "Station"
    motion: Motion
    # second-order vertical displacement of the centre of mass, ½ qᵀ H q (gravity stiffness)
    z_hessian: np.ndarray | None = None    # default: none (zeros)
    feels_transport: bool = True  # rails are fixed to the ground: no centripetal force

    def __post_init__(self):
        if self.z_hessian is None:
            n = self.motion.J.shape[1]
            self.z_hessian = np.zeros((n, n))


@dataclass(frozen=True)
class Station:
    """A place along the track: arc length s (m, from the wagon centre) and the weights that
    give its curvature, superelevation and their along-track slopes from the 8 curve inputs."""
    s: float
    kappa: np.ndarray  # κ = kappa @ c
    cant: np.ndarray   # h = cant @ c
    slope: np.ndarray  # dκ/ds = slope @ c

    def roll(self, half_rail):
        """Frame roll angle (right-handed about x) of the canted track: −h/(2b₀)."""
        return -self.cant / (2 * half_rail)


@dataclass
class Element:
    """A linear spring–damper–dry-friction element along one axis between bodies A and B.

    Δ = e_axis·(ũ_A − ũ_B) at point P in the frame of `frame`; S = kΔ + βΔ̇ + S_f, S_f the dry
    friction with memory: the pre-slip stiffness `preslip` in series with the Coulomb limit

        `friction` + max(`load_coefficient`·N, 0) + `bearer_friction`·N_sb,

    N the pressing force: the compressive elastic force of the elements `load_of` plus
    `load_offset` (N), less the load N_sb that the side bearers of bogie `bearer` take over
    (kernels.side_bearer_load; none when `bearer` is None). A `stop` adds
    stop·(Δ − clearance) beyond ±clearance (a jaw closing a clearance)."""
    name: str
    axis: int
    A: Body
    B: Body | None  # None: the ground
    point: np.ndarray
    frame: Station
    stiffness: float
    damping: float
    friction: float
    preslip: float
    load_coefficient: float = 0.0
    load_of: tuple[str, ...] = ()
    load_offset: float = 0.0
    bearer: int | None = None
    bearer_friction: float = 0.0
    clearance: float = 0.0   # beyond ±clearance (m or rad) of Δ a stop pushes back with `stop`
    stop: float = 0.0        # stiffness of the stop (N/m or N·m/rad); 0: none


class Layout:
    """Bodies, elements and stations of the wagon for one parameter set."""

    def __init__(self, p: Parameters):
        self.p = p
        if p["bogie.model"] not in (0.0, 1.0):
            raise ParameterError(f"bogie.model = {p['bogie.model']!r} must be 0 (the paper's) or 1 (three-piece)")
        self.three_piece = p["bogie.model"] == 1.0
        if p["track.model"] not in (0.0, 1.0):
            raise ParameterError(f"track.model = {p['track.model']!r} must be 0 (internal track) or 1 (external)")
        self.external_track = p["track.model"] == 1.0
        self.n = n = N_THREE_PIECE if self.three_piece else N
        self.coordinate_names = THREE_PIECE_NAMES if self.three_piece else COORDINATE_NAMES
        l, l1, b, b2 = (p["wagon.half_base"], p["bogie.half_wheelbase"],
                        p["suspension.half_spacing"], p["wheel.half_contact_spacing"])
        r, hb, hw, hg = p["wheel.radius"], p["body.height"], p["body.height_above_springs"], p["cargo.height"]
        Ax, Ay = p["cargo.shift_x"], p["cargo.shift_y"]
        self.bogie_x = np.array([l, -l])
        self.wheelset_offset = np.array([l1, -l1])  # a_m from the bogie centre
        self.wheelset_x = np.array([l + l1, l - l1, -l + l1, -l - l1])

        # stations: wheelsets carry the inputs; bogie = mean of its two, body = mean of four,
        # cargo = linear between the bogies; slopes from the wheelset pairs of each bogie
        def weights(idx, wts):
            v = np.zeros(4)
            v[list(idx)] = wts
            return v
        kap = lambda v: np.concatenate([v, np.zeros(4)])
        cnt = lambda v: np.concatenate([np.zeros(4), v])
        bogie_slope = [weights((2 * i, 2 * i + 1), (1 / (2 * l1), -1 / (2 * l1))) for i in range(2)]
        body_slope = weights(range(4), (1 / (4 * l),) * 2 + (-1 / (4 * l),) * 2)
        self.wheelset_station = [Station(self.wheelset_x[w], kap(unit(w, 4)), cnt(unit(w, 4)),
                                         kap(bogie_slope[w // 2])) for w in range(4)]
        self.bogie_station = [Station(self.bogie_x[i], kap(weights((2 * i, 2 * i + 1), (0.5, 0.5))),
                                      cnt(weights((2 * i, 2 * i + 1), (0.5, 0.5))), kap(bogie_slope[i]))
                              for i in range(2)]
        mean4 = weights(range(4), (0.25,) * 4)
        body_st = Station(0.0, kap(mean4), cnt(mean4), kap(body_slope))
        cargo_w = mean4 + Ax * np.array([1, 1, -1, -1]) / (4 * l)
        cargo_st = Station(Ax, kap(cargo_w), cnt(cargo_w), kap(body_slope))
        self.body_station, self.cargo_station = body_st, cargo_st
        half_rail = p["track.half_rail_spacing"]
        self.half_rail = half_rail

        def shift(src: Station, dst: Station, P):
            """Rigid motion (6×8 in c) of frame `src` seen from frame `dst`, evaluated at P."""
            d = dst.s - src.s
            xi = P[0] - src.s
            kap_mean = 0.5 * (src.kappa + dst.kappa)
            droll = src.roll(half_rail) - dst.roll(half_rail)
            T = np.zeros((6, NC))
            # dst's tangent is turned by κd against src's: a point beside the track lies
            # ahead in dst by its lateral offset times κd (the pedestals' deformation in a curve)
            T[X] = kap_mean * d * P[1]
            T[Y] = -kap_mean * d * (xi - d / 2) - P[2] * droll
            T[Z] = P[1] * droll
            T[ROLL] = droll
            T[YAW] = -kap_mean * d
            return T
        self._shift = shift

        bodies = []
        # wagon body
        body = Body("body", p["body.mass"], (p["body.inertia_x"], p["body.inertia_y"], p["body.inertia_z"]),
                    np.array([0.0, 0.0, hb]), body_st, Motion.zero(n))
        for k in range(6):
            body.motion.J[k, k] = 1.0
        bodies.append(body)
        rot_body = body.motion.J[3:]

        # cargo: x, z, roll and pitch ride on the body (departure 1); y_g and ψ_g are its own
        r_g = np.array([Ax, Ay, hg - hb])
        at_g = body.motion.at(r_g)
        cargo_m = Motion.zero(n)
        cargo_m.J[[X, Z, ROLL, PITCH]] = at_g.J[[X, Z, ROLL, PITCH]]
        cargo_m.J[Y, CARGO_Y] = 1.0
        cargo_m.J[YAW, CARGO_YAW] = 1.0
        sh = shift(body_st, cargo_st, np.array([Ax, Ay, hg]))
        cargo_m.T[[X, Z, ROLL]] = sh[[X, Z, ROLL]]
        cargo = Body("cargo", p["cargo.mass"], (p["cargo.inertia_x"], p["cargo.inertia_y"], p["cargo.inertia_z"]),
                     np.array([Ax, Ay, hg]), cargo_st, cargo_m,
                     z_hessian=rot_body.T @ point_z_hessian(r_g) @ rot_body)
        bodies.append(cargo)

        # bolsters: hung from the body at the centre plate (constraints 1-5), pitch with the body,
        # own roll θ_bl,i about the centre plate (the body rocks on it), yaw ψ_ki (eq. 9)
        self.bolsters = []
        self.centre_plates = []
        hcp = p["centre_plate.height"]
        for i in range(2):
            piv = np.array([self.bogie_x[i], 0.0, hcp])
            self.centre_plates.append(piv)
            r_piv = piv - [0.0, 0.0, hb]
            at = body.motion.at(r_piv)
            m = Motion.zero(n)
            m.J[PITCH] = rot_body[PITCH - 3]
            m.J[ROLL, bolster_roll(i)] = 1.0
            m.J[YAW, bogie_yaw(i)] = 1.0
            d = np.array([0.0, 0.0, hb - hw - hcp])   # bolster centre of mass from the centre plate
            m.J[:3] = at.J[:3] - skew(d) @ m.J[3:]
            m.T[[Y, Z]] = shift(body_st, self.bogie_station[i], piv)[[Y, Z]]
            rot_bl = m.J[3:]
            bl = Body(f"bolster[{i + 1}]", p["bolster.mass"],
                      (p["bolster.inertia_x"], p["bolster.inertia_y"], p["bolster.inertia_z"]),
                      piv + d, self.bogie_station[i], m,
                      z_hessian=rot_body.T @ point_z_hessian(r_piv) @ rot_body + rot_bl.T @ point_z_hessian(d) @ rot_bl)
            self.bolsters.append(bl)
            bodies.append(bl)

        # side frames: own y_fi, ψ_fi (shared by the pair), z_fij, φ_fij; no roll; x from eq. (6)
        self.frames = [[None, None], [None, None]]
        for i in range(2):
            for j in range(2):
                m = Motion.zero(n)
                # eq. (6) from the bolster's x; in the three-piece bogie from x, as the
                # wheelsets' (eq. 8), so that its pedestals meet their axle boxes without the
                # bolster's pitch term
                along = unit(X, n) if self.three_piece else self.bolsters[i].motion.J[X]
                m.J[X] = along - SIDES[j] * b * unit(bogie_yaw(i), n)
                m.J[Y, frame_y(i)] = 1.0
                m.J[Z, frame_z(i, j)] = 1.0
                m.J[PITCH, frame_pitch(i, j)] = 1.0
                m.J[YAW, frame_yaw(i)] = 1.0
                fr = Body(f"sideframe[{i + 1},{j + 1}]", p["sideframe.mass"],
                          (0.0, p["sideframe.inertia_y"], p["sideframe.inertia_z"]),
                          np.array([self.bogie_x[i], SIDES[j] * b, r]), self.bogie_station[i], m)
                self.frames[i][j] = fr
                bodies.append(fr)

        # wheelsets: own y, z, θ; yaw = bogie yaw (eq. 9), or in the three-piece bogie its own
        # yaw in the pedestals, seen from the wheelset's own tangent; x = x (spin x/r enters
        # the mass matrix only, departure 4)
        self.wheelsets = []
        for w in range(4):
            i, mm = divmod(w, 2)
            m = Motion.zero(n)
            m.J[X, X] = 1.0
            m.J[Y, wheelset_y(w)] = 1.0
            m.J[Z, wheelset_z(w)] = 1.0
            m.J[ROLL, wheelset_roll(w)] = 1.0
            if self.three_piece:
                m.J[YAW, wheelset_yaw(w)] = 1.0      # in its own frame
            else:
                m.J[YAW, bogie_yaw(i)] = 1.0
                m.T[YAW] = shift(self.bogie_station[i], self.wheelset_station[w],
                                 np.array([self.wheelset_x[w], 0.0, r]))[YAW]
            ws = Body(f"wheelset[{w + 1}]", p["wheelset.mass"],
                      (p["wheelset.inertia_x"], 0.0, p["wheelset.inertia_x"]),
                      np.array([self.wheelset_x[w], 0.0, r]), self.wheelset_station[w], m)
            self.wheelsets.append(ws)
            bodies.append(ws)

        # lateral rail masses (eq. 49): m_p + a_py, no transport, no gravity (the track carries it);
        # none with an external track
        self.rails = [[None, None] for _ in range(4)]
        for w in range(0 if self.external_track else 4):
            for j in range(2):
                m = Motion.zero(n)
                m.J[Y, rail_y(w, j)] = 1.0
                rl = Body(f"rail[{w + 1},{j + 1}]", p["track.rail_mass"] + p["track.inertia_y"], (0.0, 0.0, 0.0),
                          np.array([self.wheelset_x[w], SIDES[j] * b2, 0.0]), self.wheelset_station[w], m,
                          feels_transport=False)
                self.rails[w][j] = rl
                bodies.append(rl)
        self.bodies = bodies
        self.body, self.cargo = body, cargo
        self.elements = self._elements()

    def _elements(self):
        p = self.p
        l_g, b, b1 = p["securing.half_spacing"], p["suspension.half_spacing"], p["suspension.half_spacing"]
        hb, hw, r = p["body.height"], p["body.height_above_springs"], p["wheel.radius"]
        Ax, Ay = p["cargo.shift_x"], p["cargo.shift_y"]
        chi = p["track.dissipation"]
        law = p["central.friction_law"]
        if law not in (0.0, 1.0):
            raise ParameterError(f"central.friction_law = {law!r} must be 0 (constant) or 1 (load-proportional)")
        plate_law = p["centre_plate.friction_law"]
        if plate_law not in (0.0, 1.0):
            raise ParameterError(f"centre_plate.friction_law = {plate_law!r} must be 0 (constant S_ψ) "
                                 "or 1 (following the plate's and the side bearers' loads)")
        els = []
        # cargo securing elements n = 1, 2 at the front (+ℓ_g), 3, 4 at the rear (eqs. 11-12, 50)
        for n in range(4):
            sgn = 1.0 if n < 2 else -1.0
            els.append(Element(f"securing[{n + 1}]", Y, self.cargo, self.body,
                               np.array([Ax + sgn * l_g, Ay, hb]), self.cargo_station,
                               p["securing.stiffness"], p["securing.damping"], 0.0, 0.0))
        for i in range(2):
            bl, st = self.bolsters[i], self.bogie_station[i]
            # centre plate and side bearings: body–bolster yaw friction (eqs. 13, 53); with the
            # load-following law the bowl turns at μ_cp·⅔r_cp times its load, what the bogie's
            # spring sets carry less the bolster's weight and the side bearers' load, and a
            # closed bearer adds μ_sb·b_sb times its own
            if plate_law == 0.0:
                plate = dict(friction=p["centre_plate.friction_moment"])
            else:
                plate = dict(friction=0.0,
                             load_coefficient=p["centre_plate.friction_coefficient"] * 2 / 3 * p["centre_plate.radius"],
                             load_of=tuple(f"central_z[{i + 1},{j + 1}]" for j in range(2)),
                             load_offset=-p["bolster.mass"] * p["gravity"], bearer=i,
                             bearer_friction=p["side_bearer.friction_coefficient"] * p["side_bearer.half_spacing"])
            els.append(Element(f"centre_plate[{i + 1}]", YAW, self.body, bl, bl.position, st, 0.0, 0.0,
                               preslip=p["centre_plate.preslip_stiffness"], **plate))
            # the seated centre plate in roll; its limit (tipping) and the side bearers are
            # the nonlinear element kernels.bolster_roll_contact
            els.append(Element(f"centre_plate_roll[{i + 1}]", ROLL, self.body, bl, self.centre_plates[i], st,
                               p["centre_plate.roll_stiffness"], p["centre_plate.roll_damping"], 0.0, 0.0))
            for j in range(2):
                fr = self.frames[i][j]
                P = np.array([self.bogie_x[i], SIDES[j] * b, hb - hw])
                spring = f"central_z[{i + 1},{j + 1}]"
                for axis, key in ((Y, "y"), (Z, "z")):
                    # the 18-100's wedges are pressed by springs of the set: their friction
                    # follows the set's force (load-proportional law)
                    by_load = law == 1.0
                    els.append(Element(f"central_{key}[{i + 1},{j + 1}]", axis, bl, fr, P, st,
                                       p[f"central.stiffness_{key}"], p[f"central.damping_{key}"],
                                       0.0 if by_load else p[f"central.friction_{key}"],
                                       p[f"central.preslip_stiffness_{key}"],
                                       p[f"central.friction_coefficient_{key}"] if by_load else 0.0,
                                       (spring,) if by_load else ()))
                # warp: the bolster turning against the side frame; in a three-piece bogie the
                # two wedges' lateral friction, at ±a_w along the side frame, limits the warp
                # moment to a_w times their lateral limit (F_cψ on top)
                warp = dict(friction=p["central.friction_yaw"])
                if self.three_piece and law == 1.0:
                    warp.update(load_coefficient=p["central.wedge_lever"] * p["central.friction_coefficient_y"],
                                load_of=(spring,))
                elif self.three_piece:
                    warp["friction"] += p["central.wedge_lever"] * p["central.friction_y"]
                els.append(Element(f"central_yaw[{i + 1},{j + 1}]", YAW, bl, fr, P, st, p["central.stiffness_yaw"],
                                   p["central.damping_yaw"], preslip=p["central.preslip_stiffness_yaw"], **warp))
        for w in range(4):
            i = w // 2
            ws, st = self.wheelsets[w], self.wheelset_station[w]
            for j in range(2):
                fr = self.frames[i][j]
                P = np.array([self.wheelset_x[w], SIDES[j] * b1, r])
                for axis, key in ((Y, "y"), (Z, "z"), (YAW, "yaw")):
                    els.append(Element(f"axlebox_{key}[{w + 1},{j + 1}]", axis, fr, ws, P, st,
                                       p[f"axlebox.stiffness_{key}"], p[f"axlebox.damping_{key}"],
                                       p[f"axlebox.friction_{key}"], p[f"axlebox.preslip_stiffness_{key}"]))
                if self.three_piece:
                    # the axle box in its pedestal along the track: it slides on the side
                    # frame's pedestal roof under its load within the clearance, then meets a
                    # jaw (the wheelset's yaw against the side frames)
                    els.append(Element(f"axlebox_x[{w + 1},{j + 1}]", X, fr, ws, P, st, 0.0,
                                       p["pedestal.damping"], 0.0, p["pedestal.preslip_stiffness"],
                                       p["pedestal.friction_coefficient"], (f"axlebox_z[{w + 1},{j + 1}]",),
                                       clearance=p["pedestal.clearance"], stop=p["pedestal.stop_stiffness"]))
            for j in range(0 if self.external_track else 2):
                rl = self.rails[w][j]
                els.append(Element(f"rail_y[{w + 1},{j + 1}]", Y, rl, None, rl.position, st,
                                   p["track.stiffness_y"], chi * p["track.stiffness_y"], 0.0, 0.0))
        return els

    def end_rows(self, body: Body | None, P, frame: Station):
        """(J, T) rows of the motion of point P of `body`, expressed in `frame`."""
        if body is None:
            return Motion.zero(self.n)
        at = body.motion.at(P - body.position)
        at.T = at.T + self._shift(body.station, frame, P)
        return at

    def deformation(self, el: Element):
        """Rows (B, E) of Δ = B q + E c."""
        a = self.end_rows(el.A, el.point, el.frame)
        bb = self.end_rows(el.B, el.point, el.frame)
        return a.J[el.axis] - bb.J[el.axis], a.T[el.axis] - bb.T[el.axis]

    def tilt_rows(self, el: Element):
        """(rotation, relative translation) motions for the P-Δ term of a vertical load-carrying
        element (kernels of tilt_terms): the rotation of the end that can roll (the bolster
        over a side frame, the wheelset under one; a side frame has no roll, and a moment on
        it would be lost) and the translation of A (carried) against B (support) at P."""
        a = self.end_rows(el.A, el.point, el.frame)
        b = self.end_rows(el.B, el.point, el.frame)
        ref = a if el.A.motion.J[ROLL].any() else b
        return ref, Motion(a.J - b.J, a.T - b.T)

    def cargo_tilt_rows(self):
        """(rotation, relative translation) of the cargo on the body floor: the body's rotation
        and the cargo's translation against the floor point under it, in the cargo's frame."""
        floor = self.end_rows(self.body, self.cargo.position, self.cargo_station)
        return floor, Motion(self.cargo.motion.J - floor.J, self.cargo.motion.T - floor.T)

    def point_hessian(self, body: Body | None, P):
        """Hessian (n×n) of the second-order vertical displacement of point P of a body."""
        if body is None:
            return np.zeros((self.n, self.n))
        rot = body.motion.J[3:]
        return body.z_hessian + rot.T @ point_z_hessian(P - body.position) @ rot


def point_z_hessian(r):
    """A(r) with z₂ = ½ ωᵀ A ω the second-order vertical displacement of offset r under rotation ω."""
    rx, ry, rz = r
    return np.array([[-rz, 0.0, rx / 2], [0.0, -rz, ry / 2], [rx / 2, ry / 2, 0.0]])


def tilt_terms(rot: Motion, rel: Motion):
    """P-Δ of a load carried across a joint: a load displaced by d (rows X, Y of `rel`) on a
    support rotated by ω (rows ROLL, PITCH of `rot`) rises by z₂ = (ω × d)_z = ω_x d_y − ω_y d_x.
    With ω = a q + α c and d = b q + β c: z₂ = ½ qᵀ H q + qᵀ G c + (terms in c only).
    Returns H (n×n) and G (n×8)."""
    n = rot.J.shape[1]
    H, G = np.zeros((n, n)), np.zeros((n, NC))
    for w_row, d_row, sign in ((ROLL, Y, 1.0), (PITCH, X, -1.0)):
        a, al, b, be = rot.J[w_row], rot.T[w_row], rel.J[d_row], rel.T[d_row]
        H += sign * (np.outer(a, b) + np.outer(b, a))
        G += sign * (np.outer(a, be) + np.outer(b, al))
    return H, G
