"""Sweeps on dask.distributed (harness/studies/sweep.py, docs/sweeps.md)."""
import json
import math
from pathlib import Path

import pytest

from flatwagon_harness import cli
from flatwagon_harness.studies.sweep import (SUMMARY_KEYS, SweepError, apply_point, dump_toml, expected_duration,
                                             load_sweep, parse_sweep, read_table)

REPO = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((REPO / "harness" / "sweeps").glob("*.toml"))

BASE = {"run": {"speed_kmh": 80.0, "duration": 1.2, "start": 60.0},
        "parameters": {"cargo": {"shift_x": 0.77}},
        "track": {"segments": [{"type": "tangent", "length": 60.0},
                               {"type": "transition", "length": 20.0, "radius": 600.0, "cant": 0.1},
                               {"type": "curve", "length": 60.0, "radius": 600.0, "cant": 0.1}]}}


@pytest.fixture(scope="session")
def fmu(wagon_fmu):
    """The session's lean FlatWagon.fmu (tests/conftest.py: dist/'s when current, else built once)."""
    return wagon_fmu


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_examples_load(path):
    sw = load_sweep(path)
    assert len(sw.points) >= 4 and sw.axes


def test_grid_is_the_product_and_points_set_the_scenario():
    sw = parse_sweep({"base": BASE, "axes": {"speed_kmh": [50.0, 90.0], "radius": [400.0, 800.0],
                                             "cargo": {"shift_y": [0.0, 0.1]}}})
    assert len(sw.points) == 8
    d = sw.scenario_dict({"speed_kmh": 50.0, "radius": 400.0, "cargo.shift_y": 0.1})
    assert d["run"]["speed_kmh"] == 50.0 and d["parameters"]["cargo.shift_y"] == 0.1
    assert [s.get("radius") for s in d["track"]["segments"]] == [None, 400.0, 400.0]
    assert BASE["track"]["segments"][1]["radius"] == 600.0              # the base is not touched
    # the hand of a right-hand curve is kept
    right = apply_point({"track": {"segments": [{"type": "curve", "length": 1.0, "radius": -500.0}]}}, {"radius": 300.0})
    assert right["track"]["segments"][0]["radius"] == -300.0


@pytest.mark.parametrize("data, key, text", [
    ({"axes": {"speed_kmh": [50.0]}}, "base", "missing"),
    ({"base": BASE, "axes": {"cargo": {"shift_q": [0.1]}}}, "axes.cargo.shift_q", "did you mean"),
    ({"base": BASE, "axes": {"speed_kmh": 50.0}}, "axes.speed_kmh", "non-empty array"),
    ({"base": BASE, "axes": {"speed_kmh": ["fast"]}}, "axes.speed_kmh", "finite number"),
    ({"base": BASE, "axes": {"seed": [1]}}, "axes.seed", "no generated irregularities"),
    ({"base": BASE, "axis": {}}, "axis", "did you mean 'axes'"),
    ({"base": BASE, "steady": {"window": [5, 1]}}, "steady.window", "s0 < s1"),
    ({"base": {**BASE, "run": {"speed_kmh": -3.0}}}, "base.run.speed_kmh", "allowed"),
])
def test_bad_sweep_names_key_value_and_what_is_allowed(data, key, text):
    with pytest.raises(SweepError) as e:
        parse_sweep(data, source="bad.toml")
    assert e.value.key == key and key.split(".")[-1] in str(e.value) and text in str(e.value)


def test_expected_duration_orders_the_runs_by_the_time_they_ask_for():
    assert expected_duration(BASE) == 1.2
    assert expected_duration({"run": {"distance": 100.0, "speed_kmh": 36.0}}) == pytest.approx(10.0)
    assert expected_duration({"run": {"distance": 100.0}}) == 0.0           # unknown: no preference
    assert expected_duration({"run": {"duration": "long"}}) == 0.0          # refused later by the run itself


def test_toml_writer_round_trips():
    import tomllib
    d = apply_point(BASE, {"cargo.shift_y": 0.1, "speed_kmh": 60.0})
    d["track"]["irregularities"] = {"spectrum": "ORE-B176-low", "seed": 2, "wavelengths": [1.0, 100.0]}
    assert tomllib.loads(dump_toml(d)) == d


@pytest.fixture(scope="module")
def swept(fmu, tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep")
    sweep = tmp_path_factory.mktemp("sw") / "s.toml"
    sweep.write_text(dump_toml({"name": "small", "base": BASE,
                                "axes": {"speed_kmh": [60.0, 90.0], "cargo.shift_y": [0.05, 0.9]},
                                "steady": {"window": [60.0, 100.0]}}))
    code = cli.main(["sweep", str(sweep), "--out", str(out), "--workers", "2", "--fmu", str(fmu), "--no-progress",
                     "--csv"])
    return out, code


def test_sweep_runs_on_a_local_cluster_and_records_the_failure(swept):
    out, code = swept
    assert code == 1                                         # one run of each speed failed: reported
    rows = read_table(out / "results.parquet")
    assert [r["run"] for r in rows] == [0, 1, 2, 3]
    assert [r["status"] for r in rows] == ["ok", "failed", "ok", "failed"]
    bad = rows[1]
    assert "cargo.shift_y" in bad["error"] and "0.9" in bad["error"] and "[-0.5, 0.5]" in bad["error"]
    for r in (rows[0], rows[2]):
        assert r["error"] is None and r["simulated_time_s"] == pytest.approx(1.2)
        assert r["max_YQ"] > 0 and r["min_derailment_coefficient"] > 1 and r["wall_time_s"] > 0
        assert r["steady.samples"] > 10 and math.isfinite(r["wheel.Y[1].right.mean"])
    assert len(list((out / "scenarios").glob("run_*.toml"))) == 4


def test_table_columns_csv_and_parquet_agree(swept):
    out, _ = swept
    csv_rows, pq_rows = read_table(out / "results.csv"), read_table(out / "results.parquet")
    cols = list(pq_rows[0])
    assert cols[:5] == ["run", "speed_kmh", "cargo.shift_y", "status", "error"]
    for key in SUMMARY_KEYS:
        assert {key, f"{key}.time_s", f"{key}.track_s_m"} <= set(cols)
    assert {"max_abs_Y.wheel", "max_YQ.wheel", "max_abs_cargo_force.element", "wall_time_s",
            "body.roll.mean", "body.yaw.std", "wheel.Y[1].right.max"} <= set(cols)
    assert list(csv_rows[0]) == cols
    assert csv_rows[2]["max_YQ"] == pytest.approx(pq_rows[2]["max_YQ"], rel=1e-12)


def test_a_sweep_run_reproduces_flatwagon_run(swept, fmu, tmp_path):
    out, _ = swept
    row = read_table(out / "results.parquet")[2]
    assert cli.main(["run", str(out / "scenarios" / "run_0002.toml"), "--out", str(tmp_path), "--fmu", str(fmu),
                     "--no-progress"]) == 0
    single = json.loads((tmp_path / "summary.json").read_text())
    for key in SUMMARY_KEYS:
        assert row[key] == pytest.approx(single[key]["value"], rel=1e-9), key
        assert row[f"{key}.time_s"] == pytest.approx(single[key]["time_s"])
    # the run folder assessed afterwards gives the sweep row's assessment
    code = cli.main(["assess", str(tmp_path)])
    run = json.loads((tmp_path / "assessment.json").read_text())
    assert code == (0 if run["verdict"] == "pass" else 1) and run["verdict"] == row["assess.verdict"]
    assert run["limiting"] == row["assess.limiting"]
    for c in run["criteria"]:
        if c["value"] is not None:
            assert row[f"crit.{c['id']}"] == pytest.approx(c["value"], rel=1e-6), c["id"]
    assert (tmp_path / "verdict.png").is_file()
    # the run summary's K is the assessment's (one definition; the assessment reads results.csv)
    assert single["min_derailment_coefficient"]["value"] == pytest.approx(
        next(c["value"] for c in run["criteria"] if c["id"] == "1520.derailment"), rel=1e-6)
    # a limits file: the overridden limit decides, and the output names it
    (tmp_path / "limits.toml").write_text("k_min = 1e3\n", encoding="utf-8")
    assert cli.main(["assess", str(tmp_path), "--limits", str(tmp_path / "limits.toml"), "--out",
                     str(tmp_path / "strict")]) == 1
    strict = json.loads((tmp_path / "strict" / "assessment.json").read_text())
    assert strict["limiting"] == "1520.derailment" and strict["overridden"] == ["1520.derailment"]
    assert strict["limits_overridden"] == ["k_min = 1000 1 (default 1.3)"]
    assert "Limits overridden by the user:** k_min = 1000" in (tmp_path / "strict" / "assessment.md").read_text()


def test_assess_on_the_sweep_table(swept, tmp_path):
    out, _ = swept
    rows = read_table(out / "results.parquet")
    assert [r.get("assess.verdict") is not None for r in rows] == [True, False, True, False]   # failed: none
    assert cli.main(["assess", str(out), "--out", str(tmp_path)]) == 0
    data = json.loads((tmp_path / "assessment.json").read_text())
    assert data["speeds_kmh"] == [60.0, 90.0] and data["assessed"] == 2
    (plan,) = data["plans"]
    verdicts = [rows[0]["assess.verdict"], rows[2]["assess.verdict"]]
    expected = None if verdicts[0] == "fail" else (60.0 if verdicts[1] == "fail" else 90.0)
    assert plan["cargo.shift_y"] == 0.05 and plan["highest_admissible_speed_kmh"] == expected
    assert "admissible region of (A_x, A_y)" in (tmp_path / "assessment.md").read_text()


def test_sweep_on_an_existing_cluster_by_scheduler_address(fmu, tmp_path):
    """--scheduler ADDRESS: the runs go to a cluster this process did not start, and the FMU
    is shipped to its workers (they may not see this machine's files)."""
    from dask.distributed import LocalCluster
    sweep = tmp_path / "s.toml"
    sweep.write_text(dump_toml({"name": "remote", "base": BASE, "axes": {"speed_kmh": [70.0, 80.0]},
                                "steady": {"window": [60.0, 100.0]}}))
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=40) as cluster:
        code = cli.main(["sweep", str(sweep), "--out", str(tmp_path / "out"), "--fmu", str(fmu),
                         "--scheduler", cluster.scheduler_address, "--no-progress"])
    assert code == 0
    rows = read_table(tmp_path / "out" / "results.parquet")
    assert [r["status"] for r in rows] == ["ok", "ok"]
    assert rows[0]["max_YQ"] != rows[1]["max_YQ"]


def test_a_reused_instance_runs_as_a_fresh_one(fmu):
    """Sweep workers keep one instance (fmi2Reset + new parameters): a run on it must equal
    the same run on a new instance bit for bit, whatever ran before."""
    import numpy as np
    from flatwagon_harness.run import simulation
    from flatwagon_harness.run.scenario_file import parse_scenario
    short = {**BASE, "run": {**BASE["run"], "duration": 0.3}}
    first = parse_scenario(apply_point(short, {"cargo.shift_y": 0.1, "speed_kmh": 60.0}), source="first")
    second = parse_scenario(apply_point(short, {"cargo.shift_y": -0.05}), source="second")
    simulation.run_fmu(fmu, first, reuse=True)
    assert len(simulation._INSTANCES) == 1                   # kept for the next run
    reused = simulation.run_fmu(fmu, second, reuse=True)
    fresh = simulation.run_fmu(fmu, second)
    assert reused.error is None and fresh.error is None
    for name, x in fresh.outputs.items():
        np.testing.assert_array_equal(reused.outputs[name], x, err_msg=name)
    simulation._free_instances()
