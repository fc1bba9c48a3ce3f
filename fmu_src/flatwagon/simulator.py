"""Time integration with a small step API, outputs, and state save/restore.

    sim = Simulator(Parameters(...))      # starts at static equilibrium on straight track
    sim.set_inputs(TrackInput(...))        # held until changed
    sim.advance(t_end)                     # raises DivergenceError with what and when
    sim.outputs()                          # dict with the FMU's output names

The integrator is ROS2, a two-stage L-stable Rosenbrock (W-)method of order 2 with a fixed
step `solver.step` (the last step before t_end is shortened); see docs/solver.md for the
step-size convergence study behind the default.
"""
from __future__ import annotations

import math

import numpy as np

from . import kernels as kn
from .model import TrackInput, WagonModel
from .parameters import Parameters


class DivergenceError(RuntimeError):
    """The run left the model's domain (derailment, numerical blow-up); `time` says when (s)."""

    def __init__(self, message, time):
        super().__init__(message)
        self.time = time


class InputError(ValueError):
    """A track input refused (non-finite or beyond its limit): the message names it."""


class _StateArray:
    """A state array of the Simulator that its compiled step holds by address: assigning to
    it copies into the array (ValueError if the length differs), so the step sees it."""

    def __set_name__(self, owner, name):
        self.name, self.attr = name, "_" + name

    def __get__(self, sim, owner=None):
        return self if sim is None else getattr(sim, self.attr)

    def __set__(self, sim, value):
        now, new = getattr(sim, self.attr), np.asarray(value, float)
        if new.shape != now.shape:
            raise ValueError(f"Simulator.{self.name} takes {now.size} values, not {new.size}")
        now[:] = new


class Simulator:
    """The model stepped in time. Inputs are held in one flat array (TrackInput layout);
    outputs are computed at the end of every `advance` (no direct feedthrough)."""

    q, v, slip, filters = _StateArray(), _StateArray(), _StateArray(), _StateArray()

    def __init__(self, params: Parameters | WagonModel | None = None, track: TrackInput | None = None):
        self.model = params if isinstance(params, WagonModel) else WagonModel(params)
        # the compiled step's control array (kernels.CTL_*): solver step and reuse, outcome
        self._ctl = np.zeros(9)
        self.step = self.model.params["solver.step"]
        self.reuse = int(round(self.model.params["solver.jacobian_reuse"]))
        self._aux, self._acc_rows = output_aux(self.model)
        self._table = np.zeros(kn.TABLE_SIZE, np.int64)
        self._table_address = self._table.ctypes.data
        self._advance, self._accept = (f.ctypes for f in kn.simulator_callbacks())
        self.reset(track)

    @property
    def step(self) -> float:
        """The solver's internal step (s), solver.step."""
        return float(self._ctl[kn.CTL_STEP])

    @step.setter
    def step(self, h: float):
        self._ctl[kn.CTL_STEP] = h

    @property
    def reuse(self) -> int:
        """Steps an iteration matrix is used for, solver.jacobian_reuse."""
        return int(self._ctl[kn.CTL_REUSE])

    @reuse.setter
    def reuse(self, n: int):
        self._ctl[kn.CTL_REUSE] = n

    # -- state ----------------------------------------------------------------------------
    @property
    def t(self) -> float:
        """The model's time (s); kept in an array that a SharedStep's compiled step advances."""
        return float(self._clock[0])

    @t.setter
    def t(self, t: float):
        self._clock[0] = t

    def reset(self, track: TrackInput | None = None):
        """Time 0 at the equilibrium for `track` (default: straight, perfect track)."""
        self._clock = np.zeros(1)
        self.inputs = np.zeros(40)
        self._previous = np.zeros(40)
        self._t_inputs = np.zeros(1)
        self._given = np.zeros(kn.N_EXTERNAL_INPUTS)    # the values set_input_values was given
        self.out = np.empty(kn.N_OUTPUTS)
        self._q, self._v = np.zeros(self.model.n), np.zeros(self.model.n)
        self._slip, self._filters = np.zeros(len(self.model.friction_rows)), np.zeros(kn.N_FILTER)
        self._new_workspace()
        # the compiled calls of advance and set_input_values (no FMU value buffer: index and
        # flags unused)
        self._tabled = self.table_arrays(self._ctl, self._given, np.zeros(1, np.int64), np.zeros(5, np.int32))
        kn.fill_table(self._table, self._tabled)
        self.set_inputs(track or TrackInput())
        self._inputs_new = False     # inputs set since the last communication point
        self.q = self.model.equilibrium(self.track)
        # friction elements relaxed at the equilibrium; filters settled on it
        self.slip = self.model.friction_deformation(self.q, self.track)
        x = np.empty(3)
        kn.filter_inputs(self.q, self.v, self.inputs[0:8], self.model.mats, x)
        self.filters[2:4] = x[1]
        self._compute_outputs()

    def table_arrays(self, ctl, values, index, flags) -> tuple:
        """The arrays a table of the compiled calls names (kernels.fill_table), in their order:
        the control array `ctl` (kernels.CTL_*), this simulator's state and model, and the
        value buffer `values` with its output `index` and `flags`."""
        return (ctl, self._clock, self.q, self.v, self.inputs, self._previous, self._t_inputs, TrackInput.LIMITS,
                self.slip, self.filters, *self.model.packed, self._work, self._aux, self._acc_rows, self.out, values,
                index, flags)

    def _new_workspace(self):
        """The stepper's memory: LU of the iteration matrix, contact blocks, [steps since
        renewal, τ] (kernels.unpack_work); info[0] = −1 forces a renewal at the next step."""
        self._work = np.zeros(kn.WORK_SIZE)
        kn.unpack_work(self._work)[3][0] = -1.0

    @property
    def track(self) -> TrackInput:
        """The inputs held now (a copy)."""
        return TrackInput(values=self.inputs.copy(), rates_given=True)

    @track.setter
    def track(self, track: TrackInput):
        self.set_inputs(track)

    def set_inputs(self, track: TrackInput):
        """Inputs held from now on; InputError (a ValueError) names a non-finite or absurd one
        (and the inputs stay as they were). Without given rates, the irregularity rates are the
        backward difference from the inputs set before, over the time since then (zero at
        the first setting, kept when no time has passed)."""
        self.set_input_values(track.values if track.rates_given else track.values[:24])

    def set_input_values(self, values):
        """As set_inputs, from 24 values (curvature[4], superelevation[4], eta_v 4×2, eta_h 4×2; wheelset-major, left then right),
        40 (and eta_v_rate, eta_h_rate) in the TrackInput layout, or 56 with an external track (the 24, then
        the rail's z, vz, y, vy at the wheels: TrackInput.external)."""
        n = len(values)
        if n not in (24, 40, kn.N_EXTERNAL_INPUTS):
            raise InputError(f"set_input_values takes 24, 40 or {kn.N_EXTERNAL_INPUTS} track input values, not {n}")
        given = self._given
        given[:n] = values
        bad = self._accept(n, self._table_address)
        if bad >= 0:
            raise InputError(self._refusal(given[:n], bad))
        self._inputs_new = True

    def _refusal(self, values, bad):
        """The message for input `bad` (index in the 40-value layout, an external rail's from 40
        on: kernels.accept_inputs) of `values` refused."""
        if bad >= 40:
            value = float(values[bad - 16])
        elif bad < len(values):
            value = float(values[bad])
        else:
            value = float((values[8 + bad - 24] - self.inputs[8 + bad - 24]) / (self.t - self._t_inputs[0]))
        return TrackInput.describe(bad, value)

    def advance(self, t_end: float):
        """Integrate to t_end (s) and compute the outputs there. On divergence the state,
        inputs and outputs stay those of the last good communication point."""
        if not t_end >= self._clock[0]:
            raise ValueError(f"t_end = {t_end!r} is before the current time {self.t!r}")
        if self._advance(float(t_end), self._table_address):
            self._inputs_new = False
            return
        ctl = self._ctl
        if ctl[kn.CTL_STATUS] == kn.STATUS_UNFINISHED:
            raise RuntimeError("the compiled step raised (numba printed the error on stderr)")
        self._finish(float(ctl[kn.CTL_TIME]), int(ctl[kn.CTL_STATUS]), int(ctl[kn.CTL_DETAIL]))

    def advance_rows(self, rows, t_ends):
        """Hold each row of `rows` (40 track input values each, TrackInput layout) from the time
        reached to its entry of `t_ends` (s, increasing): set_input_values and advance per row
        in one compiled call, the outputs computed after the last row only (a staircase of
        inputs held over single solver steps costs about half as much). Raises as they would,
        with the state, inputs and outputs those of the last good row."""
        rows, t_ends = np.ascontiguousarray(rows, float), np.ascontiguousarray(t_ends, float)
        if rows.ndim != 2 or rows.shape[1] != 40 or t_ends.shape != rows.shape[:1]:
            raise InputError(f"advance_rows takes rows of 40 track input values and one end time per row, "
                             f"not {rows.shape} and {t_ends.shape}")
        if rows.shape[0] and not t_ends[0] >= self._clock[0]:
            raise ValueError(f"t_end = {t_ends[0]!r} is before the current time {self.t!r}")
        ctl = self._ctl
        ctl[kn.CTL_STATUS] = kn.STATUS_OK
        done, bad = kn.advance_rows_packed(rows, t_ends, ctl, self._clock, self.q, self.v, self.inputs, self._previous,
                                           self._t_inputs, TrackInput.LIMITS, self.slip, self.filters,
                                           *self.model.packed, self._work, self._aux, self._acc_rows, self.out)
        self._inputs_new = False
        if bad >= 0:
            self._compute_outputs()
            raise InputError(self._refusal(rows[done], bad))
        if done < rows.shape[0]:             # the kernel put the state back; the failed row's inputs go back here
            self.inputs[:] = self._previous
            self._compute_outputs()
            self._finish(float(ctl[kn.CTL_TIME]), int(ctl[kn.CTL_STATUS]), int(ctl[kn.CTL_DETAIL]))

    def publish(self, values, index, lo: int, flags):
        """The outputs of the state now, computed afresh (after SharedStep steps `out` is
        stale), into a shared value buffer, as a SharedStep's publish does."""
        self._compute_outputs()
        kn.publish(self.out, index, values, lo, flags)

    def _finish(self, t, status, detail):
        # the kernel put the state back on a failure; inputs set since the last good point go back here
        if status != kn.STATUS_OK:
            if self._inputs_new:
                self.inputs[:] = self._previous
                self._inputs_new = False
            raise DivergenceError(self._diagnose(status, detail, t), t)
        self.t = t
        self._inputs_new = False

    def _diagnose(self, status, detail, t):
        if status in (kn.STATUS_CLIMB, kn.STATUS_LIFT):
            w, j = divmod(detail, 2)
            wheel = f"wheel[{w + 1}].{('left', 'right')[j]} (wheelset {w + 1}, {('left', 'right')[j]} wheel)"
            if status == kn.STATUS_CLIMB:
                return (f"derailment at t = {t:.4f} s: {wheel} climbed beyond the flange height "
                        f"{self.model.params['wheel.flange_height']} m")
            return (f"derailment at t = {t:.4f} s: {wheel} lifted off the rail (vertical force below 0; "
                    f"the no-separation condition of the contact no longer holds)")
        what = "non-finite value" if status == kn.STATUS_NONFINITE else f"|value| > {kn.BLOWUP_LIMIT}"
        return (f"numerical divergence at t = {t:.4f} s: {what} in coordinate "
                f"{self.model.layout.coordinate_names[detail]} (step {self.step} s)")

    # state entries: name -> (attribute, dtype)
    STATE = {"q": ("q", float), "v": ("v", float), "slip": ("slip", float), "filters": ("filters", float),
             "inputs": ("inputs", float), "previous_inputs": ("_previous", float),
             "work": ("_work_state", float)}

    @property
    def _work_state(self):
        """The part of the stepper's work buffer that is state (the rest is scratch)."""
        return self._work[:kn.WORK_STATE]

    def get_state(self) -> dict:
        """Complete internal state as JSON-able data (bit-identical restore): time, coordinates
        and rates, friction slips (m or rad), body-acceleration filters, inputs and the
        stepper's memory."""
        state = {"t": self.t, "t_inputs": float(self._t_inputs[0])}
        for key, (attr, _) in self.STATE.items():
            state[key] = getattr(self, attr).tolist()
        return state

    def set_state(self, state: dict):
        """Restore a get_state; the arrays are overwritten in place (a SharedStep holds their
        addresses), ValueError if one has another length."""
        pairs = [(getattr(self, attr), np.array(state[key], dtype)) for key, (attr, dtype) in self.STATE.items()]
        for key, (now, new) in zip(self.STATE, pairs):
            if new.shape != now.shape:
                raise ValueError(f"state entry {key} has {new.size} values instead of {now.size}")
        self.t = float(state["t"])
        self._t_inputs[0] = float(state["t_inputs"])
        for now, new in pairs:
            now[:] = new
        self._inputs_new = False
        self._compute_outputs()

    def element_forces(self) -> np.ndarray:
        """Force of every linear element now (N or N·m), dry friction included, in the order of
        model.element_names."""
        return self.model.element_forces(self.q, self.v, self.track, self.slip)

    # -- outputs --------------------------------------------------------------------------
    def _compute_outputs(self):
        kn.outputs_packed(self.q, self.v, self.t, self.inputs, self.slip, self.filters, *self.model.packed,
                          self._aux, self._acc_rows, self.out)

    def output_vector(self) -> np.ndarray:
        """The outputs at the current time in the order of OUTPUT_NAMES (SI units; a copy)."""
        return self.out.copy()

    def outputs(self) -> dict[str, float]:
        """The outputs named as in docs/fmu.md (SI units)."""
        return dict(zip(OUTPUT_NAMES, self.out.tolist()))


class SharedStep:
    """An FMU's communication steps on its shared value buffer, each one compiled call that
    C makes without Python (the step callback of `addresses()`, with the table's address as
    its third argument) or Python makes through ctypes (`take`): the inputs values[0:n_in]
    taken when flags[1] is up (then lowered), and the step. The outputs are computed only
    when asked for: a step marks them stale (flags[0] = 0, flags[4] = 1), and the publish
    callback (the table's address as its argument; `publish` from Python) computes them,
    writes output index[k] into values[lo + k] and sets flags[0] = whether they are all
    finite, flags[4] = 0. The simulator's `out` is that of the last publish.
    `table` (int64, kernels.TABLE_SIZE) is the caller's, filled here; this object keeps it and
    the arrays it names alive (Simulator.reset makes new ones: then make a new SharedStep).
    `t0` (s) is the host's time of model time 0, `max_step` (s) the longest communication
    step taken. ValueError when the buffer's layout does not hold (the compiled code indexes
    it without bounds checks)."""

    def __init__(self, sim: Simulator, values, n_in: int, index, lo: int, flags, table, t0: float,
                 max_step: float):
        index = np.asarray(index)
        if not (0 < n_in <= lo and values.ndim == 1 and lo + index.size <= values.size and flags.size >= 5
                and index.size and 0 <= index.min() and index.max() < kn.N_OUTPUTS):
            raise ValueError(f"SharedStep: a value buffer of {values.size} with {n_in} inputs and outputs "
                             f"from {lo}, {index.size} output indices and {flags.size} flags do not fit")
        self.sim, self.values, self.n_in = sim, values, n_in
        self.ctl = np.array([t0, max_step, sim.step, sim.reuse, n_in, lo, kn.STATUS_OK, 0, sim.t], float)
        self._index = np.ascontiguousarray(index, np.int64)
        self._arrays = sim.table_arrays(self.ctl, values, self._index, flags)
        kn.fill_table(table, self._arrays)
        self._table = table          # held: the callbacks read it at its address
        self._table_address = table.ctypes.data
        self._step, self._publish = kn.c_callbacks()

    @staticmethod
    def addresses() -> tuple[int, int]:
        """The C addresses of the step and publish callbacks (compiled at the first call)."""
        step, publish = kn.c_callbacks()
        return step.address, publish.address

    def take(self, current_time: float, h: float):
        """The step from the host's time current_time (s) over h (s), as the C layer takes it;
        its outcome is `outcome()`."""
        self._step.ctypes(current_time, h, self._table_address)

    def publish(self):
        """The outputs of the state now into the value buffer, as the C layer computes them."""
        self._publish.ctypes(self._table_address)

    def outcome(self):
        """Of the last step: None when it was taken, else why it was refused (kernels.REFUSE_*,
        nothing changed); InputError for a refused input (nothing changed), DivergenceError as
        Simulator.advance (values untouched), RuntimeError if the compiled step did not finish."""
        status, detail, t = int(self.ctl[kn.CTL_STATUS]), int(self.ctl[kn.CTL_DETAIL]), float(self.ctl[kn.CTL_TIME])
        if status == kn.STATUS_OK:
            return None
        if status == kn.STATUS_REFUSED:
            return detail
        if status == kn.STATUS_INPUT:
            raise InputError(self.sim._refusal(self.values[0:self.n_in], detail))
        if status == kn.STATUS_UNFINISHED:
            raise RuntimeError("the compiled communication step raised (numba printed the error on stderr)")
        raise DivergenceError(self.sim._diagnose(status, detail, t), t)


OUTPUT_NAMES = (["body.x", "body.y", "body.z", "body.roll", "body.pitch", "body.yaw", "body.ay", "body.az",
                 "cargo.y", "cargo.yaw", "position.s"]
                + [f"cargo.force[{n}]" for n in range(1, 5)]
                + [f"{name}[{i}]" for i in range(1, 3) for name in ("bogie.yaw", "sideframe.yaw")]
                + [f"wheelset.{name}[{w}]" for w in range(1, 5) for name in ("y", "yaw", "roll")]
                + [f"wheel.{name}[{w}].{j}" for w in range(1, 5) for j in ("left", "right") for name in ("Q", "Y", "YQ")]
                + ["safety.derailment_coefficient", "safety.max_YQ"]
                + [f"body.{name}_bogie[{i}]" for i in range(1, 3) for name in ("ay", "az")]
                + [f"wheelset.frame_force[{w}]" for w in range(1, 5)]
                + ["body.ay_filtered", "body.az_filtered"]
                + [f"rail.{name}[{w}].{j}" for name in ("Q", "Y") for w in range(1, 5) for j in ("left", "right")]
                + [f"wheelset.s[{w}]" for w in range(1, 5)])
assert len(OUTPUT_NAMES) == kn.N_OUTPUTS


def output_aux(model: WagonModel):
    """(buffer, acc_rows): what kernels.output_vector needs besides the model's arrays, laid out
    as kernels.unpack_aux reads it."""
    p, lay = model.params, model.layout
    st = lay.body_station
    aq_row = model.speed ** 2 * st.kappa - p["gravity"] * st.cant / (2 * lay.half_rail)
    rows = ([model.element_names.index(f"securing[{n}]") for n in range(1, 5)]
            + [model.element_names.index(f"axlebox_y[{w},{j}]") for w in range(1, 5) for j in (1, 2)])
    assert len(rows) == kn.N_REPORTED
    friction = {int(r): j for j, r in enumerate(model.friction_rows)}  # element row -> friction element
    tb = math.tan(math.radians(p["wheel.flange_angle"]))
    f = p["contact.friction"]
    # accelerations needed: body lateral, vertical, pitch and yaw (the accelerometers), wheelset
    # vertical and roll (rail inertia in Q)
    acc_rows = np.array([1, 2, 4, 5] + [int(i) for w in model.widx for i in w[1:3]], np.int64)
    def padded(a):     # to N_Q columns (kernels.unpack_aux)
        return np.pad(a, ((0, 0), (0, kn.N_Q - a.shape[1])))
    buf = np.concatenate([padded(np.pad(model.Minv, ((0, kn.N_Q - model.n), (0, 0)))).ravel(), aq_row,
                          padded(model.B[rows]).ravel(), model.E[rows].ravel(),
                          (model.E @ model.c_rate)[rows].ravel(), model.k_el[rows], model.c_el[rows],
                          [float(friction.get(r, -1)) for r in rows],
                          [model.speed, p["gravity"], (tb - f) / (1 + f * tb), p["wagon.half_base"],
                           p["bogie.half_wheelbase"]],
                          np.zeros(2 * kn.N_Q + 48 + kn.N_REPORTED)])
    assert buf.size == kn.AUX_SIZE and acc_rows.size == kn.N_ACC_ROWS
    return buf, acc_rows


def derailment(Q, Y, p: Parameters):
    """(min K, max flange-ward Y/Q) of wheel forces Q, Y of shape (4, 2): see kernels.derailment."""
    tb = math.tan(math.radians(p["wheel.flange_angle"]))
    f = p["contact.friction"]
    return kn.derailment(np.ravel(Q).astype(float), np.ravel(Y).astype(float), (tb - f) / (1 + f * tb))
