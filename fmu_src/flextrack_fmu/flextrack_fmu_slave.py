"""FlexTrack as an FMI 2.0 Co-Simulation slave (pythonfmu): the rails on discrete supports of
fmu_src/flatwagon/flextrack.py (docs/flextrack.md), a track for the wagon to be coupled to.

Inputs (w = 1..4 wheelsets from the front, side left/right):
- `wheelset.s[w]` (m): track position of wheelset w (of its two contact points);
- `rail.Q[w].left|right` (N): vertical force of the wheel on the rail, positive downward (the
  wheel load, FlatWagon's `wheel.Q`);
- `rail.Y[w].left|right` (N): lateral force of the wheel on the rail, positive to the left
  (minus FlatWagon's `wheel.Y`, which is the rail's force on the wheel).
Outputs: the rail at the contact point, from the unloaded track: `rail.z[w].side` (m, up),
`rail.vz[w].side` (m/s), `rail.y[w].side` (m, left), `rail.vy[w].side` (m/s).
Parameters: FlexTrack's table (`pad.stiffness_z`, `segment.length`, `solver.step`, ...).

Feedthrough: the outputs depend directly on `wheelset.s[w]` (where the rail is read), not on
the forces: a force acts on the rail's state only through the step that holds it. At
initialisation the track is put in static equilibrium under the forces given then; with
`reference.Q[w].side` given, under those loads at the first step instead, `rail.z` measured
from there (FlexTrack.start_coupled). No FMU state (canGetAndSetFMUstate false). The first instance in a process compiles the numba kernels
into resources/flextrack_model/__pycache__ (tens of seconds; later instances reuse them).

Code identity and memory as in the TrackLayout slave: the build installs this script as
`flextrack_fmu_slave_<hash>` and the model (flextrack.py, kernels.py, parameters.py) as
`resources/flextrack_model/`, imported under a private name read from
`resources/flextrack_build.json`.
"""
import importlib
import math
import traceback

import numpy as np
from pythonfmu import Fmi2Causality, Fmi2Initial, Fmi2Slave, Fmi2Variability, Real
from pythonfmu.default_experiment import DefaultExperiment

_support = importlib.import_module(__name__ + "_support")   # slave_support.py of this build

BUILD_INFO = "flextrack_build.json"
MODEL_DIR = "flextrack_model"
STATUS_ADDRESS_VR = 0x7FFFFFF0
LIFECYCLE_VR = 0x7FFFFFF2   # the status bridge's note (set_string); kept, though there are no FMU states
W, J = range(1, 5), ("left", "right")
WHEELS = [f"[{w}].{j}" for w in W for j in J]           # wheel order 2(w-1) + j, as the model's
INPUT_NAMES = [f"wheelset.s[{w}]" for w in W] + [f"rail.Q{x}" for x in WHEELS] + [f"rail.Y{x}" for x in WHEELS]
OUTPUT_NAMES = [f"rail.{q}{x}" for q in ("z", "vz", "y", "vy") for x in WHEELS]
N_IN, N_OUT = len(INPUT_NAMES), len(OUTPUT_NAMES)
VR_S, VR_Q, VR_Y, VR_OUT, VR_PAR = 0, 4, 12, N_IN, N_IN + N_OUT


_support.keep_module_dict(globals())     # pythonfmu's re-execution: see slave_support.py


class FlexTrack(_support.StatusAndStubs, Fmi2Slave, metaclass=_support.DefinedOnce):
    author = "FlatWagon"
    license = "MIT"
    description = ("Two R65 rails on discrete pad-sleeper-ballast supports (Euler-Bernoulli beams, "
                   "Newmark): wheel forces in, rail motion at the contact points out (FMI 2.0 Co-Simulation)")
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=10.0, step_size=1e-3)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        _support.drop_repeated_path()
        self._status_word = np.zeros(1, np.int32)
        self._begin()
        self._load_error = None
        table = ()
        try:
            self._info, self._pkg = _support.load_package(self.resources, BUILD_INFO, MODEL_DIR)
            table = self._pkg.TABLE
            self.version = self._info.get("version")
        except Exception:
            self._load_error = traceback.format_exc()
        self._table = table
        self._values = [0.0] * (N_IN + N_OUT) + [p.default for p in table]   # never re-bound
        self._track = None
        self._stale = True
        self._failure = None
        self._bridge_note = ""
        for name in INPUT_NAMES:
            self._reg(Real(name, causality=Fmi2Causality.input, variability=Fmi2Variability.continuous,
                           start=0.0, description=self._describe(name)))
        for name in OUTPUT_NAMES:
            self._reg(Real(name, causality=Fmi2Causality.output, variability=Fmi2Variability.continuous,
                           initial=Fmi2Initial.calculated, description=self._describe(name)))
        for p in table:
            self._reg(Real(p.name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed,
                           initial=Fmi2Initial.exact, description=f"{p.description} [{p.range_text()}]"))
        if self._load_error:
            self._error(f"the track model could not be loaded from the FMU resources:\n{self._load_error}")

    @staticmethod
    def _describe(name):
        if name.startswith("wheelset.s"):
            return "track position of the wheelset (its contact points)"
        q, rest = name.split("[")
        w, _, side = rest.partition("].")
        what = {"rail.Q": "vertical force of the wheel on the rail (positive downward)",
                "rail.Y": "lateral force of the wheel on the rail (positive to the left)",
                "rail.z": "rail vertical displacement at the contact point (up)",
                "rail.vz": "rail vertical velocity at the contact point (up)",
                "rail.y": "rail lateral displacement at the contact point (left)",
                "rail.vy": "rail lateral velocity at the contact point (left)"}[q]
        return f"{what}, wheelset {w} {side} wheel"

    def _reg(self, var):
        var.getter, var.setter = _support.accessors(self._values, len(self.vars))
        self.register_variable(var, nested=False)

    # -- values ---------------------------------------------------------------------------
    def _inputs(self):
        v = self._values
        return (np.array(v[VR_S:VR_S + 4]), np.array(v[VR_Q:VR_Q + 8]), np.array(v[VR_Y:VR_Y + 8]))

    def _compute(self):
        positions, _, _ = self._inputs()
        z, dz, y, dy = self._track.motion(positions)
        self._values[VR_OUT:VR_OUT + N_OUT] = [float(x) for x in np.concatenate((z, dz, y, dy))]
        self._stale = False

    def get_real(self, vrs):
        self._begin()
        try:
            if (self._stale and self._track is not None and self._failure is None
                    and any(VR_OUT <= vr < VR_OUT + N_OUT for vr in vrs)):
                self._compute()
        except Exception as exc:
            self._error(f"rail motion at wheelset.s = {self._values[VR_S:VR_S + 4]} m: {exc}")
        vals = self._values
        unknown = [vr for vr in vrs if not 0 <= vr < len(vals)]
        if unknown:
            self._error(f"get_real refused: no real variable with value reference {unknown[0] % 2**32}")
        return [vals[vr] if 0 <= vr < len(vals) else math.nan for vr in vrs]

    def set_real(self, vrs, values):
        self._begin()
        for vr, x in zip(vrs, values):
            if 0 <= vr < N_IN:
                self._values[vr] = float(x)
                self._stale = True
            elif VR_PAR <= vr < len(self._values):
                if self._track is not None:
                    self._error(f"set_real refused: {self.vars[vr].name} is a fixed parameter after initialisation")
                else:
                    self._values[vr] = float(x)
            else:
                self._error(f"set_real refused: value reference {vr} is not an input or a real parameter")

    def get_string(self, vrs):
        self._begin()
        shared = {STATUS_ADDRESS_VR: str(self._status_word.ctypes.data), LIFECYCLE_VR: self._bridge_note}
        return [shared.get(vr, "") for vr in vrs]

    def set_string(self, vrs, values):
        self._begin()
        for vr, x in zip(vrs, values):
            if vr == LIFECYCLE_VR:
                self._bridge_note = str(x)
            else:
                self._error(f"set_string refused: no string variable with value reference {vr}")

    # -- life cycle -----------------------------------------------------------------------
    def exit_initialization_mode(self):
        self._begin()
        try:
            if self._load_error:
                raise RuntimeError("the track model could not be loaded (see the first message)")
            params = {p.name: self._values[VR_PAR + k] for k, p in enumerate(self._table)}
            track = self._pkg.FlexTrack(params)
            track.start_coupled(*self._inputs())
            self._track = track
            self._compute()
        except Exception as exc:
            self._failure = f"initialisation failed: {exc}"
            self._error(f"{self._failure}; the FMU cannot run with these values")

    def do_step(self, current_time, step_size):
        self._begin()
        if self._failure is not None or self._track is None:
            self._error(f"do_step refused: {self._failure or 'not initialised'}")
            return False
        try:
            if not abs(current_time - self._track.t) <= 1e-9 * max(1.0, abs(current_time)):
                raise ValueError(f"the host's time {current_time!r} s is not the FMU's {self._track.t!r} s")
            self._track.advance(current_time + step_size, *self._inputs())
            self._stale = True
        except Exception as exc:
            self._failure = f"step from t = {current_time!r} s by {step_size!r} s failed: {exc}"
            self._error(self._failure)
            return False
        return True

    def to_xml(self, model_options=None):
        options = _support.cosimulation_options(model_options, states=False)
        if self._load_error:
            raise RuntimeError(f"track model not loadable from {self.resources}:\n{self._load_error}")
        return super().to_xml(options)


# pythonfmu's re-execution keeps every class bound in its namespace: leave it only this one
_support.forget_classes(locals(), globals(), "FlexTrack")
