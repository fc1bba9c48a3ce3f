"""FlatWagon as an FMI 2.0 Co-Simulation slave (pythonfmu): a thin adapter, no physics.

Variables, statuses, logging and FMU state around `flatwagon.simulator.Simulator`; the
names, units and behaviour are the contract of docs/fmu.md.

Code identity. pythonfmu finds the slave module by name in `sys.modules`, so a host that
has imported another module of the same name would silently run that code. The build
(`flatwagon build`, harness/fmu/build.py) therefore installs this script under a name unique
to the build (`flatwagon_fmu_slave_<hash>`), ships the model package as
`resources/flatwagon_model/` and records in `resources/flatwagon_build.json` the private
package name (`_flatwagon_fmu_<hash>`) it is imported under: the host's own `flatwagon`
(or another FlatWagon FMU) is never used.

Start-up. The model's numba kernels (cache=True) are compiled at build time for a generic
x86-64 CPU (flatwagon/kernels.py) and their cache shipped next to the sources in the FMU, so
no CPU compiles them again. numba accepts a cache only when the source file's stamp equals the
one recorded with it: (mtime, size) in older numba versions, whose mtimes the loader resets
(an FMU extraction gives every file a new one), its hash in newer ones. The shipped cache is
used whatever the host's NUMBA_CACHE_DIR, and from a read-only extraction through a writable
copy (_use_shipped_cache).

pythonfmu re-executes this file at every instantiation: module level stays cheap.

Statuses. pythonfmu turns any exception that escapes into fmi2Fatal (and then frees the
Python object), so every entry point here catches, logs the traceback with `self.log`
and returns a proper status. `do_step` returning False is fmi2Discard. A build with the
status bridge (binaries built by harness/fmu/build.py around pythonfmu's library) also reads
`self._status` after calls and reports fmi2Error where this adapter sets it.

Values. All Real variables live in one numpy array, `self._values` (value reference = index,
never re-bound), that the status bridge reads and writes directly (address from get_string
of VALUES_ADDRESS_VR): it answers fmi2GetReal, and fmi2SetReal of inputs, in C without
calling Python while the `ready` flag says the buffer's outputs belong to the current state;
anything else (parameters, bad value references, outputs not finite) comes here. Outputs are
published into the buffer after initialisation and set_fmu_state; a step only marks them
`stale`, and they are computed when asked for (by the bridge in C, or here), so a host that
reads every tenth step pays for a tenth of them. A step takes the inputs from the buffer
when the `inputs_set` flag is up.

Steps. While the run can go on (`_arm`: the `armed` flag) the status bridge takes doStep in C
by calling the model's compiled communication step on a table of the simulator's arrays
(`SharedStep`, whose function and table addresses come with VALUES_ADDRESS_VR); do_step here
runs only when that step was not taken (the `tried` flag: report its outcome) or when the
bridge is absent (take the same compiled step through ctypes).
"""
import importlib
import json
import math
import os
import traceback

import numpy as np
from pythonfmu import Fmi2Causality, Fmi2Initial, Fmi2Slave, Fmi2Variability, Real
from pythonfmu.default_experiment import DefaultExperiment
from pythonfmu.enums import Fmi2Status

_support = importlib.import_module(__name__ + "_support")   # slave_support.py of this build

BUILD_INFO = "flatwagon_build.json"
MODEL_DIR = "flatwagon_model"
STATUS_ADDRESS_VR = 0x7FFFFFF0   # get_string of this value reference: address of the status word
VALUES_ADDRESS_VR = 0x7FFFFFF1   # ... "values kinds flags count": the shared value buffer
LIFECYCLE_VR = 0x7FFFFFF2        # get/set_string: the bridge's note (life-cycle state, time) in FMU states
KIND_INPUT, KIND_OUTPUT, KIND_PARAMETER = 1, 2, 3   # kinds[vr] (int8), as status_bridge.c reads them
READY, INPUTS_SET, ARMED, TRIED, STALE = range(5)   # flags (int32) shared with the bridge
STATE_VERSION = 3     # serialised with the framing of slave_support.py (state_to_bytes); 3: the bridge's note
# The most internal steps (solver.step) one communication step may take: with the smallest
# solver.step (1e-6 s) and the longest solver.max_communication_step (3600 s) one doStep would
# otherwise run for about a day; 1e6 steps take about 16 s (16 us each, measured on 2 cores under load)
MAX_INTERNAL_STEPS = 1_000_000

# -- the variable contract (docs/fmu.md) ----------------------------------------------------
W, I, N = range(1, 5), range(1, 3), range(1, 5)
J = ("left", "right")  # the side as a field: track.eta_v[1].left

INPUTS = ([(f"track.curvature[{w}]", "1/m", 0.02, f"track curvature at wheelset {w} (positive: curve to the left)")
           for w in W]
          + [(f"track.superelevation[{w}]", "m", 0.25, f"superelevation (cant) at wheelset {w}") for w in W]
          + [(f"track.eta_v[{w}].{j}", "m", 0.05, f"vertical irregularity under wheel {w} {j}")
             for w in W for j in J]
          + [(f"track.eta_h[{w}].{j}", "m", 0.05, f"lateral irregularity under wheel {w} {j}")
             for w in W for j in J]
          # an external track's rail at the contact point (track.model = 1; ignored otherwise),
          # in the order of the model's 56 inputs (TrackInput.external)
          + [(f"rail.{q}[{w}].{j}", u, lim, f"{d} at the contact point of wheel {w} {j} (external track)")
             for q, u, lim, d in (("z", "m", 0.05, "rail vertical displacement (up)"),
                                  ("vz", "m/s", 50.0, "rail vertical velocity (up)"),
                                  ("y", "m", 0.05, "rail lateral displacement (left)"),
                                  ("vy", "m/s", 50.0, "rail lateral velocity (left)"))
             for w in W for j in J])
N_TRACK_IN = 24     # the inputs the internal track takes: curvature, superelevation, irregularities

OUTPUTS = ([("body.x", "m", "body longitudinal displacement in the track frame"),
            ("body.y", "m", "body lateral displacement in the track frame"),
            ("body.z", "m", "body vertical displacement in the track frame"),
            ("body.roll", "rad", "body roll angle theta"),
            ("body.pitch", "rad", "body pitch angle phi"),
            ("body.yaw", "rad", "body yaw angle psi"),
            ("body.ay", "m/s2", "lateral acceleration at the body centre of mass as an accelerometer on the body reads it"),
            ("body.az", "m/s2", "vertical acceleration at the body centre of mass as an accelerometer on the body reads it"),
            ("cargo.y", "m", "cargo lateral displacement y_g"),
            ("cargo.yaw", "rad", "cargo yaw angle psi_g")]
           + [(f"cargo.force[{n}]", "N", f"force in cargo securing element {n} (S_g{n})") for n in N]
           + [(f"bogie.yaw[{i}]", "rad", f"yaw of bogie {i} (psi_{i})") for i in I]
           + [(f"sideframe.yaw[{i}]", "rad", f"yaw of the side frames of bogie {i} (psi_f{i})") for i in I]
           + [(f"wheelset.{q}[{w}]", u, f"{d} of wheelset {w}") for w in W
              for q, u, d in (("y", "m", "lateral displacement"), ("yaw", "rad", "yaw angle"),
                              ("roll", "rad", "roll angle"))]
           + [(f"wheel.{q}[{w}].{j}", u, f"{d}, wheel {w} {j}") for w in W for j in J
              for q, u, d in (("Q", "N", "vertical wheel-rail force (positive in compression)"),
                              ("Y", "N", "lateral force of the rail on the wheel (positive to the left)"),
                              ("YQ", "1", "ratio Y/Q"))]
           + [("safety.derailment_coefficient", "1", "minimum over the wheels of the derailment stability coefficient K"),
              ("safety.max_YQ", "1", "maximum over the wheels of Y/Q toward the flange"),
              ("position.s", "m", "distance travelled")]
           + [(f"body.{q}_bogie[{i}]", "m/s2", f"{d} acceleration of the body over the pivot of bogie {i} as an "
               "accelerometer on the body reads it") for i in I for q, d in (("ay", "lateral"), ("az", "vertical"))]
           + [(f"wheelset.frame_force[{w}]", "N", f"frame force: lateral force of wheelset {w} on the bogie frame "
               "through its axle boxes (positive to the left)") for w in W]
           + [("body.ay_filtered", "m/s2", "body.ay band-limited to 0-20 Hz (two first-order low-pass stages, -3 dB at 20 Hz)"),
              ("body.az_filtered", "m/s2", "body.az band-limited to 0-20 Hz (two first-order low-pass stages, -3 dB at 20 Hz)")]
           + [(f"rail.{q}[{w}].{j}", "N", f"{d}, wheel {w} {j} (for a track model)") for q, d in
              (("Q", "vertical force of the wheel on the rail (positive downward; = wheel.Q)"),
               ("Y", "lateral force of the wheel on the rail (positive to the left; = -wheel.Y)"))
              for w in W for j in J]
           + [(f"wheelset.s[{w}]", "m", f"track position of wheelset {w} (its contact points)") for w in W])

# SI base-unit exponents of every unit used (FMI 2.0 BaseUnit attributes), and display units
UNITS = {
    "1": {}, "m": {"m": 1}, "1/m": {"m": -1}, "1/m2": {"m": -2}, "s": {"s": 1}, "kg": {"kg": 1},
    "rad": {"rad": 1}, "m/s": {"m": 1, "s": -1}, "m/s2": {"m": 1, "s": -2}, "rad/s": {"rad": 1, "s": -1},
    "N": {"kg": 1, "m": 1, "s": -2}, "N/m": {"kg": 1, "s": -2}, "N*s/m": {"kg": 1, "s": -1},
    "N*m": {"kg": 1, "m": 2, "s": -2}, "N*m/rad": {"kg": 1, "m": 2, "s": -2, "rad": -1},
    "N*m*s/rad": {"kg": 1, "m": 2, "s": -1, "rad": -1}, "kg*m2": {"kg": 1, "m": 2},
    "deg": {"rad": 1, "factor": math.pi / 180},
}
DISPLAY_UNITS = {"m/s": [("km/h", 3.6)]}     # display value = factor * value
PARAMETER_DISPLAY_UNIT = {"speed": "km/h"}

N_IN, N_OUT = len(INPUTS), len(OUTPUTS)
# 0 at initialisation whatever the inputs and parameters: the equilibrium holds the longitudinal
# coordinate at its start value (model.equilibrium), and position.s = speed * t + body.x
START_FIXED_OUTPUTS = ("body.x", "position.s")
# and so wheelset.s[w] = position.s ± ℓ ± ℓ₁ on the geometry alone: a track model that reads its
# rail at the wheelsets (FlexTrack) then closes no loop through the wagon's initial rail inputs
START_GEOMETRY_OUTPUTS = tuple(f"wheelset.s[{w}]" for w in range(1, 5))
GEOMETRY_PARAMETERS = ("wagon.half_base", "bogie.half_wheelbase")
NO_RATES = [0.0] * 16                        # irregularity rates: estimated by the Simulator
OUT_LO, OUT_HI = N_IN, N_IN + N_OUT          # value references: inputs, outputs, parameters


# life cycle of an instance
INSTANTIATED, INITIALISING, RUNNING, FAILED_INIT = range(4)


def _read_build_info(resources):
    try:
        with open(os.path.join(resources, BUILD_INFO), encoding="utf-8") as f:
            return json.load(f)
    except (OSError, TypeError, ValueError):
        return None


def _shape_problem(ref, got, where):
    """None when `got` has the structure of `ref` (same keys, list lengths, element types,
    finite numbers), else what differs. Generic, so new state arrays are checked unchanged."""
    if isinstance(ref, dict):
        if not isinstance(got, dict) or set(got) != set(ref):
            have = sorted(got) if isinstance(got, dict) else type(got).__name__
            return f"{where} has {have} instead of the keys {sorted(ref)}"
        for k in ref:
            why = _shape_problem(ref[k], got[k], f"{where}.{k}")
            if why:
                return why
        return None
    if isinstance(ref, list):
        if not isinstance(got, list) or len(got) != len(ref):
            n = len(got) if isinstance(got, list) else type(got).__name__
            return f"{where} has {n} entries instead of {len(ref)}"
        if not ref:
            return None
        kind = np.asarray(ref).dtype.kind
        try:
            arr = np.asarray(got)
        except (ValueError, TypeError):          # ragged nesting
            arr = None
        if arr is None or arr.ndim != 1 or arr.dtype.kind != kind:
            return f"{where} is not a list of {'booleans' if kind == 'b' else 'floats'}"
        if kind == "f" and not np.isfinite(arr).all():
            return f"{where}[{int(np.flatnonzero(~np.isfinite(arr))[0])}] is not finite"
        return None
    if isinstance(ref, bool) or isinstance(got, bool):
        return None if isinstance(got, bool) and isinstance(ref, bool) else f"{where} = {got!r} has the wrong type"
    if isinstance(ref, (int, float)):
        if not isinstance(got, (int, float)) or not math.isfinite(got):
            return f"{where} = {got!r} is not a finite number"
        return None
    return None if type(got) is type(ref) else f"{where} = {got!r} has the wrong type"


def _writable_cache(shipped, build):
    """A folder of this user's that holds the shipped numba cache (copied once per build), or
    `shipped` itself when no such folder can be made (numba then only reads it)."""
    import shutil
    import tempfile
    home = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    for base in (lambda: os.path.join(home, "flatwagon-fmu"),
                 lambda: os.path.join(tempfile.gettempdir(), f"flatwagon-fmu-{os.getuid()}")):
        try:
            base = base()                # gettempdir raises when no folder is writable
            dest = os.path.join(base, build)
            os.makedirs(dest, mode=0o700, exist_ok=True)
            st = os.stat(base)
            if st.st_uid != os.getuid() or st.st_mode & 0o022:
                continue                 # another user's folder: its pickles are not loaded
            for name in os.listdir(shipped):
                src, dst = os.path.join(shipped, name), os.path.join(dest, name)
                if name.endswith((".nbi", ".nbc")) and (not os.path.exists(dst)
                                                        or os.path.getsize(dst) != os.path.getsize(src)):
                    part = f"{dst}.{os.getpid()}.part"
                    shutil.copyfile(src, part)
                    os.replace(part, dst)    # atomic: processes starting at once see whole files
            return dest
        except OSError:
            continue
    return shipped


def _use_shipped_cache(pkg_dir, build):
    """numba's cache of the model's kernels, shipped in pkg_dir/__pycache__ (compiled for a
    generic x86-64, flatwagon/kernels.py), whatever the host's NUMBA_CACHE_DIR (numba would
    look there first and compile, 40-70 s) and also when the extraction is read-only (numba's
    own locator skips a folder it cannot write to): a locator put first in numba's list (once
    per process; one entry per model folder) finds the kernels of pkg_dir in pkg_dir/__pycache__
    when it is writable, else in a writable copy (_writable_cache)."""
    shipped = os.path.join(pkg_dir, "__pycache__")
    if not os.path.isdir(shipped):
        return                           # a build without the warm-up: numba compiles
    from numba.core import caching      # newer numba versions dropped the underscores
    impl = getattr(caching, "CacheImpl", None) or caching._CacheImpl
    in_tree = getattr(caching, "InTreeCacheLocator", None) or caching._InTreeCacheLocator
    locators = impl._locator_classes
    locator = next((c for c in locators if hasattr(c, "model_caches")), None)
    if locator is None:
        class ShippedCacheLocator(in_tree):
            model_caches = {}            # model folder (real path) -> the cache folder used for it

            def __init__(self, py_func, py_file, cache_path):
                super().__init__(py_func, py_file)
                self._cache_path = cache_path

            def ensure_cache_path(self):
                pass                     # shipped, or made by _writable_cache (or read-only on purpose)

            @classmethod
            def from_function(cls, py_func, py_file):
                path = cls.model_caches.get(os.path.dirname(os.path.realpath(py_file)))
                return None if path is None else cls(py_func, py_file, path)

        locator = ShippedCacheLocator
        locators.insert(0, locator)
    writable = os.access(shipped, os.W_OK)
    locator.model_caches[os.path.realpath(pkg_dir)] = shipped if writable else _writable_cache(shipped, str(build))


def _load_model(resources, info):
    """(package, simulator module) of the model shipped in `resources`, imported under the
    build's private name; reused when already imported (same name = same build)."""
    pkg = _support.import_package(resources, info, MODEL_DIR,
                                  prepare=lambda pkg_dir: _use_shipped_cache(pkg_dir, info.get("build", info["package"])))
    return pkg, importlib.import_module(info["package"] + ".simulator")


# pythonfmu executes this file again at every instantiation: what it would keep of each
# execution, and the reference it releases, are taken care of by the shared slave support
# (slave_support.py, shipped next to this file; see its docstring)
_support.keep_module_dict(globals())


class FlatWagon(Fmi2Slave, metaclass=_support.DefinedOnce):
    author = "FlatWagon"
    license = "MIT"
    description = ("44-DOF (48 with the three-piece bogie) flat wagon-cargo-track model with a shifted cargo centre of mass "
                   "(FMI 2.0 Co-Simulation)")
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=10.0, step_size=1e-3)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        _support.drop_repeated_path()      # pythonfmu's resources folder in sys.path once more
        self._status = Fmi2Status.ok          # worst status of the current call (status bridge)
        # numpy, not ctypes arrays: ctypes makes a new array type per instance when none is
        # alive, and a type is a reference cycle that only the garbage collector frees
        self._status_word = np.zeros(1, np.int32)
        self._info = _read_build_info(self.resources) or {}
        self._guid = _support.read_guid(self.resources)
        self.version = self._info.get("version")
        self._pkg = self._sim_mod = None
        self._load_error = None
        try:
            self._pkg, self._sim_mod = _load_model(self.resources, self._info)
            table = self._pkg.TABLE
            model_outputs = list(self._sim_mod.OUTPUT_NAMES)
            if sorted(model_outputs) != sorted(o[0] for o in OUTPUTS):
                raise RuntimeError(f"the model's outputs {model_outputs} are not those of the FMU")
            self._out_index = np.array([model_outputs.index(o[0]) for o in OUTPUTS])
        except Exception:
            self._load_error = traceback.format_exc()
            table = ()
        self._table = table
        self._values = np.array([0.0] * N_IN + [0.0] * N_OUT + [p.default for p in table])
        self._kinds = np.array([KIND_INPUT] * N_IN + [KIND_OUTPUT] * N_OUT + [KIND_PARAMETER] * len(table),
                               np.int8)
        self._flags = np.zeros(5, np.int32)
        self._flags[READY] = 1               # start values: nothing to compute before initialisation
        self._param_names = [p.name for p in table]
        self._is_output = (self._kinds == KIND_OUTPUT).tolist()
        self._is_input = (self._kinds == KIND_INPUT).tolist()
        self._n_vars = len(self._values)
        self._out_names = [o[0] for o in OUTPUTS]
        self._units = {}
        for vr, (name, unit, lim, desc) in enumerate(INPUTS):
            self._register(name, Fmi2Causality.input, Fmi2Variability.continuous, None, desc)
            self._units[vr] = (unit, None, -lim, lim)
        for k, (name, unit, desc) in enumerate(OUTPUTS):
            self._register(name, Fmi2Causality.output, Fmi2Variability.continuous,
                           Fmi2Initial.calculated, desc)
            self._units[OUT_LO + k] = (unit, None, None, None)
        for k, p in enumerate(table):
            desc = f"{p.description} ({p.symbol})" if p.symbol else p.description
            self._register(p.name, Fmi2Causality.parameter, Fmi2Variability.fixed, Fmi2Initial.exact, desc)
            self._units[OUT_HI + k] = (p.unit, PARAMETER_DISPLAY_UNIT.get(p.name),
                                       p.minimum if math.isfinite(p.minimum) else None,
                                       p.maximum if math.isfinite(p.maximum) else None)
        self._mode = INSTANTIATED
        self._t0 = 0.0
        self._sim = None
        self._initial = None                 # (knowns, Simulator) made in Initialization Mode
        self._stepper = None                 # the model's SharedStep while armed
        self._step_table = np.zeros(self._sim_mod.kn.TABLE_SIZE if self._sim_mod else 2, np.int64)
        self._failure = None                 # why the run cannot go on (text), or None
        self._bridge_note = ""               # the status bridge's, kept in FMU states (LIFECYCLE_VR)
        if self._load_error:
            self._failure = "the model could not be loaded from the FMU resources"
            self._error(f"{self._failure}:\n{self._load_error}")

    def _register(self, name, causality, variability, initial, description):
        getter, setter = _support.accessors(self._values, len(self.vars))
        var = Real(name, causality=causality, variability=variability, initial=initial,
                   description=description, getter=getter, setter=setter)
        self.register_variable(var, nested=False)

    # -- statuses and logging -----------------------------------------------------------
    def _begin(self):
        self._status = Fmi2Status.ok
        self._status_word[0] = 0

    def _raise_status(self, status):
        if status > self._status:
            self._status = status
            self._status_word[0] = int(status)

    def _error(self, msg, status=Fmi2Status.error):
        self._raise_status(status)
        self.log(msg, status)

    def log(self, msg, status=Fmi2Status.ok, category=None, debug=None):
        # pythonfmu hands the text to the host's logger as its printf format: escape '%'
        super().log(str(msg).replace("%", "%%"), status, category)

    def _bug(self, where):
        self._error(f"internal error in {where} (please report):\n{traceback.format_exc()}")

    # -- FMI life cycle -------------------------------------------------------------------
    def setup_experiment(self, start_time, stop_time=None, tolerance=None):
        self._begin()
        try:
            t0 = float(start_time)
            if not math.isfinite(t0):
                self._error(f"setup_experiment refused: start time {start_time!r} s is not a finite number")
                return
            self._t0 = t0
        except Exception:
            self._bug("setup_experiment")

    def enter_initialization_mode(self, *args):
        self._begin()
        if self._mode == INSTANTIATED:
            self._mode = INITIALISING
            self._flags[READY] = 0           # gets of outputs come to get_real: _initial_outputs

    def _knowns(self):
        """The inputs and parameters set so far, as bytes (what the initial outputs depend on)."""
        return self._values[:OUT_LO].tobytes() + self._values[OUT_HI:].tobytes()

    def _initial_simulator(self):
        """(the Simulator at the initial equilibrium of the inputs and parameters set so far, None)
        or (None, why it cannot be made); the last one made is reused while they are unchanged."""
        knowns = self._knowns()
        if self._initial is not None and self._initial[0] == knowns:
            return self._initial[1], None
        values = dict(zip(self._param_names, self._values[OUT_HI:].tolist()))
        try:
            params = self._pkg.Parameters(values)
        except self._pkg.ParameterError as exc:
            return None, f"invalid parameter: {exc}"
        try:
            sim = self._sim_mod.Simulator(params, self._track())
        except ValueError as exc:
            return None, f"invalid initial input: {exc}"
        except RuntimeError as exc:
            return None, f"no static equilibrium: {exc}"
        self._initial = (knowns, sim)
        return sim, None

    def _initial_outputs(self):
        """Initialization Mode: the outputs at the initial equilibrium into the buffer (FMI 2.0
        lets a host read them before exitInitializationMode; OMSimulator reads position.s)."""
        if self._load_error:
            self._error(f"outputs unavailable: {self._failure}")
            return
        sim, why = self._initial_simulator()
        if sim is None:
            self._error(f"initial outputs unavailable: {why}")
            return
        # not self._sim: the instance is not initialised (no step, no simulator in its FMU state)
        sim.publish(self._values, self._out_index, OUT_LO, self._flags)
        self._flags[READY] = 0               # the next get asks again: a known may change before it

    def exit_initialization_mode(self):
        self._begin()
        try:
            if self._load_error:
                self._error(f"initialisation refused: {self._failure}")
                self._mode = FAILED_INIT
                return
            sim, why = self._initial_simulator()
            self._initial = None
            if sim is None:
                self._init_failed(why)
                return
            self._sim = sim
            self._flags[INPUTS_SET] = 0
            self._failure = None
            self._mode = RUNNING
            self._publish_outputs()
            self._arm()
        except Exception:
            self._bug("exit_initialization_mode")
            self._init_failed("internal error (see the previous message)")

    def _init_failed(self, why):
        self._failure = f"initialisation failed: {why}"
        self._mode = FAILED_INIT
        self._error(f"{self._failure}; the FMU cannot run with these values")

    def _external(self):
        """Whether the wheels run on an external track (track.model = 1, fixed after initialisation)."""
        return self._values[OUT_HI + self._param_names.index("track.model")] == 1.0

    def _track(self):
        if self._external():
            return self._pkg.TrackInput.external(self._values[0:N_IN])
        return self._pkg.TrackInput(values=np.concatenate([self._values[0:N_TRACK_IN], NO_RATES]))

    def do_step(self, current_time, step_size):
        # The status bridge takes the step itself (the same compiled call as `take`) while
        # armed, and comes here only when that step was not taken: TRIED says so, and its
        # outcome is reported here without stepping again.
        self._begin()
        try:
            tried = bool(self._flags[TRIED])
            self._flags[TRIED] = 0
            if self._sim is None or self._failure is not None:
                why = self._failure or "do_step called before initialisation (exit_initialization_mode)"
                self._error(f"do_step at t = {current_time:.6g} s refused: {why}")
                return False
            if not tried:
                self._stepper.take(current_time, step_size)
            try:
                refused = self._stepper.outcome()
            except self._sim_mod.InputError as exc:
                self._error(f"do_step at t = {current_time:.6g} s rejected an input: {exc}; "
                            "state unchanged", Fmi2Status.discard)
                return False
            except self._sim_mod.DivergenceError as exc:
                self._publish_outputs()
                self._failure = (f"the run stopped at t = {exc.time + self._t0:.6g} s: {exc}; outputs "
                                 "hold the last good state (restore an FMU state to go on)")
                self._arm()
                self._error(f"do_step from t = {current_time:.6g} s: {self._failure}")
                return False
            if refused is not None:
                self._error(f"do_step from t = {current_time!r} s with step {step_size!r} s refused: "
                            f"{self._step_refusal(refused, current_time, step_size)}; state unchanged")
                return False
            return True
        except Exception:
            self._bug("do_step")
            return False

    def _step_refusal(self, why, current_time, step_size):
        """The text of refusal `why` (kernels.REFUSE_*, decided by the compiled step)."""
        kn = self._sim_mod.kn
        if why == kn.REFUSE_TIME:
            return f"the communication point t = {current_time!r} s is not a finite number"
        if why == kn.REFUSE_STEP:
            return f"the step h = {step_size!r} s is not a finite number >= 0"
        if why == kn.REFUSE_LONG:
            params = self._sim.model.params
            longest = params["solver.max_communication_step"]
            if longest <= self._max_step():
                return (f"the step h = {step_size!r} s is longer than solver.max_communication_step = "
                        f"{longest!r} s (split it into shorter steps, or raise that parameter before initialisation)")
            return (f"the step h = {step_size!r} s is longer than {self._max_step()!r} s, {MAX_INTERNAL_STEPS} "
                    f"internal steps of solver.step = {params['solver.step']!r} s, the most work one "
                    "communication step may take (split it into shorter steps)")
        return (f"the FMU is at t = {self._sim.t + self._t0!r} s, not at t = {current_time!r} s "
                "(restore an FMU state to go back)")

    def _arm(self):
        """Let the status bridge take the communication steps (flag ARMED) while the run can
        go on, on a SharedStep of the current simulator, start time and value buffer."""
        self._flags[ARMED] = 0
        if self._sim is None or self._failure is not None or self._mode != RUNNING:
            self._stepper = None
            return
        n_in = N_IN if self._external() else N_TRACK_IN     # the rail inputs only with an external track
        self._stepper = self._sim_mod.SharedStep(self._sim, self._values, n_in, self._out_index, OUT_LO,
                                                 self._flags, self._step_table, self._t0, self._max_step())
        self._flags[ARMED] = 1

    def _max_step(self):
        """The longest communication step (s): bounded by its length and by its work."""
        params = self._sim.model.params
        return min(params["solver.max_communication_step"], MAX_INTERNAL_STEPS * params["solver.step"])

    def terminate(self):
        self._begin()

    # -- values ---------------------------------------------------------------------------
    def _publish_outputs(self):
        """The outputs of the current state into the shared buffer; the bridge answers gets
        from it when they are all finite, else the next get comes here and says which."""
        self._sim.publish(self._values, self._out_index, OUT_LO, self._flags)

    def get_real(self, vrs):
        self._begin()
        vals = self._values
        try:
            if self._mode == INITIALISING:
                if any(map(self._is_output.__getitem__, vrs)):
                    self._initial_outputs()
                return vals[list(vrs)].tolist()
            if self._flags[STALE]:              # no bridge to compute them
                self._publish_outputs()
            if not self._flags[READY] and any(map(self._is_output.__getitem__, vrs)):
                bad = [name for name, x in zip(self._out_names, vals[OUT_LO:OUT_HI].tolist()) if not math.isfinite(x)]
                if bad:
                    self._error(f"outputs not finite at t = {self._sim.t + self._t0:.6g} s: {', '.join(bad)}")
                self._flags[READY] = 1      # said once per state
            return vals[list(vrs)].tolist()
        except Exception:
            self._bug("get_real")
            n = self._n_vars
            return [float(vals[vr]) if 0 <= vr < n else math.nan for vr in vrs]

    def set_real(self, vrs, values):
        self._begin()
        try:
            vals, is_input, n = self._values, self._is_input, self._n_vars
            for vr, x in zip(vrs, values):
                if 0 <= vr < n and is_input[vr]:
                    vals[vr] = x
                    self._flags[INPUTS_SET] = 1
                elif OUT_HI <= vr < n and self._mode in (INSTANTIATED, INITIALISING):
                    vals[vr] = x
                elif 0 <= vr < n:
                    kind = "an output" if self._is_output[vr] else "a fixed parameter after initialisation"
                    self._error(f"set_real refused: {self.vars[vr].name} is {kind}")
                else:
                    self._error(f"set_real refused: no real variable with value reference {vr}")
        except Exception:
            self._bug("set_real")

    def get_string(self, vrs):
        # the status bridge asks for the addresses of what it shares; there are no string variables
        self._begin()
        step, publish = self._sim_mod.SharedStep.addresses() if self._sim_mod else (0, 0)
        shared = {STATUS_ADDRESS_VR: str(self._status_word.ctypes.data),
                  VALUES_ADDRESS_VR: (f"{self._values.ctypes.data} {self._kinds.ctypes.data} "
                                      f"{self._flags.ctypes.data} {self._n_vars} {step} {publish} "
                                      f"{self._step_table.ctypes.data}"),
                  LIFECYCLE_VR: self._bridge_note}
        return [shared.get(vr, "") for vr in vrs]

    def _no_variables(self, what, vrs):
        self._begin()
        if len(vrs):
            self._error(f"{what} refused: the FMU has only Real variables (value references {list(vrs)})")

    def get_integer(self, vrs):
        self._no_variables("get_integer", vrs)
        return [0] * len(vrs)

    def get_boolean(self, vrs):
        self._no_variables("get_boolean", vrs)
        return [False] * len(vrs)

    def set_integer(self, vrs, values):
        self._no_variables("set_integer", vrs)

    def set_boolean(self, vrs, values):
        self._no_variables("set_boolean", vrs)

    def set_string(self, vrs, values):
        if list(vrs) == [LIFECYCLE_VR]:       # the status bridge, before it takes an FMU state
            self._bridge_note = str(values[0])
        else:
            self._no_variables("set_string", vrs)

    # -- FMU state: everything, as JSON-able data -----------------------------------------
    def _get_fmu_state(self):
        self._begin()
        try:
            if self._flags[STALE]:
                self._publish_outputs()
            sim = self._sim
            return {"flatwagon_fmu_state": STATE_VERSION, "guid": self._guid, "mode": self._mode,
                    "t0": self._t0, "values": self._values.tolist(), "inputs_set": bool(self._flags[INPUTS_SET]),
                    "failure": self._failure, "bridge": self._bridge_note,
                    "parameters": None if sim is None else sim.model.params.as_dict(),
                    "sim": None if sim is None else sim.get_state()}
        except Exception:
            self._bug("get_fmu_state")
            return {}

    def _set_fmu_state(self, state):
        self._begin()
        try:
            why, sim = self._state_problem(state)
            if why:
                self._error(f"set_fmu_state refused: {why}; the instance is unchanged")
                return
            sim_state = state["sim"]
            self._sim = sim
            if sim_state is not None:
                sim.set_state(sim_state)
            self._mode = state["mode"]
            self._t0 = float(state["t0"])
            self._values[:] = [float(x) for x in state["values"]]    # in place: the bridge holds its address
            self._flags[INPUTS_SET] = int(bool(state["inputs_set"]))
            self._failure = state["failure"]
            self._bridge_note = state["bridge"]
            if sim_state is None:            # in Initialization Mode the outputs come from get_real
                self._flags[READY] = int(self._mode != INITIALISING)
            else:
                self._publish_outputs()
            self._arm()
        except Exception:
            self._bug("set_fmu_state")

    def _state_problem(self, state):
        """(why, simulator): why `state` cannot be restored into this instance (text) or None,
        and the simulator it goes into (this instance's; a new one for a running state set
        into an instance not initialised, which the standard allows; None for a state before
        initialisation). Everything is checked before anything is used."""
        keys = ("flatwagon_fmu_state", "guid", "mode", "t0", "values", "inputs_set", "failure", "bridge",
                "parameters", "sim")
        why = _support.envelope_problem(state, "FlatWagon", "flatwagon_fmu_state", STATE_VERSION, keys, self._guid)
        if why:
            return why, None
        mode, sim_state = state["mode"], state["sim"]
        if type(mode) is not int or mode not in (INSTANTIATED, INITIALISING, RUNNING, FAILED_INIT):
            return f"mode = {mode!r} is not a life-cycle mode", None
        why = (_shape_problem(self._t0, state["t0"], "t0")
               or _shape_problem(True, state["inputs_set"], "inputs_set")
               or _shape_problem("", state["bridge"], "bridge"))
        if why:
            return why, None
        values = state["values"]
        try:
            bad = not isinstance(values, list) or np.asarray(values).dtype.kind != "f"
        except (ValueError, TypeError):
            bad = True
        if bad or len(values) != self._n_vars:
            return f"values is not a list of {self._n_vars} floats", None
        if state["failure"] is not None and not isinstance(state["failure"], str):
            return f"failure = {state['failure']!r} is neither null nor a text", None
        if sim_state is None:
            if mode == RUNNING or state["parameters"] is not None:
                return "a running state without its simulator state", None
            return None, None
        if mode != RUNNING:
            return f"a simulator state in life-cycle mode {mode}", None
        theirs = state["parameters"]
        if not isinstance(theirs, dict):
            return "the state has no parameter fingerprint", None
        sim = self._sim
        if sim is None:
            try:
                params = self._pkg.Parameters(dict(zip(self._param_names, values[OUT_HI:])))
                # as a model runs them (a profile pair's wheel radius and contact spacing): the
                # fingerprint is the model's
                own = self._pkg.contact_tables.pair_parameters(params).as_dict()
            except self._pkg.ParameterError as exc:
                return f"its parameter values are refused: {exc}", None
        else:
            own = sim.model.params.as_dict()
        differ = [k for k in sorted(set(own) | set(theirs)) if own.get(k) != theirs.get(k)]
        if differ:
            listed = ", ".join(f"{k} = {theirs.get(k)!r} (here {own.get(k)!r})" for k in differ[:5])
            more = f" and {len(differ) - 5} more" if len(differ) > 5 else ""
            return f"the state was saved with other parameters: {listed}{more}", None
        if sim is not None and values[OUT_HI:] != self._values[OUT_HI:].tolist():
            return "the parameter values in the state differ from its parameter fingerprint", None
        if sim is None:
            try:        # its state replaces the equilibrium computed here
                sim = self._sim_mod.Simulator(params)
            except RuntimeError as exc:
                return f"no simulator for its parameters ({exc})", None
        why = _shape_problem(sim.get_state(), sim_state, "sim") or self._held_input_problem(sim_state)
        return why, None if why else sim

    def _held_input_problem(self, sim_state):
        """Why the inputs a state's simulator holds are refused (as a step refuses them after
        setReal: non-finite or out of range), or None. Inputs set and not yet taken are the
        next step's to refuse, as after setReal."""
        limits = self._pkg.TrackInput.LIMITS
        for where, held in (("held", sim_state["inputs"]), ("previous", sim_state["previous_inputs"])):
            x = np.asarray(held, float)
            bad = np.flatnonzero(~(np.abs(x) <= limits[:x.size]))
            if bad.size:
                return f"its {where} {self._pkg.TrackInput.describe(int(bad[0]), float(x[bad[0]]))}"
        return None

    _fmu_state_to_bytes = staticmethod(_support.state_to_bytes)
    _fmu_state_from_bytes = staticmethod(_support.state_from_bytes)

    # -- modelDescription.xml: what pythonfmu leaves out ----------------------------------
    def to_xml(self, model_options=None):
        from xml.etree.ElementTree import Element, SubElement

        options = _support.cosimulation_options(model_options, states=True)
        root = super().to_xml(options)
        if self._load_error:
            raise RuntimeError(f"model not loadable from {self.resources}:\n{self._load_error}")

        # unit definitions, in the order of the schema: right after CoSimulation
        used = sorted({u[0] for u in self._units.values()})
        unknown = [u for u in used if u not in UNITS]
        if unknown:
            raise ValueError(f"no SI definition for unit(s) {unknown}: add them to UNITS")
        defs = Element("UnitDefinitions")
        for u in used:
            unit = SubElement(defs, "Unit", name=u)
            base = {k: (repr(x) if k == "factor" else str(x)) for k, x in UNITS[u].items()}
            SubElement(unit, "BaseUnit", base)
            for dname, factor in DISPLAY_UNITS.get(u, ()):
                SubElement(unit, "DisplayUnit", name=dname, factor=repr(factor))
        cs_pos = list(root).index(root.find("CoSimulation"))
        root.insert(cs_pos + 1, defs)

        for sv in root.find("ModelVariables"):
            vr = int(sv.get("valueReference"))
            unit, display, lo, hi = self._units[vr]
            real = sv.find("Real")
            start = real.attrib.pop("start", None)
            real.set("unit", unit)
            if display:
                real.set("displayUnit", display)
            if lo is not None:
                real.set("min", f"{lo:.16g}")
            if hi is not None:
                real.set("max", f"{hi:.16g}")
            if start is not None:
                real.set("start", start)

        # outputs: no direct feedthrough (computed from the state reached with the inputs
        # held over the step). At initialisation they follow the static equilibrium on the
        # track the inputs describe, and the parameters; START_FIXED_OUTPUTS on neither,
        # START_GEOMETRY_OUTPUTS on the geometry's parameters only. A host that builds its
        # initialisation graph from these lists (OMSimulator) then sees no loop through
        # TrackLayout, which position.s feeds, nor through FlexTrack, which wheelset.s feeds.
        structure = root.find("ModelStructure")
        outputs = structure.find("Outputs")
        for unknown_el in outputs:
            unknown_el.set("dependencies", "")
        variables = list(root.find("ModelVariables"))
        knowns = " ".join(str(k + 1) for k, sv in enumerate(variables)
                          if sv.get("causality") in ("input", "parameter"))
        geometry = " ".join(str(k + 1) for k, sv in enumerate(variables) if sv.get("name") in GEOMETRY_PARAMETERS)
        initial = SubElement(structure, "InitialUnknowns")
        for unknown_el in outputs:
            name = variables[int(unknown_el.get("index")) - 1].get("name")
            SubElement(initial, "Unknown", index=unknown_el.get("index"),
                       dependencies="" if name in START_FIXED_OUTPUTS
                       else geometry if name in START_GEOMETRY_OUTPUTS else knowns)
        return root


# pythonfmu's re-execution keeps every class bound in its namespace: leave it only this one
_support.forget_classes(locals(), globals(), "FlatWagon")
