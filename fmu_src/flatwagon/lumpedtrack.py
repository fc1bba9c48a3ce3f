"""LumpedTrack: exactly the internal track of the wagon model as a track model of its own.

Per wheel (w, j), in wheel order 2w + j as in flextrack.py, the elements the wagon has inside
with track.model = 0 (eqs. 31, 32, 49): a vertical rail mass a_pz on the track spring k_z and
dashpot χ·k_z, and a lateral rail mass m_p + a_py on k_y and χ·k_y, each to the ground.
Coupled to the wagon with an external track (track.model = 1), the pair is the internal
model with Hertz's contact stiffness in series with k_z (docs/fmu.md): the co-simulation's
check against the monolithic run (tests/test_cosimulation.py).

The step API is FlexTrack's (set_static, start_coupled, advance, motion; positions are taken
and ignored: the rail masses travel with their wheels, so no output depends on an input). Each mass is integrated exactly under the force
held over a call (zero-order hold, as a Co-Simulation master holds it): the state (x, ẋ, 1)
advances by the exponential of its linear system, so the coupling is the only error.
"""
from __future__ import annotations

import math

import numpy as np

from .parameters import BY_NAME as WAGON_PARAMETERS
from .parameters import N_WHEELS, N_WHEELSETS, ParameterError, _p


# the wagon's own track parameters, same names, defaults and ranges
TABLE = tuple(WAGON_PARAMETERS[name] for name in ("track.stiffness_z", "track.stiffness_y", "track.dissipation",
                                                  "track.inertia_z", "track.inertia_y", "track.rail_mass")) + (
    _p("coupling.contact_stiffness", "", "N/m", 0.0, "N", 0.0, 1e11,
       "the wheel's normal contact stiffness, treated implicitly over a communication step: the held "
       "wheel force follows the rail's own vertical displacement with it from the displacement the "
       "wagon held when it computed the force (the wheel held where it was); 0: the force held. Any value converges to the same coupled solution as the step shrinks; "
       "the wagon's Hertz stiffness (FlatWagon's hertz_stiffness) makes the coupling stable at far longer "
       "steps (docs/ssp.md)"),) + tuple(
    _p(f"reference.{q}[{w}].{side}", "", "N", 0.0, "N", lo, 1e6,
       f"static {what} force of wheel {w} {side} that `start_coupled` puts the track under (at the first step), "
       f"the {axis} outputs then measured from that static state (as FlexTrack's reference.Q); all reference "
       "loads 0: the loads given at the start")
    for q, what, axis, lo in (("Q", "vertical", "vertical", 0.0), ("Y", "lateral", "lateral", -1e6))
    for w in range(1, 5) for side in ("left", "right"))
BY_NAME = {p.name: p for p in TABLE}


def lumpedtrack_parameters(values: dict | None = None) -> dict[str, float]:
    """The defaults updated by `values` (dotted names), every value checked against its range."""
    values = dict(values or {})
    unknown = sorted(set(values) - set(BY_NAME))
    if unknown:
        raise ParameterError(f"unknown LumpedTrack parameter(s) {', '.join(unknown)}; known: {', '.join(BY_NAME)}")
    out = {p.name: p.check(values.get(p.name, p.default)) for p in TABLE}
    if out["track.inertia_z"] <= 0.0:
        raise ParameterError(f"track.inertia_z = {out['track.inertia_z']!r} kg: LumpedTrack needs a vertical rail "
                             f"mass > 0 (allowed (0, {BY_NAME['track.inertia_z'].maximum:g}] kg); the wagon's "
                             "internal track may do without it, a track behind a contact spring may not")
    return out


def held_force_propagator(mass, damping, stiffness, h):
    """The 3×3 exponential of h·[[0, 1, 0], [−k/m, −c/m, 1/m], [0, 0, 0]]: (x, ẋ, F) at t + h
    from (x, ẋ, F) at t for m ẍ + c ẋ + k x = F with F held. Scaling and squaring of the
    Taylor series (the scaled matrix's norm below 1/2, 20 terms: exact to rounding)."""
    A = h * np.array([[0.0, 1.0, 0.0], [-stiffness / mass, -damping / mass, 1.0 / mass], [0.0, 0.0, 0.0]])
    squarings = max(0, int(math.ceil(math.log2(max(np.abs(A).sum(axis=1).max(), 1e-300) / 0.5))))
    A = A / 2.0 ** squarings
    term, E = np.eye(3), np.eye(3)
    for k in range(1, 21):
        term = term @ A / k
        E = E + term
    for _ in range(squarings):
        E = E @ E
    return E


def _floats(a, n, name):
    """`a` (an array or a sequence of n numbers) as a list of n finite numbers."""
    a = np.ravel(a).tolist() if isinstance(a, np.ndarray) else [float(x) for x in a]
    if len(a) != n:
        raise ValueError(f"LumpedTrack needs {n} wheel forces {name}; got {len(a)}")
    if not all(map(math.isfinite, a)):
        raise ValueError(f"wheel force {name} = {a} is not finite")
    return a


class LumpedTrack:
    """The internal track's rail masses and springs per wheel; FlexTrack's step API.

    Displacements from the unloaded track: z up, y left (m); inputs per wheel Q (N, the wheel's
    vertical force on the rail, positive downward) and Y (N, its lateral force, positive left).
    The state is kept in lists and stepped in scalar arithmetic: on eight wheels numpy's
    per-call overhead cost twice as much (docs/ssp.md)."""

    def __init__(self, values: dict | None = None):
        self.params = p = lumpedtrack_parameters(values)
        chi = p["track.dissipation"]
        # (mass, damping, stiffness) of the vertical and the lateral rail mass of a wheel
        self.contact = p["coupling.contact_stiffness"]
        self.vertical = (p["track.inertia_z"], chi * p["track.stiffness_z"], p["track.stiffness_z"] + self.contact)
        self.lateral = (p["track.rail_mass"] + p["track.inertia_y"], chi * p["track.stiffness_y"],
                        p["track.stiffness_y"])
        self._z, self._dz, self._y, self._dy = ([0.0] * N_WHEELS for _ in range(4))
        # the rail's displacement at the last communication point but one: what the wagon held
        # over its last step, when it computed the force it hands over now (no direct feedthrough)
        self._z_held = [0.0] * N_WHEELS
        self.reference, self.reference_y = (np.array([p[f"reference.{q}[{w}].{side}"] for w in range(1, 5)
                                                      for side in ("left", "right")]) for q in "QY")
        self._z_offset = np.zeros(N_WHEELS)   # what motion's z and y are measured from (start_coupled)
        self._y_offset = np.zeros(N_WHEELS)
        self._pending_start = False
        self.t = 0.0
        self._propagators: dict = {}

    # the state as arrays (m, m/s): z, dz up, y, dy left, from the unloaded track
    z = property(lambda self: np.array(self._z))
    dz = property(lambda self: np.array(self._dz))
    y = property(lambda self: np.array(self._y))
    dy = property(lambda self: np.array(self._dy))

    def _forces(self, positions, Q, Y):
        if len(positions) != N_WHEELSETS:
            raise ValueError(f"LumpedTrack needs 4 wheelset positions; got {len(positions)}")
        return _floats(Q, N_WHEELS, "Q"), _floats(Y, N_WHEELS, "Y")

    def set_static(self, positions, Q, Y):
        """Static equilibrium under the wheel forces, at rest."""
        Q, Y = self._forces(positions, Q, Y)
        kz, ky = self.vertical[2] - self.contact, self.lateral[2]
        self._z = [-q / kz for q in Q]
        self._y = [f / ky for f in Y]
        self._dz, self._dy = [0.0] * N_WHEELS, [0.0] * N_WHEELS
        self._z_held = list(self._z)

    def start_coupled(self, positions, Q, Y):
        """The start of a coupled run, as FlexTrack's: with reference loads the track is put under
        them statically at the first advance that brings wheel loads and `rail.z` and `rail.y` are
        measured from there (zero until then): the wagon's equilibrium on rails at zero is then
        the coupled one, its static lateral forces (the treads' gauge-spreading Q·tan γ) included;
        without, set_static under Q, Y."""
        if self.reference.any() or self.reference_y.any():
            self._pending_start = True
        else:
            self.set_static(positions, Q, Y)

    def advance(self, t_end, positions, Q, Y):
        """From self.t to t_end (s) with the wheel forces held."""
        interval = t_end - self.t
        if not (math.isfinite(interval) and interval >= 0):
            raise ValueError(f"advance: t_end = {t_end!r} s must be finite and not before t = {self.t!r} s")
        Q, Y = self._forces(positions, Q, Y)
        if self._pending_start:
            if not any(Q):     # no wheel loads yet (fmpy's first step): wait at the reference
                self.t = t_end
                return
            self._pending_start = False
            self.set_static(positions, self.reference, self.reference_y)
            self._z_offset, self._y_offset = np.array(self._z), np.array(self._y)
        z_held, self._z_held = self._z_held, list(self._z)
        if interval > 0:
            key = round(interval, 15)
            if key not in self._propagators:
                self._propagators[key] = tuple(held_force_propagator(*dof, interval)[:2].ravel().tolist()
                                               for dof in (self.vertical, self.lateral))
            (a, b, c, d, e, f), (g, h, i, j, k, m) = self._propagators[key]
            kc = self.contact
            Fz = [kc * zh - q for q, zh in zip(Q, z_held)]   # −Q − k_c (z − z_held): k_c is in the vertical stiffness
            z, dz, y, dy = self._z, self._dz, self._y, self._dy
            self._z = [a * p + b * v + c * F for p, v, F in zip(z, dz, Fz)]
            self._dz = [d * p + e * v + f * F for p, v, F in zip(z, dz, Fz)]
            self._y = [g * p + h * v + i * F for p, v, F in zip(y, dy, Y)]
            self._dy = [j * p + k * v + m * F for p, v, F in zip(y, dy, Y)]
        self.t = t_end

    def motion(self, positions):
        """(z, dz, y, dy) of the rail at the eight wheels (m, m/s; z and y from the static state under
        the reference loads when given, else from the unloaded track)."""
        m = np.array((self._z, self._dz, self._y, self._dy))
        m[0] -= self._z_offset
        m[2] -= self._y_offset
        return m[0], m[1], m[2], m[3]
