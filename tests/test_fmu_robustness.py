"""The FMU never crashes or hangs its host and refuses what it cannot do with a message:
one regression test per defect of issue 9 (states, communication steps, parameter ranges,
the bridge's messages, the start from irregular track, memory per instance).

Driven with fmpy's FMU2Slave from one extraction (fixtures of test_fmu.py)."""
from __future__ import annotations

import json
import math
import re
import sys
import zlib

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Error

from flatwagon import PAPER_VARIANT, TABLE, Parameters
from flatwagon import kernels as kn
from flatwagon.topology import N_THREE_PIECE as N     # the FMU's default bogie's coordinates
from flatwagon.simulator import Simulator
from leaks import garbage_modules, slave_classes
from test_fmu import H, Log, close, make, md, unzipdir, vr, fmu_path  # noqa: F401 (fixtures)

ETA_V = [f"track.eta_v[{w}].{j}" for w in range(1, 5) for j in ("left", "right")]
ETA_H = [f"track.eta_h[{w}].{j}" for w in range(1, 5) for j in ("left", "right")]


def unseal(data: bytes) -> dict:
    """The JSON of a serialised state: after the header line 'FLATWAGON-STATE <crc> <n>'."""
    head, body = data.split(b"\n", 1)
    crc, n = re.fullmatch(rb"FLATWAGON-STATE ([0-9a-f]{8}) ([0-9]+)", head).groups()
    assert int(n) == len(body) and int(crc, 16) == zlib.crc32(body)
    return json.loads(body)


def seal(state: dict) -> bytes:
    """A serialised state with a correct header: what a corrupted state that passes the
    checksum looks like."""
    body = json.dumps(state).encode()
    return b"FLATWAGON-STATE %08x %d\n" % (zlib.crc32(body), len(body)) + body


def stepped(md, unzipdir, vr, n=5, log=None, params=None):
    fmu = make(md, unzipdir, vr, params=params, log=log)
    for k in range(n):
        fmu.doStep(k * H, H)
    return fmu


def refused(call, log, *fragments):
    """`call` fails with fmi2Error and the log says every fragment (not an internal error)."""
    with pytest.raises(FMICallException) as exc:
        call()
    assert exc.value.status == fmi2Error
    text = log.text(fmi2Error)
    assert all(f in text for f in fragments), text
    assert "internal error" not in text and "Traceback" not in text, text
    log.messages.clear()


def still_runs(fmu, vr, t):
    """The instance goes on from t and its outputs stay finite."""
    fmu.doStep(t, H)
    out = fmu.getReal([vr["position.s"], vr["wheel.Q[1].left"]])
    assert all(map(math.isfinite, out))
    return out


# -- 1. corrupted FMU states ------------------------------------------------------------
@pytest.mark.parametrize("key, change, fragment", [
    ("q", lambda x: x[:10], f"sim.q has 10 entries instead of {N}"),
    ("v", lambda x: x + [0.0], f"sim.v has {N + 1} entries"),
    ("inputs", lambda x: x[:24], "sim.inputs has 24 entries"),
    ("work", lambda x: x[:-1], "sim.work has"),
    ("slip", lambda x: x + [0.0], "sim.slip has"),
    ("filters", lambda x: x[:3] + ["0.1"] + x[4:], "sim.filters is not a list of floats"),
    ("q", lambda x: x[:3] + [math.inf] + x[4:], "sim.q[3] is not finite"),
    ("q", lambda x: x[:3] + ["0.1"] + x[4:], "sim.q is not a list of floats"),
    ("t", lambda x: math.nan, "sim.t = nan is not a finite number"),
])
def test_corrupted_state_is_refused_and_the_instance_goes_on(md, unzipdir, vr, key, change, fragment):
    log = Log()
    fmu = stepped(md, unzipdir, vr, log=log)
    state = fmu.getFMUstate()
    good = unseal(fmu.serializeFMUstate(state))
    bad = json.loads(json.dumps(good))
    bad["sim"][key] = change(bad["sim"][key])
    restored = fmu.deSerializeFMUstate(seal(bad))
    refused(lambda: fmu.setFMUstate(restored), log, "set_fmu_state refused", fragment)
    ref = still_runs(fmu, vr, 5 * H)               # unchanged by the refused state ...
    fmu.setFMUstate(state)                         # ... and a good state still restores
    assert still_runs(fmu, vr, 5 * H) == ref
    close(fmu)


def test_a_state_handle_of_another_instance_is_refused_its_bytes_are_not(md, unzipdir, vr):
    log = Log()
    a, b = stepped(md, unzipdir, vr, log=log), stepped(md, unzipdir, vr, n=3, log=log)
    state = a.getFMUstate()
    refused(lambda: b.setFMUstate(state), log, "not a state this instance handed out")
    b.setFMUstate(b.deSerializeFMUstate(a.serializeFMUstate(state)))     # through its bytes
    assert still_runs(b, vr, 5 * H) == still_runs(a, vr, 5 * H)
    close(a)
    close(b)


def test_garbage_and_truncated_bytes_are_errors_not_fatal(md, unzipdir, vr):
    log = Log()
    fmu = stepped(md, unzipdir, vr, log=log)
    data = fmu.serializeFMUstate(fmu.getFMUstate())
    for bytes_ in (b"garbage", data[:len(data) // 2], data[:-1] + b"]", b"\0" * 64):
        refused(lambda: fmu.deSerializeFMUstate(bytes_), log, "fmi2DeSerializeFMUstate refused")
    still_runs(fmu, vr, 5 * H)
    close(fmu)



def test_every_state_mutation_of_the_fuzzer_is_refused_with_a_message(md, unzipdir, vr):
    # the fuzzer's mutations must reach the FMU's checks (the 'flags' of an older state
    # format were gone, and the mutation failed in the fuzzer: 12 "crashes" of 2000 cases)
    from fuzzing import STATE_MUTATIONS, _mutate
    log = Log()
    fmu = stepped(md, unzipdir, vr, log=log)
    data = fmu.serializeFMUstate(fmu.getFMUstate())
    fmu.setFMUstate(fmu.deSerializeFMUstate(_mutate(data, "none", md.guid)))
    for how in STATE_MUTATIONS[1:]:
        bytes_ = _mutate(data, how, md.guid)
        assert bytes_ != data, how
        if how in ("truncate", "flip", "garbage"):
            refused(lambda: fmu.deSerializeFMUstate(bytes_), log, "fmi2DeSerializeFMUstate refused")
        else:
            refused(lambda: fmu.setFMUstate(fmu.deSerializeFMUstate(bytes_)), log, "set_fmu_state refused")
    still_runs(fmu, vr, 5 * H)
    close(fmu)

def test_kernels_refuse_arrays_of_the_wrong_size():
    sim = Simulator()
    m = sim.model
    step = (sim.step, sim.reuse, sim.inputs)
    for q, out in ((sim.q[:10].copy(), sim.out), (sim.q.copy(), sim.out[:5].copy())):
        with pytest.raises(ValueError, match="size does not match"):
            kn.step_packed(q, sim.v.copy(), 0.0, 1e-3, *step, sim.slip.copy(), sim.filters.copy(), *m.packed,
                           sim._work, sim._aux, sim._acc_rows, out)
    for slip, filt, work in ((sim.slip[:-1].copy(), sim.filters.copy(), sim._work),
                             (sim.slip.copy(), sim.filters[:3].copy(), sim._work),
                             (sim.slip.copy(), sim.filters.copy(), sim._work[:-3])):
        with pytest.raises(ValueError, match="size does not match"):
            kn.step_packed(sim.q.copy(), sim.v.copy(), 0.0, 1e-3, *step, slip, filt, *m.packed,
                           work, sim._aux, sim._acc_rows, sim.out)
    with pytest.raises(ValueError, match="size does not match"):
        kn.outputs_packed(sim.q, sim.v[:41], 0.0, sim.inputs, sim.slip, sim.filters, *m.packed, sim._aux,
                          sim._acc_rows, sim.out)


# -- 2. a state of another instance -----------------------------------------------------
def test_state_of_an_instance_with_other_parameters_is_refused_naming_them(md, unzipdir, vr):
    log = Log()
    a = stepped(md, unzipdir, vr, params={"speed": 80 / 3.6, "cargo.shift_y": 0.1})
    b = stepped(md, unzipdir, vr, params={"speed": 15.0}, log=log)
    data = a.serializeFMUstate(a.getFMUstate())
    refused(lambda: b.setFMUstate(b.deSerializeFMUstate(data)), log,
            "other parameters", "cargo.shift_y = 0.1 (here 0.0)", "speed = 22.22")
    assert b.getReal([vr["speed"], vr["cargo.shift_y"]]) == [15.0, 0.0]
    still_runs(b, vr, 5 * H)
    c = stepped(md, unzipdir, vr, params={"speed": 80 / 3.6, "cargo.shift_y": 0.1})
    c.setFMUstate(c.deSerializeFMUstate(data))                   # same parameters: accepted
    assert still_runs(c, vr, 5 * H) == still_runs(a, vr, 5 * H)
    for fmu in (a, b, c):
        close(fmu)


def test_state_of_another_fmu_or_format_is_refused(md, unzipdir, vr):
    log = Log()
    fmu = stepped(md, unzipdir, vr, log=log)
    good = unseal(fmu.serializeFMUstate(fmu.getFMUstate()))
    assert good["guid"] == md.guid
    for change, fragment in (({"guid": "{another}"}, "a state of another FMU"),
                             ({"flatwagon_fmu_state": 1}, "format 1"),
                             ({"mode": 7}, "mode = 7"),
                             ({"values": good["values"][:-1]}, "values is not a list of"),
                             ({"extra": 1}, "keys")):
        restored = fmu.deSerializeFMUstate(seal({**good, **change}))
        refused(lambda: fmu.setFMUstate(restored), log, fragment)
    still_runs(fmu, vr, 5 * H)
    close(fmu)


# -- 3, 4. communication steps ------------------------------------------------------------
@pytest.mark.parametrize("t, h, fragment", [
    (5 * H, math.inf, "h = inf"),
    (5 * H, math.nan, "h = nan"),
    (5 * H, -1e-3, "h = -0.001"),
    (5 * H, 5e15, "longer than solver.max_communication_step = 60.0 s"),
    (5 * H, 1e6, "longer than solver.max_communication_step"),
    (math.inf, H, "t = inf"),
    (math.nan, H, "t = nan"),
    (-math.inf, H, "t = -inf"),
    (0.5, H, "not at t = 0.5"),
])
def test_bad_communication_step_is_refused_with_its_value(md, unzipdir, vr, t, h, fragment):
    log = Log()
    fmu = stepped(md, unzipdir, vr, log=log)
    before = fmu.getReal([vr["position.s"]])
    refused(lambda: fmu.doStep(t, h), log, "do_step", "refused", fragment)
    assert fmu.getReal([vr["position.s"]]) == before       # nothing happened ...
    still_runs(fmu, vr, 5 * H)                              # ... and it goes on from where it was
    close(fmu)


def test_a_long_step_within_the_cap_is_integrated(md, unzipdir, vr):
    # 2 s in one call: the wagon runs at 15 m/s on straight track, so s = 15 m/s · (5 ms + 2 s)
    fmu = stepped(md, unzipdir, vr, params={"speed": 15.0, "solver.max_communication_step": 2.0})
    fmu.doStep(5 * H, 2.0)
    assert fmu.getReal([vr["position.s"]])[0] == pytest.approx(15.0 * (5 * H + 2.0), rel=1e-12)
    close(fmu)
    log = Log()
    fmu = stepped(md, unzipdir, vr, params={"solver.max_communication_step": 2.0}, log=log)
    refused(lambda: fmu.doStep(5 * H, 2.5), log, "longer than solver.max_communication_step = 2.0 s")
    close(fmu)


def test_tiny_step_is_accepted_and_advances_time_exactly(md, unzipdir, vr):
    fmu = stepped(md, unzipdir, vr)
    t = 5 * H
    for h in (1e-13, 1e-12, 3e-16):
        fmu.doStep(t, h)
        t += h
    fmu.doStep(t, H)                                         # the FMU is at t exactly
    close(fmu)


def test_non_finite_start_time_is_refused(md, unzipdir, vr):
    from fmpy.fmi2 import FMU2Slave
    log = Log()
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="FlatWagon", instanceName="t0")
    fmu.instantiate(callbacks=log.callbacks)
    refused(lambda: fmu.setupExperiment(startTime=math.nan), log, "start time nan s")
    fmu.freeInstance()


# -- 5. parameter ranges ------------------------------------------------------------------
def test_declared_ranges_are_finite_and_those_of_the_parameter_table(md):
    by_name = {v.name: v for v in md.modelVariables}
    for p in TABLE:
        v = by_name[p.name]
        assert math.isfinite(p.minimum) and math.isfinite(p.maximum) and p.minimum < p.maximum, p.name
        assert (float(v.min), float(v.max)) == (p.minimum, p.maximum), p.name
        assert p.check(p.minimum) == p.minimum and p.check(p.maximum) == p.maximum, p.name


@pytest.mark.parametrize("name, value", [("central.friction_z", 1e300), ("body.inertia_x", math.inf),
                                         ("track.stiffness_z", math.inf), ("speed", 0.0),
                                         ("cargo.mass", 0.0), ("securing.damping", -math.inf)])
def test_absurd_parameter_is_refused_at_initialisation_naming_it_and_its_range(md, unzipdir, vr, name, value):
    from fmpy.fmi2 import FMU2Slave
    log = Log()
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="FlatWagon", instanceName="p")
    fmu.instantiate(callbacks=log.callbacks)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr[name]], [value])
    p = {q.name: q for q in TABLE}[name]
    refused(fmu.exitInitializationMode, log, name, f"allowed range {p.range_text()}")
    fmu.freeInstance()


@pytest.mark.parametrize("name", ["speed", "cargo.mass"])
def test_the_declared_minimum_is_accepted_and_runs(md, unzipdir, vr, name):
    # the modelDescription's min is a value the FMU takes (issue 8: min="0" was refused)
    by_name = {v.name: v for v in md.modelVariables}
    low = float(by_name[name].min)
    fmu = stepped(md, unzipdir, vr, params={name: low}, n=20)
    assert fmu.getReal([vr[name]]) == [low]
    close(fmu)


def test_range_ends_of_the_stiffest_and_lightest_parameters_have_an_equilibrium():
    # the ends most likely to lose the static equilibrium (softest springs carry the
    # 75 t load, lightest bodies); benchmarks/fuzz.py samples all the others. On the defaults
    # and on the paper's variant (track.stiffness_z's minimum is 10 MN/m: at 2 MN/m the
    # default pair's wheels sink 51 mm into their rails and have no equilibrium)
    names = ["central.stiffness_z", "track.stiffness_z", "axlebox.stiffness_z", "cargo.mass", "speed"]
    by_name = {p.name: p for p in TABLE}
    for variant in ({}, PAPER_VARIANT):
        for name in names:
            for x in (by_name[name].minimum, by_name[name].maximum):
                sim = Simulator(Parameters({**variant, name: x}))
                sim.advance(0.01)
                assert np.isfinite(sim.out).all(), (variant, name, x)


# -- 6. the bridge's own messages ---------------------------------------------------------
def test_bridge_messages_reach_the_host_as_text(md, unzipdir, vr):
    """The bridge's own refusals are formatted and carry the host's instance name."""
    log = Log()
    fmu = make(md, unzipdir, vr, log=log, name="wagon 7")
    with pytest.raises(FMICallException):
        fmu.getStatus(0)
    text = log.text(fmi2Error)
    assert "fmi2GetStatus(fmi2DoStepStatus) refused: the FMU never returns fmi2Pending" in text, text
    assert "%s" not in text, text
    assert log.names[-1] == "wagon 7"
    close(fmu)


# -- 7. the start on irregular track ------------------------------------------------------
def test_static_equilibrium_on_in_limit_vertical_and_lateral_irregularities(md, unzipdir, vr):
    eta_v = np.array([-4, 0, 4, -2, 2, -4, 0, 4]) * 1e-3
    eta_h = np.array([-2, 1, -1, 2, 0, -2, 1, -1]) * 1e-3
    inputs = {**dict(zip(ETA_V, eta_v)), **dict(zip(ETA_H, eta_h))}
    fmu = make(md, unzipdir, vr, inputs=inputs)
    Q = fmu.getReal([vr[f"wheel.Q[{w}].{j}"] for w in range(1, 5) for j in ("left", "right")])
    # at rest the wheel loads carry the weight: sum Q = m g (wagon + cargo)
    m = Parameters()
    total = (m["body.mass"] + m["cargo.mass"] + 2 * m["bolster.mass"] + 4 * m["sideframe.mass"]
             + 4 * m["wheelset.mass"])
    assert sum(Q) == pytest.approx(total * m["gravity"], rel=1e-6)
    still_runs(fmu, vr, 0.0)
    close(fmu)



def test_start_at_the_declared_ends_of_the_irregularity_inputs(md, unzipdir, vr):
    """Irregularities at the modelDescription's min/max: every one has a static equilibrium
    (exitInitializationMode OK). On the uniform offsets the wagon then runs, and on the twist
    corner (opposite ±max cross-levels under the two bogies, test_static.py) too: the body
    twists on its lifting centre plates and the unloaded wheels keep 1.8–3.2 kN (native
    model). On the corner η_v = (+max, −max), η_h = (−max, +max) (left, right) of every
    wheelset the gauge is 2 × max narrower, a flange is past its rail at rest and the first
    doStep says so (fmi2Error, derailment). On the paper's variant (its flange rises without
    end): on the default profile pair the twist corner lifts a wheel at the first doStep."""
    var = {v.name: v for v in md.modelVariables}
    ends = {(float(var[n].min), float(var[n].max)) for n in ETA_V + ETA_H}
    assert len(ends) == 1
    low, high = ends.pop()
    assert low == -high
    side = np.array([1.0, -1.0] * 4)
    twist = np.array([1.0, -1.0, 1.0, -1.0, -1.0, 1.0, -1.0, 1.0])
    for eta_v, eta_h in ((np.ones(8), np.ones(8)), (-np.ones(8), -np.ones(8))):
        fmu = make(md, unzipdir, vr, params=PAPER_VARIANT, inputs={**dict(zip(ETA_V, high * eta_v)), **dict(zip(ETA_H, high * eta_h))})
        still_runs(fmu, vr, 0.0)
        close(fmu)
    fmu = make(md, unzipdir, vr, params=PAPER_VARIANT, inputs={**dict(zip(ETA_V, high * twist)), **dict(zip(ETA_H, high * side))})
    still_runs(fmu, vr, 0.0)
    close(fmu)
    log = Log()
    fmu = make(md, unzipdir, vr, params=PAPER_VARIANT, log=log, inputs={**dict(zip(ETA_V, high * side)), **dict(zip(ETA_H, -high * side))})
    refused(lambda: fmu.doStep(0.0, H), log, "derailment at t = 0.0005 s", "climbed beyond the flange height")
    close(fmu)

# -- 8. memory per instance ---------------------------------------------------------------
def test_instantiation_makes_no_new_slave_class(md, unzipdir, vr):
    # pythonfmu executes the slave file again at every instantiation and keeps every class
    # it finds there: the slave hands back the class of the first execution
    close(make(md, unzipdir, vr))
    before, path = slave_classes("FlatWagon", "flatwagon_fmu_slave"), list(sys.path)
    for _ in range(3):
        close(make(md, unzipdir, vr))
    assert slave_classes("FlatWagon", "flatwagon_fmu_slave") == before == 1
    assert sys.path == path          # pythonfmu's extra entry for the resources folder is dropped


def test_a_freed_instance_leaves_nothing_to_the_garbage_collector(md, unzipdir, vr):
    # (~25 KiB of RSS per cycle when it did, benchmarks/memory.py)
    fmu = make(md, unzipdir, vr)
    fmu.doStep(0.0, H)
    owners = garbage_modules(lambda: close(fmu))
    assert not [m for m in owners if m.startswith(("flatwagon_fmu_slave", "_flatwagon_fmu_"))]
