"""`flatwagon stability`: the time-domain critical speed (harness/studies/stability.py, docs/stability.md)."""
import csv
import json

import numpy as np
import pytest

from flatwagon import PAPER_VARIANT, Parameters, linear
from flatwagon.parameters import BY_NAME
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
    p = linear.frictionless(linear.empty(Parameters(PAPER_VARIANT)))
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


FRICTIONLESS_EMPTY = linear.frictionless(linear.empty(Parameters(PAPER_VARIANT)))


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
    p = linear.empty(Parameters({**PAPER_VARIANT, "wheel.conicity": conicity}))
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


def test_kick_and_ramp_share_their_kick_at_the_top_speed(monkeypatch):
    """lowest_on_grid: the ramp-down starts with the kick method's run at the grid's top speed
    (the same run: one kicked_run there, not two); the irregular stretch runs on its own."""
    calls = []

    def fake_kicked(params, v, kick, duration):
        calls.append(v)
        return st.Run(v, "decays", 0.0, 0.0, duration), None
    monkeypatch.setattr(st, "kicked_run", fake_kicked)
    monkeypatch.setattr(st, "irregular_run", lambda params, v, distance, duration: st.Run(v, "decays", 0.0, 0.0,
                                                                                         duration))
    speeds = [99 * st.KMH, 160 * st.KMH]
    _, cs, by = st.lowest_on_grid(Parameters(), speeds)
    assert sorted(calls) == speeds and cs.speed is None
    assert by["ramp"].runs == [by["kick"].runs[-1]] and len(by["irregular"].runs) == 2


def test_sensitivity_refuses_an_unknown_parameter_before_any_run(tmp_path, capsys):
    assert main(["stability", "--out", str(tmp_path), "--sensitivity", "--parameters", "pedestal.friction,side_bearer.gap"]) == 2
    assert "--parameters = 'pedestal.friction,side_bearer.gap': pedestal.friction not a parameter" in capsys.readouterr().err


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


def test_stretch_inputs_are_the_tracks_own_with_the_fade_out_mirrored():
    """stretch_inputs (vectorised, held over a solver step) against the Track's own inputs:
    on the run-in and the full stretch they are Track.inputs' values and rates; over the
    fade-out the profile times the mirrored half-cosine, whose rate is the product rule's;
    beyond it ideal track (zeros)."""
    from flatwagon.track import Irregularities, Track, TrackLayout
    irr = Irregularities(400.0, "low", seed=3)
    x_w = [9.0, 7.0, -7.0, -9.0]
    start, end, fade, speed = 10.0, 300.0, 20.0, 25.0
    track = Track(TrackLayout([("tangent", 1000.0)]), irr, run_in=(start, fade))
    s = [0.0, 15.0, 24.5, 200.0, 290.0]             # before the fade-out reaches any wheelset
    got = st.stretch_inputs(irr, start, end, fade, s, x_w, speed)
    for row, sc in zip(got, s):
        assert row == pytest.approx(track.inputs(sc, x_w, speed).values, abs=1e-15)
    sc = end + 10.0                                  # all four wheelsets inside the fade-out
    full = Track(TrackLayout([("tangent", 1000.0)]), irr).inputs(sc, x_w, speed).values
    u = np.repeat((sc + np.array(x_w) - end) / fade, 2)
    w, dw = 0.5 * (1 + np.cos(np.pi * u)), -0.5 * np.pi / fade * np.sin(np.pi * u)
    row = st.stretch_inputs(irr, start, end, fade, [sc], x_w, speed)[0]
    for lo in (8, 16):
        assert row[lo:lo + 8] == pytest.approx(w * full[lo:lo + 8], rel=1e-12)
        assert row[lo + 16:lo + 24] == pytest.approx(w * full[lo + 16:lo + 24] + speed * dw * full[lo:lo + 8],
                                                     rel=1e-12)
    assert not st.stretch_inputs(irr, start, end, fade, [end + fade + 10.0], x_w, speed).any()


def test_the_irregular_stretch_keeps_the_empty_wagon_on_its_rails_at_80_kmh():
    """Issue 19: on 500 m of ORE B176 low a wheel of the empty wagon 'lifted' at 72–80 km/h when
    the irregularities were held over 10 ms (a 0.2 m staircase of the vertical profile); held
    over a solver step (and at half of it) no wheel leaves its rail, the minimum wheel load is
    converged (17.7, 18.2, 18.5 kN at holds of 2, 1, 0.5 ms) and the motion on the ideal track
    after it decays."""
    p = linear.empty(Parameters({"centre_plate.friction_law": 1}))
    for step in (5e-4, 2.5e-4):
        run = st.irregular_run(p.replace(**{"solver.step": step}), 80 * st.KMH)
        assert run.verdict == "decays", run


def test_a_wheel_lift_on_the_stretch_is_reported_apart_not_as_a_critical_speed(monkeypatch):
    """A stand-in irregular_run that decays below 100 km/h and lifts a wheel from there: the
    scan gives no critical speed, the lift bracketed (CriticalSpeed.lift), no hunting verdict
    above it; with a kick that hunts from 130 km/h the lowest of the methods is the kick's,
    the lift kept."""
    kmh = 1 / 3.6

    def fake_irregular(params, v, distance, duration):
        return st.Run(v, "decays" if v < 100 * kmh else "lifts", 0.0, 0.0, duration, "wheel lifted")

    def fake_kick(params, v, kick, duration):
        return st.Run(v, "decays" if v < 130 * kmh else "limit cycle", 0.0, 0.0, duration)
    monkeypatch.setattr(st, "irregular_run", fake_irregular)
    monkeypatch.setattr(st, "kick_run", fake_kick)
    irr = st.critical_speed(Parameters(), 40 * kmh, 160 * kmh, 20 * kmh, 2 * kmh, method="irregular")
    assert irr.speed is None and irr.bracket[0] < 100 * kmh <= irr.bracket[1] <= irr.bracket[0] + 2 * kmh
    assert irr.lift == pytest.approx(100 * kmh, abs=1 * kmh)
    assert irr.hunts(90 * kmh) is False and irr.hunts(150 * kmh) is None
    assert "leaves its rail" in str(irr)
    kick = st.critical_speed(Parameters(), 40 * kmh, 160 * kmh, 20 * kmh, 2 * kmh)
    name, best = st.lowest({"kick": kick, "irregular": irr})
    assert name == "kick" and best.speed == kick.speed and best.lift == irr.lift
    name, best = st.lowest({"irregular": irr})
    assert name == "irregular" and best.speed is None and best.lift == irr.lift


def test_sensitivity_varies_each_parameter_by_its_factors_for_both_cases(tmp_path, capsys):
    """`flatwagon stability --sensitivity` (here one parameter, short runs): the base and each
    factor for the empty and the loaded centred wagon, each row's value the factor times the
    default, every case run by the one method asked, and the markdown table written."""
    rows = st.sensitivity(parameters=("side_bearer.gap",), factors=(0.5, 2.0), methods=("ramp",), workers=1,
                          v_min=100 * st.KMH, v_max=120 * st.KMH, step=20 * st.KMH, tol=20 * st.KMH,
                          duration=3.0)
    gap = Parameters()["side_bearer.gap"]
    assert [(r["parameter"], r["factor"], r["case"]) for r in rows] == [
        (None, 1.0, "empty"), (None, 1.0, "loaded centred"),
        ("side_bearer.gap", 0.5, "empty"), ("side_bearer.gap", 0.5, "loaded centred"),
        ("side_bearer.gap", 2.0, "empty"), ("side_bearer.gap", 2.0, "loaded centred")]
    assert [r["value"] for r in rows[2:]] == [pytest.approx(f * gap) for f in (0.5, 0.5, 2.0, 2.0)]
    assert all(list(r["methods"]) == ["ramp"] and r["runs"] for r in rows)
    table = st.sensitivity_table(rows)
    assert table.count("\n") == 2 + 3 and "side_bearer.gap | 0.5 |" in table
    assert all(name in BY_NAME for name in st.SENSITIVITY)
