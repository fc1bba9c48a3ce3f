"""Steady curving: force balance, chord geometry, directions (docs/model.md §4)."""
import numpy as np
import pytest

from flatwagon import PAPER_VARIANT, Parameters, TrackInput, WagonModel
from flatwagon.simulator import Simulator
from flatwagon.topology import Y, bogie_yaw, frame_y, wheelset_y

def curve(radius, cant=0.0):
    return TrackInput(curvature=[1 / radius] * 4, superelevation=[cant] * 4)


@pytest.mark.parametrize("radius, cant", [(600.0, 0.0), (600.0, 0.1), (-400.0, 0.05), (1000.0, 0.15)])
def test_lateral_wheel_forces_balance_the_unbalanced_centripetal_force(shifted_model, radius, cant):
    """Σ Y over the eight wheels = M a_q, a_q = v²κ − g h/(2b₀), M the mass on the rails."""
    m, p = shifted_model, shifted_model.params
    track = curve(radius, cant)
    q = m.equilibrium(track)
    _, Yl, _ = m.wheel_loads(q, np.zeros(m.n), track)
    a_q = p["speed"] ** 2 / radius - p["gravity"] * cant / (2 * p["track.half_rail_spacing"])
    mass = (p["body.mass"] + p["cargo.mass"] + 2 * p["bolster.mass"] + 4 * p["sideframe.mass"]
            + 4 * p["wheelset.mass"])
    assert Yl.sum() == pytest.approx(mass * a_q, rel=1e-6, abs=1.0)


def test_balanced_cant_puts_the_body_on_the_chord():
    """With a_q = 0 the body centred on its bogies sits κℓ²/2 toward the centre of the curve
    relative to them, and each bogie is yawed by ∓κℓ against the body (docs/model.md §4)."""
    p = Parameters()
    radius = 500.0
    cant = p["speed"] ** 2 / radius * 2 * p["track.half_rail_spacing"] / p["gravity"]
    m = WagonModel(p)
    q = m.equilibrium(curve(radius, cant))
    l = p["wagon.half_base"]
    frames = 0.5 * (q[frame_y(0)] + q[frame_y(1)])
    assert q[Y] - frames == pytest.approx(l ** 2 / (2 * radius), rel=0.02)
    # bogie yaw is measured from the tangent at the bogie: relative to the body it is −(±κℓ)
    assert q[bogie_yaw(0)] - q[bogie_yaw(1)] == pytest.approx(0.0, abs=0.02 * 2 * l / radius)


def test_wheelsets_run_out_to_the_rigid_bogie_rolling_line():
    """Gentle curve, no flange contact, negligible a_q. A free wheelset would settle on the
    pure-rolling line μ₀|y| = r b₂ κ. Here the wheelsets yaw with the bogie (eq. 9), a rigid
    two-axle truck: lateral creep balance gives zero bogie yaw, so the wheelsets meet the
    track at ∓κℓ₁ and the lateral creep forces ∓2Fκℓ₁ make a yaw moment −4Fκℓ₁² that the
    longitudinal creep moments −2Fb₂(2b₂κ + μ₀(y₁+y₂)/r) must cancel:
    mean y = −(r b₂ κ/μ₀)(1 + ℓ₁²/b₂²)."""
    p = Parameters({**PAPER_VARIANT, "speed": 5.0})      # the paper's coned treads and square bogie
    radius = 3000.0
    m = WagonModel(p)
    q = m.equilibrium(curve(radius))
    r, b2, l1, mu0 = (p["wheel.radius"], p["wheel.half_contact_spacing"], p["bogie.half_wheelbase"],
                      p["wheel.conicity"])
    y_line = r * b2 / (radius * mu0) * (1 + l1 ** 2 / b2 ** 2)
    assert y_line < p["wheel.flange_clearance"]
    ys = [q[wheelset_y(w)] for w in range(4)]
    assert all(y < 0 for y in ys)  # outward of a left-hand curve is to the right
    assert np.mean(ys) == pytest.approx(-y_line, rel=0.05)
    assert q[bogie_yaw(0)] == pytest.approx(0.0, abs=0.05 * l1 / radius)


def test_outer_wheel_of_the_leading_wheelset_guides(shifted_params):
    """Sharp left curve, no cant: the leading wheelset's right (outer) wheel presses its flange,
    the rail pushes it to the left, and in each bogie Y/Q of its leading wheelset's outer wheel
    is the largest; safety.max_YQ is the larger of the two (here the rear bogie's, which the
    forward shift A_x unloads)."""
    sim = Simulator(shifted_params, curve(400.0))
    out = sim.outputs()
    assert out["wheel.Y[1].right"] > 0
    assert out["wheelset.y[1]"] < -shifted_params["wheel.flange_clearance"]
    yq = {(w, s): out[f"wheel.Y[{w}].{s}"] / out[f"wheel.Q[{w}].{s}"] for w in range(1, 5) for s in ("left", "right")}
    for lead, trail in ((1, 2), (3, 4)):
        bogie = {k: v for k, v in yq.items() if k[0] in (lead, trail)}
        assert max(bogie, key=bogie.get) == (lead, "right")
    assert out["safety.max_YQ"] == pytest.approx(max(yq[1, "right"], yq[3, "right"]), rel=1e-9)


def test_a_run_started_in_steady_curving_stays_there(shifted_params):
    track = curve(600.0, 0.08)
    sim = Simulator(shifted_params, track)
    before = sim.outputs()
    sim.advance(1.0)
    after = sim.outputs()
    for key in ("body.y", "body.roll", "wheelset.y[1]", "wheel.Y[1].right", "bogie.yaw[1]"):
        assert after[key] == pytest.approx(before[key], rel=1e-6, abs=1e-9), key


@pytest.mark.parametrize("shift, radius, cant", [((0.0, 0.0), 600.0, 0.1), ((0.77, 0.1), 600.0, 0.1),
                                                 ((0.0, -0.1), 400.0, 0.0)])
def test_load_transfer_follows_the_exact_moment_balance(shift, radius, cant):
    """Steady curve at 90 km/h with cant deficiency: moment about the x-axis of the body's
    station at rail level (all of it in that frame: a station at arc length s lies κs²/2 toward
    the centre of the curve, the yaw between the frames is of second order here).

        Σ_wheels Q (κs_w²/2 + y_k + s_j b₂) = Σ_bodies m g Y_i − Σ_bodies m a_q z_i

    Q acts at ±b₂ from the wheelset centre (the model's contact), the lateral forces at rail
    level have no moment, Y_i is the displaced lateral position of each centre of mass and
    z_i its height. This holds only with the P-Δ terms (lateral displacements of the cargo on
    its floor, of the body on its spring sets, of the side frames on the axle boxes); with
    gravity through rotations alone it missed 4.5 kN m (5.7 kN of load transfer) in the
    first two cases and 16 kN m in the third. The side frames have no roll
    coordinate (paper): a roll moment on them goes to that constraint, so the spring plane is
    put at axle height (h_w = h_b − r), where none arises. On the paper's profile (Q at ±b₂;
    on a pair's tables the arm follows the contact point)."""
    p = Parameters({**PAPER_VARIANT, "speed": 25.0, "cargo.shift_x": shift[0], "cargo.shift_y": shift[1],
                    "body.height_above_springs": 1.05 - 0.475})
    m = WagonModel(p)
    track = curve(radius, cant)
    c = np.concatenate([track.curvature, track.superelevation])
    q = m.equilibrium(track)
    Q, _, _ = m.wheel_loads(q, np.zeros(m.n), track)
    g, kappa, b2 = p["gravity"], 1 / radius, p["wheel.half_contact_spacing"]
    a_q = p["speed"] ** 2 * kappa - g * cant / (2 * p["track.half_rail_spacing"])
    lay = m.layout
    wheels = sum(Q[w, j] * (kappa * lay.wheelset_x[w] ** 2 / 2 + q[wheelset_y(w)] + s * b2)
                 for w in range(4) for j, s in enumerate((1.0, -1.0)))
    weights = centrifugal = 0.0
    for body in (b for b in lay.bodies if b.feels_transport):
        Y_i = kappa * body.station.s ** 2 / 2 + body.position[1] + (body.motion.J @ q + body.motion.T @ c)[Y]
        weights += body.mass * g * Y_i
        centrifugal += body.mass * a_q * body.position[2]
    assert wheels == pytest.approx(weights - centrifugal, abs=1.0)
