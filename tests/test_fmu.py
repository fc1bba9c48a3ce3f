"""dist/FlatWagon.fmu against its contract (docs/fmu.md, harness/fmu/contract.py).

The FMU is built once per session into a temporary folder (fixture `fmu_path`); most tests
drive it with fmpy's low-level FMU2Slave from one extraction (`unzipdir`), the start-up
and module-name tests run in fresh processes with fresh extractions.
"""
from __future__ import annotations

import json
import math
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Discard, fmi2Error,
                       fmi2LastSuccessfulTime)

from flatwagon import TABLE, Parameters, TrackInput
from flatwagon.simulator import OUTPUT_NAMES, Simulator
from flatwagon_harness.fmu.build import REFERENCE_XML, check_reference

REPO = Path(__file__).resolve().parent.parent
H = 1e-3
ETA = [f"track.eta_{d}[{w}].{j}" for d in "vh" for w in range(1, 5) for j in ("left", "right")]


@pytest.fixture(scope="session")
def fmu_path(wagon_fmu):
    return wagon_fmu          # tests/conftest.py: one build per session (or a current dist/)


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    return extract(str(fmu_path), unzipdir=str(tmp_path_factory.mktemp("unzip")))


@pytest.fixture(scope="session")
def md(unzipdir):
    return read_model_description(unzipdir)


@pytest.fixture(scope="session")
def vr(md):
    return {v.name: v.valueReference for v in md.modelVariables}


_LOGS = []   # callbacks must outlive every instance that may still call them


class Log:
    """fmi2 callbacks recording (status, message) of every log call.

    No fmpy logger proxy: it keeps the most recently registered callback in a process-wide
    slot that fmpy's default callbacks use too, and a collected callback there crashes
    later FMUs. Messages arrive as the printf formats the FMU passes (ours take no arguments)."""

    def __init__(self):
        from fmpy import calloc, free
        _LOGS.append(self)
        self.messages = []
        self.names = []          # the instance name of each message, in the same order
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)

    def _log(self, env, name, status, category, message):
        self.messages.append((status, message.decode("utf-8", "replace")))
        self.names.append(name.decode("utf-8", "replace") if name else "")

    def text(self, min_status=0):
        return "\n".join(m for s, m in self.messages if s >= min_status)


def make(md, unzipdir, vr, params=None, inputs=None, name="wagon", log=None, logging_on=False):
    """An FMU2Slave, initialised with `params` and initial `inputs` (name -> value)."""
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName=name)
    fmu.instantiate(callbacks=None if log is None else log.callbacks, loggingOn=logging_on)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for k, x in {**(params or {}), **(inputs or {})}.items():
        fmu.setReal([vr[k]], [x])
    fmu.exitInitializationMode()
    return fmu


def close(fmu):
    fmu.terminate()
    fmu.freeInstance()


def irregularities(n, seed=0, amplitude=2e-3):
    """(n + 1, 16) smooth irregularity values in the order of ETA."""
    t = np.arange(n + 1)[:, None] * H
    rng = np.random.default_rng(seed)
    f, ph = rng.uniform(1, 8, 16), rng.uniform(0, 2 * np.pi, 16)
    return amplitude * np.sin(2 * np.pi * f * t + ph)


def run_fmu(fmu, vr, eta, steps, start=0, read=None):
    """Set eta[k] and step, k = start..start+steps-1; outputs (OUTPUT_NAMES order) after each step."""
    read_vr = [vr[n] for n in (read or OUTPUT_NAMES)]
    eta_vr = [vr[n] for n in ETA]
    out = []
    for k in range(start, start + steps):
        fmu.setReal(eta_vr, list(eta[k]))
        fmu.doStep(k * H, H)
        out.append(fmu.getReal(read_vr))
    return np.array(out)


def native_track(row):
    return TrackInput(values=np.concatenate([np.zeros(8), row, np.zeros(16)]))


# -- the model description ----------------------------------------------------------------
def test_fmpy_validate_finds_no_problems(fmu_path):
    from fmpy.validation import validate_fmu
    assert validate_fmu(str(fmu_path)) == []


def test_fmu_meets_the_variable_contract(fmu_path):
    from flatwagon_harness.fmu.contract import CONTRACT, check
    problems, passed = check(fmu_path)
    assert problems == [] and passed == len(CONTRACT)


def test_contract_check_catches_a_renamed_variable(fmu_path, tmp_path):
    """The check can fail: the FMU with one output renamed back to the comma form."""
    import zipfile
    from flatwagon_harness.fmu.contract import check
    bad = tmp_path / "bad.fmu"
    with zipfile.ZipFile(fmu_path) as src, zipfile.ZipFile(bad, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                data = data.replace(b'name="wheel.Q[1].right"', b'name="wheel.Q[1,2]"')
            dst.writestr(item, data)
    problems, _ = check(bad)
    assert problems == ["variable name with a comma: wheel.Q[1,2]", "missing variable wheel.Q[1].right"]


def test_model_description_matches_checked_in_reference(fmu_path):
    diff = check_reference(fmu_path)
    assert diff is None, (f"the built modelDescription.xml differs from {REFERENCE_XML}; if intended, "
                          f"run `flatwagon build --update-reference`:\n{diff}")


def test_reference_check_sees_a_changed_unit(fmu_path, tmp_path):
    changed = tmp_path / "md.xml"
    changed.write_text(REFERENCE_XML.read_text().replace('unit="kg*m2"', 'unit="kg"', 1))
    assert check_reference(fmu_path, changed) is not None


def test_every_model_parameter_is_an_fmu_parameter_with_unit_and_range(md):
    by_name = {v.name: v for v in md.modelVariables}
    units = {u.name: u for u in md.unitDefinitions}
    for p in TABLE:
        v = by_name[p.name]
        assert (v.causality, v.variability, v.initial) == ("parameter", "fixed", "exact"), p.name
        assert v.unit == p.unit and p.unit in units, p.name
        assert float(v.start) == p.default, p.name
        for got, want in ((v.min, p.minimum), (v.max, p.maximum)):
            assert (got is None) == (not math.isfinite(want)), p.name
            assert got is None or float(got) == want, p.name
    speed = by_name["speed"]
    assert speed.displayUnit == "km/h"
    km_h = [d for d in units["m/s"].displayUnits if d.name == "km/h"][0]
    assert km_h.factor == pytest.approx(3.6)
    assert units["N"].baseUnit.kg == 1 and units["N"].baseUnit.m == 1 and units["N"].baseUnit.s == -2


def test_inputs_outputs_and_structure(md, fmu_path):
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    # the 24 track inputs and an external track's rail motion at the eight wheels (4 × 8)
    assert len(inputs) == 24 + 32 and all(float(v.start) == 0.0 and v.unit for v in inputs)
    assert sorted(v.name for v in outputs) == sorted(OUTPUT_NAMES)
    assert all(v.unit and v.variability == "continuous" for v in outputs)
    root = ET.fromstring(__import__("zipfile").ZipFile(fmu_path).read("modelDescription.xml"))
    cs = root.find("CoSimulation")
    for flag in ("canHandleVariableCommunicationStepSize", "canGetAndSetFMUstate", "canSerializeFMUstate"):
        assert cs.get(flag) == "true"
    assert root.get("variableNamingConvention") == "structured"
    de = root.find("DefaultExperiment")
    assert float(de.get("stopTime")) > 0 and float(de.get("stepSize")) > 0
    ms = root.find("ModelStructure")
    assert all(u.get("dependencies") == "" for u in ms.find("Outputs"))    # no direct feedthrough
    assert len(ms.find("InitialUnknowns")) == len(outputs)


def _declared(root, section):
    """{output name: the names of the knowns it depends on} from ModelStructure/<section>
    (no `dependencies` attribute: on every input and parameter, as FMI 2.0 reads it)."""
    variables = list(root.find("ModelVariables"))
    name = lambda index: variables[int(index) - 1].get("name")
    every = {sv.get("name") for sv in variables if sv.get("causality") in ("input", "parameter")}
    return {name(u.get("index")): every if u.get("dependencies") is None else
            {name(d) for d in u.get("dependencies").split()} for u in root.find("ModelStructure").find(section)}


def test_declared_dependencies_are_what_the_slave_does(md, unzipdir, vr, fmu_path):
    """ModelStructure against behaviour (hosts order their exchanges by it; OMSimulator found a
    loop through TrackLayout where none is). Outputs list no input: changed inputs leave
    them as they are until a step. InitialUnknowns: an output listed without a known keeps
    its initial value when that known is changed before exitInitializationMode."""
    root = ET.fromstring(__import__("zipfile").ZipFile(fmu_path).read("modelDescription.xml"))
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    parameters = {v.name for v in md.modelVariables if v.causality == "parameter"}
    stepping, initial = _declared(root, "Outputs"), _declared(root, "InitialUnknowns")
    assert set(stepping) == set(initial) == set(OUTPUT_NAMES)
    assert all(not deps for deps in stepping.values())
    assert all(deps <= set(inputs) | parameters for deps in initial.values())
    assert not initial["position.s"]        # TrackLayout reads it: else a loop at initialisation
    # FlexTrack reads wheelset.s: on the geometry alone, else a loop through the rail inputs
    assert all(initial[f"wheelset.s[{w}]"] == {"wagon.half_base", "bogie.half_wheelbase"} for w in range(1, 5))
    # a left-hand curve with cant and irregularities, and another wagon, against the default
    curve = {n: 1 / 600 if "curvature" in n else 0.05 if "superelevation" in n else 5e-4 * (-1) ** k
             for k, n in enumerate(inputs)}
    changed = {"speed": 15.0, "cargo.shift_x": 0.5, "cargo.shift_y": 0.1}
    read = [vr[n] for n in OUTPUT_NAMES]
    plain = make(md, unzipdir, vr, name="deps0")
    moved = make(md, unzipdir, vr, changed, curve, name="deps1")
    at_rest, in_curve = plain.getReal(read), moved.getReal(read)
    for name, a, b in zip(OUTPUT_NAMES, at_rest, in_curve):
        if not initial[name] & (set(changed) | set(curve)):
            assert a == b, name
    assert sum(a != b for a, b in zip(at_rest, in_curve)) > 50       # the knowns did act
    # no direct feedthrough: the curve's inputs on the wagon at rest move nothing before a step
    plain.setReal([vr[n] for n in inputs], list(curve.values()))
    assert plain.getReal(read) == at_rest
    plain.doStep(0.0, H)
    assert plain.getReal([vr["wheel.Y[1].left"]]) != [at_rest[OUTPUT_NAMES.index("wheel.Y[1].left")]]
    close(plain)
    close(moved)


# -- running in fmpy ----------------------------------------------------------------------
def test_simulate_fmu_rests_on_straight_perfect_track(fmu_path):
    res = simulate_fmu(str(fmu_path), stop_time=0.2, step_size=H, output_interval=H,
                       output=["body.z", "body.y", "wheel.Q[1].left", "position.s"])
    assert len(res) == 201
    for name in ("body.z", "body.y", "wheel.Q[1].left"):
        assert np.ptp(res[name]) < 1e-9 * max(1.0, abs(res[name][0])), name
    assert res["wheel.Q[1].left"][0] > 5e4                      # loaded wheel at equilibrium
    assert res["position.s"][-1] == pytest.approx(0.2 * 80 / 3.6)


def test_simulate_fmu_with_parameters_and_curve_input(fmu_path):
    n = 101
    sig = np.zeros(n, dtype=[("time", float)] + [(f"track.curvature[{w}]", float) for w in range(1, 5)])
    sig["time"] = np.linspace(0, 0.1, n)
    for w in range(1, 5):
        sig[f"track.curvature[{w}]"] = 1 / 600
    res = simulate_fmu(str(fmu_path), stop_time=0.1, step_size=H, output_interval=H, input=sig,
                       start_values={"speed": 15.0, "cargo.shift_y": 0.1}, output=["body.ay", "position.s"])
    assert res["position.s"][-1] == pytest.approx(1.5)
    assert np.all(np.isfinite(res["body.ay"]))


def test_fmu_runs_on_a_profile_pair_and_refuses_a_bad_one(fmu_path):
    """contact.profile / contact.creep_law reach the FMU: on the hollow-worn pair with Polach's
    creep it runs (a second unzipped copy in this process: the tables are read at the package's
    import, not from the folder of the first copy, which fmpy has removed) to the native
    model's wheel load; a value outside the enumeration is refused naming the allowed ones."""
    values = {"contact.profile": 4.0, "contact.creep_law": 1.0}
    for _ in range(2):
        res = simulate_fmu(str(fmu_path), stop_time=0.05, step_size=H, output_interval=H, start_values=values,
                           output=["wheel.Q[1].left"])
    native = Simulator(Parameters(values), TrackInput())
    native.advance(0.05)
    assert res["wheel.Q[1].left"][-1] == pytest.approx(native.outputs()["wheel.Q[1].left"], rel=1e-9)
    messages = []
    with pytest.raises(FMICallException):
        simulate_fmu(str(fmu_path), stop_time=0.01, start_values={"contact.profile": 7.0},
                     logger=lambda *a: messages.append(str(a[-1])))
    assert any("contact.profile = 7.0 is not one of 0 (paper), 1 (s1002_uic60)" in m for m in messages)


@pytest.mark.parametrize("bogie", [0, 1], ids=["paper", "three-piece"])
def test_fmu_equals_native_simulator(md, unzipdir, vr, bogie):
    """Bit for bit, the paper's bogie and the three-piece one (48 coordinates)."""
    n = 300
    eta = irregularities(n)
    params = {"cargo.shift_x": 0.77, "cargo.shift_y": 0.1, "bogie.model": bogie}
    fmu = make(md, unzipdir, vr, params, dict(zip(ETA, eta[0])))
    got = run_fmu(fmu, vr, eta, n)
    close(fmu)
    sim = Simulator(Parameters(params), native_track(eta[0]))
    want = []
    for k in range(n):
        sim.set_inputs(native_track(eta[k]))
        sim.advance(k * H + H)
        want.append(sim.output_vector())
    np.testing.assert_array_equal(got, np.array(want))
    assert np.ptp(got[:, OUTPUT_NAMES.index("wheel.Q[1].left")]) > 1e3      # the inputs did something


def test_external_track_fmu_equals_native_simulator(md, unzipdir, vr):
    """track.model = 1: the rail's motion set through the rail.* inputs, bit for bit as the
    Simulator takes it (TrackInput.external, kernels.external_rail), and the outputs for the
    track model: rail.Q = wheel.Q, rail.Y = -wheel.Y."""
    n = 100
    eta = irregularities(n)
    r = irregularities(n, seed=4, amplitude=1e-3)
    rail = np.hstack([r[:, :8], 5.0 * r[:, :8], r[:, 8:], 5.0 * r[:, 8:]])    # z, vz, y, vy (m, m/s)
    names = ETA + [f"rail.{q}[{w}].{j}" for q in ("z", "vz", "y", "vy") for w in range(1, 5) for j in ("left", "right")]
    values = np.hstack([eta, rail])
    params = {"cargo.shift_y": 0.1, "track.model": 1}
    fmu = make(md, unzipdir, vr, params, dict(zip(names, values[0])))
    got = []
    for k in range(n):
        fmu.setReal([vr[x] for x in names], list(values[k]))
        fmu.doStep(k * H, H)
        got.append(fmu.getReal([vr[x] for x in OUTPUT_NAMES]))
    close(fmu)
    sim = Simulator(Parameters(params), TrackInput.external(np.concatenate([np.zeros(8), values[0]])))
    want = []
    for k in range(n):
        sim.set_input_values(np.concatenate([np.zeros(8), values[k]]))
        sim.advance(k * H + H)
        want.append(sim.output_vector())
    got = np.array(got)
    np.testing.assert_array_equal(got, np.array(want))
    out = {name: got[:, i] for i, name in enumerate(OUTPUT_NAMES)}
    np.testing.assert_array_equal(out["rail.Q[2].right"], out["wheel.Q[2].right"])
    np.testing.assert_array_equal(out["rail.Y[3].left"], -out["wheel.Y[3].left"])
    assert np.ptp(out["wheel.Q[1].left"]) > 1e3


def _python_slave(instance_name):
    """The Python slave object behind an fmpy instance in this process (found by its name)."""
    import gc
    found = [o for o in gc.get_objects() if type(o).__name__ == "FlatWagon" and hasattr(o, "_stepper")
             and getattr(o, "instance_name", None) == instance_name]
    assert len(found) == 1
    return found[0]


def test_the_bridge_takes_communication_steps_without_python(md, unzipdir, vr):
    """While the run can go on the status bridge calls the model's compiled step itself: the
    slave's do_step is not called; a step the compiled code refuses goes to Python once, which
    reports it (without stepping again) and leaves the FMU where it was."""
    log = Log()
    eta = irregularities(20)
    fmu = make(md, unzipdir, vr, inputs=dict(zip(ETA, eta[0])), name="bypass", log=log)
    slave = _python_slave("bypass")
    calls = []
    python_step = slave.do_step
    slave.do_step = lambda t, h: calls.append(t) or python_step(t, h)
    try:
        run_fmu(fmu, vr, eta, 10)
        assert calls == []
        time_vr = [vr["position.s"]]
        before = fmu.getReal(time_vr)
        with pytest.raises(FMICallException):
            fmu.doStep(0.5, H)                       # not where the FMU is
        assert calls == [0.5] and fmu.getReal(time_vr) == before
        assert "not at t = 0.5 s" in log.text(fmi2Error)
        got = run_fmu(fmu, vr, eta, 10, start=10)    # goes on in C from where it was
        assert calls == [0.5] and got[-1][OUTPUT_NAMES.index("position.s")] > before[0]
    finally:
        del slave.do_step
        close(fmu)


def test_last_successful_time_after_steps_taken_in_c(md, unzipdir, vr):
    fmu = make(md, unzipdir, vr, name="lasttime")
    for k in range(3):
        fmu.doStep(k * H, H)
    assert fmu.getRealStatus(fmi2LastSuccessfulTime) == 2 * H + H
    close(fmu)


def test_outputs_available_after_initialisation(md, unzipdir, vr):
    fmu = make(md, unzipdir, vr, {"cargo.shift_y": 0.1})
    got = fmu.getReal([vr[n] for n in OUTPUT_NAMES])
    close(fmu)
    want = Simulator(Parameters({"cargo.shift_y": 0.1})).output_vector()
    np.testing.assert_array_equal(got, want)


def test_outputs_in_initialization_mode_are_the_initial_equilibriums(md, unzipdir, vr):
    """FMI 2.0 lets a host read the outputs (initial unknowns) before exitInitializationMode:
    they are the equilibrium of the knowns set so far (the native Simulator's), follow a known
    changed afterwards, and equal what the FMU gives after initialisation."""
    read = [vr[n] for n in OUTPUT_NAMES]
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="initial")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    np.testing.assert_array_equal(fmu.getReal(read), Simulator(Parameters()).output_vector())
    fmu.setReal([vr["cargo.shift_y"]], [0.1])
    fmu.setReal([vr["track.curvature[1]"]], [1 / 600])
    shifted = fmu.getReal(read)
    native = Simulator(Parameters({"cargo.shift_y": 0.1}))
    assert shifted[OUTPUT_NAMES.index("body.y")] != 0.0
    # an FMU state taken there is one before initialisation, restorable, with outputs that
    # follow the knowns as before
    state = fmu.getFMUstate()
    fmu.setReal([vr["cargo.shift_y"]], [0.0])
    fmu.setFMUstate(state)
    fmu.freeFMUstate(state)
    assert fmu.getReal(read) == shifted
    fmu.exitInitializationMode()
    assert fmu.getReal(read) == shifted
    close(fmu)
    fresh = make(md, unzipdir, vr, {"cargo.shift_y": 0.1}, {"track.curvature[1]": 1 / 600}, name="fresh")
    assert fresh.getReal(read) == shifted
    close(fresh)
    assert shifted != native.output_vector().tolist()      # the curvature input did act


def test_communication_step_size_does_not_change_results(md, unzipdir, vr):
    q11 = vr["wheel.Q[1].left"]
    a = make(md, unzipdir, vr, inputs={"track.eta_v[1].left": 1e-3})
    for k in range(100):
        a.doStep(k * H, H)
    b = make(md, unzipdir, vr, inputs={"track.eta_v[1].left": 1e-3})
    t = 0.0
    for h in (3e-3, 7e-3, 0.04, 0.05):
        b.doStep(t, h)
        t += h
    assert t == pytest.approx(0.1)
    qa, qb = a.getReal([q11])[0], b.getReal([q11])[0]
    close(a), close(b)
    assert qb == pytest.approx(qa, rel=1e-9)


# -- FMU state ----------------------------------------------------------------------------
def test_get_set_state_replays_bit_identically(md, unzipdir, vr):
    eta = irregularities(200, seed=3)
    fmu = make(md, unzipdir, vr, inputs=dict(zip(ETA, eta[0])))
    run_fmu(fmu, vr, eta, 80)
    state = fmu.getFMUstate()
    first = run_fmu(fmu, vr, eta, 100, start=80)
    fmu.setFMUstate(state)
    again = run_fmu(fmu, vr, eta, 100, start=80)
    fmu.freeFMUstate(state)
    close(fmu)
    np.testing.assert_array_equal(first, again)


def test_serialized_state_restores_in_another_instance(md, unzipdir, vr):
    eta = irregularities(200, seed=4)
    a = make(md, unzipdir, vr, inputs=dict(zip(ETA, eta[0])), name="a")
    run_fmu(a, vr, eta, 60)
    state = a.getFMUstate()
    blob = a.serializeFMUstate(state)
    a.freeFMUstate(state)
    head, body = bytes(blob).split(b"\n", 1)                 # a header line (length, CRC-32) ...
    assert head.startswith(b"FLATWAGON-STATE ") and int(head.split()[2]) == len(body)
    json.loads(body)                                          # ... and JSON-able data
    first = run_fmu(a, vr, eta, 100, start=60)
    b = make(md, unzipdir, vr, name="b")
    restored = b.deSerializeFMUstate(blob)
    b.setFMUstate(restored)
    b.freeFMUstate(restored)
    again = run_fmu(b, vr, eta, 100, start=60)
    close(a), close(b)
    np.testing.assert_array_equal(first, again)


def test_two_instances_are_independent(md, unzipdir, vr):
    eta = irregularities(150, seed=5)
    pa, pb = {"cargo.shift_y": 0.2}, {"cargo.mass": 40000.0, "speed": 15.0}
    solo_a = make(md, unzipdir, vr, pa, dict(zip(ETA, eta[0])), name="solo")
    ref_a = run_fmu(solo_a, vr, eta, 150)
    close(solo_a)
    a = make(md, unzipdir, vr, pa, dict(zip(ETA, eta[0])), name="a")
    b = make(md, unzipdir, vr, pb, name="b")
    out_a = []
    for k in range(150):                                     # interleaved, b gets other inputs
        out_a.append(run_fmu(a, vr, eta, 1, start=k)[0])
        b.setReal([vr["track.eta_h[1].left"]], [1e-3 * math.sin(k)])
        b.doStep(k * H, H)
    qb = b.getReal([vr["position.s"]])[0]
    close(a), close(b)
    np.testing.assert_array_equal(np.array(out_a), ref_a)
    assert qb == pytest.approx(150 * H * 15.0, rel=1e-6)


def test_instances_step_in_parallel_threads_as_they_step_alone(md, unzipdir, vr):
    """The bridge steps in compiled code without the GIL (fmpy's ctypes calls release it), so
    instances in different threads, as in libcosim's thread pool, really step at the same
    time: each must give what it gives alone."""
    import threading
    cases = [({"cargo.shift_y": 0.2}, 1), ({"cargo.shift_x": 0.77}, 2), ({}, 3)]
    eta = {seed: irregularities(400, seed=seed) for _, seed in cases}
    alone = []
    for params, seed in cases:
        fmu = make(md, unzipdir, vr, params, dict(zip(ETA, eta[seed][0])), name=f"alone{seed}")
        alone.append(run_fmu(fmu, vr, eta[seed], 400))
        close(fmu)
    fmus = [make(md, unzipdir, vr, params, dict(zip(ETA, eta[seed][0])), name=f"thread{seed}")
            for params, seed in cases]
    together = [None] * len(cases)

    def run(i):
        together[i] = run_fmu(fmus[i], vr, eta[cases[i][1]], 400)
    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(cases))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for fmu in fmus:
        close(fmu)
    for got, want in zip(together, alone):
        np.testing.assert_array_equal(got, want)


# -- bad input ----------------------------------------------------------------------------
@pytest.mark.parametrize("name, value", [("cargo.mass", -1.0), ("speed", 0.0), ("wheel.conicity", math.nan)])
def test_bad_parameter_is_refused_at_initialisation_with_error(md, unzipdir, vr, name, value):
    log = Log()
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="FlatWagon", instanceName="bad")
    fmu.instantiate(callbacks=log.callbacks, loggingOn=False)   # errors are logged without loggingOn
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr[name]], [value])
    with pytest.raises(FMICallException) as exc:
        fmu.exitInitializationMode()
    assert exc.value.status == fmi2Error
    text = log.text(fmi2Error)
    assert name in text and "allowed range" in text, text
    with pytest.raises(FMICallException):                    # and it stays refused
        fmu.doStep(0.0, H)
    fmu.freeInstance()


def test_nan_input_discards_the_step_and_the_run_can_go_on(md, unzipdir, vr):
    log = Log()
    fmu = make(md, unzipdir, vr, log=log)
    fmu.doStep(0.0, H)
    before = fmu.getReal([vr[n] for n in OUTPUT_NAMES])
    fmu.setReal([vr["track.eta_v[2].left"]], [math.nan])
    with pytest.raises(FMICallException) as exc:
        fmu.doStep(H, H)
    assert exc.value.status in (fmi2Discard, fmi2Error)
    text = log.text(fmi2Discard)
    assert "eta_v[2].left" in text and "t = 0.001" in text, text
    after = fmu.getReal([vr[n] for n in OUTPUT_NAMES])
    assert after == before and all(map(math.isfinite, after))
    fmu.setReal([vr["track.eta_v[2].left"]], [0.0])
    fmu.doStep(H, H)                                          # OK again
    close(fmu)


def test_absurd_input_is_refused(md, unzipdir, vr):
    log = Log()
    fmu = make(md, unzipdir, vr, log=log)
    fmu.setReal([vr["track.curvature[3]"]], [0.5])            # 2 m radius
    with pytest.raises(FMICallException):
        fmu.doStep(0.0, H)
    assert "curvature" in log.text(fmi2Discard)
    close(fmu)


def test_derailment_ends_with_error_status_and_a_message_saying_when(md, unzipdir, vr):
    log = Log()
    fmu = make(md, unzipdir, vr, log=log)
    for k in range(10):
        fmu.doStep(k * H, H)
    fmu.setReal([vr[f"track.eta_h[{w}].{j}"] for w in range(1, 5) for j in ("left", "right")], [0.03] * 8)
    with pytest.raises(FMICallException) as exc:
        for k in range(10, 1000):
            fmu.doStep(k * H, H)
    assert exc.value.status == fmi2Error
    text = log.text(fmi2Error)
    assert "derailment at t = " in text, text
    out = fmu.getReal([vr["body.y"], vr["position.s"]])
    assert all(map(math.isfinite, out))
    with pytest.raises(FMICallException):                    # no silent continuation
        fmu.doStep((k + 1) * H, H)
    close(fmu)


def test_setting_a_parameter_after_initialisation_is_an_error(md, unzipdir, vr):
    log = Log()
    fmu = make(md, unzipdir, vr, log=log)
    with pytest.raises(FMICallException) as exc:
        fmu.setReal([vr["speed"]], [10.0])
    assert exc.value.status == fmi2Error and "speed" in log.text(fmi2Error)
    fmu.doStep(0.0, H)
    assert fmu.getReal([vr["speed"]]) == [80 / 3.6]
    close(fmu)


def test_wrong_communication_point_is_refused(md, unzipdir, vr):
    fmu = make(md, unzipdir, vr)
    fmu.doStep(0.0, H)
    with pytest.raises(FMICallException):
        fmu.doStep(0.5, H)
    fmu.doStep(H, H)
    close(fmu)


# -- fresh extractions, code identity, other hosts ----------------------------------------
FRESH_START = r"""
import json, sys, types
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
import flatwagon, flatwagon.simulator            # the host's own copy of the model is imported ...
bogus = types.ModuleType("flatwagon_fmu_slave")  # ... and a module with the slave's plain name
sys.modules["flatwagon_fmu_slave"] = bogus
sys.modules["flatwagon_model"] = bogus
unzip = extract(sys.argv[1])
md = read_model_description(unzip)
vr = {v.name: v.valueReference for v in md.modelVariables}
fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier="FlatWagon", instanceName="fresh")
fmu.instantiate()
fmu.setupExperiment(startTime=0.0)
fmu.enterInitializationMode()
fmu.setReal([vr["cargo.shift_y"]], [0.1])
fmu.exitInitializationMode()
fmu.doStep(0.0, 1e-3)
q = fmu.getReal([vr["wheel.Q[1].left"]])[0]
info = json.load(open(f"{unzip}/resources/flatwagon_build.json"))
kernels = sys.modules[info["package"] + ".kernels"]
stats = {n: d.stats for n, d in vars(kernels).items() if hasattr(d, "stats")}
fmu.terminate()
fmu.freeInstance()
print(json.dumps({"q": q, "unzip": str(unzip),
                  "file": sys.modules[info["package"]].__file__,
                  "misses": sum(sum(s.cache_misses.values()) for s in stats.values()),
                  "hits": sum(sum(s.cache_hits.values()) for s in stats.values()),
                  "step_hits": sum(c.cache_hits for c in kernels.c_callbacks())}))
"""


def test_fresh_extraction_compiles_nothing_and_runs_its_own_code(fmu_path):
    proc = subprocess.run([sys.executable, "-c", FRESH_START, str(fmu_path)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    r = json.loads(proc.stdout.strip().splitlines()[-1])
    assert r["file"].startswith(r["unzip"])                  # the FMU's model, not the host's
    assert r["misses"] == 0 and r["hits"] > 0                # nothing compiled at start-up
    assert r["step_hits"] == 2                               # the compiled step and outputs the bridge calls, too
    sim = Simulator(Parameters({"cargo.shift_y": 0.1}))
    sim.advance(1e-3)
    assert r["q"] == sim.outputs()["wheel.Q[1].left"]


PROFILES_FROM_FMU = r"""
import importlib, importlib.util, json, os, sys, zipfile
fmu, unzip = sys.argv[1:]
zipfile.ZipFile(fmu).extractall(unzip)
res = os.path.join(unzip, "resources")
info = json.load(open(os.path.join(res, "flatwagon_build.json")))
pkg_dir = os.path.join(res, "flatwagon_model")
spec = importlib.util.spec_from_file_location(info["package"], os.path.join(pkg_dir, "__init__.py"),
                                              submodule_search_locations=[pkg_dir])
pkg = importlib.util.module_from_spec(spec)
sys.modules[spec.name] = pkg
spec.loader.exec_module(pkg)
profiles = importlib.import_module(info["package"] + ".profiles")
geometry = importlib.import_module(info["package"] + ".contact_geometry")
print(json.dumps({"file": profiles.__file__, "unzip": unzip, "available": profiles.available(),
                  "lift": geometry.PairGeometry("s1002_uic60").contact(0.004).lift}))
"""


def _declared_model_files():
    """The model package's files as pyproject.toml declares them: the modules of flatwagon and
    its subpackages, and their package data (paths relative to the package folder)."""
    import tomllib
    cfg = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["setuptools"]
    root = REPO / cfg["package-dir"]["flatwagon"]
    files = set()
    for package in cfg["packages"]:
        if package == "flatwagon" or package.startswith("flatwagon."):
            folder = root.joinpath(*package.split(".")[1:])
            patterns = ["*.py", *cfg.get("package-data", {}).get(package, [])]
            files |= {p.relative_to(root).as_posix() for pattern in patterns for p in folder.glob(pattern)}
    return root, files


def test_the_fmu_ships_the_whole_model_package(fmu_path, tmp_path):
    """Every module and data file of the model package (pyproject.toml: its packages and their
    package data, the profiles among them) is in resources/flatwagon_model/ byte for byte, and
    in a fresh process the profiles load from the extraction (the package imported under the
    build's private name, as the slave imports it) and give the same contact as here."""
    import zipfile
    from flatwagon.contact_geometry import PairGeometry
    from flatwagon.profiles import available

    root, files = _declared_model_files()
    assert "profiles/__init__.py" in files and "profiles/s1002.prf" in files
    with zipfile.ZipFile(fmu_path) as z:
        for name in sorted(files):
            assert z.read(f"resources/flatwagon_model/{name}") == (root / name).read_bytes(), name
    proc = subprocess.run([sys.executable, "-c", PROFILES_FROM_FMU, str(fmu_path), str(tmp_path / "unzip")],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    r = json.loads(proc.stdout.strip().splitlines()[-1])
    assert r["file"].startswith(r["unzip"])
    assert r["available"] == available()
    assert r["lift"] == PairGeometry("s1002_uic60").contact(0.004).lift


CONTAINER_RUN = r"""
import json, sys
import numpy as np
from fmpy import simulate_fmu
container, fmu = sys.argv[1:]
names = ["body.z", "wheel.Q[1].left", "cargo.force[1]", "position.s"]
sig = np.zeros(101, dtype=[("time", float), ("track.eta_v[1].left", float)])
sig["time"] = np.linspace(0, 0.1, 101)
sig["track.eta_v[1].left"] = 1e-3 * np.minimum(sig["time"] / 0.05, 1.0)
inner = simulate_fmu(container, stop_time=0.1, step_size=1e-3, output_interval=1e-3, input=sig,
                     start_values={"flatwagon.cargo.shift_y": 0.1}, output=names)
direct = simulate_fmu(fmu, stop_time=0.1, step_size=1e-3, output_interval=1e-3, input=sig,
                      start_values={"cargo.shift_y": 0.1}, output=names)
print(json.dumps({n: [inner[n].tolist(), direct[n].tolist()] for n in names}))
"""


def test_fmu_inside_a_container_fmu_from_fmu_manipulation_toolbox(fmu_path, tmp_path):
    """The container's C runtime loads and drives the wagon FMU; fmpy runs the container, in a
    process of its own (a clean host: no FlatWagon loaded before, nothing left behind)."""
    pytest.importorskip("fmu_manipulation_toolbox")
    import shutil
    shutil.copy(fmu_path, tmp_path / "FlatWagon.fmu")
    (tmp_path / "wagon.json").write_text(json.dumps(
        {"name": "WagonContainer.fmu", "step_size": H, "auto_input": True, "auto_output": True,
         "auto_parameter": True, "fmu": ["FlatWagon.fmu"]}))
    exe = Path(sys.executable).with_name("fmucontainer")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "fmu_manipulation_toolbox.cli.fmucontainer"]
    proc = subprocess.run(cmd + ["-container", "wagon.json", "-fmu-directory", str(tmp_path)],
                          cwd=tmp_path, capture_output=True, text=True)
    container = tmp_path / "WagonContainer.fmu"
    assert container.exists(), proc.stdout + proc.stderr
    proc = subprocess.run([sys.executable, "-c", CONTAINER_RUN, str(container), str(fmu_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    res = json.loads(proc.stdout.strip().splitlines()[-1])
    for n, (inner, direct) in res.items():
        assert np.all(np.isfinite(inner)), n
        # the container hands inputs over on its own schedule: same run, not bit-identical
        np.testing.assert_allclose(inner, direct, rtol=1e-4, atol=1e-6, err_msg=n)
    assert np.ptp(res["wheel.Q[1].left"][1]) > 100.0             # the input reached the model


@pytest.mark.parametrize("setting", ["clean", "fmu-env"])
def test_c_host_loads_the_fmu(md, unzipdir, vr, tmp_path, setting):
    """A C host with an empty environment (the bridge starts the Python the build recorded in
    resources/python_env.txt), and with the `flatwagon fmu-env` settings (the override)."""
    import os
    from flatwagon_harness.fmu.c_host import compile_c_host, compiler
    from flatwagon_harness.fmu.env import environment
    if compiler() is None:
        pytest.skip("no C compiler")
    exe = compile_c_host(tmp_path / "host")
    env = {}
    if setting == "fmu-env":
        env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "VIRTUAL_ENV"))}
        env.update(environment())
    lib = Path(unzipdir) / "binaries" / "linux64" / "FlatWagon.so"
    args = [str(exe), "check", str(lib), (Path(unzipdir) / "resources").as_uri(), md.guid,
            str(vr["cargo.shift_y"]), str(vr["wheel.Q[1].left"]), str(vr["cargo.mass"])]
    proc = subprocess.run(args, env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    lines = proc.stdout.splitlines()
    q = float([x for x in lines if x.startswith("Q11 ")][0].split()[1])
    sim = Simulator(Parameters({"cargo.shift_y": 0.1}))
    for k in range(100):
        sim.advance(k * H + H)
    assert q == sim.outputs()["wheel.Q[1].left"]
    assert "bad-init status 3" in lines                      # fmi2Error ...
    assert any(x.startswith("LOG 3 ") and "cargo.mass" in x for x in lines)   # ... with its message


def test_fmu_env_cli_prints_the_settings():
    proc = subprocess.run([sys.executable, "-m", "flatwagon_harness.cli", "fmu-env"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    for k in ("LD_PRELOAD=", "PYTHONHOME=", "PYTHONPATH="):
        assert f"export {k}" in proc.stdout
    import numpy
    pythonpath = [x for x in proc.stdout.splitlines() if x.startswith("export PYTHONPATH=")][0]
    assert str(Path(numpy.__file__).parent.parent) in pythonpath
