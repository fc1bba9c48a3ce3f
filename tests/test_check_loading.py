"""`flatwagon check-loading` (harness/studies/check_loading.py): the programme, the loading rules, and
the verdict of one admissible and one inadmissible plan on the reduced programme."""
import math

import numpy as np
import pytest

from flatwagon import Parameters
from flatwagon_harness.studies import check_loading as C

from test_sweep import fmu  # noqa: F401  (the session's FMU fixture)


def test_programme_speeds_follow_the_cant_rules():
    cases = C.programme(90.0)
    curve = [c for c in cases if c["case"] == "curve"]
    # R = 600 m, h = 0.1 m: balance √(g h R/2b₀) = √(9.81·0.1·600/1.6) = 19.18 m/s = 69.0 km/h, 0.7 × = 48.3;
    # a_q = 0.7 m/s² at √((0.7 + 0.613)·600) = 28.07 m/s = 101 km/h, capped at V = 90
    assert sorted({c["speed_kmh"] for c in curve if abs(c["radius"]) == 600.0}) == [48.3, 90.0]
    # R = 350 m, h = 0.12 m: balance 57.8 km/h, 0.7 × = 40.4; a_q = 0.7 at √((0.7 + 0.736)·350) = 80.7 km/h
    assert sorted({c["speed_kmh"] for c in curve if abs(c["radius"]) == 350.0}) == [40.4, 80.7]
    assert {math.copysign(1, c["radius"]) for c in curve} == {1.0, -1.0}           # both hands
    assert [c["speed_kmh"] for c in cases if c["case"] == "stability"] == [99.0]    # 1.1 V
    assert max(c["speed_kmh"] for c in cases if c["case"] == "tangent") == 90.0


def test_loading_rules_by_hand():
    plan = {"cargo.mass": 63000.0, "cargo.shift_x": 0.77, "cargo.shift_y": 0.1, "cargo.height": 2.3}
    r = {c["id"]: c for c in C.rules(plan, Parameters(plan))}
    assert r["rules.bogie_difference"]["value"] == pytest.approx(63.0 * 0.77 / 4.86)     # 9.98 t
    # 63 t at 2.3 m, body 11.8 t at 1.05 m, bogies 2·(0.6 + 0.8 + 3.1) = 9.0 t at 0.475 m
    hc = (63.0 * 2.3 + 11.8 * 1.05 + 9.0 * 0.475) / (63.0 + 11.8 + 9.0)
    assert r["rules.height"]["value"] == pytest.approx(hc)
    assert all(c["passed"] for c in r.values())
    plan["cargo.shift_y"] = 0.15
    assert not {c["id"]: c for c in C.rules(plan, Parameters(plan))}["rules.shift_y"]["passed"]


def test_verdict_table_counts_what_each_run_counts():
    rows = [{"case": "tangent", "speed_kmh": 90.0, "radius": math.inf, "assess.verdict": "pass",
             "crit.en.yq.util": None, "crit.1520.ride_z.util": 0.85, "crit.en.q_max.util": 0.66},
            {"case": "stability", "speed_kmh": 99.0, "radius": math.inf, "assess.verdict": "pass",
             "crit.en.yq.util": None, "crit.1520.ride_z.util": 0.9, "crit.1520.derailment.util": 0.17},
            {"case": "curve", "speed_kmh": 80.7, "radius": -350.0, "status": "failed", "error": "derailment"}]
    rule = [{"id": "rules.shift_y", "utilisation": 1.0}]
    labels, columns, util, limiting = C.verdict_table(rows, rule)
    assert labels == ["tangent 90 km/h", "stability 99 km/h", "curve 80.7 km/h R = 350 m right", "loading rules"]
    # en.yq is n/a in every run: no column; the stability run counts derailment and instability only
    assert columns == ["run.completed", "1520.ride_z", "en.q_max", "1520.derailment", "rules.shift_y"]
    assert util[0, 1] == 0.85 and math.isnan(util[1, 1]) and util[1, 3] == 0.17
    assert math.isinf(util[2, 0]) and np.isnan(util[2, 1:]).all() and util[3, 4] == 1.0
    assert limiting == [1, 3, 0, 4]


def test_the_stability_case_counts_hunting_by_the_lowest_of_the_methods(monkeypatch):
    """hunting(): the lowest of kick, ramp and irregular on the grid (1.1 V, 160 km/h), as the
    stability case's stability.hunting, which relevant() counts next to EN 14363's instability:
    with stand-ins whose kick and ramp decay everywhere and whose irregular stretch hunts at every
    grid speed from 120 km/h, a 130 km/h case fails (hunting already at the grid's lowest speed:
    utilisation inf) and a 99 km/h one passes with nothing to rank (every method decays over its
    grid)."""
    from flatwagon_harness.studies import stability as st
    kmh = 1 / 3.6

    def fake_grid(params, speeds, method, **options):
        hunts = method == "irregular" and speeds[-1] > 150 * kmh and speeds[0] >= 120 * kmh
        runs = [st.Run(v, "limit cycle" if hunts else "decays", 0.0, 0.0, 1.0) for v in speeds]
        if hunts:
            return st.CriticalSpeed(speeds[0], (None, speeds[0]), runs)
        return st.CriticalSpeed(None, (speeds[0], speeds[-1]), runs)
    monkeypatch.setattr(st, "critical_speed_on_grid", fake_grid)
    plan = {"cargo.mass": 63000.0, "cargo.shift_x": 0.0, "cargo.shift_y": 0.0, "cargo.height": 2.3}
    bad, ok = C.hunting(plan, 130.0), C.hunting(plan, 99.0)
    assert bad["passed"] is False and math.isinf(bad["utilisation"])
    assert ok["passed"] is True and ok["utilisation"] is None
    row = {"case": "stability", "crit.stability.hunting.util": 1.0, "crit.en.instability.util": 0.1,
           "crit.1520.ride_z.util": 0.9}
    assert dict(C.relevant(row)) == {"stability.hunting": 1.0, "en.instability": 0.1}


@pytest.fixture(scope="module")
def client():
    from flatwagon_harness.studies.sweep import make_client
    client, cluster = make_client(workers=2)
    yield client
    client.close()
    cluster.close()


def test_verdicts_of_an_admissible_and_an_inadmissible_plan(fmu, client):  # noqa: F811
    centred = {"cargo.mass": 63000.0, "cargo.shift_x": 0.0, "cargo.shift_y": 0.0, "cargo.height": 2.3}
    good = C.check_loading(centred, 60.0, quick=True, client=client, fmu=fmu, progress=False)
    assert good["runs"] == 3 and all(c["status"] == "ok" for c in good["cases"])
    assert good["verdict"] == "pass" and good["utilisation"] <= 1.0 and not good["failed"]
    shifted = {"cargo.mass": 63000.0, "cargo.shift_x": 1.5, "cargo.shift_y": 0.2, "cargo.height": 2.8}
    bad = C.check_loading(shifted, 90.0, quick=True, client=client, fmu=fmu, progress=False)
    assert bad["verdict"] == "fail" and bad["utilisation"] > 1.0
    failed = " ".join(bad["failed"])
    assert "rules.shift_y" in failed and "rules.bogie_difference" in failed
    # and the runs themselves: 19 t between the bogies and 0.2 m toward the inner rail unload the
    # outer wheels of the curve below its balance speed (K utilisation ≈ 2 when this was written)
    assert any(not f.startswith("rules.") for f in bad["failed"])
    text = C.format_result(bad)
    assert "VERDICT: FAIL" in text and bad["limiting"] in text


def test_limits_file_reaches_every_run_and_the_chart_is_written(fmu, client, tmp_path):  # noqa: F811
    """The centred plan passes (above); with the ride index limited to 0.5 every run's W fails,
    assessed in the workers from the scenarios' [assessment.limits], and the output says so."""
    centred = {"cargo.mass": 63000.0, "cargo.shift_x": 0.0, "cargo.shift_y": 0.0, "cargo.height": 2.3}
    res = C.check_loading(centred, 60.0, quick=True, client=client, fmu=fmu, progress=False, out=tmp_path,
                          limits={"ride_index": 0.5})
    assert res["verdict"] == "fail" and res["limits_overridden"] == ["ride_index = 0.5 1 (default 4)"]
    assert any(f.startswith("1520.ride_z (tangent") for f in res["failed"])
    assert "limits overridden by the user: ride_index = 0.5" in C.format_result(res)
    assert (tmp_path / "verdict.png").stat().st_size > 10_000 and (tmp_path / "check_loading.json").is_file()


def test_profile_reaches_every_run_and_a_bad_one_is_refused_before_any(capsys):
    """--profile NAME: every case's scenario runs on that contact.profile; a name that is none
    is refused, naming the allowed ones, before a run (no FMU needed)."""
    from flatwagon_harness.cli import main
    from flatwagon_harness.run.scenario_file import parse_scenario
    plan = {"cargo.mass": 63000.0, "cargo.shift_x": 0.0, "cargo.shift_y": 0.0, "cargo.height": 2.3,
            "contact.profile": "gost_hollow2_r65"}
    for case in C.programme(90.0, True):
        sc = parse_scenario(C.scenario_dict(case, plan, True), "case")
        assert sc.parameters["contact.profile"] == 3.0
    assert "gost_hollow2_r65" in C.default_folder(plan, 90.0, True)
    assert main(["check-loading", "--mass", "63000", "--shift-x", "0", "--shift-y", "0", "--height", "2.3",
                 "--profile", "hollow"]) == 2
    assert "contact.profile = 'hollow' is not one of 0 (paper)" in capsys.readouterr().err
