"""Static equilibrium against the laws of statics (docs/model.md §7, departure 2)."""
import numpy as np
import pytest

from flatwagon import PAPER_VARIANT, Parameters, TrackInput, WagonModel
from flatwagon.simulator import Simulator
from flatwagon.topology import Y



def loads(model):
    q = model.equilibrium()
    Q, Yl, _ = model.wheel_loads(q, np.zeros_like(q), TrackInput())
    return q, Q, Yl


@pytest.mark.parametrize("shift", [(0.0, 0.0), (0.77, 0.1), (-2.0, -0.3)])
def test_total_wheel_load_is_the_weight(shift):
    p = Parameters({"cargo.shift_x": shift[0], "cargo.shift_y": shift[1]})
    model = WagonModel(p)
    _, Q, _ = loads(model)
    # everything that rides on the rails: body, cargo, 2 bolsters, 4 side frames, 4 wheelsets
    weight = p["gravity"] * (p["body.mass"] + p["cargo.mass"] + 2 * p["bolster.mass"]
                             + 4 * p["sideframe.mass"] + 4 * p["wheelset.mass"])
    assert Q.sum() == pytest.approx(weight, rel=1e-9)


def test_bogie_split_follows_the_moment_balance(shifted_model):
    """Σ Q_front − Σ Q_rear = m_g g A_x / ℓ (only the cargo is shifted)."""
    p = shifted_model.params
    _, Q, _ = loads(shifted_model)
    expected = p["cargo.mass"] * p["gravity"] * p["cargo.shift_x"] / p["wagon.half_base"]
    assert Q[:2].sum() - Q[2:].sum() == pytest.approx(expected, rel=5e-3)


def test_side_split_follows_the_lever_rule_and_the_exact_roll_balance(shifted_params):
    """Σ Q_left − Σ Q_right = m_g g A_y / b₂ up to the body's static roll (5.5 mrad at
    A_y = 0.1 m, on the springs and the seated centre plates: it moves the high centres of
    mass toward the shift, ≈ 11 % more); exactly, the roll moment of the wheel loads about the
    track centre line balances the weights at the displaced centres of mass. On the paper's
    profile, whose wheel loads act at ±b₂ (on a pair's tables the arm follows the contact point)."""
    model = WagonModel(shifted_params.updated(PAPER_VARIANT))
    p, lay = model.params, model.layout
    q, Q, _ = loads(model)
    b2, g = p["wheel.half_contact_spacing"], p["gravity"]
    lever = p["cargo.mass"] * g * p["cargo.shift_y"] / b2
    diff = Q[:, 0].sum() - Q[:, 1].sum()
    assert diff == pytest.approx(lever, rel=0.15)
    moment_weights = sum(b.mass * g * (b.position[1] + b.motion.J[Y] @ q)
                         for b in lay.bodies if b.feels_transport)
    assert diff * b2 == pytest.approx(moment_weights, rel=2e-3)


def test_leading_and_trailing_wheelsets_of_a_bogie_share_its_load(shifted_model):
    _, Q, _ = loads(shifted_model)
    assert Q[0].sum() == pytest.approx(Q[1].sum(), rel=1e-3)
    assert Q[2].sum() == pytest.approx(Q[3].sum(), rel=1e-3)


def test_static_spring_deflection_matches_load_over_stiffness():
    """The body sinks by the sprung weight over the four spring sets, plus the axle boxes and
    the track in series, plus the radius lost when the conical treads spread the rails: the
    lateral part μ₀N of each wheel load pushes its rail out by μ₀N/k_y, so the wheel rolls
    on a radius smaller by μ₀²N/k_y (the paper's conical profile)."""
    p = Parameters(PAPER_VARIANT)
    model = WagonModel(p)
    q, Q, _ = loads(model)
    g = p["gravity"]
    sprung = (p["body.mass"] + p["cargo.mass"] + 2 * p["bolster.mass"]) * g
    frames = sprung + 4 * p["sideframe.mass"] * g
    total = frames + 4 * p["wheelset.mass"] * g
    expected = (sprung / (4 * p["central.stiffness_z"]) + frames / (8 * p["axlebox.stiffness_z"])
                + total / (8 * p["track.stiffness_z"])
                + p["wheel.conicity"] ** 2 * (total / 8) / p["track.stiffness_y"])
    assert -q[2] == pytest.approx(expected, rel=1e-6)


@pytest.mark.parametrize("bogie", [0, 1], ids=["paper", "three-piece"])
def test_perfect_straight_track_run_stays_at_rest(shifted_params, bogie):
    sim = Simulator(shifted_params.updated({"bogie.model": bogie}))
    before = sim.outputs()
    sim.advance(2.0)
    after = sim.outputs()
    assert np.max(np.abs(sim.v)) < 1e-8
    for key in ("body.y", "body.z", "body.roll", "body.pitch", "body.yaw", "wheelset.y[1]", "cargo.y"):
        assert after[key] == pytest.approx(before[key], abs=1e-9), key
    assert after["wheel.Q[1].left"] == pytest.approx(before["wheel.Q[1].left"], rel=1e-9)
    assert after["position.s"] == pytest.approx(2.0 * shifted_params["speed"], rel=1e-12)


def _plate_moment_and_slope(alpha, k_cp, cap):
    """A rigid plate on a Winkler bed, strip of width 2r across the roll plane, load P, tilted
    by α (Timoshenko's footing: contact pressure linear in the distance, never negative): the
    whole face bears while the pressure at its edge is ≥ 0, M = k_cp α, up to M = P r/3 at
    α₀ = P r/(3 k_cp); beyond, a triangle of pressure over the contact length a = 2r √(α₀/α)
    carries P at a/3 from the edge: M = P (r − a/3) = cap (1 − ⅔ √(α₀/α)), cap = P r. Returns
    |M| (N·m) and dM/dα (N·m/rad) at |α|."""
    a0, x = cap / (3.0 * k_cp), abs(alpha)
    if x <= a0:
        return k_cp * x, k_cp
    return cap * (1.0 - 2.0 / 3.0 * np.sqrt(a0 / x)), k_cp * (a0 / x) ** 1.5


def test_centre_plate_and_side_bearers_against_the_roll_balance():
    """Body on its centre plates, cargo centred in x: each bogie takes half the roll moment
    M = ½ Σ m g (Y_i − Y_plate) of body and cargo about the centre plates (displaced
    positions). The plate (half width r_cp, load P = ½ (m + m_g) g) answers with the moment of
    _plate_moment_and_slope, and a side bearer, once b_sb|α| passes the gap, adds
    k_sb b_sb (b_sb|α| − gap): the relative roll α solves M_plate(α) + M_bearer(α) = |M|
    (by bisection, here). Three loadings: seated (A_y = 0.05 m, M < P r/3), the plate's face
    partly lifted with the bearer open (0.1 m), and on the side bearer (−0.2 m). The roll
    stiffness of plate and bearers between body and bolster (the tangent's body–bolster roll
    term beyond the assembled matrices and the friction elements' pre-slip stiffnesses, which
    the tangent carries stuck, plus the seated k_cp in them) is dM/dα of the same law."""
    from scipy.optimize import brentq

    from flatwagon.topology import ROLL, bolster_roll
    for shift_y, state in ((0.05, "seated"), (0.1, "lifting"), (-0.2, "on the bearer")):
        p = Parameters({"cargo.shift_y": shift_y})
        model = WagonModel(p)
        lay = model.layout
        q = model.equilibrium()
        g, r_cp, b = p["gravity"], p["centre_plate.radius"], p["side_bearer.half_spacing"]
        k_cp, k_sb, gap = p["centre_plate.roll_stiffness"], p["side_bearer.stiffness"], p["side_bearer.gap"]
        plate = lay.end_rows(lay.body, lay.centre_plates[0], lay.body_station).J[Y] @ q
        M = 0.5 * sum(bd.mass * g * (bd.position[1] + bd.motion.J[Y] @ q - plate) for bd in (lay.body, lay.cargo))
        cap = 0.5 * (p["body.mass"] + p["cargo.mass"]) * g * r_cp

        def moment(x):
            return _plate_moment_and_slope(x, k_cp, cap)[0] + k_sb * b * max(b * x - gap, 0.0)

        x = brentq(lambda x: moment(x) - abs(M), 0.0, 0.1, xtol=1e-15)
        assert state == ("seated" if abs(M) <= cap / 3 else "lifting" if b * x < gap else "on the bearer")
        assembled = model.K + model.Bd.T @ (model.kd[:, None] * model.Bd)
        for i in range(2):
            alpha = q[ROLL] - q[bolster_roll(i)]
            assert alpha == pytest.approx(-np.sign(M) * x, rel=1e-6)
        Kt, _ = model.tangent(q, np.zeros_like(q), TrackInput())
        slope = _plate_moment_and_slope(x, k_cp, cap)[1] + (k_sb * b * b if b * x > gap else 0.0)
        assert k_cp - (Kt - assembled)[ROLL, bolster_roll(0)] == pytest.approx(slope, rel=1e-6)


def test_equilibrium_is_relaxed_from_perfect_track():
    """Irregularities of a few mm, different at every wheel (flanges in contact): Newton's
    method from the vertical start does not converge, the relaxation from the perfect track
    reaches f(q, 0) = 0 with the weight on the wheels. On the paper's square bogie: on the
    three-piece one Newton converges from this start, which would not exercise the relaxation."""
    from flatwagon.model import VERTICAL
    p = Parameters({"bogie.model": 0})
    model = WagonModel(p)
    ev = np.array([-4.0, 4.0, 3.0, -6.0, -2.0, -1.0, 3.0, -1.0]) * 1e-3
    eh = np.array([1.0, 5.0, 4.0, -2.0, -1.0, -2.0, -6.0, -5.0]) * 1e-3
    track = TrackInput(values=np.concatenate([np.zeros(8), ev, eh, np.zeros(16)]))
    with pytest.raises(RuntimeError):
        q = model._newton(np.zeros(model.n), VERTICAL, track, 1e-9, 100)
        model._newton(q, np.arange(1, model.n), track, 1e-9, 100)
    q = model.equilibrium(track)
    weight = p["gravity"] * (p["body.mass"] + p["cargo.mass"] + 2 * p["bolster.mass"]
                             + 4 * p["sideframe.mass"] + 4 * p["wheelset.mass"])
    assert np.max(np.abs(model.forces(q, np.zeros_like(q), track)[1:])) < 1e-9 * weight
    Q, _, _ = model.wheel_loads(q, np.zeros_like(q), track)
    assert Q.sum() == pytest.approx(weight, rel=1e-6)


def test_equilibrium_of_the_shifted_cargo_on_hollow_worn_wheels():
    """gost_hollow4_r65 with Polach's law and the cargo shifted as in the paper's plan (A_x =
    0.77 m, A_y = 0.1 m): Newton's method stalls on perfect track (83 N·m left in a bogie's
    yaw, no descent along its step), the relaxation from there reaches f(q, 0) = 0 with the
    weight on the wheels."""
    p = Parameters({"contact.profile": "gost_hollow4_r65", "contact.creep_law": 1,
                    "cargo.shift_x": 0.77, "cargo.shift_y": 0.1})
    model = WagonModel(p)
    q = model.equilibrium(TrackInput())
    assert np.max(np.abs(model.forces(q, np.zeros_like(q), TrackInput())[model.free])) < 1e-9 * _weight(p)
    Q, _, _ = model.wheel_loads(q, np.zeros_like(q), TrackInput())
    assert Q.sum() == pytest.approx(_weight(p), rel=1e-6)


def _weight(p):
    return p["gravity"] * (p["body.mass"] + p["cargo.mass"] + 2 * p["bolster.mass"]
                           + 4 * p["sideframe.mass"] + 4 * p["wheelset.mass"])


def _irregularity_cases(limit):
    """(η_v, η_h, tame) per wheel (left, right by wheelset) at the corners of the inputs' range
    and at random points inside: equal, opposite left/right (cross-level, gauge), opposite
    between the bogies (twist), random corners and random points. tame: the uniform offsets
    and the random inner points, on which the wagon must stand."""
    one, side = np.ones(8), np.array([1.0, -1.0] * 4)
    twist = np.array([1.0, -1.0, 1.0, -1.0, -1.0, 1.0, -1.0, 1.0])
    cases = [(one, one, True), (-one, -one, True), (side, -side, False), (-side, side, False),
             (twist, side, False), (-twist, one, False)]
    rng = np.random.default_rng(2026)
    cases += [(rng.choice([-1.0, 1.0], 8), rng.choice([-1.0, 1.0], 8), False) for _ in range(6)]
    cases += [(rng.uniform(-1, 1, 8), rng.uniform(-1, 1, 8), True) for _ in range(6)]
    return [(limit * ev, limit * eh, tame) for ev, eh, tame in cases]


def test_equilibrium_over_the_whole_irregularity_range():
    """Every η_v, η_h inside the accepted |η| <= 0.05 m (TrackInput.LIMITS, the FMU's min/max)
    has a static equilibrium at the start, with the weight on the wheels (vertical force
    balance). Run in time with the inputs held (the integrator, not the static solver, judges
    the balance) the wagon stays at rest, or, where the corners of the range put a wheel off
    the rail at rest (a gauge narrowed by 100 mm: past the flange; a wheel load below zero,
    which no corner reaches with the default data: opposite ±50 mm cross-levels under the
    two bogies leave 1.8 kN), the run says so at its first step; on the tame points it stays
    at rest. On the paper's profile, whose flange rises without end: on a pair's tables a
    wheel more than 20 mm off its rail's centre climbs, which most of these points put it
    (the uniform offsets stand on the default pair too: the last lines)."""
    from flatwagon.simulator import DivergenceError
    p = Parameters(PAPER_VARIANT)
    limit = TrackInput.FIELDS[2][4]
    assert limit == TrackInput.FIELDS[3][4] == 0.05
    for ev, eh, tame in _irregularity_cases(limit):
        sim = Simulator(p, TrackInput(eta_v=ev, eta_h=eh, eta_v_rate=np.zeros(8), eta_h_rate=np.zeros(8)))
        Q, _, _ = sim.model.wheel_loads(sim.q, np.zeros_like(sim.q), sim.track)
        assert Q.sum() == pytest.approx(_weight(p), rel=1e-6), (ev, eh)
        q0 = sim.q.copy()
        try:
            sim.advance(0.2)
        except DivergenceError as exc:
            assert not tame, (ev, eh, str(exc))
            assert exc.time <= p["solver.step"], (ev, eh, str(exc))
            assert ("climbed" in str(exc) or ("lifted" in str(exc) and Q.min() <= 0.0)), (ev, eh, Q, str(exc))
            continue
        assert np.max(np.abs(sim.v)) < 1e-6, (ev, eh)
        assert np.max(np.abs(sim.q[1:] - q0[1:])) < 1e-7, (ev, eh)
    for ev, eh, _ in _irregularity_cases(limit)[:2]:
        sim = Simulator(Parameters(), TrackInput(eta_v=ev, eta_h=eh, eta_v_rate=np.zeros(8), eta_h_rate=np.zeros(8)))
        q0 = sim.q.copy()
        sim.advance(0.2)
        assert np.max(np.abs(sim.q[1:] - q0[1:])) < 1e-7, (ev, eh)


def test_a_state_of_another_bogie_model_is_refused_naming_the_sizes():
    """The kernels read q and v without bounds checks: a square bogie's 44 coordinates given to
    the three-piece model (48) are refused, not read past their end."""
    model = WagonModel(Parameters({"bogie.model": 1}))
    square = WagonModel(Parameters({"bogie.model": 0}))
    assert (model.n, square.n) == (48, 44)
    q = model.equilibrium()
    with pytest.raises(ValueError, match=r"model's 48 coordinates \(bogie.model = 1\).*\(44,\)"):
        model.wheel_loads(q, np.zeros(square.n), TrackInput())
    with pytest.raises(ValueError, match="48 coordinates"):
        model.forces(np.zeros(square.n), np.zeros(square.n), TrackInput())
