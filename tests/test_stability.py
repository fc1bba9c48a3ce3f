"""`flatwagon stability`: the time-domain critical speed (harness/studies/stability.py, docs/stability.md)."""
import csv
import json

import pytest

from flatwagon import Parameters, linear
from flatwagon.simulator import Simulator
from flatwagon_harness.studies import stability as st
from flatwagon_harness.cli import main


def test_time_domain_critical_speed_brackets_the_linear_one():
    """Known answer: the empty wagon without dry friction is a linear system for a 1 mm kick
    (far inside the 7 mm flange clearance), so its motion decays below the linear critical
    speed v_lin and grows above it. The bisection must bracket v_lin, up to the decay rate the
    verdict needs (DECAY_RATE): it counts as unstable a motion decaying more slowly, which moves
    the bracket down by at most DECAY_RATE/(dRe λ/dv), dRe λ/dv from the eigenvalues at the
    ends."""
    p = linear.frictionless(linear.empty(Parameters()))
    v_lin = linear.critical_speed(p, 30.0, 45.0, friction="sliding", n_scan=3, tol=0.1).speed
    lo_v, hi_v = 0.85 * v_lin, 1.1 * v_lin
    cs = st.critical_speed(p, v_min=lo_v, v_max=hi_v, step=hi_v - lo_v, tol=0.1 * v_lin, kick=1e-3,
                           duration=10.0)
    first, last = cs.runs[0], cs.runs[-1]
    assert (first.speed, first.verdict) == (pytest.approx(lo_v), "decays")
    assert (last.speed, last.verdict) == (pytest.approx(hi_v), "limit cycle")
    assert last.amplitude > 1e-3 and last.trend > 1   # still growing: no saturation at 1.1 v_lin
    slope = ((linear.stability(p, hi_v, "sliding").max_real_part - linear.stability(p, lo_v, "sliding").max_real_part)
             / (hi_v - lo_v))
    lo, hi = cs.bracket
    assert hi - lo <= 0.1 * v_lin
    assert lo <= v_lin <= hi + st.DECAY_RATE / slope


FRICTIONLESS_EMPTY = linear.frictionless(linear.empty(Parameters()))


@pytest.fixture(scope="module")
def v_lin():
    """The linear critical speed (m/s) of the frictionless empty wagon (sliding limit)."""
    return linear.critical_speed(FRICTIONLESS_EMPTY, 30.0, 45.0, friction="sliding", n_scan=3, tol=0.1).speed


@pytest.mark.parametrize("conicity", [0.05, 0.2, 0.4])
def test_a_kick_inside_the_flange_clearance_keeps_every_wheel_on_its_rail(conicity):
    """The kicked state is consistent: for kicks up to the flange clearance δ (7 mm) either
    way, the empty wagon (the lightest wheels) starts with every wheel loaded and steps on.
    A bare displacement of the wheelsets lifted a wheel at t = 0.0005 s at conicities 0.2–0.3
    (issue 19): their roll μ₀y/b₂ on the coned wheels compressed one axle box and stretched the
    other; settling the vertical coordinates carries the side frames with them."""
    p = linear.empty(Parameters({"wheel.conicity": conicity}))
    delta = p["wheel.flange_clearance"]
    for kick in (-0.99 * delta, 0.5 * delta, 0.99 * delta):
        sim = Simulator(p)
        static = min(sim.outputs()[f"wheel.Q[{w}].{s}"] for w in range(1, 5) for s in ("left", "right"))
        st.kicked_state(sim, kick)
        out = sim.outputs()
        assert out["wheelset.y[1]"] == pytest.approx(kick, rel=1e-9)
        assert min(out[f"wheel.Q[{w}].{s}"] for w in range(1, 5) for s in ("left", "right")) > 0.5 * static
        sim.advance(0.01)                      # no DivergenceError: no wheel off its rail


def test_ramp_down_brackets_the_linear_critical_speed(v_lin):
    """Known answer: on the frictionless empty wagon (linear for small motions: a 0.1 mm kick
    that has grown to ≈ 1.6 mm, far inside the flange clearance) a motion started at 1.1 v_lin
    grows; stepped down with its state to 0.85 v_lin it decays, and the bisection between them
    brackets v_lin (up to the decay rate the verdict needs, as for the kick) — for a linear
    system the fold is the linear critical speed."""
    fold = st.ramp_down(FRICTIONLESS_EMPTY, 1.1 * v_lin, v_min=0.85 * v_lin, step=0.25 * v_lin,
                        tol=0.1 * v_lin, kick=1e-4, duration=10.0)
    lo, hi = fold.bracket
    top = max(fold.runs, key=lambda r: r.speed)
    assert top.speed == pytest.approx(1.1 * v_lin) and top.verdict == "limit cycle"
    assert hi - lo <= 0.1 * v_lin
    slope = ((linear.stability(FRICTIONLESS_EMPTY, 1.1 * v_lin, "sliding").max_real_part
              - linear.stability(FRICTIONLESS_EMPTY, 0.85 * v_lin, "sliding").max_real_part) / (0.25 * v_lin))
    assert lo <= v_lin <= hi + st.DECAY_RATE / slope


def test_ramp_down_finds_the_fold_below_the_hopf_speed(v_lin):
    """Subcritical bifurcation: the frictionless empty wagon loses its rest position at v_lin
    (Hopf), but a motion that has grown into the flanges (a 1 mm kick at 1.1 v_lin, ≈ 9 mm)
    is a limit cycle that survives below v_lin as the speed is stepped down: the fold the
    ramp-down finds lies below v_lin, where a kick of 0.1 mm decays."""
    fold = st.ramp_down(FRICTIONLESS_EMPTY, 1.1 * v_lin, v_min=0.85 * v_lin, step=0.125 * v_lin,
                        tol=0.05 * v_lin, kick=1e-3, duration=10.0)
    top = max(fold.runs, key=lambda r: r.speed)
    assert top.amplitude > FRICTIONLESS_EMPTY["wheel.flange_clearance"]
    lo, hi = fold.bracket
    assert hi < v_lin
    assert st.kick_run(FRICTIONLESS_EMPTY, hi, kick=1e-4, duration=10.0).verdict == "decays"


def test_irregular_stretch_then_ideal_track_decays_below_and_grows_above_the_linear_speed(v_lin):
    """Known answer: on the frictionless empty wagon, after 200 m of (scaled-down) ORE B176
    irregularities the motion on ideal track decays at 0.85 v_lin and grows at 1.1 v_lin."""
    below = st.irregular_run(FRICTIONLESS_EMPTY, 0.85 * v_lin, distance=200.0, duration=10.0, scale=0.2)
    above = st.irregular_run(FRICTIONLESS_EMPTY, 1.1 * v_lin, distance=200.0, duration=10.0, scale=0.2)
    assert below.verdict == "decays", below
    assert above.verdict == "limit cycle" and above.trend > 1, above


def test_stability_verb_writes_runs_and_the_linear_values(tmp_path, capsys):
    """Two cases (empty, loaded centred), two speeds each, short runs: every run has a verdict
    and an amplitude, and the linear values come labelled."""
    assert main(["stability", "--out", str(tmp_path), "--shift-x", "0", "--shift-y", "0", "--v-min", "60",
                 "--v-max", "80", "--step", "20", "--tol", "20", "--duration", "3", "--workers", "1"]) == 0
    text = capsys.readouterr().out
    assert "sliding limit" in text and "stuck limit" in text
    with open(tmp_path / "stability.csv") as f:
        rows = list(csv.DictReader(f))
    assert {r["case"] for r in rows} == {"empty", "loaded centred"}
    assert all(r["verdict"] in st.VERDICTS and float(r["amplitude_mm"]) >= 0 for r in rows)
    data = json.loads((tmp_path / "stability.json").read_text())
    assert [c["case"] for c in data["cases"]] == ["empty", "loaded centred"]
    assert (tmp_path / "stability.png").stat().st_size > 10_000


def test_profile_is_a_case_dimension(tmp_path, capsys):
    """--profile a,b: every case on each profile pair, named after it; a name that is no
    contact.profile is refused naming the allowed ones."""
    out = st.cases((0.0,), (0.0, 0.1), profiles=("paper", "gost_hollow4_r65"))
    assert [c.name for c in out] == ["empty on paper", "loaded centred on paper", "loaded A_x=0 A_y=0.1 on paper",
                                     "empty on gost_hollow4_r65", "loaded centred on gost_hollow4_r65",
                                     "loaded A_x=0 A_y=0.1 on gost_hollow4_r65"]
    assert [c.params["contact.profile"] for c in out] == [0.0] * 3 + [4.0] * 3
    assert out[3].params["cargo.mass"] < out[4].params["cargo.mass"] and out[5].params["cargo.shift_y"] == 0.1
    assert main(["stability", "--out", str(tmp_path), "--profile", "paper,gost_worn"]) == 2
    assert "contact.profile = 'gost_worn' is not one of 0 (paper)" in capsys.readouterr().err


def test_stability_verb_refuses_a_bad_kick(tmp_path, capsys):
    assert main(["stability", "--out", str(tmp_path), "--kick", "30"]) == 2
    assert "--kick = 30.0 mm" in capsys.readouterr().err


def test_grid_bisection_brackets_a_known_threshold_with_few_runs(monkeypatch):
    """critical_speed_on_grid against a stand-in kick_run whose motion decays below 83 km/h:
    on the 8-speed grid 50–120 km/h the bracket is (80, 90) km/h from at most 2 + ⌈log₂ 7⌉ = 5
    runs, every grid speed's verdict follows, and grids that decay throughout or nowhere take
    their two (one) end runs only."""
    kmh = 1 / 3.6
    threshold = [83 * kmh]

    def fake(params, v, kick, duration):
        return st.Run(v, "decays" if v < threshold[0] else "limit cycle", 0.0, 0.0, duration)
    monkeypatch.setattr(st, "kick_run", fake)
    grid = [v * kmh for v in range(50, 121, 10)]
    cs = st.critical_speed_on_grid(Parameters(), grid)
    assert cs.bracket == (pytest.approx(80 * kmh), pytest.approx(90 * kmh)) and len(cs.runs) <= 5
    assert [cs.hunts(v) for v in grid] == [v >= threshold[0] for v in grid]
    threshold[0] = 200 * kmh
    cs = st.critical_speed_on_grid(Parameters(), grid)
    assert cs.speed is None and len(cs.runs) == 2 and not any(cs.hunts(v) for v in grid)
    threshold[0] = 10 * kmh
    cs = st.critical_speed_on_grid(Parameters(), grid)
    assert cs.below_range and len(cs.runs) == 2 and all(cs.hunts(v) for v in grid)
