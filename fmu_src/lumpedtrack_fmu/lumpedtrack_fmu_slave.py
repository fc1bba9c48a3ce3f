"""LumpedTrack as an FMI 2.0 Co-Simulation slave (pythonfmu): exactly the wagon's internal track
(fmu_src/flatwagon/lumpedtrack.py: per wheel a vertical rail mass on the track spring and a
lateral one on its spring, eqs. 31, 32, 49) as a track model of its own, for the co-simulation's
check against the monolithic model (docs/ssp.md, WagonOnLumpedTrack.ssp).

The interface is FlexTrack's (slave_support.py RailTrack): inputs `wheelset.s[w]` (m, taken and
ignored: the rail masses travel with their wheels), `rail.Q[w].side` (N, down) and
`rail.Y[w].side` (N, left); outputs `rail.z|vz|y|vy[w].side` (m, m/s); parameters the wagon's
track parameters (same names, defaults and ranges), `coupling.contact_stiffness` and
`reference.Q[w].side`. Feedthrough: none, the outputs are the rail masses' state. No numba.

The build installs this script as `lumpedtrack_fmu_slave_<hash>` and the model (lumpedtrack.py,
parameters.py) as `resources/lumpedtrack_model/`, imported under a private name read from
`resources/lumpedtrack_build.json`.
"""
import importlib

from pythonfmu import Fmi2Slave
from pythonfmu.default_experiment import DefaultExperiment

_support = importlib.import_module(__name__ + "_support")   # slave_support.py of this build

_support.keep_module_dict(globals())     # pythonfmu's re-execution: see slave_support.py


class LumpedTrack(_support.RailTrack, Fmi2Slave, metaclass=_support.DefinedOnce):
    author = "FlatWagon"
    license = "MIT"
    description = ("The wagon's internal track per wheel (rail masses on the track springs) as a track model: "
                   "wheel forces in, rail motion at the contact points out (FMI 2.0 Co-Simulation)")
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=10.0, step_size=1e-4)
    build_info, model_dir, model_class = "lumpedtrack_build.json", "lumpedtrack_model", "LumpedTrack"
    positions_feed_through = False      # the rail masses travel with their wheels


# pythonfmu's re-execution keeps every class bound in its namespace: leave it only this one
_support.forget_classes(locals(), globals(), "LumpedTrack")
