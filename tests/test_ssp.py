"""dist/TrackLayout.fmu (the track model as an FMU) and dist/WagonOnTrack.ssp in the SSP
masters: the project's own (run_ssp), fmpy's simulate_ssp and libcosim, against `flatwagon run`."""
from __future__ import annotations

import sys
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from flatwagon_harness.fmu.build import SCENARIO_EXAMPLES, TRACK_REFERENCE_XML, check_reference
from flatwagon_harness.fmu.ssp import (DEFAULT_SCENARIO, build_ssp, run_ssp, run_ssp_fmpy, run_ssp_libcosim,
                                       validate_ssp)
from flatwagon_harness.run.scenario_file import load_scenario, run_in_window
from flatwagon_harness.run.simulation import run_fmu
from leaks import garbage_modules, slave_classes
from test_fmu import Log, make
from test_fmu_robustness import refused, seal, unseal

SHORT = """
name = "ssp check"
[run]
speed_kmh = 80.0
duration = 1.5
start = -10.0
communication_step = 0.001
output_interval = 0.001
[parameters]
centre_plate.friction_law = 0
contact.profile = "paper"
contact.creep_law = "carter"
[parameters.cargo]
shift_y = 0.1
[[track.segments]]
type = "tangent"
length = 5.0
[[track.segments]]
type = "transition"
length = 20.0
radius = 300.0
cant = 0.1
[[track.segments]]
type = "curve"
length = 100.0
radius = 300.0
cant = 0.1
"""
IRREGULAR = SHORT + '[track.irregularities]\nspectrum = "ORE-B176-low"\nseed = 3\nrun_in = 20.0\n'
SIGNALS = ["body.y", "body.roll", "wheelset.y[1]", "wheel.Q[1].left", "wheel.Q[1].right", "wheel.Y[1].right",
           "safety.max_YQ", "cargo.force[1]"]


@pytest.fixture(scope="module")
def md(track_fmu):
    return read_model_description(str(track_fmu))


def _track_instance(track_fmu, unzip, md, scenario=None, params=None, log=None):
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier="TrackLayout", instanceName="track")
    fmu.instantiate(callbacks=None if log is None else log.callbacks)
    fmu.setupExperiment(startTime=0.0)
    if scenario is not None:
        fmu.setString([vr["track.scenario"]], [scenario])
    for k, x in (params or {}).items():
        fmu.setReal([vr[k]], [x])
    fmu.enterInitializationMode()
    return fmu, vr


def test_track_fmu_model_description_matches_checked_in_reference(track_fmu):
    diff = check_reference(track_fmu, TRACK_REFERENCE_XML)
    assert diff is None, (f"the built modelDescription.xml differs from {TRACK_REFERENCE_XML}; if intended, "
                          f"run `flatwagon build --update-reference`:\n{diff}")


def test_track_fmu_passes_fmpy_validation_and_has_the_wagon_inputs_as_outputs(track_fmu, wagon_fmu, md):
    from fmpy.validation import validate_fmu
    assert validate_fmu(str(track_fmu)) == []
    wagon = read_model_description(str(wagon_fmu))
    wagon_inputs = [(v.name, v.unit) for v in wagon.modelVariables if v.causality == "input"]
    outputs = [(v.name, v.unit) for v in md.modelVariables if v.causality == "output"]
    # the wagon's first 24 inputs; the rest are an external track's rail (rail.*)
    assert outputs == wagon_inputs[:24] and len(outputs) == 24
    assert all(name.startswith("rail.") for name, _ in wagon_inputs[24:])
    assert [(v.name, v.type) for v in md.modelVariables if v.causality in ("input", "parameter")] == [
        ("position.s", "Real"), ("wagon.half_base", "Real"), ("bogie.half_wheelbase", "Real"),
        ("track.scenario", "String"), ("track.run_in", "Real")]
    assert all(u.dependencies and u.dependencies[0].name == "position.s" for u in md.outputs)
    assert "numba" not in " ".join(zipfile.ZipFile(track_fmu).namelist())
    assert "import numba" not in zipfile.ZipFile(track_fmu).read(
        "resources/tracklayout_model/model.py").decode()


def test_track_fmu_answers_gets_from_its_value_buffer(track_fmu, md, tmp_path):
    """The status bridge answers fmi2GetReal from the slave's value buffer while the outputs
    there are those of position.s now: one Python call per new position, however many
    one-variable gets a host makes (OMSimulator: one per connection and per result column,
    each of which went through Python before); a new position or a restored state is
    computed afresh. The set of position.s and doStep are the bridge's alone (position.s of
    its feedthrough kind; armed with nothing to step): neither enters Python."""
    import gc
    unzip = extract(str(track_fmu), unzipdir=str(tmp_path / "u"))
    fmu, vr = _track_instance(track_fmu, unzip, md)
    fmu.exitInitializationMode()
    fmu.setReal([vr["position.s"]], [-123.25])        # finds this instance's Python slave
    slave, = [o for o in gc.get_objects() if type(o).__name__ == "TrackLayout" and hasattr(o, "_flags")
              and o._values[0] == -123.25]
    calls, entered = [], []
    python_get, python_set, python_step = slave.get_real, slave.set_real, slave.do_step
    slave.get_real = lambda vrs: calls.append(list(vrs)) or python_get(vrs)
    slave.set_real = lambda vrs, values: entered.append("set") or python_set(vrs, values)
    slave.do_step = lambda t, h: entered.append("doStep") or python_step(t, h)
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    seen = {}
    try:
        for k, s in enumerate((0.0, 37.25, 12.5)):
            fmu.setReal([vr["position.s"]], [s])
            calls.clear()
            one_by_one = [fmu.getReal([r])[0] for r in outs]
            assert len(calls) == 1 and fmu.getReal(outs) == one_by_one and len(calls) == 1
            seen[s] = one_by_one
            fmu.doStep(k * 1e-3, 1e-3)
            assert fmu.getReal(outs) == one_by_one and len(calls) == 1     # no dynamics: the same
        assert seen[0.0] != seen[37.25] != seen[12.5] and entered == []
        state = fmu.getFMUstate()
        fmu.setReal([vr["position.s"]], [37.25])
        assert fmu.getReal(outs) == seen[37.25]
        fmu.setFMUstate(state)
        assert fmu.getReal(outs) == seen[12.5]
        fmu.freeFMUstate(state)
    finally:
        del slave.get_real, slave.set_real, slave.do_step
        fmu.terminate()
        fmu.freeInstance()


@pytest.mark.parametrize("scenario", ["paper_curve.toml", "measured_track.toml", "text"])
def test_track_fmu_outputs_are_the_track_model_at_the_wheelsets(track_fmu, md, tmp_path, scenario):
    unzip = extract(str(track_fmu), unzipdir=str(tmp_path / "u"))
    if scenario == "text":
        path = tmp_path / "irr.toml"
        path.write_text(IRREGULAR)
        value = IRREGULAR
    else:
        path = SCENARIO_EXAMPLES / scenario
        value = scenario
    sc = load_scenario(path)
    l, l1, run_in = 4.2, 0.9, 15.0               # the FMU's geometry and run-in, not the scenario's
    if sc.track_info["irregularities"]["run_in_m"]:
        run_in = sc.track_info["irregularities"]["run_in_m"]     # a scenario's own is kept
    fmu, vr = _track_instance(track_fmu, unzip, md, value, {"wagon.half_base": l, "bogie.half_wheelbase": l1,
                                                            "track.run_in": run_in})
    fmu.exitInitializationMode()
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    x_w = np.array([l + l1, l - l1, -l + l1, -l - l1])
    track = type(sc.track)(sc.layout, sc.irregularities, run_in=run_in_window(None, sc.start, x_w, run_in))
    for k, s in enumerate([0.0, 0.7, 12.0, 130.25, 160.0]):
        fmu.setReal([vr["position.s"]], [s])
        got = fmu.getReal(outs)
        fmu.doStep(k * 1e-3, 1e-3)
        np.testing.assert_array_equal(got, track.fmu_inputs(sc.start + s, x_w))
        if s == 0.0:
            assert not np.any(got[8:]), "the run starts on perfect track (run-in)"
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.parametrize("scenario, params", [(SHORT.replace('"tangent"', '"tangnet"'), {}),
                                              (IRREGULAR, {"track.run_in": 5.0})])
def test_track_fmu_refuses_a_bad_scenario_at_initialisation(track_fmu, md, tmp_path, scenario, params):
    """A scenario with a typo; a scenario whose run-in differs from track.run_in."""
    unzip = extract(str(track_fmu), unzipdir=str(tmp_path / "u"))
    fmu, _ = _track_instance(track_fmu, unzip, md, scenario, params)
    with pytest.raises(FMICallException) as exc:
        fmu.exitInitializationMode()
    assert exc.value.status == 3                  # fmi2Error, through the status bridge
    fmu.freeInstance()


def test_track_fmu_defaults_run_the_packed_scenario(track_fmu, md, tmp_path):
    """No string to set: track.scenario's default is the scenario packed with the FMU
    (paper_curve.toml in dist/TrackLayout.fmu), with its run-in as track.run_in's default."""
    unzip = extract(str(track_fmu), unzipdir=str(tmp_path / "u"))
    fmu, vr = _track_instance(track_fmu, unzip, md)
    fmu.exitInitializationMode()
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    fmu.setReal([vr["position.s"]], [130.25])
    sc = load_scenario(DEFAULT_SCENARIO)
    np.testing.assert_array_equal(fmu.getReal(outs), sc.track.fmu_inputs(sc.start + 130.25, sc.wheelset_x))
    fmu.terminate()
    fmu.freeInstance()


def _track_cycle(track_fmu, unzip, md, free=True):
    """An instance initialised and stepped, freed (free=False: returned as it is)."""
    fmu, vr = _track_instance(track_fmu, unzip, md)
    fmu.exitInitializationMode()
    for k in range(10):
        fmu.setReal([vr["position.s"]], [k * 0.02])
        fmu.doStep(k * 1e-3, 1e-3)
    fmu.getReal([vr["track.eta_v[1].left"]])
    fmu.terminate()
    if not free:
        return fmu
    fmu.freeInstance()


def test_track_fmu_instantiation_makes_no_new_slave_class(track_fmu, md, tmp_path):
    # pythonfmu executes the slave file again at every instantiation and keeps every class
    # it finds there: the slave hands back the class of the first execution
    unzip = extract(str(track_fmu), unzipdir=str(tmp_path / "u"))
    _track_cycle(track_fmu, unzip, md)
    before, path = slave_classes("TrackLayout", "tracklayout_fmu_slave"), list(sys.path)
    for _ in range(3):
        _track_cycle(track_fmu, unzip, md)
    assert slave_classes("TrackLayout", "tracklayout_fmu_slave") == before == 1
    assert sys.path == path          # pythonfmu's extra entry for the resources folder is dropped


def test_a_freed_track_fmu_instance_leaves_nothing_to_the_garbage_collector(track_fmu, md, tmp_path):
    # as FlatWagon's (test_fmu_robustness): ~55 KiB of RSS per instance cycle when it did
    unzip = extract(str(track_fmu), unzipdir=str(tmp_path / "u"))
    fmu = _track_cycle(track_fmu, unzip, md, free=False)
    owners = garbage_modules(fmu.freeInstance)
    assert not [m for m in owners if m.startswith(("tracklayout_fmu_slave", "_tracklayout_fmu_"))]


def _stepped_track(track_fmu, unzip, md, s, scenario=None, log=None):
    """An initialised instance stepped once at position.s = s, and its output value references."""
    fmu, vr = _track_instance(track_fmu, unzip, md, scenario, log=log)
    fmu.exitInitializationMode()
    fmu.setReal([vr["position.s"]], [s])
    fmu.doStep(0.0, 1e-3)
    return fmu, vr, [v.valueReference for v in md.modelVariables if v.causality == "output"]


def _bits(values):
    return np.array(values).tobytes()        # bit-identical: -0.0 is not 0.0


def test_track_fmu_serialised_state_restores_bit_identically(track_fmu, md, tmp_path):
    # the status bridge refused every serialised TrackLayout state: pythonfmu's plain JSON
    # lacked the header it checks ("not a serialised FlatWagon FMU state (no header)")
    unzip = extract(str(track_fmu), unzipdir=str(tmp_path / "u"))
    a, vr, outs = _stepped_track(track_fmu, unzip, md, 130.25)
    saved = _bits(a.getReal(outs))
    assert np.any(np.frombuffer(saved)[8:]), "irregular track: outputs worth comparing"
    state = a.getFMUstate()
    data = a.serializeFMUstate(state)
    assert data.startswith(b"FLATWAGON-STATE ") and unseal(data)["guid"] == md.guid
    a.setReal([vr["position.s"]], [131.5])
    a.doStep(1e-3, 1e-3)
    continued = _bits(a.getReal(outs))
    # into the same instance, and into one initialised with another scenario (a state holds
    # the parameters): the outputs of the saved point, then those of the continuation
    b, _, _ = _stepped_track(track_fmu, unzip, md, 3.0, scenario=IRREGULAR)
    for fmu in (a, b):
        restored = fmu.deSerializeFMUstate(data)
        fmu.setFMUstate(restored)
        fmu.freeFMUstate(restored)
        assert _bits(fmu.getReal(outs)) == saved
        fmu.setReal([vr["position.s"]], [131.5])
        fmu.doStep(1e-3, 1e-3)
        assert _bits(fmu.getReal(outs)) == continued
    a.freeFMUstate(state)
    for fmu in (a, b):
        fmu.terminate()
        fmu.freeInstance()


def test_track_fmu_refuses_damaged_and_foreign_states_and_goes_on(track_fmu, wagon_fmu, md, tmp_path):
    unzip = extract(str(track_fmu), unzipdir=str(tmp_path / "u"))
    wagon_unzip = extract(str(wagon_fmu), unzipdir=str(tmp_path / "w"))
    wagon_md = read_model_description(wagon_unzip)
    wagon_vr = {v.name: v.valueReference for v in wagon_md.modelVariables}
    log = Log()
    fmu, vr, outs = _stepped_track(track_fmu, unzip, md, 130.25, log=log)
    wagon = make(wagon_md, wagon_unzip, wagon_vr, log=log)
    wagon.doStep(0.0, 1e-3)
    data = fmu.serializeFMUstate(fmu.getFMUstate())
    wagon_data = wagon.serializeFMUstate(wagon.getFMUstate())
    fmu.setReal([vr["position.s"]], [12.0])
    before = _bits(fmu.getReal(outs))
    for bytes_ in (b"garbage", data[:len(data) // 2], data[:-1] + b"]", b"\0" * 64):
        refused(lambda: fmu.deSerializeFMUstate(bytes_), log, "fmi2DeSerializeFMUstate refused")
    good = unseal(data)
    for bytes_, fragment in ((wagon_data, "not a TrackLayout FMU state of format 3 (format None)"),
                             (seal({**good, "guid": "{another}"}), "a state of another FMU"),
                             (seal({**good, "tracklayout_fmu_state": 1}), "format 1"),
                             (seal({**good, "values": good["values"][:-1]}), "values is not a list of 27 floats"),
                             (seal({**good, "values": ["0.1"] * 27}), "values is not a list of 27 floats"),
                             (seal({**good, "extra": 1}), "keys"),
                             (seal({**good, "initialised": 1}), "initialised = 1 has the wrong type"),
                             (seal({**good, "scenario": None}), "scenario = None has the wrong type"),
                             (seal({**good, "scenario": "no_such.toml"}), "track.scenario cannot be used here")):
        refused(lambda: fmu.setFMUstate(fmu.deSerializeFMUstate(bytes_)), log, "set_fmu_state refused", fragment)
        assert _bits(fmu.getReal(outs)) == before, fragment      # the instance is unchanged
    refused(lambda: wagon.setFMUstate(wagon.deSerializeFMUstate(data)), log,
            "not a FlatWagon FMU state of format 3 (format None)")
    fmu.doStep(1e-3, 1e-3)
    for f in (fmu, wagon):
        f.terminate()
        f.freeInstance()


@pytest.fixture(scope="module")
def short_ssps(wagon_fmu, track_fmu, tmp_path_factory):
    d = tmp_path_factory.mktemp("ssp")
    out = {}
    for key, text in (("perfect", SHORT), ("irregular", IRREGULAR)):
        (d / f"{key}.toml").write_text(text)
        out[key] = (build_ssp(d / f"{key}.ssp", d / f"{key}.toml", wagon_fmu, track_fmu),
                    run_fmu(wagon_fmu, load_scenario(d / f"{key}.toml")))
    return out


def test_ssp_passes_fmpy_schema_and_fmu_validation(wagon_fmu, track_fmu, short_ssps, tmp_path):
    default = build_ssp(tmp_path / "WagonOnTrack.ssp", DEFAULT_SCENARIO, wagon_fmu, track_fmu)
    for ssp in (default, short_ssps["irregular"][0]):
        assert validate_ssp(ssp) == []
    names = zipfile.ZipFile(default).namelist()
    assert sorted(names) == ["SystemStructure.ssd", "resources/FlatWagon.fmu", "resources/FlatWagon.ssv",
                             "resources/TrackLayout.fmu", "resources/TrackLayout.ssv"]
    ssd = zipfile.ZipFile(default).read("SystemStructure.ssd").decode()
    assert ssd.count("<ssd:Connection ") == 25
    assert '<osp:FixedStepAlgorithm baseStepSize="0.001"/>' in ssd and 'oms:FixedStepMaster' in ssd
    for name in ("FlatWagon.ssv", "TrackLayout.ssv"):            # Real values only
        ssv = zipfile.ZipFile(default).read(f"resources/{name}").decode()
        assert ssv.count("<ssv:Parameter ") == ssv.count("<ssv:Real ") > 0, ssv
    assert 'startElement="FlatWagon" startConnector="position.s" endElement="TrackLayout"' in ssd


@pytest.fixture(scope="module")
def flextrack_ssp(built, tmp_path_factory):
    from flatwagon_harness.fmu.ssp import build_flextrack_ssp
    return build_flextrack_ssp(tmp_path_factory.mktemp("flex") / "WagonOnFlexTrack.ssp", DEFAULT_SCENARIO,
                               built["wagon"], built["track"], built["flextrack"])


@pytest.mark.parametrize("which", ["track", "flextrack", "lumpedtrack"])
def test_ssp_has_no_loop_in_the_graph_hosts_order_their_exchanges_by(which, request, tmp_path):
    """The SSD's connections and the FMUs' ModelStructure (an unknown without `dependencies`
    depends on every input) are the graphs a master orders its exchanges by, at
    initialisation (InitialUnknowns) and in steps (Outputs): both acyclic in the three SSPs, so
    no host solves a connection as an algebraic loop (OMSimulator iterated the wagon-track one
    before FlatWagon declared its initial unknowns' dependencies, and the wagon-FlexTrack one,
    36 variables: rail.z -> the wagon's wheelset.s -> FlexTrack's rail.z, before wheelset.s
    was declared to depend on the geometry alone)."""
    from fmpy.ssp.ssd import find_components, read_ssd
    ssp = {"track": lambda: request.getfixturevalue("short_ssps")["irregular"][0],
           "flextrack": lambda: request.getfixturevalue("flextrack_ssp"),
           "lumpedtrack": lambda: request.getfixturevalue("lumped_runs")[2]}[which]()
    ssd = read_ssd(str(ssp))
    edges = {}
    with zipfile.ZipFile(ssp) as z:
        for comp in find_components(ssd.system):
            md = read_model_description(z.extract(comp.source, tmp_path))
            knowns = [v.name for v in md.modelVariables if v.causality in ("input", "parameter")]
            for section in ("outputs", "initialUnknowns"):
                graph = edges.setdefault(section, {})
                for u in getattr(md, section):
                    deps = knowns if u.dependencies is None else [v.name for v in u.dependencies]
                    for d in deps:
                        graph.setdefault(f"{comp.name}.{d}", set()).add(f"{comp.name}.{u.variable.name}")
    for graph in edges.values():
        for c in ssd.system.connections:
            graph.setdefault(f"{c.startElement}.{c.startConnector}", set()).add(f"{c.endElement}.{c.endConnector}")
    assert "FlatWagon.track.curvature[1]" in edges["initialUnknowns"]       # the wagon's initial state follows the track
    for section, graph in edges.items():
        state = {}          # depth-first search: 1 on the path, 2 done

        def visit(node, path):
            state[node] = 1
            for nxt in graph.get(node, ()):
                assert state.get(nxt) != 1, f"{section}: loop {' -> '.join(path + [node, nxt])}"
                if nxt not in state:
                    visit(nxt, path + [node])
            state[node] = 2
        for node in list(graph):
            if node not in state:
                visit(node, [])


def _compare(time, ssp_values, native, rel):
    worst = {}
    for n in SIGNALS:
        want = native.outputs[n]
        got = np.interp(native.time, time, ssp_values[f"FlatWagon.{n}"])
        worst[n] = np.max(np.abs(got - want)) / np.max(np.abs(want))
    assert max(worst.values()) < rel, worst
    return worst


def test_ssp_gauss_seidel_agrees_with_flatwagon_run(short_ssps):
    """The wagon steps with the track at its own position at the start of each step, as
    `flatwagon run` feeds it; the only difference: TrackLayout reads FlatWagon's position.s,
    which includes the body's longitudinal displacement body.x (< 1 mm here), where
    `flatwagon run` uses the nominal v*t. Measured: < 1e-3 of each signal's peak."""
    ssp, native = short_ssps["irregular"]
    time, values = run_ssp(ssp, master="gauss-seidel")
    assert len(time) == len(native.time) and time[-1] == pytest.approx(1.5)
    _compare(time, values, native, 3e-3)


def test_ssp_jacobi_agrees_within_the_one_step_delay(short_ssps):
    """Jacobi exchange: the track reaches the wagon one step (22 mm at 80 km/h) late, which
    shifts the irregularity seen by every wheel by dη/ds·22 mm (metre wavelengths: a few %
    of the contact-force excitation). Measured: < 3 % of each signal's peak; bound 6 %. On the
    paper's variant (SHORT's parameters, bogie.model at its default 0); on the default profile
    pair the largest is 8.2 %, not yet looked into."""
    ssp, native = short_ssps["irregular"]
    time, values = run_ssp(ssp, master="jacobi")
    _compare(time, values, native, 6e-2)


def test_ssp_refuses_a_scenario_that_does_not_start_on_perfect_track(wagon_fmu, track_fmu, tmp_path):
    (tmp_path / "s.toml").write_text(IRREGULAR.replace("run_in = 20.0\n", ""))
    with pytest.raises(ValueError, match="run_in"):
        build_ssp(tmp_path / "s.ssp", tmp_path / "s.toml", wagon_fmu, track_fmu)


def test_fmpy_simulate_ssp_unmodified_agrees_with_flatwagon_run(short_ssps):
    """fmpy's own simulate_ssp, unpatched (the SSD's bindings handed over as its parameter_set,
    as it does not read them): it starts the FMUs from zero inputs, which the run-in makes the
    true inputs, and exchanges Jacobi; its rows carry the values at time + step_size.
    Same bound as the Jacobi master (docs/ssp.md)."""
    ssp, native = short_ssps["irregular"]
    res = run_ssp_fmpy(ssp, stop_time=1.5, step_size=1e-3)
    time = res["time"] + 1e-3
    values = {n: res[n] for n in res.dtype.names}
    _compare(time, values, native, 6e-2)


def test_libcosim_runs_the_ssp_file_and_agrees_with_flatwagon_run(short_ssps):
    """libcosim (OSP) from the SSP file alone, no step given: the step comes from the SSD's
    FixedStepAlgorithm annotation, the parameters from the SSV bindings; it steps all FMUs in
    parallel and exchanges after the step (Jacobi): same bound (docs/ssp.md)."""
    pytest.importorskip("libcosimpy")
    ssp, native = short_ssps["irregular"]
    time, values = run_ssp_libcosim(ssp, output_interval=1e-3, outputs=SIGNALS)
    assert time[-1] == pytest.approx(1.5)
    _compare(time, values, native, 6e-2)


def test_wagon_on_flextrack_ssp_runs_in_three_masters(flextrack_ssp):
    """dist/WagonOnFlexTrack.ssp (FlatWagon with its external track, FlexTrack, TrackLayout):
    fmpy's schema validation, then 20 ms of the paper's curve start (H = 1e-4 s, FLEX_STEP) in
    this module's Jacobi master, in libcosim from the SSP file alone and in fmpy's simulate_ssp:
    all run, starting at rest on the track loaded statically (FlexTrack's reference loads); the
    first two agree (the same Jacobi exchange) to 1e-9 of the wheel load; fmpy's, whose first
    step passes zeros (the track starts a step later), stays within 5 % of the static load."""
    from flatwagon_harness.fmu.ssp import FLEX_STEP
    ssp = flextrack_ssp
    assert validate_ssp(ssp) == []
    times, ours = run_ssp(ssp, stop_time=0.02, step_size=FLEX_STEP, output_interval=0.01, master="jacobi")
    q = ours["FlatWagon.wheel.Q[1].left"]
    assert abs(q[0] - q[-1]) < 0.05 * q[0]                  # still on the rail, near its static load
    t_cosim, theirs = run_ssp_libcosim(ssp, stop_time=0.02, output_interval=0.01, outputs=("wheel.Q[1].left",))
    assert theirs["FlatWagon.wheel.Q[1].left"][-1] == pytest.approx(q[-1], rel=1e-9)
    fmpy_q = run_ssp_fmpy(ssp, stop_time=0.02, step_size=FLEX_STEP)["FlatWagon.wheel.Q[1].left"]
    assert np.max(np.abs(fmpy_q - q[0])) < 0.05 * q[0]


# the paper's curve entry (60 m clothoid to R = 600 m, 100 mm cant, perfect track), the front
# wheelset 0.5 m before the clothoid at t = 0; the wagon's solver step the finest communication
# step, so that every run takes the same solver steps
CURVE_ENTRY = """
name = "curve entry"
[run]
speed_kmh = 80.0
duration = 0.2
start = -5.285
communication_step = 0.0001
output_interval = 0.01
[parameters.cargo]
shift_x = 0.77
shift_y = 0.1
[parameters.solver]
step = 2.5e-5
[[track.segments]]
type = "tangent"
length = 1.0
[[track.segments]]
type = "transition"
length = 60.0
radius = 600.0
cant = 0.1
[[track.segments]]
type = "curve"
length = 100.0
radius = 600.0
cant = 0.1
"""
LUMPED_STEPS = (1e-4, 5e-5, 2.5e-5)
LUMPED_SIGNALS = ("wheel.Q[1].left", "wheel.Y[1].right", "wheelset.y[1]", "cargo.force[1]")


@pytest.fixture(scope="module")
def lumped_runs(built, tmp_path_factory):
    """WagonOnLumpedTrack.ssp for the curve entry at three communication steps, run in libcosim
    from the SSP files alone (0.2 s each), and the internal-track run of the same scenario."""
    pytest.importorskip("libcosimpy")
    from flatwagon_harness.fmu.ssp import build_lumpedtrack_ssp
    d = tmp_path_factory.mktemp("lumped")
    (d / "entry.toml").write_text(CURVE_ENTRY)
    runs = {}
    for H in LUMPED_STEPS:
        ssp = build_lumpedtrack_ssp(d / f"entry_{H:g}.ssp", d / "entry.toml", built["wagon"], built["track"],
                                    built["lumpedtrack"], step=H)
        runs[H] = run_ssp_libcosim(ssp, output_interval=0.01, outputs=LUMPED_SIGNALS)
    return runs, run_fmu(built["wagon"], load_scenario(d / "entry.toml")), ssp


@pytest.mark.parametrize("name", LUMPED_SIGNALS)
def test_wagon_on_lumpedtrack_ssp_converges_at_first_order_to_the_internal_track(lumped_runs, name):
    """FlatWagon (track.model = 1) and LumpedTrack.fmu, the internal track's elements as an FMU,
    through the SSP in libcosim (Jacobi, zero-order hold; TrackLayout's inputs also one step
    late): first order in the communication step H, the differences of successive halvings
    falling by 2 (order printed). The first-order extrapolated limit differs from the internal-
    track run by what the models differ in: the Hertz spring in series with the track spring
    (k_z/k_H = 4.8 %, the internal wheel carries its rail rigidly) and the start, the wagon's
    equilibrium on rigid rails with the track preloaded under it (reference.Q, reference.Y)
    instead of the coupled equilibrium: the rails' static sag and spread (1.5-1.8 mm, 0.2 mm)
    are not under the wagon, as if the internal track had them as a constant irregularity (the
    wheel loads 48 N apart at rest, the wagon 0.2 mm further right: displacements are compared
    from their first sample), and over this short run the wagon's response to the clothoid's
    start differs by up to 0.9 kN in the wheel load (measured: 0.7 % of the peak in Q, 1.6 % in
    Y, 3.4 % in cargo.force, a signal through zero, 0.7 % in wheelset.y): within 5 % of each
    signal's peak (max |difference| / max |signal|, as test_ssp's other comparisons; the Jacobi
    masters' bound against `flatwagon run` is 6 %)."""
    runs, internal, _ = lumped_runs
    x = [runs[H][1][f"FlatWagon.{name}"] for H in LUMPED_STEPS]
    for H in LUMPED_STEPS:
        assert runs[H][0] == pytest.approx(internal.time[1:], abs=1e-9)
    d1, d2 = np.max(np.abs(x[0] - x[1])), np.max(np.abs(x[1] - x[2]))
    order = np.log2(d1 / d2)
    want = internal.outputs[name][1:]
    if name == "wheelset.y[1]":
        x, want = [v - v[0] for v in x], want - want[0]
    peak = np.max(np.abs(want))
    gap = np.max(np.abs(2 * x[2] - x[1] - want)) / peak
    print(f"{name}: differences {d1:.3g}, {d2:.3g} -> order {order:.2f}; limit vs internal {gap:.2%} of {peak:.3g}")
    assert 0.7 < order < 1.6
    assert gap < 0.05
