"""FlexTrack against closed forms: the beam on an elastic foundation (static), the pinned-pinned
frequency of the discretely supported rail, a slow moving load, and convergence in mesh and step.

References (docs/flextrack.md, "Validation"):
  - Winkler beam (Hetényi): w(x) = (Fβ/2k)·e^(−β|x|)(cos βx + sin β|x|), β = (k/4EI)^(1/4), with the
    discrete supports smeared, k = (k_p k_b/(k_p + k_b))/L. The discrete and the smeared models
    differ by O((βL)⁴); at βL ≈ 0.56 (R65, L = 0.5435 m) that is a few 0.1 %, so 2 % at the load.
  - pinned-pinned frequency f_pp = (π/(2L²))·sqrt(EI/m): the standing wave sin(πx/L) has nodes at
    every sleeper, so the supports do not move and the rail is pinned at each one.
"""
import math

import numpy as np
import pytest
import scipy.linalg
import scipy.sparse
import scipy.sparse.linalg

from flatwagon.flextrack import (LATERAL_LEFT, LATERAL_RIGHT, VERTICAL_LEFT, FlexTrack, ParameterError,
                                 smeared_foundation)

LOAD = 100e3  # N, about one wheel of a loaded wagon


def winkler(x, F, k, EI):
    """Static deflection of an infinite beam on a Winkler foundation under a point load F at x = 0."""
    beta = (k / (4 * EI)) ** 0.25
    bx = beta * np.abs(x)
    return F * beta / (2 * k) * np.exp(-bx) * (np.cos(bx) + np.sin(bx))


def foundation(track, direction):
    """Smeared modulus and bending stiffness of one rail. Laterally both rails share the sleeper's
    ballast spring; loaded alike, each rail sees half of it."""
    p = track.params
    if direction == "z":
        k = smeared_foundation(p["pad.stiffness_z"], p["ballast.stiffness_z"], track.spacing)
        return k, p["rail.youngs_modulus"] * p["rail.second_moment_z"]
    k = smeared_foundation(p["pad.stiffness_y"], p["ballast.stiffness_y"] / 2, track.spacing)
    return k, p["rail.youngs_modulus"] * p["rail.second_moment_y"]


def loads(direction, wheel_load):
    """Q, Y with the load on the first wheelset: vertical on the left wheel, or lateral on both."""
    Q, Y = np.zeros(8), np.zeros(8)
    if direction == "z":
        Q[0] = wheel_load
    else:
        Y[0] = Y[1] = wheel_load
    return Q, Y


@pytest.fixture(scope="module")
def track():
    return FlexTrack({"segment.length": 40.0})


@pytest.mark.parametrize("direction", ["z", "y"])
@pytest.mark.parametrize("in_bay", [0.0, 0.25, 0.5])
def test_static_deflection_matches_beam_on_elastic_foundation(track, direction, in_bay):
    """At a sleeper, a quarter and half way between two: within 2 % at the load, and the whole
    deflection line within 2 % of the peak."""
    x_load = track.start + (36 + in_bay) * track.spacing
    positions = np.full(4, x_load)
    Q, Y = loads(direction, LOAD)
    track.set_static(positions, Q, Y)
    k, EI = foundation(track, direction)
    z, _, y, _ = track.motion(positions)
    under_load = -z[0] if direction == "z" else y[0]
    assert under_load / winkler(0.0, LOAD, k, EI) == pytest.approx(1.0, abs=0.02)
    x, line = track.rail_profile(VERTICAL_LEFT if direction == "z" else LATERAL_LEFT)
    line = -line if direction == "z" else line
    near = np.abs(x - x_load) < 6.0
    assert np.max(np.abs(line[near] - winkler(x[near] - x_load, LOAD, k, EI))) < 0.02 * winkler(0.0, LOAD, k, EI)


def test_signs_and_superposition(track):
    """A wheel load pushes its rail down only; a lateral force to the left moves the rail left;
    two loads give the sum of their deflections (the model is linear)."""
    x = track.start + 30 * track.spacing
    positions = np.full(4, x)
    Q, Y = np.zeros(8), np.zeros(8)
    Q[0], Y[1] = LOAD, 0.3 * LOAD
    track.set_static(positions, Q, Y)
    z, _, y, _ = track.motion(positions)
    assert z[0] < 0 and z[1] == 0 and y[1] > 0 and y[0] > 0  # left rail pulled by the shared sleeper
    both = z[0]
    Q[0] = 2 * LOAD
    track.set_static(positions, Q, Y)
    assert track.motion(positions)[0][0] == pytest.approx(2 * both, rel=1e-12)


def dense(band):
    n = band.shape[1]
    out = np.zeros((n, n))
    for d in range(band.shape[0]):
        i = np.arange(n - d)
        out[i + d, i] = out[i, i + d] = band[d, i]
    return out


def pinned_pinned_frequency(elements_per_bay, beam):
    """The model's frequency (Hz) of the mode closest to sin(πx/L) on one beam, and f_pp.

    The beam's block of the matrices with its end nodes pinned (the antisymmetric continuation of
    the wave beyond the segment); the mode is picked by its modal assurance criterion."""
    track = FlexTrack({"segment.length": 20.0, "mesh.elements_per_bay": elements_per_bay})
    p, L = track.params, track.spacing
    inertia = p["rail.second_moment_z"] if beam == VERTICAL_LEFT else p["rail.second_moment_y"]
    f_pp = math.pi / (2 * L * L) * math.sqrt(p["rail.youngs_modulus"] * inertia / p["rail.mass_per_length"])
    block = np.arange(track.dof_w[1, 0]) if beam == VERTICAL_LEFT else np.arange(track.dof_w[2, 0], track.n)
    keep = np.setdiff1d(block, [track.dof_w[beam, 0], track.dof_w[beam, -1]])
    K, M = (scipy.sparse.csc_matrix(dense(m)[np.ix_(keep, keep)]) for m in (track.K, track.M))
    # the few modes nearest f_pp (shift-invert Lanczos): a full eigendecomposition of the
    # block costs tens of seconds at 8 elements per bay and finds the same mode
    omega2, modes = scipy.sparse.linalg.eigsh(K, k=6, M=M, sigma=(2 * math.pi * f_pp) ** 2)
    x = track.element_length * np.arange(track.n_elements + 1)
    shape = np.zeros(track.n)
    shape[track.dof_w[beam]] = np.sin(math.pi * x / L)
    shape[track.dof_t[beam]] = math.pi / L * np.cos(math.pi * x / L)
    shape = shape[keep]
    mac = (modes.T @ M @ shape) ** 2 / np.einsum("ij,ij->j", modes, M @ modes) / (shape @ M @ shape)
    best = np.argmax(mac)
    assert mac[best] > 0.999
    return math.sqrt(omega2[best]) / (2 * math.pi), f_pp


@pytest.mark.parametrize("beam", [VERTICAL_LEFT, LATERAL_RIGHT])
def test_pinned_pinned_frequency_converges_to_formula(beam):
    """Hermite elements converge in the frequency at order 4 (error ∝ h⁴): the error falls ~16×
    per halving; at 4 elements per bay it is below 0.1 %."""
    errors = []
    for n in (2, 4, 8):
        f, f_pp = pinned_pinned_frequency(n, beam)
        errors.append(f / f_pp - 1)
    orders = [math.log2(errors[i] / errors[i + 1]) for i in range(2)]
    assert all(3.5 < o < 4.5 for o in orders), orders
    assert 0 < errors[1] < 1e-3


def test_slow_moving_load_equals_static():
    """At 2 m/s (sleeper passing 3.7 Hz, far below the track's first resonance of ~50 Hz and the
    critical speed of hundreds of m/s, dynamic amplification ~(v/v_cr)² ~ 1e-5) the deflection
    under the moving load equals the static deflection at the same position within 0.1 %, from
    the first step on (the run starts from the static state, so there is no start-up transient
    to speak of)."""
    track = FlexTrack({"segment.length": 30.0, "solver.step": 1e-3})
    static = FlexTrack({"segment.length": 30.0})
    speed, dt = 2.0, 1e-3
    x = track.start + 20 * track.spacing
    Q, Y = loads("z", LOAD)
    track.set_static(np.full(4, x), Q, Y)
    ratios = []
    for i in range(1, 1101):  # two metres, nearly four bays
        positions = np.full(4, x + speed * dt * i)
        track.advance(dt * i, positions, Q, Y)
        static.set_static(positions, Q, Y)
        ratios.append(track.motion(positions)[0][0] / static.motion(positions)[0][0])
    ratios = np.array(ratios)
    assert np.max(np.abs(ratios - 1)) < 1e-3, (ratios.min(), ratios.max())


def test_newmark_converges_at_second_order():
    """Free vibration from a smooth initial rail velocity (a Gaussian bump of 1 m width on the
    left rail): the displacement at 10 ms of the sleeper under the bump, for steps h, h/2, h/4,
    h/8; the differences fall 4× per halving (trapezoidal rule).

    The sleeper is observed because the pad filters out the rail's element modes (kHz and up,
    excited by the supports' scattering, beyond the resolution of these steps): at the rail the
    step's error is already ~1e-5 of the motion at h = 2e-4 s and shows no clean order."""
    values = []
    for h in (2e-4, 1e-4, 5e-5, 2.5e-5):
        track = FlexTrack({"segment.length": 20.0, "solver.step": h})
        x_mid = track.start + 18.3 * track.spacing
        x = track.start + track.element_length * np.arange(track.n_elements + 1)
        bump = np.exp(-0.5 * ((x - x_mid) / 1.0) ** 2)
        track.v[track.dof_w[VERTICAL_LEFT]] = 0.01 * bump  # m/s
        track.v[track.dof_t[VERTICAL_LEFT]] = -0.01 * bump * (x - x_mid)
        track.a[:] = scipy.linalg.solveh_banded(track.M, -track_damping_force(track), lower=True)
        track.advance(1e-2, np.full(4, x_mid), np.zeros(8), np.zeros(8))
        values.append(track.u[track.dof_sleeper_z[0, 18]])
    diffs = np.abs(np.diff(values))
    orders = np.log2(diffs[:-1] / diffs[1:])
    assert all(1.8 < o < 2.2 for o in orders), orders


def track_damping_force(track):
    """C v with the model's band damping matrix."""
    return dense(track.C) @ track.v


def test_bad_input_names_the_parameter(track):
    with pytest.raises(ParameterError, match="pad.stiffness_z"):
        FlexTrack({"pad.stiffness_z": -1.0})
    with pytest.raises(ParameterError, match="unknown FlexTrack parameter"):
        FlexTrack({"pad.stiffnes_z": 1e8})
    with pytest.raises(ParameterError, match="mesh.elements_per_bay"):
        FlexTrack({"mesh.elements_per_bay": 2.5})
    Q, Y = loads("z", LOAD)
    with pytest.raises(ValueError, match=r"wheelset position\[0\].*segment.margin"):
        track.set_static(np.full(4, track.start), Q, Y)
    with pytest.raises(ValueError, match=r"wheelset position\[3\]"):
        track.motion(np.array([0.0, 0.0, 0.0, track.end]))
    Q[3] = math.nan
    with pytest.raises(ValueError, match="wheel force Q"):
        track.set_static(np.full(4, track.start + 20), Q, Y)
    with pytest.raises(ValueError, match="t_end"):
        track.advance(track.t - 1.0, np.full(4, track.start + 20), np.zeros(8), Y)
