"""FlexTrack.fmu: its modelDescription against the checked-in one, fmpy's validator, the same
numbers as the Python model bit for bit (the FMU only maps variables), and bad values refused
with the parameter's name."""
import sys

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from flatwagon.flextrack import FlexTrack
from flatwagon_harness.fmu.build import FLEXTRACK_REFERENCE_XML, check_reference
from leaks import garbage_modules, slave_classes
from test_fmu import Log, close, make

W, J = range(1, 5), ("left", "right")
POSITIONS = [f"wheelset.s[{w}]" for w in W]
Q_IN = [f"rail.Q[{w}].{j}" for w in W for j in J]
Y_IN = [f"rail.Y[{w}].{j}" for w in W for j in J]
OUT = [f"rail.{q}[{w}].{j}" for q in ("z", "vz", "y", "vy") for w in W for j in J]
X0 = np.array([20.0, 18.15, 10.28, 8.43])   # m: the wagon's wheelsets, front to rear
PARAMS = {"segment.length": 60.0}


@pytest.fixture(scope="module")
def fmu_path(built):
    return built["flextrack"]        # the session's build (conftest.py)


@pytest.fixture(scope="module")
def unpacked(fmu_path):
    unzip = extract(fmu_path)
    md = read_model_description(unzip)
    return md, unzip, {v.name: v.valueReference for v in md.modelVariables}


def test_model_description_matches_reference_and_validates(fmu_path):
    assert check_reference(fmu_path, FLEXTRACK_REFERENCE_XML) is None
    assert validate_fmu(str(fmu_path)) == []


def test_fmu_runs_the_python_model(unpacked):
    """200 steps of 1 ms, the wheelsets moving at 20 m/s and the loads varying: the outputs equal
    FlexTrack's in Python exactly."""
    md, unzip, vr = unpacked
    Q, Y = np.full(8, 110e3), np.tile([5e3, -5e3], 4)
    inputs = dict(zip(POSITIONS + Q_IN + Y_IN, [*X0, *Q, *Y]))
    fmu = make(md, unzip, vr, params=PARAMS, inputs=inputs, name="flextrack")
    reference = FlexTrack(PARAMS)
    reference.set_static(X0, Q, Y)
    t, h = 0.0, 1e-3
    for _ in range(200):
        x, q = X0 + 20.0 * t, Q * (1 + 0.1 * np.sin(30 * t))
        fmu.setReal([vr[n] for n in POSITIONS + Q_IN], [*x, *q])
        fmu.doStep(t, h)
        reference.advance(t + h, x, q, Y)
        t += h
    got = np.array(fmu.getReal([vr[n] for n in OUT]))
    close(fmu)
    assert np.array_equal(got, np.concatenate(reference.motion(x)))
    assert got[0] < 0 and got[16] > 0   # loaded rail down; left rail pushed left


def test_bad_values_are_refused_by_name(unpacked):
    md, unzip, vr = unpacked
    log = Log()
    with pytest.raises(FMICallException):
        make(md, unzip, vr, params={"pad.stiffness_z": -1.0}, name="bad", log=log)
    assert "pad.stiffness_z" in log.text()
    log = Log()
    fmu = make(md, unzip, vr, params=PARAMS, inputs=dict(zip(POSITIONS, X0)), name="off", log=log)
    fmu.setReal([vr[POSITIONS[0]]], [1e3])
    with pytest.raises(FMICallException):
        fmu.doStep(0.0, 1e-3)
    assert "wheelset position[0]" in log.text()
    close(fmu)


def test_instances_make_no_new_slave_class_and_leave_no_garbage(unpacked):
    """As TrackLayout's (test_ssp.py): pythonfmu's re-execution of the slave file hands back the
    first class, and a freed instance leaves nothing to the garbage collector."""
    md, unzip, vr = unpacked
    close(make(md, unzip, vr, params=PARAMS, inputs=dict(zip(POSITIONS, X0)), name="first"))
    before, path = slave_classes("FlexTrack", "flextrack_fmu_slave"), list(sys.path)
    for k in range(3):
        close(make(md, unzip, vr, params=PARAMS, inputs=dict(zip(POSITIONS, X0)), name=f"again{k}"))
    assert slave_classes("FlexTrack", "flextrack_fmu_slave") == before == 1
    assert sys.path == path
    fmu = make(md, unzip, vr, params=PARAMS, inputs=dict(zip(POSITIONS, X0)), name="freed")
    fmu.terminate()
    owners = garbage_modules(fmu.freeInstance)
    assert not [m for m in owners if m.startswith(("flextrack_fmu_slave", "_flextrack_fmu_"))]
