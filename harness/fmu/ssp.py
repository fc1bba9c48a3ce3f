"""dist/WagonOnTrack.ssp: FlatWagon.fmu and TrackLayout.fmu connected (SSP 1.0), and a runner.

    build_ssp("dist/WagonOnTrack.ssp", "harness/scenarios/paper_curve.toml") -> Path
    run_ssp("dist/WagonOnTrack.ssp") -> (time, {"FlatWagon.body.y": values, ...})

The SSP (a zip) holds SystemStructure.ssd, resources/FlatWagon.fmu, resources/TrackLayout.fmu
and one parameter set per component (resources/FlatWagon.ssv, resources/TrackLayout.ssv),
bound to its component by a ParameterBinding. The system connects TrackLayout's 24 outputs
to FlatWagon's 24 inputs (same names) and FlatWagon's `position.s` back to TrackLayout's
`position.s`. This loop is well posed in co-simulation: FlatWagon's outputs have no direct
feedthrough (the track it sees over a step acts through its state only), so a master
exchanges values once per communication step, and the track reaches the wagon one step
late (in fmpy's Jacobi master: the inputs of the step from t_k are the track at the
position of t_(k-1)). docs/ssp.md has the details and the measured agreement with
`flatwagon run`.

Self-contained FMUs (`flatwagon build`'s default) share one Python in the SSP: TrackLayout's
copy, the first component, carries it, FlatWagon's copy runs on it (fmu/bundle.py
share_runtime).

The scenario travels inside the SSP's copy of TrackLayout.fmu, as the scenario packed with
it (resources/scenarios/scenario.toml, the default of its `track.scenario`; the whole TOML
text, so the irregularities are generated exactly as `flatwagon run` generates them): the SSV
files bind only Real values (FlatWagon: the scenario's parameter overrides; TrackLayout: the
wagon geometry and the run-in of the irregularities). The SSD carries OMSimulator's
fixed-step master and OSP's FixedStepAlgorithm annotations at the scenario's communication step.

Runners: `run_ssp` (a fixed-step master on fmpy's SSD reader that initialises the loop as an
SSP tool should), `run_ssp_fmpy` (fmpy's `simulate_ssp` unmodified; it ignores the SSD's
ParameterBindings, so they are handed to it as its parameter_set) and `run_ssp_libcosim`
(libcosim from the SSP file alone).
"""
from __future__ import annotations

import tomllib
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

from .build import DEFAULT_SCENARIO, TRACK_PACKED_SCENARIO, read_entries, shared_runtime

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OMS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
OSP = "http://opensimulationplatform.com/SSP/OSPAnnotations"
WAGON, TRACK, FLEX, LUMPED = "FlatWagon", "TrackLayout", "FlexTrack", "LumpedTrack"
GEOMETRY = ("wagon.half_base", "bogie.half_wheelbase")


def _variables(fmu):
    from fmpy import read_model_description
    return read_model_description(str(fmu)).modelVariables


def _connectors(variables, causalities):
    rows = []
    for v in variables:
        if v.causality in causalities:
            unit = f' unit={quoteattr(v.unit)}' if getattr(v, "unit", None) else ""
            rows.append(f'        <ssd:Connector name={quoteattr(v.name)} kind="{v.causality}">'
                        f'<ssc:{v.type}{unit}/></ssd:Connector>')
    return "\n".join(rows)


def _ssv(name, values: dict) -> str:
    rows = []
    for k, (typ, x) in values.items():
        val = repr(float(x)) if typ == "Real" else str(x)
        rows.append(f'    <ssv:Parameter name={quoteattr(k)}><ssv:{typ} value={quoteattr(val)}/></ssv:Parameter>')
    return (f'<?xml version="1.0" encoding="UTF-8"?>\n<ssv:ParameterSet xmlns:ssv="{SSV}" version="1.0" '
            f'name={quoteattr(name)}>\n  <ssv:Parameters>\n' + "\n".join(rows) + "\n  </ssv:Parameters>\n</ssv:ParameterSet>\n")


def _packed_track(track_fmu, text: str, csv: Path | None) -> dict[str, bytes]:
    """TrackLayout.fmu's entries (read_entries) with `scenario` packed as its default
    track.scenario (resources/scenarios/scenario.toml) and the measured-track CSV it names, if
    any, beside it: the SSP binds no String, every tool runs the scenario's track."""
    entries = read_entries(track_fmu)
    entries[f"resources/{TRACK_PACKED_SCENARIO}"] = text.encode("utf-8")
    if csv is not None:
        entries[f"resources/scenarios/{csv.name}"] = csv.read_bytes()
    return entries


def _check_start(sc):
    """An SSP master may start FlatWagon with zero inputs (fmpy's does) and pass the track on
    after the first step: refuse a scenario whose track at t = 0 is not straight perfect track."""
    from flatwagon.track import FMU_INPUT_NAMES
    values = sc.track.fmu_inputs(sc.start, sc.wheelset_x)
    bad = [f"{n} = {x:.3g}" for n, x in zip(FMU_INPUT_NAMES, values) if x != 0.0]
    if bad:
        raise ValueError(f"scenario {sc.name!r}: the track inputs at t = 0 are not zero ({', '.join(bad[:3])}"
                         f"{', ...' if len(bad) > 3 else ''}); an SSP master that starts the wagon from zero inputs "
                         "would see them jump in within one step: start on tangent track and fade the "
                         "irregularities in with track.irregularities.run_in (docs/scenarios.md)")


def _annotations(step: float, name: str, output_interval: float) -> tuple[str, str]:
    """(System annotation, DefaultExperiment annotation): OMSimulator's fixed-step master and
    OSP's (libcosim) FixedStepAlgorithm, both at the scenario's communication step, and
    OMSimulator's result file <name>_res.mat with a row every output interval (its default, a
    row per step flushed at once, cost it more than the FMUs' steps; docs/ssp.md)."""
    system = (f'    <ssd:Annotations>\n      <ssc:Annotation type="org.openmodelica">\n'
              f'        <oms:Annotations><oms:SimulationInformation><oms:FixedStepMaster description="oms-ma" '
              f'stepSize="{step!r}"/></oms:SimulationInformation></oms:Annotations>\n'
              f'      </ssc:Annotation>\n    </ssd:Annotations>\n')
    # OMSimulator 3.0.0 reads the first Annotation of the DefaultExperiment only
    experiment = (f'    <ssd:Annotations>\n      <ssc:Annotation type="org.openmodelica">\n'
                  f'        <oms:Annotations><oms:SimulationInformation resultFile="{name}_res.mat" '
                  f'loggingInterval="{output_interval!r}" bufferSize="100" signalFilter=".*"/></oms:Annotations>\n'
                  f'      </ssc:Annotation>\n      <ssc:Annotation type="com.opensimulationplatform">\n'
                  f'        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{step!r}"/></osp:Algorithm>\n'
                  f'      </ssc:Annotation>\n    </ssd:Annotations>\n')
    return system, experiment


def _component(name, variables, causalities=("input", "output")):
    """An SSD Component of resources/<name>.fmu with its connectors and its SSV binding."""
    return (f'      <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" '
            f'source="resources/{name}.fmu">\n        <ssd:Connectors>\n'
            + _connectors(variables, causalities).replace("\n        ", "\n          ").replace(
                "        <ssd:Connector", "          <ssd:Connector", 1)
            + f'\n        </ssd:Connectors>\n        <ssd:ParameterBindings>\n'
            f'          <ssd:ParameterBinding type="application/x-ssp-parameter-set" '
            f'source="resources/{name}.ssv"/>\n        </ssd:ParameterBindings>\n      </ssd:Component>')


def _ssd(name, description, components, connections, step, duration, output_interval) -> str:
    """SystemStructure.ssd: `components` (name, FMU variables) in that order, `connections`
    (start element, connector, end element, connector), both tools' annotations at `step`
    (OMSimulator's result rows every `output_interval`)."""
    rows = [f'      <ssd:Connection startElement="{a}" startConnector={quoteattr(x)} '
            f'endElement="{b}" endConnector={quoteattr(y)}/>' for a, x, b, y in connections]
    system_note, experiment_note = _annotations(step, name, output_interval)
    elements = "\n".join(_component(n, variables) for n, variables in components)
    return f'''<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="{SSD}" xmlns:ssc="{SSC}" xmlns:oms="{OMS}" xmlns:osp="{OSP}"
    version="1.0" name="{name}" generationTool="flatwagon (harness/fmu/ssp.py)">
  <ssd:System name="{name}" description={quoteattr(description)}>
    <ssd:Elements>
{elements}
    </ssd:Elements>
    <ssd:Connections>
{chr(10).join(rows)}
    </ssd:Connections>
{system_note}  </ssd:System>
  <ssd:DefaultExperiment startTime="0.0" stopTime="{duration!r}">
{experiment_note}  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
'''


def build_ssp(dest="dist/WagonOnTrack.ssp", scenario=DEFAULT_SCENARIO, wagon_fmu="dist/FlatWagon.fmu",
              track_fmu="dist/TrackLayout.fmu") -> Path:
    """Write the SSP for `scenario` (a scenario file) around the two built FMUs."""
    sc, text, csv = _scenario(scenario)
    wagon_vars, track_vars = _variables(wagon_fmu), _variables(track_fmu)
    wagon_params = {v.name for v in wagon_vars if v.causality == "parameter"}
    track_in = [v.name for v in track_vars if v.causality == "output"]
    missing = [n for n in track_in if n not in {v.name for v in wagon_vars if v.causality == "input"}]
    if missing:
        raise RuntimeError(f"{wagon_fmu} lacks the inputs {missing[:3]} that {track_fmu} feeds")
    wagon_values = {k: ("Real", x) for k, x in sc.overrides.items() if k in wagon_params}
    track_values = {k: ("Real", sc.parameters[k]) for k in GEOMETRY}
    track_values["track.run_in"] = ("Real", (sc.track_info["irregularities"] or {}).get("run_in_m", 0.0))
    connections = [(TRACK, n, WAGON, n) for n in track_in] + [(WAGON, "position.s", TRACK, "position.s")]
    ssd = _ssd("WagonOnTrack", "FlatWagon on the track of scenario " + sc.name,
               [(TRACK, track_vars), (WAGON, wagon_vars)], connections, sc.communication_step, sc.duration,
               sc.output_interval)
    return _write_ssp(dest, ssd, {TRACK: _packed_track(track_fmu, text, csv), WAGON: read_entries(wagon_fmu)},
                      {WAGON: wagon_values, TRACK: track_values}, sc.name)


def _scenario(scenario):
    """(scenario, its TOML text, its measured-track CSV or None): validated (load_scenario, and a
    start an SSP master can take), the CSV named in the text as packed beside it."""
    from ..run.scenario_file import load_scenario
    scenario = Path(scenario)
    sc = load_scenario(scenario)            # validates it, gives parameters and the run's length
    _check_start(sc)
    text = scenario.read_text(encoding="utf-8")
    irr = tomllib.loads(text).get("track", {}).get("irregularities", {})
    csv = None
    if "file" in irr:                       # a measured-track CSV: packed beside the scenario
        csv = (scenario.parent / irr["file"]).resolve()
        text = text.replace(f'"{irr["file"]}"', f'"{csv.name}"')
    return sc, text, csv


def _write_ssp(dest, ssd: str, fmus: dict, values: dict, what: str) -> Path:
    """The SSP zip: the SSD, resources/<name>.fmu and resources/<name>.ssv of each component."""
    dest = Path(dest)
    dest.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(dest, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        # in the SSD's order; self-contained FMUs share one Python (fmu/bundle.py share_runtime);
        # stored, not deflated again: an FMU is a deflated zip already
        for name, data in shared_runtime(fmus).items():
            z.writestr(f"resources/{name}.fmu", data, compress_type=zipfile.ZIP_STORED)
        for name, vals in values.items():
            z.writestr(f"resources/{name}.ssv", _ssv(f"{name} parameters of {what}", vals))
    return dest


# the communication step WagonOnFlexTrack.ssp and WagonOnLumpedTrack.ssp need: the Hertz spring
# across the exchange, treated implicitly on the track model's side (coupling.contact_stiffness),
# is stable at 1e-4 s (docs/ssp.md, "The wagon on a track model")
FLEX_STEP = 1e-4


def build_flextrack_ssp(dest="dist/WagonOnFlexTrack.ssp", scenario=DEFAULT_SCENARIO, wagon_fmu="dist/FlatWagon.fmu",
                        track_fmu="dist/TrackLayout.fmu", flex_fmu="dist/FlexTrack.fmu", duration=None) -> Path:
    """Write the SSP of FlatWagon on an external track (track.model = 1), FlexTrack, with
    TrackLayout's curvature, cant and irregularities, for `scenario`: FlexTrack's segment
    covers the wheelsets' positions over the run (`duration`, s, default the scenario's), the
    rest as `_track_model_ssp`."""
    sc = _scenario(scenario)[0]
    duration = sc.duration if duration is None else float(duration)
    reach = float(max(abs(x) for x in sc.wheelset_x))
    margin = 8.0 + 1.0                       # FlexTrack's segment.margin and a sleeper bay or so
    segment = {"segment.start": ("Real", -reach - margin),
               "segment.length": ("Real", sc.parameters["speed"] * duration + 2 * (reach + margin)),
               "solver.step": ("Real", min(5e-4, FLEX_STEP))}
    return _track_model_ssp(dest, scenario, wagon_fmu, track_fmu, flex_fmu, FLEX, "WagonOnFlexTrack", segment,
                            FLEX_STEP, duration)


def build_lumpedtrack_ssp(dest="dist/WagonOnLumpedTrack.ssp", scenario=DEFAULT_SCENARIO,
                          wagon_fmu="dist/FlatWagon.fmu", track_fmu="dist/TrackLayout.fmu",
                          lumped_fmu="dist/LumpedTrack.fmu", step=FLEX_STEP) -> Path:
    """Write the SSP of FlatWagon on an external track (track.model = 1), LumpedTrack (the
    wagon's internal track as a model of its own: the check against the monolithic model), with
    TrackLayout's curvature, cant and irregularities, for `scenario`, at the communication step
    `step` (default FLEX_STEP); LumpedTrack gets the scenario's track parameters, the rest as
    `_track_model_ssp`."""
    from flatwagon.lumpedtrack import TABLE
    sc = _scenario(scenario)[0]
    own = {p.name: ("Real", sc.parameters[p.name]) for p in TABLE if p.name in sc.overrides}
    return _track_model_ssp(dest, scenario, wagon_fmu, track_fmu, lumped_fmu, LUMPED, "WagonOnLumpedTrack", own,
                            step, sc.duration)


def _track_model_ssp(dest, scenario, wagon_fmu, track_fmu, model_fmu, name, ssp_name, model_values, step,
                     duration) -> Path:
    """The SSP TrackLayout -> FlatWagon (track.model = 1) <-> the track model `name` (FlexTrack's
    interface): `model_values` and the contact stiffness (the wagon's Hertz stiffness), the
    reference loads (the wagon's static wheel loads, and lateral forces where the model has
    reference.Y) and the inputs' start values (the wagon's at the start) in the track model's SSV."""
    from flatwagon.simulator import Simulator
    sc, text, csv = _scenario(scenario)
    wagon_vars, track_vars, model_vars = _variables(wagon_fmu), _variables(track_fmu), _variables(model_fmu)
    wagon_params = {v.name for v in wagon_vars if v.causality == "parameter"}
    wagon_values = {k: ("Real", x) for k, x in sc.overrides.items() if k in wagon_params}
    wagon_values["track.model"] = ("Real", 1.0)
    params = sc.parameters.updated({"track.model": 1.0})
    wagon = Simulator(params)                # its equilibrium on straight track, the rails at zero
    values = dict(model_values)
    values["coupling.contact_stiffness"] = ("Real", wagon.model.hertz_stiffness())
    # the track starts under the wagon's static wheel loads on the rails at zero, which are
    # where the wagon starts whatever a master passes it at initialisation (fmpy's: zeros)
    wheels = [f"[{w}].{j}" for w in range(1, 5) for j in ("left", "right")]
    # (and their lateral forces, the treads' gauge-spreading Q·tan γ, where the model takes them:
    # LumpedTrack's reference.Y)
    model_params = {v.name for v in model_vars if v.causality == "parameter"}
    loads = [q for q in "QY" if f"reference.{q}[1].left" in model_params]
    values.update({f"reference.{q}{x}": ("Real", wagon.outputs()[f"rail.{q}{x}"]) for q in loads for x in wheels})
    # and its inputs' start values the wagon's at the start: a master that steps before the first
    # exchange (fmpy's) holds them over the first step, instead of zero loads at zero
    values.update({f"rail.{q}{x}": ("Real", wagon.outputs()[f"rail.{q}{x}"]) for q in loads for x in wheels})
    values.update({f"wheelset.s[{w}]": ("Real", wagon.outputs()[f"wheelset.s[{w}]"]) for w in range(1, 5)})
    track_values = {k: ("Real", sc.parameters[k]) for k in GEOMETRY}
    track_values["track.run_in"] = ("Real", (sc.track_info["irregularities"] or {}).get("run_in_m", 0.0))
    track_out = [v.name for v in track_vars if v.causality == "output"]
    to_model = [v.name for v in model_vars if v.causality == "input"]
    from_model = [v.name for v in model_vars if v.causality == "output"]
    connections = ([(TRACK, n, WAGON, n) for n in track_out] + [(WAGON, "position.s", TRACK, "position.s")]
                   + [(WAGON, n, name, n) for n in to_model] + [(name, n, WAGON, n) for n in from_model])
    ssd = _ssd(ssp_name, f"FlatWagon on {name} along the track of scenario {sc.name}",
               [(TRACK, track_vars), (WAGON, wagon_vars), (name, model_vars)], connections, step, duration,
               max(step, sc.output_interval))
    return _write_ssp(dest, ssd, {TRACK: _packed_track(track_fmu, text, csv), WAGON: read_entries(wagon_fmu),
                                  name: read_entries(model_fmu)},
                      {WAGON: wagon_values, TRACK: track_values, name: values}, sc.name)


def validate_ssp(ssp) -> list[str]:
    """fmpy's schema validation of the SSD and every bound SSV, and the FMUs inside; problems."""
    import tempfile
    from fmpy.ssp.ssd import find_components, read_ssd
    from fmpy.validation import validate_fmu
    problems = []
    try:
        ssd = read_ssd(str(ssp), validate=True)     # also reads (and validates) the bound .ssv files
    except Exception as exc:
        return [f"SSD/SSV: {exc}"]
    with zipfile.ZipFile(ssp) as z, tempfile.TemporaryDirectory() as tmp:
        for comp in find_components(ssd.system):
            path = z.extract(comp.source, tmp)
            problems += [f"{comp.name}: {p}" for p in validate_fmu(path)]
    return problems


def parameter_set(ssp):
    """The SSD's component ParameterBindings as one fmpy ParameterSet ("Component.variable")."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, read_ssd
    ssd = read_ssd(str(ssp))
    merged = ParameterSet(name="bindings")
    for comp in find_components(ssd.system):
        for binding in comp.parameterBindings:
            prefix = binding.prefix or ""
            for pset in binding.parameterValues:
                for p in pset.parameters:
                    q = Parameter(name=f"{comp.name}.{prefix}{p.name}")
                    q.type, q.value, q.unit = p.type, p.value, getattr(p, "unit", None)
                    merged.parameters.append(q)
    return merged


def run_ssp_fmpy(ssp="dist/WagonOnTrack.ssp", stop_time=None, step_size=1e-3):
    """Run the SSP with fmpy's own SSP master (`fmpy.ssp.simulation.simulate_ssp`, unmodified:
    fixed step, Jacobi exchange), given the SSD's parameter bindings, which it does not read
    itself. It starts every FMU with its inputs at 0 and exchanges values after the first step
    (the run-in of the irregularities makes that harmless), and labels each row with the time
    at the *start* of the step that produced it (the values are those at time + step_size)."""
    from fmpy.ssp.simulation import simulate_ssp
    return simulate_ssp(str(ssp), start_time=0.0, stop_time=_stop_time(ssp, stop_time),
                        step_size=step_size, parameter_set=parameter_set(ssp))


def run_ssp_libcosim(ssp="dist/WagonOnTrack.ssp", stop_time=None, output_interval=1e-2,
                     outputs=("body.y",)):
    """Run the SSP with libcosim (Open Simulation Platform, libcosimpy) as it comes: the SSD's
    OSP FixedStepAlgorithm gives the step, the SSV bindings the parameters. Returns
    (time, {"FlatWagon.<output>": values}) every output_interval from the first step on
    (libcosim's observer has no values before it)."""
    import numpy as np
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    stop_time = _stop_time(ssp, stop_time)
    log_output_level(CosimLogLevel.WARNING)          # libcosim logs every FMI call at its default
    execution = CosimExecution.from_ssp_file(str(ssp))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    wagon = execution.slave_index_from_instance_name(WAGON)
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(wagon)}
    vrs = [refs[n] for n in outputs]
    step = _base_step(ssp)
    per_out = max(1, int(round(output_interval / step)))
    n_steps = int(round(stop_time / step))
    times, rows = [], []
    for k in range(1, n_steps + 1):         # the observer has values from the first step on
        if not execution.step():
            raise RuntimeError(f"libcosim stopped at t = {(k - 1) * step:g} s: {execution.status()}")
        if k % per_out == 0 or k == n_steps:
            times.append(k * step)
            rows.append(observer.last_real_values(wagon, vrs))
    data = np.array(rows, float)
    return np.array(times), {f"{WAGON}.{n}": data[:, j] for j, n in enumerate(outputs)}


def _base_step(ssp) -> float:
    import re
    with zipfile.ZipFile(ssp) as z:
        ssd_text = z.read("SystemStructure.ssd").decode("utf-8")
    m = re.search(r'<osp:FixedStepAlgorithm[^>]*baseStepSize="([^"]+)"', ssd_text)
    if not m:
        raise ValueError(f"{ssp}: no OSP FixedStepAlgorithm annotation")
    return float(m.group(1))


def _stop_time(ssp, stop_time):
    import re
    if stop_time is not None:
        return float(stop_time)
    with zipfile.ZipFile(ssp) as z:
        ssd_text = z.read("SystemStructure.ssd").decode("utf-8")
    m = re.search(r'<ssd:DefaultExperiment[^>]*stopTime="([^"]+)"', ssd_text)
    return float(m.group(1)) if m else 1.0


def run_ssp(ssp="dist/WagonOnTrack.ssp", stop_time=None, step_size=1e-3, output_interval=None,
            master="gauss-seidel"):
    """Run the SSP with this module's fixed-step master (fmpy's SSD reader and FMU2Slave).

    Initialisation as an SSP tool does it: parameters from the bindings, every FMU in
    initialisation mode, then in the SSD's element order (TrackLayout, the direct-feedthrough
    source, first): inputs from the connected outputs, exitInitializationMode, outputs read
    and passed on; so FlatWagon starts from its equilibrium on the track at the start.
    Steps: master="gauss-seidel" steps the components in SSD order, passing each one's outputs
    on at once (the wagon steps with the track at its own position at the start of the step,
    as `flatwagon run` feeds it); master="jacobi" steps all from the values exchanged after
    the previous step (the track then reaches the wagon one step late, as in fmpy's master).
    Returns (time, {"Component.variable": array}) at t = 0 and every output interval."""
    import shutil

    import numpy as np
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    from fmpy.ssp.simulation import get_value, set_value
    from fmpy.ssp.ssd import find_components, get_connections, read_ssd

    if master not in ("gauss-seidel", "jacobi"):
        raise ValueError(f"master {master!r}: 'gauss-seidel' or 'jacobi'")
    stop_time = _stop_time(ssp, stop_time)
    ssd = read_ssd(str(ssp))
    components = find_components(ssd.system)
    connections = get_connections(ssd.system)       # (start connector, end connector)
    pset = parameter_set(ssp)
    ssp_dir = extract(str(ssp))
    value = {}                                       # "Component.connector" -> last value
    feeds = {}                                       # end "Comp.name" -> start "Comp.name"
    for a, b in connections:
        feeds[f"{b.parent.name}.{b.name}"] = f"{a.parent.name}.{a.name}"
    n_steps = int(round(stop_time / step_size))
    per_out = max(1, int(round((output_interval or step_size) / step_size)))
    try:
        for c in components:
            c.unzipdir = extract(str(Path(ssp_dir) / c.source))
            md = read_model_description(c.unzipdir)
            c.variables = {v.name: v for v in md.modelVariables}
            c.fmu = FMU2Slave(guid=md.guid, unzipDirectory=c.unzipdir,
                              modelIdentifier=md.coSimulation.modelIdentifier, instanceName=c.name)
            c.fmu.instantiate()
            c.fmu.setupExperiment(startTime=0.0)
            for p in pset.parameters:
                if p.name.startswith(c.name + "."):
                    set_value(c, p.name[len(c.name) + 1:], p.value)
            c.fmu.enterInitializationMode()
            for conn in c.connectors:
                value[f"{c.name}.{conn.name}"] = c.variables[conn.name].start or 0.0

        def set_inputs(c):
            for conn in c.connectors:
                key = f"{c.name}.{conn.name}"
                if conn.kind == "input" and key in feeds:
                    set_value(c, conn.name, value[feeds[key]])

        def read_outputs(c, into):
            for conn in c.connectors:
                if conn.kind == "output":
                    into[f"{c.name}.{conn.name}"] = get_value(c, conn.name)

        for c in components:
            set_inputs(c)
            c.fmu.exitInitializationMode()
            read_outputs(c, value)
        names = [k for k in value if any(k == f"{c.name}.{x.name}" and x.kind == "output"
                                         for c in components for x in c.connectors)]
        times, rows = [0.0], [[value[k] for k in names]]
        for k in range(n_steps):
            t = k * step_size
            new = {} if master == "jacobi" else value
            for c in components:
                set_inputs(c)
                c.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step_size)
                read_outputs(c, new)
            value.update(new)
            if (k + 1) % per_out == 0 or k + 1 == n_steps:
                times.append((k + 1) * step_size)
                rows.append([value[n] for n in names])
    finally:
        for c in components:
            fmu = getattr(c, "fmu", None)
            if fmu is not None:
                try:
                    fmu.terminate()
                    fmu.freeInstance()
                except Exception:
                    pass
            shutil.rmtree(getattr(c, "unzipdir", "") or "/nonexistent", ignore_errors=True)
        shutil.rmtree(ssp_dir, ignore_errors=True)
    data = np.array(rows, float)
    return np.array(times), {n: data[:, j] for j, n in enumerate(names)}


def main(argv=None) -> int:
    """python -m flatwagon_harness.fmu.ssp [SSP] [--master jacobi] [--out results.csv]"""
    import argparse

    from flatwagon.scenario import RunResult, write_csv
    parser = argparse.ArgumentParser(prog="python -m flatwagon_harness.fmu.ssp", description="run an SSP (run_ssp)")
    parser.add_argument("ssp", nargs="?", default="dist/WagonOnTrack.ssp")
    parser.add_argument("--master", default="gauss-seidel", choices=("gauss-seidel", "jacobi"))
    parser.add_argument("--step", type=float, default=1e-3)
    parser.add_argument("--output-interval", type=float, default=1e-2)
    parser.add_argument("--out", default=None, help="CSV to write (FMI cross-check layout)")
    a = parser.parse_args(argv)
    problems = validate_ssp(a.ssp)
    if problems:
        print("\n".join(problems))
        return 1
    time, values = run_ssp(a.ssp, step_size=a.step, output_interval=a.output_interval, master=a.master)
    print(f"{a.ssp}: {len(time)} samples to t = {time[-1]:g} s")
    if a.out:
        write_csv(RunResult(time, values), a.out)
        print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    import sys
    sys.exit(main())
