"""Dry friction with memory: the elasto-plastic element against hand calculations, the
load-proportional wedge law, a stuck element in a long steady curve, state replay, and the
stepper's determinism and Jacobian-reuse accuracy."""
import json

import numpy as np
import pytest

from flatwagon import PAPER_VARIANT, Parameters, TrackInput
from flatwagon import kernels as kn
from flatwagon.model import WagonModel
from flatwagon.simulator import OUTPUT_NAMES, Simulator
from flatwagon.track import Irregularities, Track, TrackLayout

K, F = 1e8, 18.6e3          # pre-slip stiffness (N/m) and Coulomb limit (N) of a wedge
D_PS = F / K                # pre-slip displacement 0.186 mm


def drive(history):
    """Forces of one element driven through a displacement history from rest (slip 0)."""
    slip, out = 0.0, []
    for d in history:
        out.append(kn.friction_force(d, slip, K, F))
        slip = kn.friction_slip(d, slip, K, F)
    return np.array(out)


def test_element_sticks_with_its_preslip_stiffness_and_slides_at_the_limit():
    d = np.linspace(0.0, 5 * D_PS, 501)
    S = drive(d)
    stick = d <= D_PS
    assert S[stick] == pytest.approx(K * d[stick], rel=1e-12)     # slope k up to F/k
    assert np.all(S[~stick] == F)                                 # then exactly the limit
    # unloading from the sliding state: stuck again, slope k, until it slides at −F after 2F/k
    back = 5 * D_PS - np.linspace(0.0, 4 * D_PS, 401)
    S = drive(np.concatenate([d, back]))[len(d):]
    u = 5 * D_PS - back
    assert S[u <= 2 * D_PS] == pytest.approx(F - K * u[u <= 2 * D_PS], rel=1e-9, abs=1e-6)
    assert np.all(S[u > 2 * D_PS] == -F)


@pytest.mark.parametrize("amplitude", [1.5 * D_PS, 4 * D_PS, 20 * D_PS])
def test_hysteresis_loop_energy(amplitude):
    """Δ = a sin ωt: once the first quarter has loaded the element, every cycle dissipates the
    area of the parallelogram loop, 4F(a − F/k) (elastic–perfectly plastic element)."""
    n = 20000
    phase = np.linspace(0.0, 2 * np.pi * 3.25, int(3.25 * n) + 1)
    d = amplitude * np.sin(phase)
    S = drive(d)
    start = np.searchsorted(phase, 2 * np.pi * 1.25)             # a maximum: the loop closes there
    stop = start + n
    work = np.sum(0.5 * (S[start + 1:stop + 1] + S[start:stop]) * np.diff(d[start:stop + 1]))
    assert work == pytest.approx(4 * F * (amplitude - F / K), rel=2e-3)


def test_element_below_its_preslip_range_dissipates_nothing():
    d = 0.9 * D_PS * np.sin(np.linspace(0.0, 6 * np.pi, 3001))
    S = drive(d)
    assert S == pytest.approx(K * d, rel=1e-12, abs=1e-9)


def test_load_proportional_wedge_limits_equal_the_papers_values_at_the_loaded_static_load():
    """Centred 63 t cargo on straight track: each spring set carries (body + cargo + two
    bolsters)·g/4 = 76 000·9.81/4 = 186.4 kN, so φ_z·186.4 kN = F_cz = 18.6 kN and
    φ_y·186.4 kN = F_cy = 10 kN. Empty (1 kg cargo): 13 001·9.81/4 = 31.9 kN per set, the
    limits fall by the same ratio. The constant law keeps F_cz, F_cy whatever the load."""
    def limits(p):
        m = WagonModel(p)
        lim = m.friction_limits(m.equilibrium(), TrackInput())
        return {name: lim[k] for k, name in enumerate(m.friction_names)}
    p = Parameters()
    loaded = limits(p)
    for j in (1, 2):
        for i in (1, 2):
            assert loaded[f"central_z[{i},{j}]"] == pytest.approx(p["central.friction_z"], rel=1e-6)
            assert loaded[f"central_y[{i},{j}]"] == pytest.approx(p["central.friction_y"], rel=1e-6)
    ratio = (11800 + 1 + 2 * 600) / (11800 + 63000 + 2 * 600)
    empty = limits(p.updated({"cargo.mass": 1.0, "cargo.inertia_x": 0.86, "cargo.inertia_y": 5.7,
                              "cargo.inertia_z": 5.9}))
    assert empty["central_z[1,1]"] == pytest.approx(ratio * p["central.friction_z"], rel=1e-6)
    shifted = limits(p.updated({"cargo.shift_x": 0.77}))
    # the front sets carry more: m_g·g·A_x/(2ℓ) more per bogie, half of it per set (0.3 % more
    # in the model: the body pitches forward and carries the raised cargo with it, section 5)
    extra = 63000 * 9.81 * 0.77 / (2 * 4.86) / 2 * p["central.friction_coefficient_z"]
    assert shifted["central_z[1,1]"] - loaded["central_z[1,1]"] == pytest.approx(extra, rel=5e-3)
    const = limits(p.updated({"central.friction_law": 0, "cargo.shift_x": 0.77}))
    assert const["central_z[1,1]"] == p["central.friction_z"] and const["central_y[2,2]"] == p["central.friction_y"]
    with pytest.raises(ValueError, match="central.friction_law"):
        WagonModel(p.updated({"central.friction_law": 0.5}))


EMPTY = {"cargo.mass": 1.0, "cargo.inertia_x": 0.86, "cargo.inertia_y": 5.7, "cargo.inertia_z": 5.9}
LOAD_FOLLOWING_PLATE = {"centre_plate.friction_law": 1}


def plate_limits(m, q):
    """The turning-resistance limits (N·m) of the two centre plates at q."""
    lim = m.friction_limits(q, TrackInput())
    return np.array([lim[m.friction_names.index(f"centre_plate[{i}]")] for i in (1, 2)])


def test_centre_plate_moment_follows_the_static_plate_load():
    """Load-following law: the bowl turns at μ_cp·N·⅔r_cp with N the plate's load, the body
    and cargo (centred) on two plates, (m + m_g)·g/2: 74 800·9.81/2 = 366.9 kN loaded, where
    μ_cp is chosen to give the paper's S_ψ, and 11 801·9.81/2 = 57.9 kN empty. The empty/loaded
    moment ratio is the plate-load ratio (within 1 %, the brief's tolerance; the model's
    spring sets carry exactly the weight, so it is far closer). The constant law keeps S_ψ."""
    p = Parameters(LOAD_FOLLOWING_PLATE)
    loaded_model = WagonModel(p)
    loaded = plate_limits(loaded_model, loaded_model.equilibrium())
    r_eff = 2 / 3 * p["centre_plate.radius"]
    P_loaded = (p["body.mass"] + p["cargo.mass"]) * p["gravity"] / 2
    assert loaded == pytest.approx(p["centre_plate.friction_coefficient"] * r_eff * P_loaded, rel=1e-6)
    assert loaded == pytest.approx(p["centre_plate.friction_moment"], rel=1e-6)
    empty_model = WagonModel(p.updated(EMPTY))
    empty = plate_limits(empty_model, empty_model.equilibrium())
    ratio = (p["body.mass"] + 1.0) / (p["body.mass"] + p["cargo.mass"])
    assert empty / loaded == pytest.approx(ratio, rel=1e-2)
    assert empty[0] == pytest.approx(1.42e3, rel=1e-2)      # 0.2453 · 0.1 m · 57.9 kN
    const = WagonModel(p.updated({**EMPTY, "centre_plate.friction_law": 0}))
    assert np.all(plate_limits(const, const.equilibrium()) == p["centre_plate.friction_moment"])
    with pytest.raises(ValueError, match="centre_plate.friction_law"):
        WagonModel(p.updated({"centre_plate.friction_law": 0.5}))


@pytest.mark.parametrize("alpha", [0.3e-3, -3e-3, 8e-3, -8e-3])
def test_centre_plate_moment_follows_the_plate_load_while_the_body_rocks(alpha):
    """The loaded body rolled on bolster 1 by α (the bolster's roll changed, which leaves its
    spring sets' total force as it is): seated (|α| < α₀ = P r_cp/(3 k_cp) = 0.61 mrad), the
    face lifting (α₀ < |α| < gap/b_sb = 6.56 mrad) and on a side bearer (beyond). By hand:
    the bearer carries N_sb = k_sb (b_sb|α| − gap) when closed, the plate P − N_sb, and the
    limit is μ_cp (P − N_sb) ⅔r_cp + μ_sb N_sb b_sb (at 8 mrad: N_sb = 54.8 kN, 18.1 kN·m,
    twice the seated 9.0 kN·m). The friction force of a plate turned far past its pre-slip
    range is that limit, in the generalised forces."""
    p = Parameters(LOAD_FOLLOWING_PLATE)
    m = WagonModel(p)
    q0 = m.equilibrium()
    q = q0.copy()
    q[42] -= alpha - (q0[3] - q0[42])             # bolster 1's roll: relative roll α
    P = (p["body.mass"] + p["cargo.mass"]) * p["gravity"] / 2
    closure = p["side_bearer.half_spacing"] * abs(alpha) - p["side_bearer.gap"]
    n_sb = p["side_bearer.stiffness"] * max(closure, 0.0)
    expected = (p["centre_plate.friction_coefficient"] * (P - n_sb) * 2 / 3 * p["centre_plate.radius"]
                + p["side_bearer.friction_coefficient"] * n_sb * p["side_bearer.half_spacing"])
    lim = plate_limits(m, q)
    assert lim[0] == pytest.approx(expected, rel=1e-6)
    assert lim[1] == pytest.approx(plate_limits(m, q0)[1], rel=1e-12)   # the other bogie as it was
    assert (n_sb > 0) == (abs(alpha) > 6.6e-3)
    # turned far past its pre-slip range, the plate carries its limit
    track = TrackInput()
    row = m.friction_names.index("centre_plate[1]")
    slip = m.friction_deformation(q, track)
    turned = slip.copy()
    turned[row] -= 1e-2
    dq = m.forces(q, np.zeros_like(q), track, turned) - m.forces(q, np.zeros_like(q), track, slip)
    assert abs(dq[8]) == pytest.approx(expected, rel=1e-6)             # on the bogie's yaw


def quasi_static_loop(params, coordinate, amplitude, cycles=2.25, n=4000):
    """One coordinate of the loaded wagon driven quasi-statically by −A sin(2πt) from its
    equilibrium (everything else held there), the friction slips updated after every
    increment as the stepper does: (the excursion A sin(2πt), the generalised force on the
    coordinate against that at the equilibrium) — a moment–angle loop."""
    m = WagonModel(params)
    track = TrackInput()
    c = track.kernel_args()[0]
    q0 = m.equilibrium()
    slip = m.friction_deformation(q0, track)
    f0 = m.forces(q0, np.zeros_like(q0), track, slip)
    angle = amplitude * np.sin(2 * np.pi * np.linspace(0.0, cycles, int(cycles * n) + 1))
    moment = np.empty_like(angle)
    for k, a in enumerate(angle):
        q = q0.copy()
        q[coordinate] -= a
        moment[k] = (m.forces(q, np.zeros_like(q), track, slip) - f0)[coordinate]
        kn.update_slip(q, c, m.mats, slip)
    return angle, moment


def loop_energy(angle, moment, n=4000):
    """∮ M dθ over the cycle that starts at the second maximum (the loop closes there)."""
    start = n + n // 4
    sl = slice(start, start + n + 1)
    return np.sum(0.5 * (moment[sl][1:] + moment[sl][:-1]) * np.diff(angle[sl]))


LOADED_SET = (11800 + 63000 + 2 * 600) * 9.81 / 4      # N: each spring set, centred cargo


def test_three_piece_warp_loop_against_the_hand_calculation():
    """Three-piece bogie, loaded: the front bogie's side frames turned against its bolster by
    the warp angle ω. The moment is the elastic part k_e ω, k_e = 2k_cψ (spring nests) +
    4k_fψ (adapters) + 4k_fy ℓ₁² (the pedestals carried laterally against the wheelsets as the
    side frames turn), plus the two wedge pairs' friction: per side a pre-slip stiffness
    k_cψ,ps in series with the limit F_w = a_w φ_y N_set = 0.2 m · 0.0537 · 186.4 kN = 2.0 kN·m.
    Stuck: slope k_e + 2k_cψ,ps; sliding: exactly k_e ω ± 2F_w; a cycle of amplitude A
    dissipates 2·4F_w(A − F_w/k_cψ,ps) (the elasto-plastic loop). The paper's bogie
    (bogie.model = 0, F_cψ = 0) has no loop."""
    p = Parameters()                                           # the default three-piece bogie
    F_w = p["central.wedge_lever"] * p["central.friction_coefficient_y"] * LOADED_SET
    assert F_w == pytest.approx(2.0e3, rel=1e-3)
    k_ps = p["central.preslip_stiffness_yaw"]
    A = 5 * F_w / k_ps
    omega, moment = quasi_static_loop(p, 12, A)                  # frame_yaw(0) turned by −ω
    k_e = (2 * p["central.stiffness_yaw"] + 4 * p["axlebox.stiffness_yaw"]
           + 4 * p["axlebox.stiffness_y"] * p["bogie.half_wheelbase"] ** 2)
    first = np.arange(len(omega)) < len(omega) // 9           # the first quarter cycle
    stuck = first & (omega < F_w / k_ps)
    assert moment[stuck] == pytest.approx((k_e + 2 * k_ps) * omega[stuck], rel=1e-6, abs=1e-3)
    sliding = first & (omega > 1.01 * F_w / k_ps)
    assert moment[sliding] - k_e * omega[sliding] == pytest.approx(2 * F_w, rel=1e-6)
    assert loop_energy(omega, moment) == pytest.approx(2 * 4 * F_w * (A - F_w / k_ps), rel=2e-3)
    omega, moment = quasi_static_loop(Parameters({"bogie.model": 0}), 12, A)
    assert abs(loop_energy(omega, moment)) < 1e-6 * 2 * 4 * F_w * A
    assert moment == pytest.approx(k_e * omega, rel=1e-6, abs=1e-3)


def test_wheelset_yaw_in_its_pedestals_against_the_hand_calculation():
    """Three-piece bogie, loaded: wheelset 1 turned by ε against its side frames (which hold
    the bolster's yaw along the track, eq. 6). Each axle box, at ±b₁, slides along its
    pedestal roof under its load Q_box = (body + cargo + bolsters + side frames)·g/8 = 95.2 kN
    with μ_ped (F = 19.0 kN) after the pre-slip k_ped,ps, and meets the jaw beyond the
    clearance c_ped (stiffness k_ped); the adapters add 2k_fψ ε. So: stuck, slope 2k_fψ +
    2k_ped,ps b₁²; sliding within the clearance, 2k_fψ ε + 2F b₁; beyond it, + 2k_ped b₁(b₁ε −
    c_ped); the loop of amplitude A dissipates 2·4F(b₁A − F/k_ped,ps) (the jaw is elastic)."""
    p = Parameters({"bogie.model": 1})
    b1 = p["suspension.half_spacing"]
    Q_box = (11800 + 63000 + 2 * 600 + 4 * 400) * 9.81 / 8
    F = p["pedestal.friction_coefficient"] * Q_box
    k_ps, c, k_stop = p["pedestal.preslip_stiffness"], p["pedestal.clearance"], p["pedestal.stop_stiffness"]
    A = 1.5 * c / b1
    eps, moment = quasi_static_loop(p, 44, A)                   # wheelset_yaw(0) turned by −ε
    k_adapter = 2 * p["axlebox.stiffness_yaw"]
    first = np.arange(len(eps)) < len(eps) // 9
    stuck = first & (b1 * eps < F / k_ps)
    assert moment[stuck] == pytest.approx((k_adapter + 2 * k_ps * b1 ** 2) * eps[stuck], rel=1e-6, abs=1e-3)
    sliding = first & (b1 * eps > 1.01 * F / k_ps)
    stop = 2 * k_stop * b1 * np.maximum(b1 * eps[sliding] - c, 0.0)
    assert np.any(stop > 0) and np.any(stop == 0)
    assert moment[sliding] - k_adapter * eps[sliding] - stop == pytest.approx(2 * F * b1, rel=1e-6)
    assert loop_energy(eps, moment) == pytest.approx(2 * 4 * F * (b1 * A - F / k_ps), rel=2e-3)


CURVE = TrackLayout([("tangent", 5.0), ("transition", 40.0, 600.0, 0.1), ("curve", 1600.0, 600.0, 0.1)])


SHIFTED_PAPER = Parameters({**PAPER_VARIANT, "cargo.shift_x": 0.77, "cargo.shift_y": 0.1})   # eq. (53)'s S_ψ


def curve_run(times, params=None, dt=0.01):
    """The shifted cargo through a perfect-track entry into R = 600 m; (outputs, element
    forces, friction slips, the simulator) at each of `times` (s)."""
    sim = Simulator(params or Parameters({"cargo.shift_x": 0.77, "cargo.shift_y": 0.1}))
    m = sim.model
    track = Track(CURVE)
    sim.reset(track.inputs(0.0, m.layout.wheelset_x, m.speed))
    found, n = [], 0
    for t_probe in times:
        while sim.t < t_probe - 1e-9:
            n += 1
            sim.set_inputs(track.inputs(m.speed * sim.t, m.layout.wheelset_x, m.speed))
            sim.advance(n * dt)
        found.append((sim.outputs(), sim.element_forces(), sim.slip.copy(), sim))
    return found


def test_centre_plate_keeps_its_turning_resistance_in_a_long_steady_curve():
    """Eq. (53), S_ψ·sign(Δψ): entering the curve the bogies turn against the body by ≈ κℓ =
    8 mrad, far beyond the pre-slip rotation S_ψ/k_ψ,ps = 0.45 mrad, so the centre plates slide
    at S_ψ and then stick: the moment opposes the turn and is held, not relaxed, from 60 s to
    80 s after entry (to 1e-4: what is left of the entry transient, a sway of cargo and body
    that decays slowly with the wedges stuck and the body rocking on its partly lifted centre
    plates: ±40 N·m at 22 s, ±1.5 N·m at 42 s, ±0.15 N·m at 62 s), no friction element slips
    meanwhile, and the guiding forces stay."""
    (o1, f1, s1, _), (o2, f2, s2, sim) = curve_run([62.0, 82.0], SHIFTED_PAPER)
    m = sim.model
    S_psi = m.params["centre_plate.friction_moment"]
    rows = [m.element_names.index(f"centre_plate[{i}]") for i in (1, 2)]
    plates = [m.friction_names.index(f"centre_plate[{i}]") for i in (1, 2)]
    start = Track(CURVE).inputs(0.0, m.layout.wheelset_x, m.speed)
    turn = (m.friction_deformation(sim.q, sim.track)
            - m.friction_deformation(m.equilibrium(start), start))[plates]
    assert np.all(np.abs(turn) > 5 * S_psi / m.params["centre_plate.preslip_stiffness"])
    assert np.all(f2[rows] * turn > 0.0)                   # S_ψ·sign(Δψ): against the turn ...
    assert np.all(np.abs(f2[rows]) > 0.5 * S_psi)          # ... with a large part of S_ψ
    assert f2[rows] == pytest.approx(f1[rows], rel=1e-4)   # ... held for 20 s
    assert np.array_equal(s1, s2)                          # no element slipped meanwhile
    for key in ("wheel.Y[1].right", "wheel.Y[3].right"):
        assert o2[key] == pytest.approx(o1[key], rel=1e-4)


def test_steady_curve_forces_converge_under_step_refinement():
    """With no regularisation left, the steady guiding forces and centre-plate moments 20 s
    after entry converge as the step shrinks: successive differences fall, and the default
    step is within 1 % of the finest. On the paper's variant (constant S_ψ): on the defaults
    the guiding forces converge as well (0.07 %), the rear plate's moment, 3.3 kN·m below
    its limit, within 1.4 % (45 N·m)."""
    keys = ("wheel.Y[1].right", "wheel.Y[3].right")
    vals = []
    for h in (1e-3, 5e-4, 2.5e-4, 1.25e-4):
        (o, f, _, sim), = curve_run([22.0], SHIFTED_PAPER.updated({"solver.step": h}))
        rows = [sim.model.element_names.index(f"centre_plate[{i}]") for i in (1, 2)]
        vals.append(np.array([o[k] for k in keys] + list(f[rows])))
    vals = np.array(vals)
    diffs = np.abs(np.diff(vals, axis=0)).max(axis=1)
    assert diffs[0] > diffs[2]
    assert np.all(np.abs(vals[1] - vals[-1]) <= 0.01 * np.abs(vals[-1]))


ENTRY = TrackLayout([("tangent", 5.0), ("transition", 25.0, 400.0, 0.1), ("curve", 200.0, 400.0, 0.1)])


def entry_outputs(params, duration=2.0, accumulate=False, h=1e-3):
    """Outputs every 10 ms over a curve entry with ORE B176 low irregularities; inputs from
    n·h, the time either stepped as t = n·h or accumulated t += h (as some hosts do)."""
    sim = Simulator(params)
    m = sim.model
    v, x_w = m.speed, m.layout.wheelset_x
    track = Track(ENTRY, Irregularities(300, "low", seed=1))
    sim.reset(track.inputs(0.0, x_w, v))
    t, rows = 0.0, []
    for n in range(1, int(round(duration / h)) + 1):
        sim.set_inputs(track.inputs(v * (n - 1) * h, x_w, v))
        t = t + h if accumulate else n * h
        sim.advance(t)
        if n % 10 == 0:
            rows.append(sim.output_vector())
    return np.array(rows)


SHIFTED = Parameters({"cargo.shift_x": 0.77, "cargo.shift_y": 0.1})


def excursion_error(a, b):
    """Per output: max |a − b| over max |b − b(0)| (the peak of its motion), 0 for outputs that
    do not move."""
    peak = np.abs(b - b[0]).max(axis=0)
    err = np.abs(a - b).max(axis=0)
    return np.where(peak > 0, err / np.where(peak > 0, peak, 1.0), 0.0)


def test_host_time_arithmetic_does_not_change_the_results():
    """t += h (rounding accumulates) and t = n·h give the same outputs to 1e-9 of their peak:
    the iteration matrix is not renewed for last-bit differences of the step."""
    a = entry_outputs(SHIFTED)
    b = entry_outputs(SHIFTED, accumulate=True)
    err = excursion_error(b, a)
    assert err.max() < 1e-9, OUTPUT_NAMES[int(np.argmax(err))]


def test_jacobian_reuse_changes_no_output_by_more_than_one_percent():
    """Default reuse against a fresh iteration matrix every step: every output within 1 % of
    its peak, the accelerations in their 0–20 Hz band (body.ay_filtered, body.az_filtered),
    on the defaults (measured 0.70 %, wheels on their flange roots) and on the paper's variant
    (0.01 %). On the default pair the matrix with the flange's curvature term and reused for
    4 steps moved wheel.Y[2].right by 4.0 % of its peak (docs/solver.md)."""
    raw = [OUTPUT_NAMES.index(n) for n in ("body.ay", "body.az")]
    names = [n for k, n in enumerate(OUTPUT_NAMES) if k not in raw]
    for params in (SHIFTED, SHIFTED.updated(PAPER_VARIANT)):
        a = entry_outputs(params)
        b = entry_outputs(params.updated({"solver.jacobian_reuse": 1}))
        checked = np.delete(excursion_error(a, b), raw)
        assert checked.max() < 0.01, names[int(np.argmax(checked))]


def test_tiny_communication_steps_are_exact_small_steps():
    """A step of 1e-13 s (a host's rounding remainder) neither fails nor moves the state more
    than its length allows; the run goes on as if it had not been split."""
    sim = Simulator(SHIFTED)
    sim.set_inputs(TrackInput(curvature=[1 / 600] * 4, superelevation=[0.1] * 4))
    sim.advance(0.1)
    ref = Simulator(SHIFTED)
    ref.set_state(sim.get_state())
    q = sim.q.copy()
    sim.advance(0.1 + 1e-13)
    assert np.abs(sim.q - q).max() <= 1e-13 * np.abs(sim.v).max() * 1.01 + 1e-18
    sim.advance(0.2)
    ref.advance(0.2)
    assert sim.q == pytest.approx(ref.q, rel=1e-9, abs=1e-12)


def test_state_replay_with_the_friction_slips_is_bit_identical():
    """get_state after a curve entry (friction elements slid: nonzero slips), through JSON,
    restored in a fresh simulator: the continuation is bit-identical; a state whose slips are
    changed gives a different continuation (they are state)."""
    sim = Simulator(SHIFTED)
    m = sim.model
    track = Track(ENTRY, Irregularities(300, "low", seed=1))
    sim.reset(track.inputs(0.0, m.layout.wheelset_x, m.speed))
    for n in range(1, 801):
        sim.set_inputs(track.inputs(m.speed * sim.t, m.layout.wheelset_x, m.speed))
        sim.advance(n * 1e-3)
    state = json.loads(json.dumps(sim.get_state()))
    slip0 = m.friction_deformation(m.equilibrium(track.inputs(0.0, m.layout.wheelset_x, m.speed)),
                                   track.inputs(0.0, m.layout.wheelset_x, m.speed))
    assert np.abs(np.array(state["slip"]) - slip0).max() > 1e-5   # something slid

    def go_on(s):
        for n in range(801, 1301):
            s.set_inputs(track.inputs(m.speed * s.t, m.layout.wheelset_x, m.speed))
            s.advance(n * 1e-3)
        return s.output_vector(), s.slip.copy()
    out1, slip1 = go_on(sim)
    other = Simulator(SHIFTED)
    other.set_state(state)
    out2, slip2 = go_on(other)
    assert np.array_equal(out1, out2) and np.array_equal(slip1, slip2)
    state["slip"] = (np.array(state["slip"]) + 1e-4).tolist()
    other.set_state(state)
    out3, _ = go_on(other)
    assert not np.allclose(out1, out3, rtol=1e-6)


def test_frame_force_carries_the_axle_box_dry_friction_with_its_slip():
    """wheelset.frame_force[w] = −(S_left + S_right) of the axle-box lateral elements (docs/model.md
    §8), S with their dry friction at the current slip: with F_fy = 2 kN the output equals the
    element forces of the model (friction included) through a curve entry, where the friction
    carries a part of them that a purely viscoelastic sum would miss."""
    sim = Simulator(Parameters({"cargo.shift_x": 0.77, "cargo.shift_y": 0.1, "axlebox.friction_y": 2e3}))
    m = sim.model
    track = Track(ENTRY, Irregularities(300, "low", seed=1))
    sim.reset(track.inputs(0.0, m.layout.wheelset_x, m.speed))
    worst, friction_part = 0.0, 0.0
    for n in range(1, 601):
        sim.set_inputs(track.inputs(m.speed * sim.t, m.layout.wheelset_x, m.speed))
        sim.advance(n * 1e-3)
        if n % 50:
            continue
        S = sim.element_forces()
        S_visco = m.element_forces(sim.q, sim.v, sim.track)   # no slips given: no friction force
        out = sim.outputs()
        for w in range(1, 5):
            rows = [m.element_names.index(f"axlebox_y[{w},{j}]") for j in (1, 2)]
            worst = max(worst, abs(out[f"wheelset.frame_force[{w}]"] + S[rows].sum()))
            friction_part = max(friction_part, abs(S[rows].sum() - S_visco[rows].sum()))
    assert worst < 1e-6 * 2e3
    assert friction_part > 0.1 * 2e3
