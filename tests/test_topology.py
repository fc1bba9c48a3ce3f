"""The declarative assembly: rigid motions deform nothing, inertia and gravity terms."""
import numpy as np
import pytest

from flatwagon import Parameters, WagonModel
from flatwagon import topology as tp

P = Parameters({"cargo.shift_x": 0.77, "cargo.shift_y": 0.1})
MODEL = WagonModel(P)                                      # the default three-piece bogie
SQUARE = WagonModel(P.updated({"bogie.model": 0}))         # the paper's square bogie (eq. 9)


def rigid_motion(translation, rotation, model=MODEL):
    """Coordinates of the whole wagon moved as one rigid body (small motion) on straight
    track: every body's coordinate follows u + ω × r at its own reference point."""
    q = np.zeros(model.n)
    u, om = np.asarray(translation, float), np.asarray(rotation, float)
    at = lambda r: u + np.cross(om, r)
    lay = model.layout
    hb = P["body.height"]
    q[[tp.X, tp.Y, tp.Z]] = u
    q[[tp.ROLL, tp.PITCH, tp.YAW]] = om
    q[tp.CARGO_Y] = at(lay.cargo.position - [0, 0, hb])[1]
    q[tp.CARGO_YAW] = om[2]
    for i in range(2):
        q[tp.bogie_yaw(i)] = om[2]
        q[tp.bolster_roll(i)] = om[0]
        q[tp.frame_yaw(i)] = om[2]
        q[tp.frame_y(i)] = at(lay.frames[i][0].position - [0, 0, hb])[1]
        for j in range(2):
            q[tp.frame_z(i, j)] = at(lay.frames[i][j].position - [0, 0, hb])[2]
            q[tp.frame_pitch(i, j)] = om[1]
    for w in range(4):
        r = lay.wheelsets[w].position - [0, 0, hb]
        q[tp.wheelset_y(w)], q[tp.wheelset_z(w)] = at(r)[1], at(r)[2]
        q[tp.wheelset_roll(w)] = om[0]
        for j in range(2):
            q[tp.rail_y(w, j)] = at(lay.rails[w][j].position - [0, 0, hb])[1]
        if lay.three_piece:
            q[tp.wheelset_yaw(w)] = om[2]
    return q


@pytest.mark.parametrize("translation, rotation", [
    ((0.0, 0.01, 0.0), (0, 0, 0)), ((0.0, 0.0, 0.01), (0, 0, 0)), ((0.01, 0, 0), (0, 0, 0)),
    ((0, 0, 0), (0.0, 0.0, 1e-3)), ((0, 0, 0), (1e-3, 0.0, 0.0)), ((0, 0, 0), (0.0, 1e-3, 0.0)),
])
@pytest.mark.parametrize("model", [SQUARE, MODEL], ids=["paper", "three-piece"])
def test_rigid_motion_of_the_suspension_deforms_no_element(translation, rotation, model):
    """Every suspension and securing deformation vanishes when the wagon moves as a rigid
    body — which needs the body yaw ψ, not ψ_g, in eqs. (11)-(12) (departure 3) and the
    cargo's roll term; in the three-piece bogie the pedestals' longitudinal elements too. The
    rails are tied to the ground and not checked."""
    q = rigid_motion(translation, rotation, model)
    d = model.B @ q
    # side frames cannot roll (paper): under a rigid roll only the elements above them stay
    # undeformed
    checked = ("securing", "centre_plate") if rotation[0] else ("securing", "centre_plate", "central", "axlebox")
    names = [n for n in model.element_names if n.startswith(checked)]
    assert len(names) >= 6
    assert any(n.startswith("axlebox_x") for n in names) == (model.layout.three_piece and not rotation[0])
    for name in names:
        assert d[model.element_names.index(name)] == pytest.approx(0.0, abs=1e-12), name


@pytest.mark.parametrize("radius, cant", [(600.0, 0.1), (-350.0, 0.0)])
def test_pedestals_in_a_curve_follow_the_chord_geometry(radius, cant):
    """Three-piece bogie on a steady curve. Each wheelset's yaw ψ_w is seen from its own
    tangent, turned by κa_m (a_m = ±ℓ₁) against the bogie's, so against the bolster it is
    ψ_w + κa_m − ψ_i, and its axle box at s_j b has moved along the side frame's pedestal by
    Δx = s_j b (ψ_w + κa_m − ψ_i) (side frame − axle box). A wheelset parallel to its bolster
    (the square bogie) leaves every pedestal undeformed, a radial one (ψ_w = 0) has moved
    each by s_j b κ a_m; with the side frames square to the bolster, Δx = −s_j b times the
    adapters' yaw deformation ψ_fi − (ψ_w + κa_m), an element written independently."""
    m, p = MODEL, P
    kappa, b, l1 = 1 / radius, p["suspension.half_spacing"], p["bogie.half_wheelbase"]
    c = np.concatenate([[kappa] * 4, [cant] * 4])
    rng = np.random.default_rng(19)
    for square in (True, False, None):
        q = np.zeros(m.n)
        for i in range(2):
            q[tp.bogie_yaw(i)] = q[tp.frame_yaw(i)] = rng.uniform(-3e-3, 3e-3)
        for w in range(4):
            i, a_m = w // 2, m.layout.wheelset_offset[w % 2]
            q[tp.wheelset_yaw(w)] = {True: q[tp.bogie_yaw(i)] - kappa * a_m, False: 0.0,
                                     None: rng.uniform(-3e-3, 3e-3)}[square]
        d = m.B @ q + m.E @ c
        for w in range(4):
            i, a_m = w // 2, m.layout.wheelset_offset[w % 2]
            for j, s_j in enumerate(tp.SIDES):
                dx = d[m.element_names.index(f"axlebox_x[{w + 1},{j + 1}]")]
                dyaw = d[m.element_names.index(f"axlebox_yaw[{w + 1},{j + 1}]")]
                expected = s_j * b * (q[tp.wheelset_yaw(w)] + kappa * a_m - q[tp.bogie_yaw(i)])
                assert dx == pytest.approx(expected, abs=1e-12)
                assert dx == pytest.approx(-s_j * b * dyaw, abs=1e-12)
                if square:
                    assert dx == pytest.approx(0.0, abs=1e-12)
                elif square is False:
                    assert dx == pytest.approx(s_j * b * (kappa * a_m - q[tp.bogie_yaw(i)]), abs=1e-12)


def test_cargo_securing_deformation_uses_body_yaw_and_roll():
    """Δ_g = y_g ± ℓ_g ψ_g − y − (A_x ± ℓ_g) ψ + (h_g − h_b) θ (eqs. 11-12 corrected)."""
    Ax, lg = P["cargo.shift_x"], P["securing.half_spacing"]
    c = P["cargo.height"] - P["body.height"]
    for n, sgn in enumerate((1, 1, -1, -1)):
        row = MODEL.B[n]
        assert row[tp.CARGO_Y] == pytest.approx(1.0)
        assert row[tp.CARGO_YAW] == pytest.approx(sgn * lg)
        assert row[tp.Y] == pytest.approx(-1.0)
        assert row[tp.YAW] == pytest.approx(-(Ax + sgn * lg))
        assert row[tp.ROLL] == pytest.approx(c)


def test_longitudinal_inertia_includes_wheelset_spin():
    """½ M_xx ẋ² is the translational energy of everything on the rails plus the spin energy
    of the four wheelsets rolling without slip, 4·½ I_yk (ẋ/r)² (departure 4)."""
    mass = MODEL.total_mass()
    r = MODEL.params["wheel.radius"]       # on a profile pair, the pair's rolling radius
    assert MODEL.M[tp.X, tp.X] == pytest.approx(mass + 4 * P["wheelset.inertia_y"] / r ** 2)


def test_rail_vertical_inertia_enters_the_wheelset_mass_matrix():
    """Constraint (10) ties the rail deflection to the wheel: a_pz adds to the wheelset's
    vertical mass (two wheels) and roll inertia (a_pz b₂² per wheel) (departure 6)."""
    a, b2 = P["track.inertia_z"], P["wheel.half_contact_spacing"]
    z, th = tp.wheelset_z(0), tp.wheelset_roll(0)
    assert MODEL.M[z, z] == pytest.approx(P["wheelset.mass"] + 2 * a)
    assert MODEL.M[th, th] == pytest.approx(P["wheelset.inertia_x"] + 2 * a * b2 ** 2)


def test_bogie_yaw_inertia():
    """ψ_ki turns the bolster (I_zbl), both wheelsets (2 I_zk) and, by eq. (6), moves the side
    frames longitudinally (2 m_f b²); the paper's eq. (45) keeps only 2 I_zk."""
    k = tp.bogie_yaw(0)
    expected = (P["bolster.inertia_z"] + 2 * P["wheelset.inertia_x"]
                + 2 * P["sideframe.mass"] * P["suspension.half_spacing"] ** 2)
    assert SQUARE.M[k, k] == pytest.approx(expected)
    # the three-piece bogie: the wheelsets yaw on their own coordinates, with I_zk each
    assert MODEL.M[k, k] == pytest.approx(expected - 2 * P["wheelset.inertia_x"])
    for w in range(4):
        kw = tp.wheelset_yaw(w)
        assert MODEL.M[kw, kw] == pytest.approx(P["wheelset.inertia_x"])
        assert np.count_nonzero(MODEL.M[kw]) == 1


def test_gravity_roll_stiffness_of_the_sprung_masses():
    """Geometric stiffness of body and cargo rolled as one rigid body about the spring plane
    (springs and securing not sheared: y = −h_w θ, y_g = −(h_w + h_g − h_b) θ), an inverted
    pendulum: −g[(m + m_g) h_w + m_g (h_g − h_b)] (the bolsters at the spring plane add nothing)."""
    g, hw = P["gravity"], P["body.height_above_springs"]
    c = P["cargo.height"] - P["body.height"]
    roll = np.zeros(MODEL.n)
    roll[[tp.ROLL, tp.Y, tp.CARGO_Y, tp.bolster_roll(0), tp.bolster_roll(1)]] = 1.0, -hw, -(hw + c), 1.0, 1.0
    expected = -g * ((P["body.mass"] + P["cargo.mass"]) * hw + P["cargo.mass"] * c)
    assert roll @ MODEL.K_geometric @ roll == pytest.approx(expected, rel=1e-3)


def test_gravity_roll_stiffness_of_the_body_rocking_on_its_centre_plates():
    """Body and cargo rolled as one about the centre plates, the bolsters held: an inverted
    pendulum on the pivot at h_cp, −g[(m + m_g)(h_b − h_cp) + m_g (h_g − h_b)]."""
    g, h = P["gravity"], P["body.height"] - P["centre_plate.height"]
    c = P["cargo.height"] - P["body.height"]
    rock = np.zeros(MODEL.n)
    rock[[tp.ROLL, tp.Y, tp.CARGO_Y]] = 1.0, -h, -(h + c)
    expected = -g * ((P["body.mass"] + P["cargo.mass"]) * h + P["cargo.mass"] * c)
    assert rock @ MODEL.K_geometric @ rock == pytest.approx(expected, rel=1e-3)


def test_cargo_sliding_on_the_tilted_floor_is_a_p_delta_term():
    """The cargo displaced by d across the floor of the body rolled by θ rises by θ d
    (section 5 of model.md): the geometric stiffness couples body roll and cargo lateral by
    m_g g, and the securing takes the down-slope weight component m_g g θ."""
    assert MODEL.K_geometric[tp.ROLL, tp.CARGO_Y] == pytest.approx(P["cargo.mass"] * P["gravity"], rel=1e-12)


def test_mass_matrix_is_symmetric_positive_definite():
    assert np.allclose(MODEL.M, MODEL.M.T)
    assert np.linalg.eigvalsh(MODEL.M).min() > 0
