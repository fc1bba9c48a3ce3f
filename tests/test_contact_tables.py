"""The compiled step on the contact tables (kernels.contact_lookup, the candidates' contact
forces, the contact patch's creep law) against the geometry and the closed forms they come
from, and contact.profile / contact.creep_law as parameters."""
import math

import numpy as np
import pytest

from flatwagon import Parameters, ParameterError, TrackInput, WagonModel
from flatwagon import contact_tables as ct
from flatwagon import kernels as kn
from flatwagon.contact_geometry import PairGeometry, paper_wheel_table
from flatwagon.contact_patch import E_STEEL, NU_STEEL, hertz_semi_axes, kalker_coefficients

PAIR = "gost_new_r65"


@pytest.fixture(scope="module")
def pair_model():
    return WagonModel(Parameters({"contact.profile": PAIR}))


def test_shipped_tables_are_what_the_documented_command_computes():
    """step_tables.npz (the golden file; its provenance names the command) against the tables
    recomputed from the profiles now, for one pair and the contact patch's tables."""
    fresh = ct.build([PAIR])
    shipped = ct._shipped()
    assert "python -m flatwagon.contact_tables" in str(shipped["provenance"])
    for key in (f"{PAIR}.table", f"{PAIR}.header", "hertz_alpha", "hertz_beta", "kalker_c11", "kalker_c22"):
        assert shipped[key].shape == fresh[key].shape, key
        np.testing.assert_allclose(shipped[key], fresh[key], rtol=0, atol=1e-12, err_msg=key)


def _paper_table(p):
    """The paper's formula on the table interface (one candidate, the roll axis constant)."""
    t = paper_wheel_table(p["wheel.conicity"], p["wheel.flange_clearance"], p["wheel.flange_coefficient"])
    table = np.repeat(t.arrays[:, :, :, None], ct.ROLLS.size, axis=3)
    table[:, 5:7] = 0.0
    header = np.zeros(kn.HEADER_SIZE)
    header[:7] = [t.u0, t.du, t.arrays.shape[2], 1, ct.ROLLS[0], ct.ROLLS[1] - ct.ROLLS[0], ct.ROLLS.size]
    return ct.pack(table, t.du), header


def test_lookup_reproduces_a_piecewise_cubic_exactly():
    """Cubic Hermite on (lift, tan γ) is exact for a cubic between nodes: the paper's formula
    tabulated (δ a node) is looked up to rounding, with its slope and curvature (kernels.profile),
    at any roll; above u_max status 1 (climb) and the straight continuation."""
    p = Parameters()
    table, header = _paper_table(p)
    cp = WagonModel(p).cp
    for u in np.linspace(-0.0199, 0.0199, 397):
        st, lift, tg, d2, dr, _, sw, _, _ = kn.contact_lookup(table, header, 0, u, 0.004)
        ref = kn.profile(u, cp)
        assert st == 0 and sw == 0.0
        assert lift == pytest.approx(ref[0], abs=1e-15)
        assert tg == pytest.approx(ref[1], abs=1e-12)
        assert d2 == pytest.approx(ref[2], abs=1e-8 * 6 * p["wheel.flange_coefficient"] * 0.02)
    st, lift, tg, *_ = kn.contact_lookup(table, header, 0, 0.021, 0.0)
    end = kn.profile(0.02, cp)
    assert st == 1 and lift == pytest.approx(end[0] + end[1] * 0.001) and tg == pytest.approx(end[1])


@pytest.mark.parametrize("pair", ["gost_new_r65", "s1002_uic60"])
def test_lookup_between_the_nodes_against_the_geometry(pair):
    """The principal candidate's lift and tan γ looked up off the nodes (u and roll) against the
    rigid contact computed there directly (PairGeometry.contact, the wheelset shifted by
    u − r₀ϑ and rolled by ϑ, less the rigid rotation b_t ϑ): the interpolation's error is
    below 3 µm of lift on the tread (u < 6 mm) and 10 µm on the flange (1.5 % of a wheel's
    static penetration, ≈ 0.7 mm: the roll axis is linear between nodes 5 mrad apart), and
    0.01 of tan γ where no second candidate is within 20 µm of the lift (near a crossing the
    geometry's global contact may be the other one: both press there)."""
    table, header = ct.step_arrays(Parameters({"contact.profile": pair}))
    geom = PairGeometry(pair)
    h0 = geom.contact(0.0).lift
    rng = np.random.default_rng(3)
    for u, th in zip(rng.uniform(-0.01, 0.012, 25), rng.uniform(-0.012, 0.012, 25)):
        lifts = sorted(kn.contact_lookup(table, header, k, u, th)[1] for k in range(int(header[kn.HDR_K])))
        k = kn.principal_candidate(table, header, kn.table_position(header, u, th))
        st, lift, tg, *_ = kn.contact_lookup(table, header, k, u, th)
        c = geom.contact(u - geom.r0 * th, th)
        assert st == 0
        assert lift == pytest.approx(c.lift - h0 + geom.taping * th, abs=3e-6 if u < 0.006 else 1e-5), (u, th)
        if len(lifts) == 1 or lifts[-1] - lifts[-2] > 2e-5:
            assert tg == pytest.approx(c.tan_gamma, abs=0.01), (u, th)


@pytest.mark.parametrize("pair", ["gost_new_r65", "gost_hollow4_r65"])
def test_skipped_candidates_cannot_press_and_the_principal_is_the_highest(pair):
    """The step skips a candidate without looking it up where the interval's lift bound
    (contact_tables.pack) says it cannot press (w0 + h ≤ 0) nor be the highest, and takes the
    principal candidate from the bounds where only one can be the highest: against every
    candidate looked up, at random positions over the grids and penetration offsets w0 from
    −2 to +2 mm of the highest lift, a skipped candidate never presses and is never the highest,
    principal_candidate is the highest lift's, and the flange candidate is skipped somewhere."""
    table, header = ct.step_arrays(Parameters({"contact.profile": pair}))
    K = int(header[kn.HDR_K])
    rng = np.random.default_rng(5)
    skipped = 0
    for u, th, dw in zip(rng.uniform(-0.0199, 0.0199, 400), rng.uniform(-0.0149, 0.0149, 400),
                         rng.uniform(-0.002, 0.002, 400)):
        pos = kn.table_position(header, u, th)
        found = [kn.contact_lookup(table, header, k, u, th) for k in range(K)]
        lifts = [f[1] if f[0] != 2 else -np.inf for f in found]
        top = int(np.argmax(lifts))
        assert kn.principal_candidate(table, header, pos) == top
        w0 = dw - lifts[top]
        for k in range(K):
            if kn.candidate_idle(table, header, k, pos, w0):
                skipped += found[k][0] != 2
                assert k != top and (found[k][0] == 2 or w0 + found[k][1] <= 0.0), (u, th, dw, k)
    assert skipped > 0


def test_pair_sets_radius_and_spacing_and_bad_values_are_refused():
    """wheel.radius is the centred wheel's rolling radius (nominal 0.46 m at the taping line,
    plus the radius gain where the centred wheel touches) and the contact spacing the taping
    lines'; values outside the enumeration are refused by name."""
    m = WagonModel(Parameters({"contact.profile": "s1002_uic60", "contact.creep_law": "polach"}))
    geom = PairGeometry("s1002_uic60")
    assert m.params["wheel.radius"] == pytest.approx(0.46 + geom.radius_gain(geom.contact(0.0)), abs=1e-12)
    assert m.params["wheel.half_contact_spacing"] == pytest.approx(geom.taping)
    for bad in (5, 1.5, "gost_new", -1, float("nan")):
        with pytest.raises(ParameterError, match=r"contact\.profile = .* is not one of 0 \(paper\), 1 \(s1002_uic60\)"):
            Parameters({"contact.profile": bad})
    with pytest.raises(ParameterError, match=r"contact\.creep_law = 1 \(polach\) needs .* contact\.profile"):
        WagonModel(Parameters({"contact.profile": "paper", "contact.creep_law": 1}))


def _pressed_wheel(model, load, creep_x=0.0, creep_y=0.0, u=0.0):
    """wheel_contact of a left wheel at the outward shift u pressed with `load` (N) by its
    penetration alone, sliding with the creepages given (through the yaw rate and yaw)."""
    cp, table, header = model.cp, model.contact_table, model.contact_header
    k = kn.principal_candidate(table, header, kn.table_position(header, u, 0.0))
    _, lift, _, _, dr, *_ = kn.contact_lookup(table, header, k, u, 0.0)
    v, b2 = cp[kn.CP_V], cp[kn.CP_B2]
    spin = -(creep_x + dr / cp[kn.CP_R]) * v / b2          # ε_x = −b₂ ψ̇/v − Δr/r
    return kn.wheel_contact_tables(u, lift - load / cp[kn.CP_KZ], 0.0, -creep_y, 0.0, 0.0, 0.0, 0.0, spin, 0.0, 0.0,
                                   0.0, 0.0, 0.0, 0.0, 1.0, cp, table, header), k, u


def test_creep_law_inside_the_step_small_creep_is_kalker_large_creep_is_coulomb():
    """contact.creep_law = 1 in the step's wheel_contact_tables: at 1e-7 creepage the force per creepage is
    Kalker's G a b C11 (longitudinal) and G a b C22 (lateral) on the Hertz ellipse of the
    tabulated contact point (contact_patch, its closed forms with the elliptic integrals), to
    0.3 % (the step interpolates the Hertz and Kalker tables); at creepage 1 it is μN to 0.1 %."""
    model = WagonModel(Parameters({"contact.profile": PAIR, "contact.creep_law": 1}))
    cp, table, header = model.cp, model.contact_table, model.contact_header
    load = 100e3
    G = E_STEEL / (2 * (1 + NU_STEEL))
    for direction in ("x", "y"):
        eps = 1e-7
        (N, ex, ey, F, dr, *_), k, u = _pressed_wheel(model, load, *((eps, 0.0) if direction == "x" else (0.0, eps)))
        assert N == pytest.approx(load, rel=1e-9)
        _, _, tg, _, dr, _, _, cw, cr = kn.contact_lookup(table, header, k, u, 0.0)
        A = 0.5 / ((cp[kn.CP_R] + dr) * math.sqrt(1 + tg * tg))
        a, b = hertz_semi_axes(load, A, 0.5 * (cw + cr))
        c11, c22, _ = kalker_coefficients(a, b)
        slope = G * a * b * (c11 if direction == "x" else c22)
        creep = math.hypot(ex, ey)
        assert F == pytest.approx(slope, rel=3e-3) and creep < 2e-6
    (N, ex, ey, F, *_), _, _ = _pressed_wheel(model, load, 0.6, 0.8)
    assert F * math.hypot(ex, ey) == pytest.approx(cp[kn.CP_FFR] * N, rel=1e-3)


def test_hertz_table_of_the_step_against_the_closed_form():
    """The header's Hertz table (a, b = (α, β)·(N/(A + B))^(1/3) over ln(B/A)) interpolated as
    creep_secant does, against hertz_semi_axes at ratios between its nodes, to 0.2 %."""
    _, header = ct.step_arrays(Parameters({"contact.profile": PAIR}))
    for ratio in (0.013, 0.3, 1.7, 6.1, 77.0):
        A, B, N = 1.3, 1.3 * ratio, 8e4
        alpha, beta = kn._uniform(header, kn.HDR_HERTZ, math.log(B / A))
        scale = (N / (A + B)) ** (1 / 3)
        a, b = hertz_semi_axes(N, A, B)
        assert alpha * scale == pytest.approx(a, rel=2e-3) and beta * scale == pytest.approx(b, rel=2e-3)


def test_tangent_of_the_table_contact_agrees_with_central_differences(pair_model):
    """The analytic contact blocks on the tables (each pressing candidate's stiffness, its arm)
    against central differences of the forces, at a displaced state with the flange in contact
    on one wheel while its tread still presses (two-point contact), v = 0: the rows of the
    forces on y, z, θ and the rails to 2 % of the largest entry (measured 0.4 %: the tangent
    leaves out ∂tan γ/∂ϑ, the roll axis's slope; a W-method needs a consistent matrix, not the
    exact one); the yaw row is the creep moment, whose coefficients the tangent freezes."""
    m = pair_model
    q = m.equilibrium(TrackInput())
    v = np.zeros(m.n)
    track = TrackInput()
    c, ev, eh, dev, deh = track.kernel_args()
    table, header = m.contact_table, m.contact_header

    def lifts(y):       # the candidates' lifts, highest first, of the left wheel of wheelset 1 at y
        u = y + m.cp[kn.CP_R] * q[m.widx[0, 2]] - q[m.widx[0, 4]]
        return sorted((kn.contact_lookup(table, header, k, u, q[m.widx[0, 2]])[1]
                       for k in range(int(header[kn.HDR_K]))), reverse=True)
    # wheelset 1 onto its left flange, where the tread still presses: two-point contact
    y = next(y for y in np.arange(0.007, 0.012, 1e-5) if lifts(y)[0] - lifts(y)[1] < 2e-4)
    q[m.widx[0, 0]] = y
    Kc, Cc = np.zeros((4, 6, 6)), np.zeros((4, 6, 6))
    kn.contact_tangent(q, v, c, ev, eh, dev, deh, m.widx, m.wyaw, m.cp, Kc, Cc, np.empty(18), table, header)
    idx = m.widx[0]
    J = np.zeros((6, 6))
    for b, i in enumerate(idx):
        cols = []
        for h in (1e-7, -1e-7):
            x = q.copy()
            x[i] += h
            out = np.zeros(m.n)
            kn.contact_forces(x, v, c, ev, eh, dev, deh, m.mats, out, np.empty((8, 3)))
            cols.append(out[idx])
        J[:, b] = -(cols[0] - cols[1]) / 2e-7
    normal = [0, 1, 2, 4, 5]     # the yaw row is the creep moment, its coefficient frozen by design
    assert np.abs(Kc[0] - J)[normal].max() <= 2e-2 * np.abs(J).max()


def test_a_table_profile_wheelset_at_rest_carries_the_paper_loads(pair_model):
    """On a straight perfect track the wagon at rest carries the same wheel loads whatever the
    profile (statics: the weights and the lever arms of a symmetric wagon), and no wheel moves
    laterally (the profiles are symmetric)."""
    paper = WagonModel(Parameters())
    for m in (paper, pair_model):
        m.q_rest = m.equilibrium(TrackInput())
    Qp = paper.wheel_loads(paper.q_rest, np.zeros(paper.n), TrackInput())[0]
    Qt = pair_model.wheel_loads(pair_model.q_rest, np.zeros(pair_model.n), TrackInput())[0]
    np.testing.assert_allclose(Qt, Qp, rtol=1e-6)
    assert np.abs(pair_model.q_rest[pair_model.widx[:, 0]]).max() < 1e-9
