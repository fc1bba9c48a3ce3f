"""The headline study (harness/studies/study.py, `flatwagon demo`, docs/study.md)."""
import copy
import json
from pathlib import Path

import pytest

from flatwagon_harness import cli
from flatwagon_harness.studies.study import QUICK, findings
from flatwagon_harness.studies.sweep import read_table

from test_sweep import fmu  # noqa: F401  (the session fixture)

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def quick_demo(fmu, tmp_path_factory):  # noqa: F811
    out = tmp_path_factory.mktemp("demo")
    code = cli.main(["demo", "--out", str(out), "--quick", "--workers", "2", "--fmu", str(fmu), "--no-progress"])
    return out, code


def test_quick_demo_writes_its_table_and_plots(quick_demo):
    out, code = quick_demo
    assert code == 0
    rows = read_table(out / "results.parquet")
    n = len(QUICK["speed_kmh"]) * len(QUICK["cargo.shift_x"]) * len(QUICK["cargo.shift_y"])
    assert len(rows) == n and all(r["status"] == "ok" for r in rows)
    for name in ("body.png", "bogies.png", "safety.png", "admissible.png", "stability_map.png", "comparison.md"):
        assert (out / name).stat().st_size > 1000 or name == "comparison.md", name
    assert not (out / "results.csv").exists()                # CSV only on request (--csv)
    study = json.loads((out / "study.json").read_text())
    assert len(study["findings"]) == 5 and len(study["admissible"]) == n
    # one stability-map entry per loading, and its verdict in every row (the map decays at
    # both quick speeds: the criterion passes, with no utilisation to rank)
    loadings = study["stability_map"]["loadings"]
    assert len(loadings) == len(QUICK["cargo.shift_x"]) * len(QUICK["cargo.shift_y"])
    assert all("crit.stability.hunting" in r for r in rows)
    md = (out / "comparison.md").read_text()
    assert sum(line.startswith("| ") for line in md.splitlines()) == 6 and all(f["verdict"] in md for f in study["findings"])


def test_comparison_entries_are_computed_from_the_runs(quick_demo):
    out, _ = quick_demo
    rows = read_table(out / "results.parquet")
    study = json.loads((out / "study.json").read_text())
    smap = study["stability_map"]["loadings"]
    found = findings(copy.deepcopy(rows), smap)
    assert [f["values"] for f in found] == [f["values"] for f in study["findings"]]
    # make every loading hunt from the lowest map speed: the body-instability verdict must follow
    hunting = [dict(e, critical_speed=e["bracket"][0], bracket=[None, e["bracket"][0]]) for e in smap]
    hunted = findings(copy.deepcopy(rows), hunting)[1]
    assert hunted["values"]["tangent: hunting at 90 km/h"] == f"{len(smap)}/{len(smap)}"
    assert hunted["verdict"] in ("agree", "partly (tangent track)") and hunted["verdict"] != found[1]["verdict"]
    # flip the sign of the body's lateral motion: the first verdict must follow
    flipped = copy.deepcopy(rows)
    for r in flipped:
        r["body.y.mean"] = -r["body.y.mean"]
    assert findings(flipped)[0]["verdict"] == "differ" and found[0]["verdict"] == "agree"
    # make the guiding force fall 40 % toward the inner rail: the fifth verdict must follow
    fall = copy.deepcopy(rows)
    for r in fall:
        r["wheel.Y[1].right.mean"] = 50e3 * (1 - 4.0 * r["cargo.shift_y"])
    f5 = findings(fall)[4]
    assert f5["verdict"] == "agree" and all(v == pytest.approx(-40.0) for v in f5["values"].values())


def test_study_doc_has_the_committed_plots():
    doc = (REPO / "docs" / "study.md").read_text()
    for name in ("body.png", "bogies.png", "safety.png", "admissible.png", "stability_map.png"):
        assert f"study/{name}" in doc and (REPO / "docs" / "study" / name).is_file()


def test_study_on_a_profile_pair_runs_every_sweep_point_and_map_point_on_it(monkeypatch):
    """The study's --profile reaches the curve sweep's scenarios and the stability map's model
    (its runs by every method are replaced by one that records the parameters); a bad name is refused
    before any run."""
    from flatwagon_harness.studies import study
    sweep = study.study_sweep(quick=True, profile="gost_hollow4_r65")
    assert sweep.base["parameters"]["contact.profile"] == "gost_hollow4_r65"
    seen = []

    def grid(params, speeds, duration, distance):
        seen.append(params["contact.profile"])
        from flatwagon_harness.studies.stability import CriticalSpeed
        cs = CriticalSpeed(20.0, (15.0, 25.0), [])
        return "kick", cs, {"kick": cs}
    monkeypatch.setattr(study, "lowest_on_grid", grid)
    study.map_point(0.0, 0.1, [50.0], 1.0, profile="gost_hollow4_r65")
    assert seen == [4.0]
    with pytest.raises(ValueError, match="contact.profile = 'new' is not one of"):
        study.run_study("unused", profile="new")


def test_study_on_the_papers_variant_sets_it_in_the_sweep_and_the_map(monkeypatch):
    """`flatwagon demo --paper`: PAPER_VARIANT in every scenario of the curve sweep and in the
    stability map's model; --profile paper alone sets Carter's creep with the formula."""
    from flatwagon import PAPER_VARIANT
    from flatwagon_harness.studies import study
    base = study.study_sweep(quick=True, paper=True).base["parameters"]
    assert {k: base[k] for k in PAPER_VARIANT} == PAPER_VARIANT
    assert study.study_parameters("paper")["contact.creep_law"] == 0.0
    seen = []

    def grid(params, speeds, duration, distance):
        seen.append({k: params[k] for k in PAPER_VARIANT})
        from flatwagon_harness.studies.stability import CriticalSpeed
        cs = CriticalSpeed(None, (None, 25.0), [])
        return None, cs, {"kick": cs}
    monkeypatch.setattr(study, "lowest_on_grid", grid)
    study.map_point(0.0, 0.1, [50.0], 1.0, paper=True)
    assert seen == [PAPER_VARIANT]
