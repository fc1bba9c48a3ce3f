"""Scenario files (docs/scenarios.md) and `flatwagon run` on the FMU."""
import copy
import csv
import json
import math
import tomllib
import zipfile
from pathlib import Path

import numpy as np
import pytest

from flatwagon import ParameterError, TrackInput
from flatwagon.scenario import RunResult
from flatwagon.scenario import run as native_run
from flatwagon_harness import cli
from flatwagon_harness.run.scenario_file import (ScenarioError, ScenarioParameterError, load_scenario, parse_scenario,
                                                 wheelset_offsets)
from flatwagon_harness.run.simulation import DEFAULT_FMU, FmuNotFound, run_fmu
from flatwagon_harness.run.summary import format_summary, summarize, write_summary

REPO = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((REPO / "harness" / "scenarios").glob("*.toml"))

BASE = {"run": {"speed_kmh": 80.0, "duration": 1.0},
        "track": {"segments": [{"type": "tangent", "length": 100.0},
                               {"type": "curve", "length": 50.0, "radius": 600.0, "cant": 0.1}]}}


# -- loading -----------------------------------------------------------------------------------

def test_examples_exist():
    names = {p.stem for p in EXAMPLES}
    assert {"paper_curve", "straight_fra4", "reverse_curve", "measured_track"} <= names


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_every_example_loads(path):
    sc = load_scenario(path)
    assert sc.duration > 0 and sc.speed > 0 and sc.name
    json.dumps(summarize(RunResult(np.zeros(1), {}), sc)["scenario"], allow_nan=False)


def test_paper_curve_is_the_builtin_case():
    sc = load_scenario(REPO / "harness" / "scenarios" / "paper_curve.toml")
    assert sc.overrides == pytest.approx({"speed": 80 / 3.6, "cargo.mass": 63000.0, "cargo.shift_x": 0.77,
                                          "cargo.shift_y": 0.1})
    assert sc.distance == pytest.approx(440.0) and sc.layout.curvature(300.0) == pytest.approx(1 / 600)
    assert sc.track_info["irregularities"]["spectrum"] == "ORE-B176-low"


def test_reverse_curve_example_has_both_hands_with_a_positive_cant():
    sc = load_scenario(REPO / "harness" / "scenarios" / "reverse_curve.toml")
    ks = sc.layout.curvature(np.array([150.0, 350.0]))
    hs = sc.layout.superelevation(np.array([150.0, 350.0]))
    assert ks == pytest.approx([1 / 500, -1 / 500]) and hs == pytest.approx([0.08, -0.08])
    assert sc.distance == pytest.approx(sc.layout.length)         # runs to the end of the layout


def test_measured_example_csv_is_what_its_script_writes(tmp_path, monkeypatch):
    import importlib.util
    spec = importlib.util.spec_from_file_location("make_measured_example",
                                                  REPO / "harness" / "scenarios" / "make_measured_example.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    monkeypatch.setattr(mod, "OUT", tmp_path / "m.csv")
    mod.main()
    assert (tmp_path / "m.csv").read_text() == (REPO / "harness" / "scenarios" / "measured_track.csv").read_text()


def test_wheelset_offsets_are_the_models():
    from flatwagon import Parameters, WagonModel
    p = Parameters({"wagon.half_base": 4.0, "bogie.half_wheelbase": 0.9})
    assert wheelset_offsets(p) == pytest.approx(WagonModel(p).layout.wheelset_x)


def test_toml_dotted_and_table_parameters_are_the_same(tmp_path):
    a, b = tmp_path / "a.toml", tmp_path / "b.toml"
    track = '[[track.segments]]\ntype = "tangent"\nlength = 50.0\n'
    a.write_text('[parameters]\ncargo.mass = 50000\n"cargo.shift_y" = 0.05\n' + track)
    b.write_text('[parameters.cargo]\nmass = 50000\nshift_y = 0.05\n' + track)
    assert load_scenario(a).overrides == load_scenario(b).overrides == {"cargo.mass": 50000.0, "cargo.shift_y": 0.05}
    sc = load_scenario(a)
    assert sc.distance == pytest.approx(50.0) and sc.speed == pytest.approx(80 / 3.6)


def _bad(mutate):
    data = copy.deepcopy(BASE)
    mutate(data)
    with pytest.raises(ScenarioError) as err:
        parse_scenario(data, source="bad.toml")
    return err.value


@pytest.mark.parametrize("mutate, key, words", [
    (lambda d: d["track"]["segments"][1].update(radius=30.0), "track.segments[1].radius", ["30.0", ">= 50 m"]),
    (lambda d: d["track"]["segments"][1].update(cant=0.5), "track.segments[1].cant", ["0.5", "[-0.2, 0.2]"]),
    (lambda d: d["track"]["segments"][1].update(radius=-600.0, cant=-0.1), "track.segments[1].cant",
     ["-0.1", "OUTER rail", "cant positive"]),
    (lambda d: d["track"]["segments"][1].update(hand="up"), "track.segments[1].hand", ["'up'", "'left', 'right'"]),
    (lambda d: d["track"]["segments"][1].update(radius=-600.0, hand="left"), "track.segments[1].hand",
     ["contradicts"]),
    (lambda d: d["track"]["segments"][1].update(superelevation=0.1), "track.segments[1].superelevation",
     ["outer rail"]),
    (lambda d: d["track"]["segments"][0].update(type="spiral"), "track.segments[0].type",
     ["'spiral'", "'tangent', 'transition', 'curve'"]),
    (lambda d: d["track"]["segments"][0].pop("length"), "track.segments[0].length", ["missing"]),
    (lambda d: d["track"].update(segments=[]), "track.segments", ["non-empty"]),
    (lambda d: d.pop("track"), "track", ["missing"]),
    (lambda d: d["run"].update(sped_kmh=50), "run.sped_kmh", ["did you mean 'speed_kmh'", "Allowed keys"]),
    (lambda d: d.update(speed=3), "speed", ["unknown key", "run, parameters, track"]),
    (lambda d: d["run"].update(speed_kmh=500.0), "run.speed_kmh", ["500.0", "(0, 216]"]),
    (lambda d: d["run"].update(speed_kmh="fast"), "run.speed_kmh", ["'fast'", "must be a number"]),
    (lambda d: d["run"].update(output_interval=0.0025), "run.output_interval", ["0.0025", "whole multiple"]),
    (lambda d: d["run"].update(communication_step=0.0), "run.communication_step", ["(0, 0.1]"]),
    (lambda d: d["run"].update(distance=10.0), "run.duration", ["not both"]),
    (lambda d: d.update(parameters={"speed": 20.0}), "run.speed_kmh", ["give it once"]),
    (lambda d: d.update(parameters={"cargo": {"mas": 6e4}}), "parameters.cargo.mas",
     ["no model parameter", "did you mean 'cargo.mass'"]),
    (lambda d: d.update(parameters={"cargo": {"mass": "heavy"}}), "parameters.cargo.mass", ["'heavy'", "number"]),
    (lambda d: d.update(parameters={"contact": {"profile": "gost_old"}}), "parameters.contact.profile",
     ["'gost_old'", "0 (paper)", "2 (gost_new_r65)"]),
    (lambda d: d["track"].update(irregularities={"spectrum": "FRA-9"}), "track.irregularities.spectrum",
     ["'FRA-9'", "FRA-1", "ORE-B176-low"]),
    (lambda d: d["track"].update(irregularities={"spectrum": "FRA-5", "file": "x.csv"}), "track.irregularities",
     ["exactly one"]),
    (lambda d: d["track"].update(irregularities={"spectrum": "FRA-5", "seed": 1.5}), "track.irregularities.seed",
     ["integer"]),
    (lambda d: d["track"].update(irregularities={"spectrum": "FRA-5", "wavelengths": [5.0]}),
     "track.irregularities.wavelengths", ["[shortest, longest]"]),
    (lambda d: d["track"].update(irregularities={"spectrum": "FRA-5", "colour": "red"}), "track.irregularities.colour",
     ["unknown key"]),
    (lambda d: (d["run"].update(duration=15.0), d["track"].update(irregularities={"spectrum": "FRA-2"})),
     "track.irregularities.spectrum",
     ["mm", "input limit", "narrower band"]),
    (lambda d: d["track"].update(irregularities={"file": "no/such.csv"}), "track.irregularities.file",
     ["cannot read"]),
    (lambda d: (d["run"].update(communication_step=0.01, output_interval=0.01),
                d["track"].update(irregularities={"spectrum": "FRA-5"})), "run.communication_step",
     ["shortest irregularity wavelength"]),
])
def test_bad_scenarios_name_key_value_and_what_is_allowed(mutate, key, words):
    err = _bad(mutate)
    assert err.key == key
    text = str(err)
    assert text.startswith("scenario bad.toml: " + key)
    for w in words:
        assert w in text, (w, text)


def test_a_profile_pair_by_name():
    """contact.profile given by a pair's name is its number in the enumeration."""
    path = REPO / "harness" / "scenarios" / "paper_curve.toml"
    text = path.read_text().replace("[parameters.cargo]", '[parameters]\ncontact.profile = "gost_new_r65"\n'
                                    "[parameters.cargo]")
    sc = parse_scenario(tomllib.loads(text), "profile.toml", base_dir=path.parent)
    assert sc.parameters["contact.profile"] == 2.0 and sc.overrides["contact.profile"] == 2.0


def test_parameter_range_errors_come_from_the_model():
    err = _bad(lambda d: d.update(parameters={"cargo": {"mass": -1.0}}))
    assert isinstance(err, ScenarioParameterError) and isinstance(err, ParameterError)
    assert err.key == "parameters.cargo.mass" and "cargo.mass = -1.0" in str(err) and "[1, 100000] kg" in str(err)


def test_bad_toml_and_missing_file(tmp_path):
    bad = tmp_path / "x.toml"
    bad.write_text("[run\nspeed_kmh = 3\n")
    with pytest.raises(ScenarioError, match="not valid TOML"):
        load_scenario(bad)
    with pytest.raises(ScenarioError, match="cannot read"):
        load_scenario(tmp_path / "none.toml")


def test_measured_file_must_cover_the_run(tmp_path):
    (tmp_path / "m.csv").write_text("s,vertical_left,vertical_right,lateral_left,lateral_right\n"
                                    "-10,0,0,0,0\n30,0.001,0,0,0\n")
    data = copy.deepcopy(BASE)
    data["run"]["duration"] = 2.0
    data["track"]["irregularities"] = {"file": "m.csv"}
    with pytest.raises(ScenarioError, match=r"cover s = -10 \.\.\. 30 m but the run needs"):
        parse_scenario(data, source="t.toml", base_dir=tmp_path)
    data["run"]["duration"] = 0.5            # 11 m + 5.8 m of wheelset ahead: covered
    sc = parse_scenario(data, source="t.toml", base_dir=tmp_path)
    assert sc.track_info["irregularities"]["rows"] == 2


def test_bad_measured_file_error_names_the_line(tmp_path):
    (tmp_path / "m.csv").write_text("s,vertical_left,vertical_right,lateral_left,lateral_right\n0,0,0,0,0\n1,0,0,?,0\n")
    data = copy.deepcopy(BASE)
    data["track"]["irregularities"] = {"file": "m.csv"}
    with pytest.raises(ScenarioError, match="line 3, column lateral_left: '\\?' is not a number") as err:
        parse_scenario(data, source="t.toml", base_dir=tmp_path)
    assert err.value.key == "track.irregularities.file"


# -- summary ---------------------------------------------------------------------------------------

def test_summary_figures_with_where_and_when(tmp_path):
    t = np.linspace(0.0, 1.0, 11)
    out = {"position.s": 20.0 * t, "body.ay": np.sin(7 * t), "safety.max_YQ": 0.1 + t * (1 - t),
           "safety.derailment_coefficient": np.full(11, 100.0)}
    for w in range(1, 5):
        for j in ("left", "right"):
            out[f"wheel.Q[{w}].{j}"] = np.full(11, 1e5)
            out[f"wheel.Y[{w}].{j}"] = np.zeros(11)
            out[f"wheel.YQ[{w}].{j}"] = np.zeros(11)
    out["wheel.Y[3].right"][4] = -5e4          # away from its flange (which faces left): no K
    out["wheel.Y[1].left"][7] = -4e4           # toward its flange
    out["wheel.YQ[2].left"] = -out["safety.max_YQ"]
    for n in range(1, 5):
        out[f"cargo.force[{n}]"] = n * 1e3 * np.cos(t)
    res = RunResult(t, out, "stopped")
    s = summarize(res)
    assert s["completed"] is False and s["error"] == "stopped"
    assert s["max_abs_Y"]["value"] == 5e4 and s["max_abs_Y"]["wheel"] == "[3].right"
    assert s["max_abs_Y"]["time_s"] == pytest.approx(0.4) and s["max_abs_Y"]["position_s_m"] == pytest.approx(8.0)
    assert s["max_YQ"]["value"] == pytest.approx(0.35) and s["max_YQ"]["wheel"] == "[2].left"
    # K as criterion 1520.derailment (10 Hz sampling: nothing above the 20 Hz low-pass):
    # (tan 60° − 0.3)/(1 + 0.3 tan 60°)·100/40 = 0.9424·2.5, the FMU's own output not used
    d = s["min_derailment_coefficient"]
    assert d["value"] == pytest.approx((math.sqrt(3) - 0.3) / (1 + 0.3 * math.sqrt(3)) * 2.5, rel=1e-12)
    assert d["wheel"] == "[1].left" and d["time_s"] == pytest.approx(0.7) and "μ = 0.3" in d["processing"]
    assert s["max_abs_body_ay"]["time_s"] == pytest.approx(0.2)
    assert s["max_abs_cargo_force"]["element"] == 4 and s["max_abs_cargo_force"]["value"] == pytest.approx(4e3)
    write_summary(s, tmp_path / "s.json")
    json.loads((tmp_path / "s.json").read_text())
    assert "wheel [3].right" in format_summary(s)


# -- flatwagon run on the FMU ----------------------------------------------------------------------

def _fmu_build(path: Path):
    try:
        info = json.loads(zipfile.ZipFile(path).read("resources/flatwagon_build.json"))
        return info.get("build")
    except (OSError, KeyError, ValueError, zipfile.BadZipFile):
        return None


@pytest.fixture(scope="session")
def fmu(wagon_fmu):
    """dist/FlatWagon.fmu when it was built from the current sources, else a fresh build
    (tests/conftest.py, once per session)."""
    return wagon_fmu


SHORT = """
name = "short curve entry"
[run]
speed_kmh = 80.0
duration = {duration}
start = 85.0
communication_step = 0.001
output_interval = 0.01
[parameters.cargo]
shift_x = 0.77
shift_y = 0.1
[[track.segments]]
type = "tangent"
length = 100.0
[[track.segments]]
type = "transition"
length = 30.0
radius = -400.0
cant = 0.08
[[track.segments]]
type = "curve"
length = 200.0
radius = -400.0
cant = 0.08
[track.irregularities]
spectrum = "ORE-B176-low"
seed = 3
"""


def _read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], float)


def test_flatwagon_run_writes_csv_summary_and_plots(fmu, tmp_path, capsys):
    from fmpy import read_model_description
    scenario = tmp_path / "short.toml"
    scenario.write_text(SHORT.format(duration=1.5))
    out = tmp_path / "out"
    assert cli.main(["run", str(scenario), "--out", str(out), "--fmu", str(fmu)]) == 0
    md = read_model_description(str(fmu))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    header_line = (out / "results.csv").read_text().splitlines()[0]
    assert header_line == ",".join(f'"{n}"' for n in ["time"] + outputs)     # cross-check layout
    names, data = _read_csv(out / "results.csv")
    assert data.shape == (151, 1 + len(outputs))
    assert np.allclose(data[:, 0], np.arange(151) * 0.01)
    in_names, inputs = _read_csv(out / "inputs.csv")
    assert in_names[1:5] == [f"track.curvature[{w}]" for w in range(1, 5)] and len(in_names) == 25
    sc = load_scenario(scenario)
    for k in (0, 700, 1499):   # the inputs are the track's at s = start + v t_k + x_w
        assert np.allclose(inputs[k, 1:], sc.track.fmu_inputs(sc.start + sc.speed * inputs[k, 0], sc.wheelset_x))
    assert inputs[-1, 1] < 0 and inputs[-1, 5] < 0            # right-hand curve: κ < 0 and h < 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["completed"] is True
    for key in ("max_abs_Y", "max_YQ", "min_derailment_coefficient", "max_abs_body_ay", "max_abs_cargo_force"):
        e = summary[key]
        assert e["value"] is not None and 0.0 <= e["time_s"] <= 1.5
        assert e["track_s_m"] == pytest.approx(85.0 + e["position_s_m"])
    assert summary["scenario"]["parameters"]["cargo.shift_x"] == 0.77
    for png in ("results.png", "track.png"):
        assert (out / png).read_bytes()[:4] == b"\x89PNG"
    printed = capsys.readouterr().out
    assert "max Y/Q" in printed and "results.csv" in printed


def test_fmu_run_agrees_with_the_native_model(fmu, tmp_path):
    path = tmp_path / "short.toml"
    path.write_text(SHORT.format(duration=1.0))
    sc = load_scenario(path)
    res = run_fmu(fmu, sc)

    class FromStart:
        """The scenario's track from the wagon centre's s = 0, where the native run starts; there
        (its equilibrium and first step) without the irregularities' rates, as the FMU holds its
        first inputs (rates zero at the first setting): on the three-piece bogie the rates' creep
        moves the equilibrium by 37 µm in cargo.y, 1 % of the run's span."""
        def inputs(self, s, x_w, v):
            held = sc.track.inputs(sc.start + s, x_w, v)
            return held if abs(s) > 1e-6 else TrackInput(values=[*held.values[:24], *[0.0] * 16])

    nat = native_run(sc.parameters, FromStart(), sc.duration, sc.output_interval, sc.communication_step)
    assert res.error is None and res.time == pytest.approx(nat.time)
    for name in ("body.y", "body.roll", "wheelset.y[1]", "bogie.yaw[1]", "cargo.y", "wheel.Y[1].left"):
        a, b = res.outputs[name], nat.outputs[name]
        assert np.max(np.abs(a - b)) < 0.01 * np.ptp(b), name
    # wheel loads: the FMU differentiates the irregularity inputs itself (the native run gets
    # the profile's slopes), so the damping forces differ slightly
    assert np.max(np.abs(res.outputs["wheel.Q[1].left"] - nat.outputs["wheel.Q[1].left"])) < 0.05 * np.ptp(
        nat.outputs["wheel.Q[1].left"])


def test_diverging_run_keeps_its_results_and_says_what_and_when(fmu, tmp_path, capsys):
    scenario = tmp_path / "derail.toml"
    scenario.write_text("""
[run]
speed_kmh = 180.0
duration = 4.0
[[track.segments]]
type = "tangent"
length = 20.0
[[track.segments]]
type = "transition"
length = 20.0
radius = 150.0
[[track.segments]]
type = "curve"
length = 200.0
radius = 150.0
""")
    out = tmp_path / "out"
    assert cli.main(["run", str(scenario), "--out", str(out), "--fmu", str(fmu)]) == 1
    err = capsys.readouterr().err
    assert "the run stopped" in err and ("Discard" in err or "Error" in err) and "t = " in err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["completed"] is False and "derail" in summary["error"]
    _, data = _read_csv(out / "results.csv")
    assert 0.3 < data[-1, 0] < 4.0 and np.all(np.isfinite(data))
    assert summary["simulated_time_s"] == pytest.approx(data[-1, 0])
    assert (out / "results.png").is_file()


def test_missing_fmu_says_to_build(tmp_path, capsys, monkeypatch):
    scenario = tmp_path / "s.toml"
    scenario.write_text(SHORT.format(duration=0.1))
    assert cli.main(["run", str(scenario), "--out", str(tmp_path / "o"), "--fmu", str(tmp_path / "no.fmu")]) == 2
    err = capsys.readouterr().err
    assert "no.fmu not found" in err and "flatwagon build" in err
    monkeypatch.chdir(tmp_path)                      # no dist/FlatWagon.fmu here
    with pytest.raises(FmuNotFound, match="run `flatwagon build` first"):
        run_fmu(DEFAULT_FMU, load_scenario(scenario))


def test_bad_scenario_on_the_command_line(tmp_path, capsys):
    scenario = tmp_path / "s.toml"
    scenario.write_text('[run]\nspeed_kmh = -3\n[[track.segments]]\ntype = "tangent"\nlength = 5.0\n')
    assert cli.main(["run", str(scenario), "--out", str(tmp_path / "o")]) == 2
    assert "run.speed_kmh = -3.0" in capsys.readouterr().err
