"""Wheel–rail contact laws against published formulas."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from flatwagon import PAPER_VARIANT, Parameters, WagonModel
from flatwagon import kernels as kn
from flatwagon.simulator import Simulator, derailment
from flatwagon.topology import N

P = Parameters(PAPER_VARIANT)      # the paper's contact laws, eqs. (24)-(29)
MODEL = WagonModel(P)


def test_creep_coefficient_of_eq_29():
    """f = 235P − 2.4P² + 0.01P³ with P in kN, f in kN: ≈ 10.5 MN at P = 115 kN (docs/model.md §3)."""
    assert kn.creep_coefficient(115e3, MODEL.cp) == pytest.approx(1e3 * (235 * 115 - 2.4 * 115 ** 2 + 0.01 * 115 ** 3))
    assert kn.creep_coefficient(115e3, MODEL.cp) == pytest.approx(10.5e6, rel=0.01)
    assert kn.creep_coefficient(-1.0, MODEL.cp) == 0.0


def test_profile_flange_side_radius_grows():
    """Δr = μ₀u + α₁(u − δ)³ for u > δ (eq. 24), slope tan α (eq. 25)."""
    mu0, delta, a1 = P["wheel.conicity"], P["wheel.flange_clearance"], P["wheel.flange_coefficient"]
    for u in (-0.01, 0.003, 0.009):
        dr, slope, _ = kn.profile(u, MODEL.cp)
        e = max(u - delta, 0.0)
        assert dr == pytest.approx(mu0 * u + a1 * e ** 3)
        assert slope == pytest.approx(mu0 + 3 * a1 * e ** 2)


def test_saturated_creep_force_tends_to_coulomb():
    """|T| → f_fr·P for large creepage (eq. 27)."""
    N = 100e3
    kz = MODEL.cp[kn.CP_KZ]
    # a wheel loaded with N on its rail, spun about the vertical so that it slides
    # longitudinally at half the running speed
    spin = 0.5 * P["speed"] / P["wheel.half_contact_spacing"]
    out = kn.wheel_contact(0.0, -N / kz, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, spin, 0.0,
                           0.0, 0.0, 0.0, 0.0, 0.0, 1.0, MODEL.cp)
    Nc, ex, ey, F = out[:4]
    assert Nc == pytest.approx(N)
    assert F * math.hypot(ex, ey) == pytest.approx(P["contact.friction"] * N, rel=2e-3)


def free_wheelset_wavelength(speed, params=P, roll=None):
    """A free wheelset (no suspension, rigid rails, constant load) released at y = 1 mm:
    the distance between upward zero crossings of its lateral motion (m); roll(y): its roll
    (rad) at y (default none)."""
    m = WagonModel(params.replace(speed=speed))
    load = 100e3
    mass, inertia = 1.0, 1.0  # nearly massless: the kinematic motion
    q = np.zeros(N)
    q[m.widx[0, 1]] = -load / m.cp[kn.CP_KZ]
    zeros = np.zeros(8)

    def rhs(t, x):
        y, psi, dy, dpsi = x
        qq, vv = q.copy(), np.zeros(N)
        qq[m.widx[0, 0]], qq[m.widx[0, 3]] = y, psi
        if roll is not None:
            qq[m.widx[0, 2]] = roll(y)
        vv[m.widx[0, 0]], vv[m.widx[0, 3]] = dy, dpsi
        Nl, Nr, Txl, Txr, Tyl, Tyr, drpl, drpr = kn.wheelset_contact(
            qq, vv, zeros, zeros, zeros, zeros, zeros, m.widx, m.wyaw, m.cp, 0, m.contact_table, m.contact_header)[:8]
        lateral = -Nl * drpl + Nr * drpr + Tyl + Tyr
        yaw = -m.params["wheel.half_contact_spacing"] * (Txl - Txr)
        return [dy, dpsi, lateral / mass, yaw / inertia]

    T = 60.0 / speed
    sol = solve_ivp(rhs, (0, T), [1e-3, 0.0, 0.0, 0.0], method="LSODA", rtol=1e-8, atol=1e-12,
                    max_step=T / 2000, dense_output=True)
    t = np.linspace(0, T, 20001)
    y = sol.sol(t)[0]
    up = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    crossings = t[up] - y[up] * (t[up + 1] - t[up]) / (y[up + 1] - y[up])
    return speed * np.diff(crossings).mean()


def test_free_wheelset_hunts_with_klingels_wavelength():
    """Klingel (1883): λ = 2π √(r b₂ / μ₀)."""
    klingel = 2 * math.pi * math.sqrt(P["wheel.radius"] * P["wheel.half_contact_spacing"] / P["wheel.conicity"])
    assert free_wheelset_wavelength(10.0) == pytest.approx(klingel, rel=0.01)


def test_free_wheelset_on_a_profile_pair_hunts_with_its_equivalent_conicity():
    """On the tables of the new 1520 mm wheel on R65 (contact.profile, Carter's creep), the
    kinematic wavelength at 1 mm amplitude is Klingel's with the pair's equivalent conicity
    (EN 15302 harmonic linearisation of the rigid wheelset's Δr(y), contact_geometry: the
    roll solved, an independent computation) and its wheel radius and contact spacing, to 1 %;
    the wheelset rolls as the rigid one does at its y (on the tables' roll axis)."""
    from flatwagon.contact_geometry import PairGeometry, equivalent_conicity, wheelset_table
    params = P.updated({"contact.profile": "gost_new_r65"})
    m = WagonModel(params)
    geom = PairGeometry("gost_new_r65")
    y = np.linspace(-2e-3, 2e-3, 21)
    rigid = wheelset_table(geom, y)
    conicity = equivalent_conicity(y, rigid.d_radius, [1e-3], geom.taping, geom.r0, "harmonic")[0]
    r, b = m.params["wheel.radius"], m.params["wheel.half_contact_spacing"]
    assert conicity == pytest.approx(0.05, abs=0.01)
    klingel = 2 * math.pi * math.sqrt(r * b / conicity)
    wavelength = free_wheelset_wavelength(10.0, params, lambda x: float(np.interp(x, y, rigid.roll)))
    assert wavelength == pytest.approx(klingel, rel=0.01)


def test_nadal_limit_gives_unit_derailment_coefficient():
    """K = [(tan β − f)/(1 + f tan β)]·Q/Y; at Nadal's Y/Q ≈ 1.03 (β = 60°, f = 0.25) K = 1."""
    nadal = (math.tan(math.radians(60)) - 0.25) / (1 + 0.25 * math.tan(math.radians(60)))
    assert nadal == pytest.approx(1.03, abs=0.005)
    Q = np.full((4, 2), 100e3)
    Y = np.zeros((4, 2))
    Y[0, 1] = nadal * 100e3   # right wheel pushed left by its rail: flanging
    K, max_yq = derailment(Q, Y, P)
    assert K == pytest.approx(1.0)
    assert max_yq == pytest.approx(nadal)
    Y[0, 1] = -50e3           # pushed away from its flange: not a derailment risk
    K, max_yq = derailment(Q, Y, P)
    assert K > 50 and max_yq < 0.5


def test_outputs_are_named_as_in_the_fmu_contract():
    from flatwagon_harness.fmu.contract import CONTRACT as contract
    outputs = Simulator(P).outputs()
    assert set(outputs) == {k for k, (causality, _) in contract.items() if causality == "output"}
    assert all(math.isfinite(x) for x in outputs.values())
    assert {k for k, (c, _) in contract.items() if c == "parameter"} <= {p.name for p in __import__("flatwagon").TABLE}
