"""The study's figures and the stability verdicts do not depend on the integration step
(issue 7, item 9). The long runs behind the chosen cases are benchmarks/convergence_study.py
(docs/study.md, "Convergence"); these are short versions cheap enough for CI."""
import pytest

from flatwagon import PAPER_VARIANT, Parameters, linear
from flatwagon.scenario import run
from flatwagon_harness.run.scenario_file import parse_scenario
from flatwagon_harness.studies import stability as st
from flatwagon_harness.studies.study import PARAMETERS, study_sweep
from flatwagon_harness.studies.sweep import steady_stats

STUDY_STEP, FINE_STEP = PARAMETERS["solver.step"], PARAMETERS["solver.step"] / 4


def steady_figures(point, step, curve=100.0):
    """Steady statistics (flatwagon_harness.studies.sweep.steady_stats) of one run of the study's scenario with a
    `curve` m long circular curve, on the native model at `step` (s)."""
    sweep = study_sweep(curve=curve)
    sc = parse_scenario(sweep.scenario_dict(point), source="convergence test")
    res = run(sc.parameters.updated({"solver.step": step}), sc.track, sc.duration, sc.output_interval,
              sc.communication_step)
    assert res.error is None, res.error
    return steady_stats(res, sc, settle=sweep.settle)


# the study's figures (window means and stds behind its plots and comparison table) at a point
# of the long-run study with the body on a side bearer at cant excess (50 km/h, A_y = −0.2 m;
# docs/study.md, "Convergence": there body.y.mean changes by ≤ 0.22 % over all its points;
# at 90 km/h the 100 m curve leaves fewer than 300 steady samples); measured 0.03–0.10 %
FIGURES = ("body.y.mean", "body.roll.mean", "wheel.Y[1].right.mean", "body.yaw.std")
POINT = {"speed_kmh": 50.0, "cargo.shift_x": 0.77, "cargo.shift_y": -0.2}


def test_steady_curve_figures_of_the_study_converge_to_2_percent():
    """The study's step against a 4× finer one on a 100 m curve (a 5 s steady window): every
    figure of FIGURES within the 2 % of its value that the study needs."""
    point = POINT
    a, b = steady_figures(point, STUDY_STEP), steady_figures(point, FINE_STEP)
    assert a["steady.samples"] > 300
    for name in FIGURES:
        assert a[name] == pytest.approx(b[name], rel=0.02), name


def test_stability_verdicts_do_not_change_with_the_step():
    """At the study's step and a 4× finer one: (a) the most demanding case of the stability
    grid (A_x = 0.77 m, A_y = 0.2 m, 160 km/h) decays at both; (b) a case with a threshold known
    independently, the paper's empty wagon without dry friction (a linear system for a 1 mm kick), keeps
    its verdicts at ±5 % of its linear critical speed v_lin (Re λ = −0.11 and +0.13 1/s there by
    linear.stability, over five times DECAY_RATE): decays below, grows above, at both steps."""
    loaded = Parameters({**PARAMETERS, "cargo.shift_x": 0.77, "cargo.shift_y": 0.2})
    assert [st.kick_run(loaded.updated({"solver.step": h}), 160 / 3.6, duration=10.0).verdict
            for h in (STUDY_STEP, FINE_STEP)] == ["decays", "decays"]
    free = linear.frictionless(linear.empty(Parameters(PAPER_VARIANT)))   # v_lin = 36.6 m/s
    v_lin = linear.critical_speed(free, 30.0, 45.0, friction="sliding", n_scan=3, tol=0.1).speed
    for factor, verdict in ((0.95, "decays"), (1.05, "limit cycle")):
        for h in (STUDY_STEP, FINE_STEP):
            run_ = st.kick_run(free.updated({"solver.step": h}), factor * v_lin, kick=1e-3, duration=10.0)
            assert run_.verdict == verdict, (factor, h)
