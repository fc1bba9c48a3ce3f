"""LumpedTrack.fmu (the wagon's internal track as an FMU, slave_support.py RailTrack as
FlexTrack's): its modelDescription against the checked-in one, fmpy's validator, no direct
feedthrough declared, the Python model's numbers bit for bit with the reference-load start, and a
bad value refused by name."""
import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from flatwagon.lumpedtrack import LumpedTrack
from flatwagon_harness.fmu.build import LUMPEDTRACK_REFERENCE_XML, check_reference
from test_flextrack_fmu import OUT, POSITIONS, Q_IN, X0, Y_IN
from test_fmu import Log, close, make

REFERENCE = {**{f"reference.Q[{w}].{j}": 100e3 + 5e3 * w for w in range(1, 5) for j in ("left", "right")},
             **{f"reference.Y[{w}].{j}": 5e3 * (-1) ** k for w in range(1, 5) for k, j in enumerate(("left", "right"))}}
PARAMS = {**REFERENCE, "coupling.contact_stiffness": 1.45e9}


@pytest.fixture(scope="module")
def unpacked(built):
    unzip = extract(built["lumpedtrack"])
    md = read_model_description(unzip)
    return md, unzip, {v.name: v.valueReference for v in md.modelVariables}


def test_model_description_matches_reference_validates_and_declares_no_feedthrough(built, unpacked):
    assert check_reference(built["lumpedtrack"], LUMPEDTRACK_REFERENCE_XML) is None
    assert validate_fmu(str(built["lumpedtrack"])) == []
    md = unpacked[0]
    assert len(md.outputs) == len(OUT) and all(u.dependencies == [] for u in md.outputs + md.initialUnknowns)
    assert {v.name for v in md.modelVariables if v.causality == "input"} == set(POSITIONS + Q_IN + Y_IN)


def test_fmu_runs_the_python_model(unpacked):
    """300 steps of 0.1 ms, the vertical loads varying about the reference: the outputs equal
    LumpedTrack's in Python exactly; zero before the first step (measured from the static state
    under the reference loads), the lateral ones zero throughout under the reference's lateral
    forces."""
    md, unzip, vr = unpacked
    Q, Y = np.array(list(REFERENCE.values())[:8]), np.array(list(REFERENCE.values())[8:])
    fmu = make(md, unzip, vr, params=PARAMS, inputs=dict(zip(POSITIONS + Q_IN + Y_IN, [*X0, *Q, *Y])), name="lumped")
    reference = LumpedTrack(PARAMS)
    reference.start_coupled(X0, Q, Y)
    assert not np.any(fmu.getReal([vr[n] for n in OUT]))
    t, h = 0.0, 1e-4
    for _ in range(300):
        q = Q * (1 + 0.1 * np.sin(300 * t))
        fmu.setReal([vr[n] for n in Q_IN], list(q))
        fmu.doStep(t, h)
        reference.advance(t + h, X0, q, Y)
        t += h
    got = np.array(fmu.getReal([vr[n] for n in OUT]))
    close(fmu)
    assert np.array_equal(got, np.concatenate(reference.motion(X0)))
    assert np.abs(got[:8]).max() > 1e-6 and np.abs(got[16:]).max() < 1e-15   # the load's swing shows, the lateral at rest


def test_bad_value_is_refused_by_name(unpacked):
    md, unzip, vr = unpacked
    log = Log()
    with pytest.raises(FMICallException):
        make(md, unzip, vr, params={"track.inertia_z": 0.0}, name="bad", log=log)
    assert "track.inertia_z" in log.text()
