"""The wagon on a track model of its own: a fixed-step co-simulation on the step APIs.

    result = coupled_run(params, track, LumpedTrack(), duration, communication_step=2e-4)

`params` with track.model = 1 (the wagon's external track); `track` the layout and the
irregularities (flatwagon.track.Track, as for scenario.run); the track model has FlexTrack's
step API (set_static, advance, motion: flextrack.FlexTrack, lumpedtrack.LumpedTrack).

The exchange is what an FMI master does with FlatWagon.fmu and a track FMU (docs/ssp.md):
at every communication point t_k the wagon's outputs (computed at the end of its last step,
with the inputs it held over it: no direct feedthrough) give the wheelsets' positions and the
forces on the rails; the track model gives the rail's motion at those positions from its
state; each takes the other's values, held over [t_k, t_k + H], and both step (a Jacobi
scheme with zero-order hold: first order in H). There is no algebraic loop: neither side's
outputs depend directly on the inputs it takes from the other.

Start: the coupled static equilibrium, by fixed-point iteration between the wagon's
equilibrium on the rail displaced as the track model says and the track's static deflection
under the wagon's wheel forces (the wheel loads change little with the rail's deflection:
a few iterations to 1e-12 of the weight).
"""
from __future__ import annotations

import numpy as np

from .kernels import N_EXTERNAL_INPUTS
from .model import TrackInput
from .parameters import Parameters
from .scenario import RunResult
from .simulator import OUTPUT_NAMES, DivergenceError, Simulator

_S = np.array([OUTPUT_NAMES.index(f"wheelset.s[{w}]") for w in range(1, 5)])
_WHEELS = [f"[{w}].{j}" for w in range(1, 5) for j in ("left", "right")]
_Q = np.array([OUTPUT_NAMES.index(f"rail.Q{x}") for x in _WHEELS])
_Y = np.array([OUTPUT_NAMES.index(f"rail.Y{x}") for x in _WHEELS])


class CoupledWagon:
    """The wagon (track.model = 1) and a track model, exchanging at communication points."""

    def __init__(self, params: Parameters, track, track_model, tol: float = 1e-12, max_iter: int = 50):
        if params["track.model"] != 1.0:
            raise ValueError(f"a coupled run needs the wagon's external track: track.model = 1, not {params['track.model']!r}")
        self.track, self.track_model = track, track_model
        self.sim = sim = Simulator(params)
        self.weight = sim.model.total_mass() * params["gravity"]
        self.rail = np.zeros(32)        # z, vz, y, vy at the eight wheels
        for _ in range(max_iter):
            Q = sim.out[_Q].copy()
            track_model.set_static(sim.out[_S], Q, sim.out[_Y])
            self.rail = np.concatenate(track_model.motion(sim.out[_S]))
            sim.reset(TrackInput.external(self._inputs()))
            if np.max(np.abs(sim.out[_Q] - Q)) <= tol * self.weight:
                return
        raise RuntimeError(f"no coupled static equilibrium after {max_iter} iterations: the wheel loads still "
                           f"change by {np.max(np.abs(sim.out[_Q] - Q)):.3g} N")

    def _inputs(self):
        model = self.sim.model
        s_centre = model.speed * self.sim.t + self.sim.q[0]
        base = self.track.inputs(s_centre, model.layout.wheelset_x, model.speed).values[:24]
        return np.concatenate([base, self.rail])

    def step(self, H: float):
        """One communication step of H (s): exchange at the current point, then both advance."""
        out = self.sim.out
        positions, Q, Y = out[_S].copy(), out[_Q].copy(), out[_Y].copy()
        self.rail = np.concatenate(self.track_model.motion(positions))
        values = self._inputs()
        assert values.size == N_EXTERNAL_INPUTS
        self.sim.set_input_values(values)
        t_next = self.sim.t + H
        self.track_model.advance(t_next, positions, Q, Y)
        self.sim.advance(t_next)


def coupled_run(params: Parameters, track, track_model, duration: float, communication_step: float = 2e-4,
                output_interval: float = 0.01) -> RunResult:
    """Simulate `duration` s of the coupled system; outputs of the wagon every output interval,
    with the track model's rail motion at the wheels as `rail.z[w].side` ... (m, m/s)."""
    if not 0 < communication_step <= output_interval:
        raise ValueError(f"communication step {communication_step!r} s must be in (0, output interval "
                         f"{output_interval!r} s]")
    coupled = CoupledWagon(params, track, track_model)
    rail_names = [f"rail.{q}{x}" for q in ("z", "vz", "y", "vy") for x in _WHEELS]
    per_output = max(1, int(round(output_interval / communication_step)))
    n_steps = int(round(duration / communication_step))

    def sample():
        return {**coupled.sim.outputs(), **dict(zip(rail_names, coupled.rail.tolist()))}

    times, rows, error = [0.0], [sample()], None
    for n in range(1, n_steps + 1):
        try:
            coupled.step(n * communication_step - coupled.sim.t)
        except DivergenceError as exc:
            error = str(exc)
            break
        if n % per_output == 0 or n == n_steps:
            times.append(coupled.sim.t)
            rows.append(sample())
    return RunResult(np.array(times), {k: np.array([r[k] for r in rows]) for k in rows[0]}, error)
