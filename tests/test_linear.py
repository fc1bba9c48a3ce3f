"""Linear analysis (flatwagon.linear) against independent references.

The references are hand estimates from the parameter table (fmu_src/flatwagon/parameters.py), physical principles
(conservation of longitudinal momentum, mirror symmetry, kinematic wavelength of a bogie) and
the analytic tangent of the kernels; none is copied from the code under test.
"""
import math

import numpy as np
import pytest

from flatwagon import linear as L
from flatwagon.parameters import PAPER_VARIANT, Parameters
from flatwagon.topology import COORDINATE_NAMES, N

P = Parameters(PAPER_VARIANT)      # the paper's profile: conicity μ₀, Klingel's wavelength


@pytest.fixture(scope="module")
def loaded_sliding():
    return L.modes(P, friction="sliding")


@pytest.fixture(scope="module")
def loaded_stuck():
    return L.modes(P, friction="stuck")


def _series(*k):
    return 1.0 / sum(1.0 / x for x in k)


def _support_stiffness(p):
    """Vertical stiffness per spring set with what lies below it in series: the side frame sits
    on two axle boxes (k_fz each), each on one wheel on one rail (k_z)."""
    return _series(p["central.stiffness_z"], 2 * p["axlebox.stiffness_z"], 2 * p["track.stiffness_z"])


def test_loaded_bounce_matches_sprung_mass_estimate(loaded_sliding):
    """Bounce: four spring sets carry body, cargo and both bolsters,
    f = √(4 k_cz / (m + m_g + 2 m_bl)) / 2π ≈ 2.29 Hz; with the axle boxes and the track in
    series (k_cz → 3.82 MN/m) ≈ 2.26 Hz."""
    m_s = P["body.mass"] + P["cargo.mass"] + 2 * P["bolster.mass"]
    f_rigid = math.sqrt(4 * P["central.stiffness_z"] / m_s) / (2 * math.pi)
    f_series = math.sqrt(4 * _support_stiffness(P) / m_s) / (2 * math.pi)
    assert f_rigid == pytest.approx(2.3, abs=0.02)
    bounce = loaded_sliding.find("z")
    assert bounce is not None and bounce.group_share(["z"]) > 0.95
    assert bounce.frequency == pytest.approx(f_rigid, rel=0.03)
    assert bounce.frequency == pytest.approx(f_series, rel=0.01)
    # damping ratio of the viscous part: 4 β_cz / (2 √(4 k m))
    zeta = 4 * P["central.damping_z"] / (2 * math.sqrt(4 * _support_stiffness(P) * m_s))
    assert bounce.damping_ratio == pytest.approx(zeta, rel=0.05)


def test_loaded_pitch_matches_inertia_estimate(loaded_sliding):
    """Pitch: stiffness 4 k_cz ℓ² (spring sets at x = ±ℓ), minus the gravity term W·h of the
    sprung weight W at height h above the spring plane (it tips the load over the springs:
    0.3 %). Inertia about the body's centre of mass, from the parameters:

        I_y + I_yg + m_g((h_g − h_b)² + A_x²)       body, cargo (it rides on the body)
        + 2 (I_ybl + m_bl (h_w² + ℓ²))               bolsters at (±ℓ, −h_w), rigid with the body
        + 4 m_f h_w²                                  side frames follow the bolster along x (eq. 6)

    The longitudinal coordinate x is free (the wagon rolls; its spin inertia 4 I_yk/r² adds
    to the longitudinal mass). Pitching swings the high cargo forward and back, and momentum
    conservation, M_xx ẋ + M_xφ φ̇ = 0, makes the whole wagon recoil: the effective inertia is
    I − M_xφ²/M_xx with M_xφ = m_g (h_g − h_b) − 2 m_bl h_w − 4 m_f h_w and
    M_xx = m + m_g + 2 m_bl + 4 m_f + 4 m_k + 4 I_yk/r². This lowers I by ~10 % (5 % in f):
    a model that merely deleted x would come out at ≈ 3.8 Hz instead of ≈ 3.95 Hz."""
    l, hw, hb, hg = P["wagon.half_base"], P["body.height_above_springs"], P["body.height"], P["cargo.height"]
    mg, mbl, mf = P["cargo.mass"], P["bolster.mass"], P["sideframe.mass"]
    I = (P["body.inertia_y"] + P["cargo.inertia_y"] + mg * ((hg - hb) ** 2 + P["cargo.shift_x"] ** 2)
         + 2 * (P["bolster.inertia_y"] + mbl * (hw ** 2 + l ** 2)) + 4 * mf * hw ** 2)
    M_xphi = mg * (hg - hb) - 2 * mbl * hw - 4 * mf * hw
    M_xx = (P["body.mass"] + mg + 2 * mbl + 4 * mf + 4 * P["wheelset.mass"]
            + 4 * P["wheelset.inertia_y"] / P["wheel.radius"] ** 2)
    I_eff = I - M_xphi ** 2 / M_xx
    W = P["gravity"] * (P["body.mass"] + mg + 2 * mbl)
    h = (P["body.mass"] * hb + mg * hg + 2 * mbl * (hb - hw)) / (P["body.mass"] + mg + 2 * mbl) - (hb - hw)
    f_rigid = math.sqrt(4 * P["central.stiffness_z"] * l ** 2 / I_eff) / (2 * math.pi)
    f_series = math.sqrt((4 * _support_stiffness(P) * l ** 2 - W * h) / I_eff) / (2 * math.pi)
    f_x_held = math.sqrt((4 * _support_stiffness(P) * l ** 2 - W * h) / I) / (2 * math.pi)
    assert f_rigid == pytest.approx(4.0, abs=0.05)
    pitch = loaded_sliding.find("pitch")
    assert pitch is not None and pitch.group_share(["pitch"]) > 0.95
    assert pitch.frequency == pytest.approx(f_rigid, rel=0.03)
    assert pitch.frequency == pytest.approx(f_series, rel=0.01)
    assert abs(pitch.frequency - f_x_held) > 0.03 * f_x_held  # the x coupling is resolved
    # the mode shape carries the recoil: x = −(M_xφ/M_xx) φ... with x measured from v·t
    assert pitch.shape[0] / pitch.shape[COORDINATE_NAMES.index("pitch")] == pytest.approx(
        -M_xphi / M_xx, rel=1e-3)


def test_empty_bounce_and_pitch():
    """The same estimates for the empty wagon (1 kg cargo): bounce ≈ 5.5 Hz, pitch ≈ 6.7 Hz."""
    p = L.empty(P)
    res = L.modes(p, friction="sliding")
    l, hw = p["wagon.half_base"], p["body.height_above_springs"]
    m_s = p["body.mass"] + p["cargo.mass"] + 2 * p["bolster.mass"]
    k = _support_stiffness(p)
    assert res.find("z").frequency == pytest.approx(math.sqrt(4 * k / m_s) / (2 * math.pi), rel=0.01)
    I = p["body.inertia_y"] + 2 * (p["bolster.inertia_y"] + p["bolster.mass"] * (hw ** 2 + l ** 2))
    assert res.find("pitch").frequency == pytest.approx(math.sqrt(4 * k * l ** 2 / I) / (2 * math.pi), rel=0.02)


def test_eigenvalues_in_conjugate_pairs(loaded_stuck):
    lam = loaded_stuck.eigenvalues
    assert len(lam) == 2 * (N - 1)
    for x in lam:
        assert np.min(np.abs(lam - np.conj(x))) <= 1e-8 * max(1.0, abs(x))
    assert 2 * len(loaded_stuck.oscillatory) + len(loaded_stuck.real) == len(lam)
    for m in loaded_stuck.oscillatory:
        assert m.eigenvalue.imag > 0
        assert m.energy.sum() == pytest.approx(1.0)
    freqs = [m.frequency for m in loaded_stuck.oscillatory]
    assert freqs == sorted(freqs)


@pytest.mark.parametrize("friction", ["stuck", "sliding"])
def test_linearisation_reproduces_forces_to_second_order(friction):
    """f(q₀ + a·d, a·w) − (f₀ + J_q a d + J_v a w) = O(a²): halving a divides the error by ≥ 4
    (3.5 allowed), and the remainder is a small part of the linear change. Stuck: the slips
    held at the equilibrium, displacements well inside the pre-slip range F/k (≈ 0.2 mm)."""
    sys = L.linearise(P, friction=friction)
    rng = np.random.default_rng(7)
    d, w = rng.standard_normal(N), rng.standard_normal(N)
    scale = 0.01 if friction == "stuck" else 1.0
    err = []
    for a in (4e-4 * scale, 2e-4 * scale, 1e-4 * scale):
        dq, dv = a * d, 1e-2 * a * w
        f = sys.model.forces(sys.q0 + dq, dv, sys.track, sys.slip)
        lin = sys.force(dq, dv)
        err.append(np.abs(f - lin).max())
        assert err[-1] < 1e-3 * np.abs(lin - sys.f0).max()
    assert err[0] / err[1] > 3.5 and err[1] / err[2] > 3.5
    assert np.abs(sys.f0).max() < 1e-6 * np.abs(sys.model.f0).max()  # an equilibrium


def test_jacobian_agrees_with_analytic_tangent():
    """The central differences agree with the kernels' own analytic tangent (model.tangent),
    an independent implementation (exact at v = 0 on straight track, where the creepages are 0)."""
    sys = L.linearise(P, friction="stuck")
    Kt, Ct = sys.model.tangent(sys.q0, np.zeros(N), sys.track)
    assert np.abs(Kt + sys.Jq).max() <= 1e-8 * np.abs(Kt).max()
    assert np.abs(Ct + sys.Jv).max() <= 1e-7 * np.abs(Ct).max()


def test_friction_choice():
    """Stuck: every friction element is its pre-slip spring, so the body's direct vertical
    stiffness gains 4 k_cz,ps (four wedge sets between bolsters and side frames) and the
    centre plates add k_ψ,ps between body and bolster yaw; sliding: the friction drops out
    (the Jacobian of the model rebuilt without friction). Neither adds damping."""
    stuck, sliding = L.linearise(P, friction="stuck"), L.linearise(P, friction="sliding")
    bare = L.linearise(L.frictionless(P), friction="stuck")
    assert len(bare.model.Fd) == 0
    z, yaw, psi1 = (COORDINATE_NAMES.index(n) for n in ("z", "yaw", "bogie_yaw[1]"))
    assert -(stuck.Jq - sliding.Jq)[z, z] == pytest.approx(4 * P["central.preslip_stiffness_z"], rel=1e-6)
    assert (stuck.Jq - sliding.Jq)[yaw, psi1] == pytest.approx(P["centre_plate.preslip_stiffness"], rel=1e-6)
    assert np.abs(sliding.Jq - bare.Jq).max() <= 1e-9 * np.abs(bare.Jq).max()
    assert np.abs(stuck.Jv - sliding.Jv).max() <= 1e-9 * np.abs(sliding.Jv).max()
    with pytest.raises(ValueError):
        L.linearise(P, friction="coulomb")


def test_longitudinal_momentum_conserved_in_every_mode(loaded_sliding):
    """No force acts along x, so every mode has zero longitudinal momentum (M·shape)[x] = 0."""
    M = loaded_sliding.system.M
    for m in loaded_sliding.oscillatory + loaded_sliding.real:
        p = M @ m.shape
        assert abs(p[0]) <= 1e-9 * np.abs(p).max()


def test_mirror_symmetry_of_lateral_shift():
    """Shifting the cargo by −A_y is the mirror image of +A_y: the same spectrum; and the
    shift does change it (the test is not vacuous)."""
    lam = {}
    for sy in (0.1, -0.1, 0.0):
        lam[sy] = np.sort_complex(L.modes(P.replace(cargo__shift_y=sy)).eigenvalues)
    scale = np.maximum(1.0, np.abs(lam[0.1]))
    assert np.max(np.abs(lam[0.1] - lam[-0.1]) / scale) < 1e-6
    assert np.max(np.abs(lam[0.1] - lam[0.0]) / scale) > 1e-3


def test_kinematic_mode_at_low_speed():
    """At low speed the least-damped lateral mode of the empty wagon is the kinematic motion of
    the bogies: frequency v/L with L = 2π √(r b₂/λ · (1 + ℓ₁²/b₂²)) (Wickens' rigid bogie; 26.5 m)."""
    p = L.empty(P)
    v = 5.0
    Lk = 2 * math.pi * math.sqrt(p["wheel.radius"] * p["wheel.half_contact_spacing"] / p["wheel.conicity"]
                                 * (1 + (p["bogie.half_wheelbase"] / p["wheel.half_contact_spacing"]) ** 2))
    assert Lk == pytest.approx(26.5, abs=0.1)
    res = L.stability(p, v, friction="sliding")
    m = max(res.oscillatory, key=lambda m: m.eigenvalue.real)
    assert m.eigenvalue.real < 0
    assert m.damped_frequency == pytest.approx(v / Lk, rel=0.02)


def test_empty_wagon_critical_speed():
    """The empty wagon, sliding-friction limit: hunting sets in within 5–60 m/s, at a speed
    plausible for an 18-100 bogie (25–35 m/s in service with worn profiles; the new 1:20 profile
    of the defaults puts it somewhat higher: accept 25–50 m/s). The unstable mode is the bogies'
    kinematic motion (frequency ≈ v_crit / L, L as above) with the body following laterally."""
    p = L.empty(P)
    crit = L.critical_speed(p, 5.0, 60.0, friction="sliding")
    assert crit is not None and not crit.below_range
    assert 25.0 <= crit.speed <= 50.0
    lo, hi = crit.bracket
    assert lo < crit.speed < hi and hi - lo <= 0.05
    assert L.stability(p, lo, "sliding").max_real_part <= 0.0 < L.stability(p, hi, "sliding").max_real_part
    assert crit.frequency == pytest.approx(crit.speed / L.bogie_kinematic_wavelength(p), rel=0.05)
    lateral = ["y", "yaw", "roll"] + [f"wheelset_y[{w}]" for w in range(1, 5)]
    assert crit.dominant in lateral and crit.mode.group_share(lateral) > 0.8


def test_no_instability_reported_when_stable():
    """Below every instability found above, the function says so (None)."""
    assert L.critical_speed(L.empty(P), 2.0, 20.0, friction="sliding", n_scan=4) is None


def test_report_text():
    text = L.report(P, v_min=5.0, v_max=60.0)
    for word in ("bounce", "pitch", "lateral / roll", "yaw", "critical speed", "loaded", "empty"):
        assert word in text


@pytest.mark.parametrize("speed", [30.0, 45.0])
def test_time_simulation_follows_the_least_stable_eigenvalue(speed):
    """Independent check by the time integrator (ROS2 stepper, simulator.py): started from the
    equilibrium plus a small multiple of the least stable mode (displacement and velocity), the oscillation of the leading
    wheelset grows or decays at the rate Re λ (envelope over one period, fitted after 1 s)."""
    from flatwagon.simulator import Simulator
    p = L.frictionless(L.empty(P).replace(speed=speed))
    res = L.modes(p, friction="sliding")
    mode = res.least_stable()
    k = COORDINATE_NAMES.index("wheelset_y[1]")
    shape = mode.shape.copy()
    shape[0] = 0.0
    scale = 2e-5 / abs(shape[k].real)   # 20 µm: far inside the flange clearance
    sim = Simulator(res.system.model)
    # displacement and velocity of Re(φ e^{λt}) at t = 0: the mode alone, not its neighbour
    # of almost the same frequency (the bogies' yaw mode, 1 mHz away at 30 m/s)
    sim.q = sim.q + scale * shape.real
    sim.v = sim.v + scale * (mode.eigenvalue * shape).real
    dt, T = 0.01, 5.0
    ts = np.arange(dt, T, dt)
    ys = []
    for t in ts:
        sim.advance(t)
        ys.append(sim.q[k] - res.system.q0[k])
    ys = np.abs(np.array(ys))
    n = int(1.0 / (mode.damped_frequency * dt)) + 1
    te = np.array([ts[i] for i in range(0, len(ts) - n, n)])
    env = np.array([ys[i:i + n].max() for i in range(0, len(ts) - n, n)])
    rate = np.polyfit(te[te > 1.0], np.log(env[te > 1.0]), 1)[0]
    assert rate == pytest.approx(mode.eigenvalue.real, rel=0.1)
    assert np.sign(rate) == np.sign(mode.eigenvalue.real)
