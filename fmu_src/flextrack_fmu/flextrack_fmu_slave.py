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

The variables and the life cycle are slave_support.py's RailTrack, shared with the LumpedTrack
slave. Code identity and memory as in the TrackLayout slave: the build installs this script as
`flextrack_fmu_slave_<hash>` and the model (flextrack.py, kernels.py, parameters.py) as
`resources/flextrack_model/`, imported under a private name read from
`resources/flextrack_build.json`.
"""
import importlib

from pythonfmu import Fmi2Slave
from pythonfmu.default_experiment import DefaultExperiment

_support = importlib.import_module(__name__ + "_support")   # slave_support.py of this build

_support.keep_module_dict(globals())     # pythonfmu's re-execution: see slave_support.py


class FlexTrack(_support.RailTrack, Fmi2Slave, metaclass=_support.DefinedOnce):
    author = "FlatWagon"
    license = "MIT"
    description = ("Two R65 rails on discrete pad-sleeper-ballast supports (Euler-Bernoulli beams, "
                   "Newmark): wheel forces in, rail motion at the contact points out (FMI 2.0 Co-Simulation)")
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=10.0, step_size=1e-3)
    build_info, model_dir, model_class = "flextrack_build.json", "flextrack_model", "FlexTrack"


# pythonfmu's re-execution keeps every class bound in its namespace: leave it only this one
_support.forget_classes(locals(), globals(), "FlexTrack")
