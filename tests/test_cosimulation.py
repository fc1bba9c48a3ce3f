"""The wagon on a track model of its own (track.model = 1, flatwagon.coupling): against the
monolithic model with the internal track, conservation at rest, and the step's convergence."""
import numpy as np
import pytest

from flatwagon.coupling import CoupledWagon, coupled_run
from flatwagon.lumpedtrack import LumpedTrack, held_force_propagator
from flatwagon.model import TrackInput, WagonModel
from flatwagon.parameters import PAPER_VARIANT, ParameterError, Parameters
from flatwagon.scenario import BUILTIN_SHIFT, run
from flatwagon.simulator import OUTPUT_NAMES, Simulator
from flatwagon.track import Track, TrackLayout

SOLVER_STEP = 2.5e-5     # the finest communication step: every run takes the same solver steps
STEPS = (1e-4, 5e-5, 2.5e-5)
WHEELS = [f"[{w}].{j}" for w in range(1, 5) for j in ("left", "right")]
OUTPUT_INDEX = {name: k for k, name in enumerate(OUTPUT_NAMES)}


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


def _held_wheel_run(contact, H, duration, k_H=1.45e9, Q0=1.1e5, lift=2e-5):
    """The rail of one wheel in LumpedTrack against a wheel held still, exchanged as a master
    does: the wheel's Hertz force Q = Q0 + k_H (z_held − z_w) from the rail displacement z_held
    it held over its last step (the track's output at the previous communication point), the
    track advancing with it held. The rail starts at rest in its static state under Q0, the
    wheel `lift` above the rail's position there. Returns the track, the rail's z at the
    communication points and the wheel's z_w."""
    track = LumpedTrack({"coupling.contact_stiffness": contact})
    x, Y = np.zeros(4), np.zeros(8)
    track.set_static(x, np.full(8, Q0), Y)
    z_w = track.z[0] + lift
    held, zs = track.z[0], [track.z[0]]
    for k in range(int(round(duration / H))):
        Q = Q0 + k_H * (held - z_w)
        held = track.motion(x)[0][0]
        track.advance((k + 1) * H, x, np.full(8, Q), Y)
        zs.append(track.motion(x)[0][0])
    return track, np.array(zs), z_w


def _rail_on_two_springs(track, t, z0, z_w, k_H=1.45e9, Q0=1.1e5):
    """The monolithic solution: the rail mass m on the track spring k_z and dashpot c and on the
    Hertz spring k_H to the still wheel, m z'' + c z' + (k_z + k_H) z = −Q0 + k_H z_w, from
    rest at z0: a damped oscillation about z_eq = (−Q0 + k_H z_w)/(k_z + k_H)."""
    m, c, k_z = track.vertical[0], track.vertical[1], track.params["track.stiffness_z"]
    K = k_z + k_H
    z_eq = (-Q0 + k_H * z_w) / K
    a, wd = c / (2 * m), np.sqrt(K / m - (c / (2 * m)) ** 2)
    e0 = z0 - z_eq
    return z_eq + np.exp(-a * t) * (e0 * np.cos(wd * t) + a * e0 / wd * np.sin(wd * t))


@pytest.mark.parametrize("H", [1e-4, 4e-4])
def test_implicit_contact_spring_is_the_monolithic_contact_against_a_still_wheel(H):
    """coupling.contact_stiffness k_c = k_H: the track applies −Q − k_c (z − z_held) over its
    step, and with the wheel still, Q = Q0 + k_H (z_held − z_w), that is −Q0 − k_H (z − z_w),
    the monolithic contact force at every instant whatever H: the co-simulation is the closed
    form of the rail on its track spring and the Hertz spring, to rounding (relative to the
    oscillation's amplitude), also at steps far beyond the explicit exchange's limit."""
    track, z, z_w = _held_wheel_run(1.45e9, H, 0.02)
    t = H * np.arange(z.size)
    want = _rail_on_two_springs(track, t, z[0], z_w)
    amplitude = np.abs(want - want[-1]).max()
    assert amplitude > 1e-6
    assert np.abs(z - want).max() < 1e-9 * amplitude


def test_explicit_exchange_converges_at_first_order_to_the_implicit_contact_spring():
    """k_c = 0, the wheel force held over the step: an explicit, delayed contact spring; as H
    shrinks it converges at first order (order printed) to the same monolithic solution that
    the implicit contact spring gives at any step."""
    errors = []
    for H in (1e-5, 5e-6, 2.5e-6):
        track, z, z_w = _held_wheel_run(0.0, H, 0.005)
        t = H * np.arange(z.size)
        every = int(round(1e-5 / H))        # compare at the common points
        want = _rail_on_two_springs(track, t[::every], z[0], z_w)
        errors.append(np.abs(z[::every] - want).max() / np.abs(want - want[0]).max())
    orders = np.log2(np.array(errors[:-1]) / errors[1:])
    print(f"explicit contact: relative errors {[f'{e:.3g}' for e in errors]}, orders {orders.round(2)}")
    assert 0.01 < errors[0] < 0.5
    assert np.all((0.8 < orders) & (orders < 1.3))
# the comparisons of the external track with the internal one are made on the paper's variant
# (one contact candidate: the same contact but for Hertz's spring in series). On the default
# profile pair they differ by more (Q 3.8 %, Y 75 % of their spans at H -> 0; FlexTrack's Q
# against the matched stiffness 0.79 of its difference) because the internal model's table contact is not the external one's:
# every candidate presses with its own penetration of the track spring k_z, so a flange
# candidate 1.44 mm below the tread's rail deflection carries 31.6 kN (wheel [1].right, steady
# R = 600 m, BUILTIN_SHIFT), where on one rail displaced by the track model it is clear until
# within Hertz's approach (0.1 mm); static wheelset.y[1] then differs by 1.0 mm, Y[2] by 2.0 kN. The
# fix is a common rail deflection per wheel in the internal model's table contact (not made)
PAPER_SHIFT = {**BUILTIN_SHIFT, **PAPER_VARIANT}


@pytest.fixture(scope="module")
def curve_runs():
    """The internal-track run of the paper's curve entry and the co-simulations with LumpedTrack
    at three communication steps (0.5 s each)."""
    base = {**PAPER_SHIFT, "solver.step": SOLVER_STEP}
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


@pytest.fixture(scope="module")
def steady_curving():
    """Steady curving on R = 600 m with 100 mm cant at 80 km/h: the coupled static equilibrium of
    the wagon on FlexTrack, and the internal-track equilibrium on the same curve inputs."""
    from flatwagon.flextrack import FlexTrack
    track = Track(TrackLayout([("curve", 300.0, 600.0, 0.1)], start=-20.0))
    flex = FlexTrack({"segment.start": -40.0, "segment.length": 80.0})
    coupled = CoupledWagon(Parameters({**PAPER_SHIFT, "track.model": 1}), track, flex)
    inputs = track.inputs(0.0, coupled.sim.model.layout.wheelset_x, coupled.sim.model.speed)
    return coupled, flex, inputs


def _forces(outputs):
    return (np.array([outputs[f"wheel.Q{x}"] for x in WHEELS]), np.array([outputs[f"wheel.Y{x}"] for x in WHEELS]))


def test_steady_curving_on_flextrack_differs_from_the_internal_track_by_its_stiffness(steady_curving):
    """FlatWagon on FlexTrack against the internal track in steady curving. The lateral forces sum
    to the same total (they balance the body forces of the same curve, whatever the track). The
    wheel loads differ where the track's stiffness differs: FlexTrack's point stiffness under
    the wagon's wheels, Q/|z_rail| ≈ 60 MN/m, in series with Hertz's 1.45 GN/m, against k_z =
    70 MN/m; the four-wheelset wagon is statically indeterminate on its springs and the track,
    so its wheel loads follow the track's stiffness. With the internal track's k_z set to that
    series stiffness (and k_y to FlexTrack's mean lateral point stiffness) the wheel loads agree
    to a tenth of the difference. The guiding forces differ by less than 2 % of the largest:
    FlexTrack's rails bend laterally as continuous beams under both wheelsets of a bogie
    (point stiffness 33-43 MN/m from wheel to wheel), where the internal track has one
    independent 30 MN/m spring per wheel."""
    coupled, flex, inputs = steady_curving
    Q, Y = _forces(coupled.sim.outputs())
    z, _, y, _ = flex.motion(coupled.sim.out[[OUTPUT_INDEX[f"wheelset.s[{w}]"] for w in range(1, 5)]])
    internal = Simulator(Parameters(PAPER_SHIFT), inputs)
    Qi, Yi = _forces(internal.outputs())
    kz = Q / np.abs(z)
    ky = np.abs(Y) / np.abs(y)
    hertz = coupled.sim.model.hertz_stiffness()
    series = kz.mean() * hertz / (kz.mean() + hertz)
    matched = Simulator(Parameters({**PAPER_SHIFT, "track.stiffness_z": series,
                                    "track.stiffness_y": ky.mean()}), inputs)
    Qm, _ = _forces(matched.outputs())
    static = coupled.weight / 8
    print(f"FlexTrack point stiffness {kz.min() / 1e6:.1f}-{kz.max() / 1e6:.1f} MN/m vertical, "
          f"{ky.min() / 1e6:.1f}-{ky.max() / 1e6:.1f} lateral; wheel loads vs internal {np.abs(Q - Qi).max():.0f} N, "
          f"vs matched stiffness {np.abs(Q - Qm).max():.0f} N; guiding forces {np.abs(Y - Yi).max():.0f} N "
          f"of {np.abs(Y).max():.0f} N")
    assert 50e6 < kz.min() and kz.max() < 70e6
    assert Y.sum() == pytest.approx(Yi.sum(), rel=1e-6)
    assert Q.sum() == pytest.approx(Qi.sum(), rel=1e-9)
    assert np.abs(Q - Qi).max() > 1e-3 * static            # the stiffness shows
    assert np.abs(Q - Qm).max() < 0.1 * np.abs(Q - Qi).max()
    assert np.abs(Y - Yi).max() < 0.02 * np.abs(Y).max()


@pytest.mark.parametrize("contact, step, stable", [(0.0, 1e-4, False), ("hertz", 2e-4, True)])
def test_flextrack_coupling_needs_the_contact_stiffness_on_its_side(contact, step, stable):
    """The stability condition of the exchange (docs/ssp.md): FlexTrack holding the wheel load
    over a step sees the 1.45 GN/m Hertz spring explicitly, against a rail element of a few kg:
    the run on the irregular track diverges within 0.1 s at H = 0.1 ms. Treating the contact
    spring implicitly on its side (coupling.contact_stiffness = the wagon's Hertz stiffness,
    from the rail displacement the wagon held) it runs at 0.2 ms."""
    from flatwagon.flextrack import FlexTrack
    from flatwagon.track import Irregularities
    params = Parameters({**BUILTIN_SHIFT, "track.model": 1, "solver.step": 1e-4})
    k_c = WagonModel(params).hertz_stiffness() if contact == "hertz" else contact
    layout = TrackLayout([("tangent", 100.0)], start=-20.0)
    flex = FlexTrack({"segment.start": -30.0, "segment.length": 60.0, "solver.step": step,
                      "coupling.contact_stiffness": k_c})
    result = coupled_run(params, Track(layout, Irregularities(layout.length, "low", 1)), flex, 0.1, step, 0.01)
    assert (result.error is None) == stable, result.error
