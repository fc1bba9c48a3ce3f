"""TrackLayout as an FMI 2.0 Co-Simulation slave (pythonfmu): the track model of
fmu_src/flatwagon/track.py seen from the wagon, for system-level co-simulation (SSP).

Input `position.s` (m): distance travelled by the wagon centre (FlatWagon's output
`position.s`). Outputs: the wagon's 24 track inputs (`track.curvature[w]`,
`track.superelevation[w]`, `track.eta_v[w,j]`, `track.eta_h[w,j]`) at the wheelsets
s_w = run.start + position.s + x_w, x_w = (l + l1, l - l1, -l + l1, -l - l1) with
l = `wagon.half_base`, l1 = `bogie.half_wheelbase`. Direct feedthrough, no dynamic state:
an FMU state holds the variables, the parameters and the life cycle, serialised with
FlatWagon's framing (slave_support.py) and, like FlatWagon's, refused with fmi2Error and the
reason when damaged or not this FMU's.

Parameters:
- `track.scenario` (String): a FlatWagon scenario (docs/scenarios.md) as TOML text, or the
  path of a scenario file; a relative path (and a measured-track CSV named by a scenario
  given as text) is looked up in the FMU's resources/scenarios/ (the examples of
  harness/scenarios/ are packed there). Only [run] (start, distance/duration, speed, which
  fix the span of the generated irregularities) and [track] are used, exactly as
  `flatwagon run` reads them, so the same scenario gives the same profiles. The default,
  `scenario.toml`, is the scenario packed with the FMU (the SSP packs its own): a host
  need not set a string.
- `track.run_in` (m): distance over which the irregularities fade in from the leading
  wheelset's position at t = 0 (docs/scenarios.md); a scenario that states another
  `run_in` is refused.
- `wagon.half_base`, `bogie.half_wheelbase` (m): the wagon geometry (FlatWagon's defaults).

Code identity as in the FlatWagon slave: the build installs this script as
`tracklayout_fmu_slave_<hash>` and the track package as `resources/tracklayout_model/`
imported under a private name read from `resources/tracklayout_build.json`. No numba.

The status bridge answers fmi2GetReal from the value buffer while flags[READY] is up (a call
through pythonfmu costs microseconds, and hosts such as OMSimulator get one variable per call):
every change that moves the outputs lowers it, the next get computes them here and raises it.
position.s has the bridge's feedthrough kind: the bridge stores it and lowers the flag when its
value changes; a parameter or a restored state comes here (`_stale`). While flags[ARMED] is up
(initialised, no failure) the bridge takes fmi2DoStep itself (nothing to step): a
communication step costs no call into Python beyond the first get after position.s moved.

Memory as in the FlatWagon slave (slave_support.py, shipped next to this file): pythonfmu's
re-execution of this file at every instantiation gets the class of the first execution, and
nothing refers back to an instance, so fmi2FreeInstance frees it at once.
"""
import importlib
import math
import os
import traceback
import weakref

import numpy as np
from pythonfmu import Fmi2Causality, Fmi2Initial, Fmi2Slave, Fmi2Variability, Real, String
from pythonfmu.default_experiment import DefaultExperiment

_support = importlib.import_module(__name__ + "_support")   # slave_support.py of this build

BUILD_INFO = "tracklayout_build.json"
MODEL_DIR = "tracklayout_model"
SCENARIO_DIR = "scenarios"
STATUS_ADDRESS_VR = 0x7FFFFFF0
VALUES_ADDRESS_VR = 0x7FFFFFF1  # ... "values kinds flags count step publish table": the value buffer
LIFECYCLE_VR = 0x7FFFFFF2  # get/set_string: the status bridge's note (life-cycle state, time) in FMU states
DEFAULT_SCENARIO = "scenario.toml"
DEFAULT_RUN_IN = 20.0      # m, as harness/scenarios/paper_curve.toml
STATE_VERSION = 3          # 1 had no GUID and was serialised without the bridge's header; 2 no bridge note
READY, ARMED = 0, 2         # flags[READY] up: the outputs in the value buffer are those of position.s now;
                           # flags[ARMED] up: the bridge takes doStep (status_bridge.c's FLAG_ARMED)
KIND_FEEDTHROUGH = 4       # kinds[VR_S], status_bridge.c's: its set lowers flags[READY] in C
N_FLAGS = 5                # as many flags as status_bridge.c indexes (FlatWagon's READY ... STALE)
W, J = range(1, 5), ("left", "right")
OUTPUT_NAMES = ([f"track.curvature[{w}]" for w in W] + [f"track.superelevation[{w}]" for w in W]
                + [f"track.eta_v[{w}].{j}" for w in W for j in J]
                + [f"track.eta_h[{w}].{j}" for w in W for j in J])
N_OUT = len(OUTPUT_NAMES)
VR_S, VR_OUT, VR_L, VR_L1, VR_SCENARIO, VR_RUN_IN = 0, 1, 1 + N_OUT, 2 + N_OUT, 3 + N_OUT, 4 + N_OUT


def _load(resources):
    info, pkg = _support.load_package(resources, BUILD_INFO, MODEL_DIR)
    return info, pkg, importlib.import_module(info["package"] + ".scenario_file")


def _attribute(ref, name):
    # (getter, setter) of an attribute of the instance behind the weak reference `ref`
    return (lambda: getattr(ref(), name)), (lambda x: setattr(ref(), name, x))


_support.keep_module_dict(globals())     # pythonfmu's re-execution: see slave_support.py


class TrackLayout(_support.StatusAndStubs, Fmi2Slave, metaclass=_support.DefinedOnce):
    author = "FlatWagon"
    license = "MIT"
    description = ("Track layout and irregularities of a FlatWagon scenario as the 24 track inputs "
                   "of the wagon at its wheelsets (FMI 2.0 Co-Simulation)")
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=10.0, step_size=1e-3)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        _support.drop_repeated_path()      # pythonfmu's resources folder in sys.path once more
        self._status_word = np.zeros(1, np.int32)   # not ctypes: a new array type (a cycle) per instance
        self._begin()
        self._load_error = None
        self._guid = _support.read_guid(self.resources)
        defaults = (4.5, 0.925)
        try:
            self._info, self._pkg, self._sf = _load(self.resources)
            p = self._pkg.Parameters()
            defaults = (p["wagon.half_base"], p["bogie.half_wheelbase"])
            self.version = self._info.get("version")
        except Exception:
            self._load_error = traceback.format_exc()
        # never re-bound: the accessors and the status bridge hold them
        self._values = np.array([0.0] + [0.0] * N_OUT + list(defaults))
        self._kinds = np.zeros(len(self._values), np.int8)
        self._kinds[VR_S] = KIND_FEEDTHROUGH
        self._flags = np.zeros(N_FLAGS, np.int32)
        self._scenario = DEFAULT_SCENARIO
        self._run_in = DEFAULT_RUN_IN
        self._track = None          # (key, track, start, x_w) of the parsed scenario
        self._stale = True
        self._initialised = False
        self._failure = None
        self._bridge_note = ""      # the status bridge's, kept in FMU states (LIFECYCLE_VR)
        # the variables' getters and setters refer to the value buffer, or to the instance
        # through a weak reference, never to the instance itself: an instance that its
        # variables refer back to is a reference cycle, freed by the garbage collector only.
        # pythonfmu calls them from none of the methods this class answers with (every get,
        # set and FMU state call), so they are plain storage, without the checks of set_real
        ref = weakref.ref(self)
        self._reg(Real("position.s", causality=Fmi2Causality.input, variability=Fmi2Variability.continuous,
                       description="distance travelled by the wagon centre (FlatWagon's position.s)"))
        for name in OUTPUT_NAMES:
            self._reg(Real(name, causality=Fmi2Causality.output, variability=Fmi2Variability.continuous,
                           initial=Fmi2Initial.calculated, description=self._describe(name)))
        for name, desc in (("wagon.half_base", "half the distance between the bogie centres (l)"),
                           ("bogie.half_wheelbase", "half the wheelbase of a bogie (l1)")):
            self._reg(Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed,
                           initial=Fmi2Initial.exact, description=desc))
        getter, setter = _attribute(ref, "_scenario")
        self._reg(String("track.scenario", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed,
                         initial=Fmi2Initial.exact,
                         description="FlatWagon scenario: TOML text, or a scenario file (relative: in resources/scenarios)",
                         getter=getter, setter=setter), buffered=False)
        getter, setter = _attribute(ref, "_run_in")
        self._reg(Real("track.run_in", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed,
                       initial=Fmi2Initial.exact,
                       description="distance over which the irregularities fade in from the start (0: none)",
                       getter=getter, setter=setter), buffered=False)
        if self._load_error:
            self._error(f"the track model could not be loaded from the FMU resources:\n{self._load_error}")

    @staticmethod
    def _describe(name):
        q, rest = name[len("track."):].split("[")
        w, _, side = rest.partition("]")
        where = f"wheelset {w}" + (f" {side.lstrip('.')} wheel" if side else "")
        return {"curvature": "track curvature (positive: curve to the left)",
                "superelevation": "superelevation (cant)", "eta_v": "vertical irregularity",
                "eta_h": "lateral irregularity"}[q] + f" at {where}"

    def _reg(self, var, buffered=True):
        if buffered:            # value reference = index in self._values
            var.getter, var.setter = _support.accessors(self._values, len(self.vars))
        self.register_variable(var, nested=False)

    # -- values ---------------------------------------------------------------------------
    @property
    def _stale(self):
        """The outputs in the value buffer are not those of position.s now."""
        return not self._flags[READY]

    @_stale.setter
    def _stale(self, stale):
        self._flags[READY] = 0 if stale else 1

    def _set_s(self, x):
        self._values[VR_S] = float(x)
        self._stale = True

    def _set_param(self, vr, x):
        if self._initialised:
            self._error(f"set_real refused: {self.vars[vr].name} is a fixed parameter after initialisation")
            return
        if vr == VR_RUN_IN:
            self._run_in = float(x)
        else:
            self._values[vr] = float(x)
        self._stale = True

    def _set_scenario(self, text):
        if self._initialised:
            self._error("set_string refused: track.scenario is a fixed parameter after initialisation")
            return
        self._scenario = str(text)
        self._stale = True

    def _parse(self):
        key = (self._scenario, self._values[VR_L], self._values[VR_L1], self._run_in)
        if self._track is not None and self._track[0] == key:
            return self._track
        if self._load_error:
            raise RuntimeError("the track model could not be loaded (see the first message)")
        sf = self._sf
        base = os.path.join(self.resources, SCENARIO_DIR)
        text = self._scenario
        if "\n" in text or "[" in text:
            import tomllib
            try:
                data = tomllib.loads(text)
            except tomllib.TOMLDecodeError as exc:
                raise sf.ScenarioError(f"track.scenario is not valid TOML: {exc}") from None
            sc = sf.parse_scenario(data, source="track.scenario", base_dir=base)
        else:
            path = text if os.path.isabs(text) else os.path.join(base, text)
            sc = sf.load_scenario(path)
        l, l1 = float(self._values[VR_L]), float(self._values[VR_L1])
        x_w = [l + l1, l - l1, -l + l1, -l - l1]
        if not all(map(math.isfinite, x_w)) or not l > l1 > 0:
            raise ValueError(f"wagon.half_base = {l!r} m and bogie.half_wheelbase = {l1!r} m: need "
                             "wagon.half_base > bogie.half_wheelbase > 0")
        run_in = self._run_in
        if not (math.isfinite(run_in) and 0 <= run_in <= 1e4):
            raise ValueError(f"track.run_in = {run_in!r} m: allowed 0 to 10000 m")
        stated = (sc.track_info.get("irregularities") or {}).get("run_in_m", 0.0)
        if stated and stated != run_in:
            raise ValueError(f"the scenario's run_in = {stated!r} m differs from track.run_in = {run_in!r} m: "
                             "set track.run_in to the scenario's value")
        track = type(sc.track)(sc.layout, sc.irregularities, run_in=sf.run_in_window(None, sc.start, x_w, run_in))
        self._track = (key, track, sc.start, x_w)
        self._stale = True
        return self._track

    def _compute(self):
        _, track, start, x_w = self._parse()
        s = float(self._values[VR_S])
        if not math.isfinite(s):
            raise ValueError(f"position.s = {s!r} is not finite")
        self._values[VR_OUT:VR_OUT + N_OUT] = track.fmu_inputs_at(start + s, x_w)
        self._stale = False

    def get_real(self, vrs):
        self._begin()
        try:
            if self._stale and self._failure is None and any(VR_OUT <= vr < VR_OUT + N_OUT for vr in vrs):
                self._compute()
        except Exception as exc:
            self._error(f"track outputs at position.s = {float(self._values[VR_S])!r} m: {exc}")
        vals = self._values
        unknown = [vr for vr in vrs if not (0 <= vr < len(vals) or vr == VR_RUN_IN)]
        if unknown:     # the status bridge refuses them first
            self._error(f"get_real refused: no real variable with value reference {unknown[0] % 2**32}")
        return [self._run_in if vr == VR_RUN_IN else float(vals[vr]) if 0 <= vr < len(vals) else math.nan
                for vr in vrs]

    def set_real(self, vrs, values):
        self._begin()
        for vr, x in zip(vrs, values):
            if vr == VR_S:
                self._set_s(x)
            elif vr in (VR_L, VR_L1, VR_RUN_IN):
                self._set_param(vr, x)
            else:
                self._error(f"set_real refused: value reference {vr} is not an input or a real parameter")

    def get_string(self, vrs):
        self._begin()
        shared = {STATUS_ADDRESS_VR: str(self._status_word.ctypes.data), LIFECYCLE_VR: self._bridge_note,
                  VALUES_ADDRESS_VR: (f"{self._values.ctypes.data} {self._kinds.ctypes.data} "
                                      f"{self._flags.ctypes.data} {len(self._values)} 0 0 0"),
                  VR_SCENARIO: self._scenario}
        return [shared.get(vr, "") for vr in vrs]

    def set_string(self, vrs, values):
        self._begin()
        for vr, x in zip(vrs, values):
            if vr == VR_SCENARIO:
                self._set_scenario(x)
            elif vr == LIFECYCLE_VR:      # the status bridge, before it takes an FMU state
                self._bridge_note = str(x)
            else:
                self._error(f"set_string refused: no string parameter with value reference {vr}")

    # -- life cycle -----------------------------------------------------------------------
    def exit_initialization_mode(self):
        self._begin()
        try:
            self._parse()
            self._compute()
            self._initialised = True
            self._flags[ARMED] = 1
        except Exception as exc:
            self._failure = f"initialisation failed: {exc}"
            self._error(f"{self._failure}; the FMU cannot run with these values")

    def do_step(self, current_time, step_size):
        self._begin()
        if self._failure is not None or not self._initialised:
            self._error(f"do_step refused: {self._failure or 'not initialised'}")
            return False
        return True

    # -- FMU state ------------------------------------------------------------------------
    # serialised with FlatWagon's framing (slave_support.py): the status bridge of either FMU
    # refuses bytes without it; the contents say whose state it is
    _fmu_state_to_bytes = staticmethod(_support.state_to_bytes)
    _fmu_state_from_bytes = staticmethod(_support.state_from_bytes)

    def _get_fmu_state(self):
        return {"tracklayout_fmu_state": STATE_VERSION, "guid": self._guid, "values": self._values.tolist(),
                "scenario": self._scenario, "run_in": self._run_in,
                "initialised": self._initialised, "failure": self._failure, "bridge": self._bridge_note}

    def _set_fmu_state(self, state):
        self._begin()
        why = self._state_problem(state)
        if why is None and state["initialised"]:
            # the state's parameters replace this instance's: its scenario must load here
            before = self._get_fmu_state()
            self._restore(state)
            try:
                self._parse()
            except Exception as exc:
                self._restore(before)
                why = f"its track.scenario cannot be used here ({exc})"
        elif why is None:
            self._restore(state)
        if why:
            self._error(f"set_fmu_state refused: {why}; the instance is unchanged")

    def _restore(self, state):
        self._values[:] = state["values"]      # in place: the accessors and the bridge hold it
        self._scenario = state["scenario"]
        self._run_in = state["run_in"]
        self._initialised = state["initialised"]
        self._failure = state["failure"]
        self._bridge_note = state["bridge"]
        self._flags[ARMED] = 1 if self._initialised and self._failure is None else 0
        self._stale = True

    def _state_problem(self, state):
        """Why `state` cannot be restored into this instance (text), or None: everything is
        checked before anything is used."""
        why = _support.envelope_problem(state, "TrackLayout", "tracklayout_fmu_state", STATE_VERSION,
                                        self._get_fmu_state(), self._guid)
        if why:
            return why
        values = state["values"]
        if not (isinstance(values, list) and len(values) == len(self._values)
                and all(type(x) is float for x in values)):
            return f"values is not a list of {len(self._values)} floats"
        for key, kinds in (("scenario", (str,)), ("run_in", (float,)), ("initialised", (bool,)),
                           ("failure", (str, type(None))), ("bridge", (str,))):
            if type(state[key]) not in kinds:
                return f"{key} = {state[key]!r} has the wrong type"
        return None

    def to_xml(self, model_options=None):
        options = _support.cosimulation_options(model_options, states=True)
        if self._load_error:
            raise RuntimeError(f"track model not loadable from {self.resources}:\n{self._load_error}")
        return super().to_xml(options)


# pythonfmu's re-execution keeps every class bound in its namespace: leave it only this one
_support.forget_classes(locals(), globals(), "TrackLayout")
