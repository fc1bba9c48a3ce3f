"""The wagon on a track model of its own (track.model = 1, flatwagon.coupling): against the
monolithic model with the internal track, conservation at rest, and the step's convergence."""
import numpy as np
import pytest

from flatwagon.coupling import CoupledWagon, coupled_run
from flatwagon.lumpedtrack import LumpedTrack, held_force_propagator
from flatwagon.model import TrackInput, WagonModel
from flatwagon.parameters import ParameterError, Parameters
from flatwagon.scenario import BUILTIN_SHIFT, run
from flatwagon.simulator import Simulator
from flatwagon.track import Track, TrackLayout

SOLVER_STEP = 2.5e-5     # the finest communication step: every run takes the same solver steps
STEPS = (1e-4, 5e-5, 2.5e-5)
WHEELS = [f"[{w}].{j}" for w in range(1, 5) for j in ("left", "right")]


def paper_curve():
    """The paper's curve entry (60 m clothoid to R = 600 m, 100 mm cant), the wagon's front
    bogie at the clothoid's start."""
    return Track(TrackLayout([("tangent", 1.0), ("transition", 60.0, 600.0, 0.1), ("curve", 100.0, 600.0, 0.1)],
                             start=-10.0))


def test_the_rail_masses_drop_out_and_the_contact_is_hertz():
    internal, external = WagonModel(Parameters()), WagonModel(Parameters({"track.model": 1}))
    assert external.n == internal.n and external.held.size == 8
    assert not external.M[external.held].any() and not external.K_el[external.held].any()
    # the mass that rides on the rails is the same; the internal model adds the rails' inertia
    assert external.total_mass() == internal.total_mass()
    assert np.trace(internal.M) - np.trace(external.M) > 8 * (150 + 200)
    k = external.hertz_stiffness()
    assert 1e9 < k < 2e9          # steel wheel on rail, ~100 kN: the textbook 1-2 GN/m
    with pytest.raises(ParameterError, match="track.model"):
        Parameters({"track.model": 2})
    with pytest.raises(ParameterError, match="track.model"):
        WagonModel(Parameters({"track.model": 0.5}))


def test_a_rail_displacement_is_an_irregularity_and_its_velocity_enters_the_creepage():
    """The rail moved by d under a wheel acts as an irregularity d; the rail's lateral
    velocity enters the lateral creepage like the internal rail mass's (kernels.CP_RAIL_VELOCITY)."""
    sim = Simulator(Parameters({"track.model": 1}))
    rail = np.zeros(32)
    rail[0], rail[16 + 1] = 1e-4, -2e-4       # rail.z[1].left, rail.y[1].right
    rail[24 + 2:24 + 4] = 0.01                 # rail.vy[2].left, .right
    track = TrackInput.external(np.concatenate([np.zeros(24), rail]))
    assert track.eta_v[0, 0] == 1e-4 and track.eta_h[0, 1] == -2e-4 and track.eta_h_rate[1, 1] == 0.01
    model, q, v = sim.model, sim.q, sim.v.copy()
    rest = TrackInput.external(np.concatenate([np.zeros(24), np.where(np.arange(32) >= 24, 0.0, rail)]))
    back = v.copy()
    back[model.widx[1, 0]] -= 0.01              # the wheelset moving right on a rail at rest
    Y_moving_rail = model.wheel_loads(q, v, track)[1][1]
    Y_moving_wheelset = model.wheel_loads(q, back, rest)[1][1]
    assert np.abs(Y_moving_rail).min() > 500.0   # a creep force worth comparing
    assert Y_moving_rail == pytest.approx(Y_moving_wheelset, rel=1e-12)
    assert not np.allclose(Y_moving_rail, model.wheel_loads(q, v, rest)[1][1], rtol=1e-3)


def test_wheel_loads_sum_to_the_weight_at_rest():
    """ΣQ = m g (1e-9) for the coupled static equilibrium, on the wagon's side (its rail.Q
    outputs) and on the track's (its springs' forces), and still after 0.2 s of the coupled run
    on straight, perfect track."""
    params = Parameters({**BUILTIN_SHIFT, "track.model": 1})
    track = LumpedTrack({"coupling.contact_stiffness": WagonModel(params).hertz_stiffness()})
    coupled = CoupledWagon(params, Track(TrackLayout([("tangent", 100.0)], start=-20.0)), track)
    weight = coupled.weight
    assert weight == pytest.approx(WagonModel(params).total_mass() * params["gravity"], rel=1e-15)
    Q = np.array([coupled.sim.outputs()[f"rail.Q{x}"] for x in WHEELS])
    assert Q.sum() == pytest.approx(weight, rel=1e-9)
    spring = track.params["track.stiffness_z"]
    assert -(spring * track.z).sum() == pytest.approx(weight, rel=1e-9)
    for _ in range(int(0.2 / 1e-4)):
        coupled.step(1e-4)
    Q = np.array([coupled.sim.outputs()[f"rail.Q{x}"] for x in WHEELS])
    assert Q.sum() == pytest.approx(weight, rel=1e-9)


def test_held_force_propagator_is_the_exact_solution():
    """Under a held force F the mass on its spring-damper moves as the closed form."""
    m, c, k, F, h = 500.0, 1.05e5, 7e7, -1e5, 3e-3
    E = held_force_propagator(m, c, k, h)
    x0, v0 = 1e-3, 0.2
    x, v = E[0] @ [x0, v0, F], E[1] @ [x0, v0, F]
    zeta_w, wd = c / (2 * m), np.sqrt(k / m - (c / (2 * m)) ** 2)
    e0 = x0 - F / k
    e = np.exp(-zeta_w * h) * (e0 * np.cos(wd * h) + (v0 + zeta_w * e0) / wd * np.sin(wd * h))
    de = np.exp(-zeta_w * h) * (v0 * np.cos(wd * h) - (zeta_w * v0 + (zeta_w ** 2 + wd ** 2) * e0) / wd * np.sin(wd * h))
    assert x == pytest.approx(F / k + e, rel=1e-12, abs=1e-15)
    assert v == pytest.approx(de, rel=1e-11)


@pytest.fixture(scope="module")
def curve_runs():
    """The internal-track run of the paper's curve entry and the co-simulations with LumpedTrack
    at three communication steps (0.5 s each)."""
    base = {**BUILTIN_SHIFT, "solver.step": SOLVER_STEP}
    track, duration = paper_curve(), 0.5
    internal = run(Parameters(base), track, duration, 0.01, SOLVER_STEP)
    external = Parameters({**base, "track.model": 1})
    stiffness = WagonModel(external).hertz_stiffness()
    runs = {H: coupled_run(external, track, LumpedTrack({"coupling.contact_stiffness": stiffness}), duration, H, 0.01)
            for H in STEPS}
    for H, r in runs.items():
        assert r.error is None, f"H = {H}: {r.error}"
    return internal, runs


@pytest.mark.parametrize("name", ["wheel.Q[1].left", "wheel.Y[1].right", "wheelset.y[1]", "cargo.force[1]"])
def test_cosimulation_converges_at_first_order_to_the_internal_track(curve_runs, name):
    """Jacobi with zero-order hold is first order in the communication step H: the differences of
    successive halvings fall by 2 (order printed). The limit differs from the internal-track run
    by the Hertz contact in series with the track spring (k_z/k_H = 4.8 %: the wheel on the
    rail mass through a 1.45 GN/m spring instead of rigidly): well within 1.5 % of the quantity's
    range over the run (measured 0.15-0.94 %)."""
    internal, runs = curve_runs
    x = [runs[H].outputs[name] for H in STEPS]
    d1, d2 = np.max(np.abs(x[0] - x[1])), np.max(np.abs(x[1] - x[2]))
    order = np.log2(d1 / d2)
    span = np.ptp(internal.outputs[name])
    limit = x[2] - (x[1] - x[2])                # Richardson, first order
    gap = np.max(np.abs(limit - internal.outputs[name])) / span
    print(f"{name}: differences {d1:.3g}, {d2:.3g} -> order {order:.2f}; limit vs internal {gap:.2%} of {span:.3g}")
    assert 0.7 < order < 1.6
    assert gap < 0.015
