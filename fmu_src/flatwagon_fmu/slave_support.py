"""What the FMU slaves (FlatWagon, TrackLayout, FlexTrack, LumpedTrack) do about pythonfmu's instantiation, so that
an instance cycle (instantiate ... fmi2FreeInstance) leaves nothing behind.

The build (harness/fmu/build.py) ships this file next to each slave as `<slave module>_support.py`
(a name unique to the build, like the slave's); a slave imports it at module level with
`importlib.import_module(__name__ + "_support")` (pythonfmu has put resources/ on sys.path)
and uses it as follows:

    _support.keep_module_dict(globals())                 # every execution of the file
    class Slave(Fmi2Slave, metaclass=_support.DefinedOnce): ...
        def __init__(self, **kwargs):
            super().__init__(**kwargs)
            _support.drop_repeated_path()
            getter, setter = _support.accessors(self._values, vr)   # per variable
    _support.forget_classes(locals(), globals(), "Slave")  # last line of the file

What pythonfmu (0.7) does at every instantiation, and the answer here:
* it executes the slave file again, in a fresh namespace whose globals are the module's
  dict, and keeps a reference to every class bound in that namespace for good: a new slave
  class per instance (~50 KiB with its functions and code: `DefinedOnce` hands back the
  first one) and the classes the file imports (~5 KiB of names: `forget_classes`);
* it releases a reference to the module's dict that it never took (PyModule_GetDict's is
  borrowed); the leaked classes used to hold enough references to hide that: take the one
  it will release (`keep_module_dict`), or the dict is freed under the module;
* it puts the resources folder in front of sys.path again (`drop_repeated_path`).
And a variable's getter and setter must not refer to the instance (`accessors`): an instance
that its variables refer back to is a reference cycle, left to the garbage collector when the
host frees it (dead instances pile up between collections and fragment the heap). Both slaves
answer every get, set and FMU state call themselves; the accessors are there so that
pythonfmu does not install its own, which close over the instance.

Both slaves also serialise their FMU states here (`state_to_bytes`, `state_from_bytes`): the
status bridge refuses, before Python sees them, bytes that do not carry this framing
(status_bridge.c, STATE_MAGIC), and `read_guid` gives the GUID a state carries so that a
state of the other FMU (or another build) is refused by its contents.
"""
import ctypes
import importlib.util
import json
import math
import os
import re
import sys
import traceback
import zlib

import numpy as np
from pythonfmu import Fmi2Causality, Fmi2Initial, Fmi2Slave, Fmi2Variability, Real
from pythonfmu.enums import Fmi2Status


def accessors(values, vr):
    """(getter, setter) of entry `vr` of the value buffer `values`: closures over the buffer,
    not over the instance."""
    return (lambda: float(values[vr])), (lambda x: values.__setitem__(vr, float(x)))


class DefinedOnce(type(Fmi2Slave)):
    """Metaclass of a slave class: the class statement executed again (pythonfmu's
    re-execution of the file) hands back the class of the first execution, the import."""

    def __new__(mcs, name, bases, namespace, **kwargs):
        module = sys.modules.get(namespace.get("__module__"))   # its dict: the re-execution's globals
        cls = getattr(module, name, None)
        if isinstance(cls, mcs) and cls.__module__ == namespace.get("__module__"):
            if "__classcell__" in namespace:          # the new body's super() then means cls
                namespace["__classcell__"].cell_contents = cls
            return cls
        return super().__new__(mcs, name, bases, namespace, **kwargs)


def keep_module_dict(module_globals):
    """The reference to the module's dict that pythonfmu releases after this execution."""
    ctypes.pythonapi.Py_IncRef(ctypes.py_object(module_globals))


def drop_repeated_path():
    """Drop the resources folder that pythonfmu has put in front of sys.path once more."""
    if sys.path and sys.path.count(sys.path[0]) > 1:
        del sys.path[0]


def forget_classes(namespace, module_globals, keep):
    """In pythonfmu's re-execution (a namespace of its own), unbind every class name but the
    slave's, so that pythonfmu keeps none of them."""
    if namespace is not module_globals:
        for name in [n for n, v in namespace.items() if isinstance(v, type) and n != keep]:
            del namespace[name]


# serialised FMU state: this header line, then the state as JSON; the status bridge checks
# magic, length and CRC-32 before the bytes reach Python (status_bridge.c, STATE_MAGIC)
STATE_HEADER = re.compile(rb"FLATWAGON-STATE ([0-9a-f]{8}) ([0-9]{1,12})\n")


def state_to_bytes(state):
    body = json.dumps(state).encode("utf-8")
    return b"FLATWAGON-STATE %08x %d\n" % (zlib.crc32(body), len(body)) + body


def state_from_bytes(data):
    """The state in `data`, or {"refused": why}. Never raises (pythonfmu would make that
    fmi2Fatal and drop the instance): what is wrong travels to the slave's _set_fmu_state,
    which refuses the state with it."""
    m = STATE_HEADER.match(data)
    if not m:
        return {"refused": "the bytes are not a serialised FlatWagon/TrackLayout FMU state (no header)"}
    body = data[m.end():]
    if len(body) != int(m.group(2)) or zlib.crc32(body) != int(m.group(1), 16):
        return {"refused": "the serialised FMU state is damaged (its length or CRC-32 does not match)"}
    try:
        return json.loads(body.decode("utf-8"))
    except Exception as exc:
        return {"refused": f"the serialised FMU state is not readable ({type(exc).__name__})"}


def envelope_problem(state, fmu, version_key, version, keys, guid):
    """Why `state` is not a state of the `fmu` kind in format `version` (under `version_key`),
    with exactly `keys`, of the FMU with `guid` (text), or None: the checks both slaves make
    before they look at their own contents."""
    if not isinstance(state, dict):
        return f"not a {fmu} FMU state"
    if "refused" in state:                           # from state_from_bytes
        return str(state["refused"])
    found = state.get(version_key)
    if found != version:
        return f"not a {fmu} FMU state of format {version} (format {found!r})"
    if set(state) != set(keys):
        return f"the state has the keys {sorted(state)} instead of {sorted(keys)}"
    if state["guid"] != guid:
        return f"a state of another FMU (GUID {state['guid']!r}; this FMU's is {guid!r})"
    return None


def read_guid(resources):
    """The GUID of the FMU (FMU states carry it): from the copy of modelDescription.xml in
    `resources` (the build ships one; fmpy's simulate_fmu extracts only resources/ and
    binaries/), else the one next to it; None when neither is readable."""
    for path in (os.path.join(str(resources), "modelDescription.xml"),
                 os.path.join(os.path.dirname(os.path.normpath(str(resources))), "modelDescription.xml")):
        try:
            with open(path, "rb") as f:
                m = re.search(rb'\sguid="([^"]*)"', f.read(4096))
        except (OSError, TypeError):
            continue
        return m.group(1).decode("utf-8", "replace") if m else None
    return None


def cosimulation_options(model_options, states: bool) -> dict:
    """The Co-Simulation capability flags of a slave's modelDescription, the build's
    `model_options` on top; `states`: the slave gets, sets and serialises its FMU state."""
    options = {"canHandleVariableCommunicationStepSize": True, "canGetAndSetFMUstate": states,
               "canSerializeFMUstate": states, "canInterpolateInputs": False,
               "canBeInstantiatedOnlyOncePerProcess": False, "needsExecutionTool": True}
    options.update(model_options or {})
    return options


def load_package(resources, build_info, model_dir):
    """(the build's info from resources/<build_info>, its private model package: import_package)."""
    with open(os.path.join(resources, build_info), encoding="utf-8") as f:
        info = json.load(f)
    return info, import_package(resources, info, model_dir)


def import_package(resources, info, model_dir, prepare=None):
    """The package resources/<model_dir>/ imported under the build's private name
    info["package"], once per process (same name = same build). The sources get the build's
    recorded mtimes (info["stamps"]) first, which numba's cache index keys on, and
    `prepare(package folder)` runs before the import (FlatWagon: where numba finds its cache)."""
    name = info["package"]
    pkg = sys.modules.get(name)
    if pkg is None:
        pkg_dir = os.path.join(resources, model_dir)
        for fname, stamp in info.get("stamps", {}).items():
            path = os.path.join(pkg_dir, fname)
            try:
                if os.stat(path).st_mtime != stamp:
                    os.utime(path, (stamp, stamp))
            except OSError:
                pass                     # read-only extraction: numba of this version hashes the sources
        if prepare is not None:
            prepare(pkg_dir)
        spec = importlib.util.spec_from_file_location(name, os.path.join(pkg_dir, "__init__.py"),
                                                      submodule_search_locations=[pkg_dir])
        pkg = importlib.util.module_from_spec(spec)
        sys.modules[name] = pkg
        try:
            spec.loader.exec_module(pkg)
        except BaseException:
            sys.modules.pop(name, None)
            raise
    return pkg


class StatusAndStubs:
    """Mixin of a slave (before Fmi2Slave in its bases) with a call's status (`_begin`, `_error`:
    the worst status of the call, also in `_status_word` for the status bridge), messages passed
    to the host verbatim (`log`), and the calls of a slave without Integer and Boolean variables."""

    def _begin(self):
        self._status = Fmi2Status.ok
        self._status_word[0] = 0

    def _error(self, msg, status=Fmi2Status.error):
        if status > self._status:
            self._status = status
            self._status_word[0] = int(status)
        self.log(msg, status)

    def log(self, msg, status=Fmi2Status.ok, category=None, debug=None):
        super().log(str(msg).replace("%", "%%"), status, category)

    def get_integer(self, vrs):
        return [0] * len(vrs)

    def get_boolean(self, vrs):
        return [False] * len(vrs)

    def set_integer(self, vrs, values):
        pass

    def set_boolean(self, vrs, values):
        pass

    def enter_initialization_mode(self, *args):
        self._begin()

    def terminate(self):
        self._begin()

# -- a track model's slave (FlexTrack, LumpedTrack): wheel forces in, rail motion out -------------
TRACK_STATUS_ADDRESS_VR = 0x7FFFFFF0
TRACK_VALUES_ADDRESS_VR = 0x7FFFFFF1  # "values kinds flags count 0 0 0": the value buffer the status bridge answers from
TRACK_LIFECYCLE_VR = 0x7FFFFFF2   # the status bridge's note (set_string); kept, though there are no FMU states
KIND_INPUT, FLAG_READY, N_FLAGS = 1, 0, 5      # as status_bridge.c's KIND_INPUT, FLAG_READY and its flags
W, J = range(1, 5), ("left", "right")
WHEELS = [f"[{w}].{j}" for w in W for j in J]           # wheel order 2(w-1) + j, as the models'
INPUT_NAMES = [f"wheelset.s[{w}]" for w in W] + [f"rail.Q{x}" for x in WHEELS] + [f"rail.Y{x}" for x in WHEELS]
OUTPUT_NAMES = [f"rail.{q}{x}" for q in ("z", "vz", "y", "vy") for x in WHEELS]
N_IN, N_OUT = len(INPUT_NAMES), len(OUTPUT_NAMES)
VR_S, VR_Q, VR_Y, VR_OUT, VR_PAR = 0, 4, 12, N_IN, N_IN + N_OUT


class RailTrack(StatusAndStubs):
    """Mixin of a track model's slave (before Fmi2Slave in its bases): the variables and the life
    cycle of a model with FlexTrack's step API (start_coupled, advance, motion) and a parameter
    TABLE, the class `model_class` of the private package resources/<model_dir>/ named in
    resources/<build_info>. Inputs `wheelset.s[w]`, `rail.Q[w].side`, `rail.Y[w].side`, outputs
    `rail.z|vz|y|vy[w].side`, the table's parameters (fixed). No FMU states.

    The status bridge answers fmi2GetReal from the value buffer while flags[READY] is up (a host
    such as OMSimulator gets, and records, one variable per call: through Python each costs
    microseconds), and takes fmi2SetReal of the forces (kind input: they act on the outputs
    only through the next step, which reads them from the buffer) and, when no output depends
    on them (`positions_feed_through` false: LumpedTrack), of the positions too; any other set
    comes here and lowers the flag, as a step does; the next get computes the outputs here."""
    build_info = model_dir = model_class = None     # set by the slave class
    positions_feed_through = True                   # the outputs depend directly on wheelset.s

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        drop_repeated_path()
        self._status_word = np.zeros(1, np.int32)
        self._begin()
        self._load_error = None
        table = ()
        try:
            self._info, self._pkg = load_package(self.resources, self.build_info, self.model_dir)
            table = self._pkg.TABLE
            self.version = self._info.get("version")
        except Exception:
            self._load_error = traceback.format_exc()
        self._table = table
        # never re-bound: the accessors and the status bridge hold them
        self._values = np.array([0.0] * (N_IN + N_OUT) + [p.default for p in table])
        self._kinds = np.zeros(len(self._values), np.int8)
        self._kinds[VR_Q:VR_Y + 8] = KIND_INPUT
        if not self.positions_feed_through:
            self._kinds[VR_S:VR_S + 4] = KIND_INPUT
        self._flags = np.zeros(N_FLAGS, np.int32)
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
        var.getter, var.setter = accessors(self._values, len(self.vars))
        self.register_variable(var, nested=False)

    @property
    def _stale(self):
        """The outputs in the value buffer are not those of the state and positions now."""
        return not self._flags[FLAG_READY]

    @_stale.setter
    def _stale(self, stale):
        self._flags[FLAG_READY] = 0 if stale else 1

    # -- values ---------------------------------------------------------------------------
    def _inputs(self):
        v = self._values
        return (np.array(v[VR_S:VR_S + 4]), np.array(v[VR_Q:VR_Q + 8]), np.array(v[VR_Y:VR_Y + 8]))

    def _compute(self):
        positions, _, _ = self._inputs()
        z, dz, y, dy = self._track.motion(positions)
        self._values[VR_OUT:VR_OUT + N_OUT] = np.concatenate((z, dz, y, dy))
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
        return [float(vals[vr]) if 0 <= vr < len(vals) else math.nan for vr in vrs]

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
        shared = {TRACK_STATUS_ADDRESS_VR: str(self._status_word.ctypes.data), TRACK_LIFECYCLE_VR: self._bridge_note,
                  TRACK_VALUES_ADDRESS_VR: (f"{self._values.ctypes.data} {self._kinds.ctypes.data} "
                                            f"{self._flags.ctypes.data} {len(self._values)} 0 0 0")}
        return [shared.get(vr, "") for vr in vrs]

    def set_string(self, vrs, values):
        self._begin()
        for vr, x in zip(vrs, values):
            if vr == TRACK_LIFECYCLE_VR:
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
            track = getattr(self._pkg, self.model_class)(params)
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
        options = cosimulation_options(model_options, states=False)
        if self._load_error:
            raise RuntimeError(f"track model not loadable from {self.resources}:\n{self._load_error}")
        return super().to_xml(options)
