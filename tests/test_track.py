"""Track model: published PSDs, generated profiles, layouts, measured-track CSV (docs/track.md)."""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from flatwagon.track import (DIRECTIONS, FMU_INPUT_NAMES, SPECTRA, Irregularities, LayoutError,
                             MeasuredIrregularities, MeasuredTrackError, Track, TrackLayout, fra_psd,
                             get_spectrum, ore_b176_psd)

TWO_PI = 2 * math.pi
X_W = np.array([5.785, 3.935, -3.935, -5.785])


# -- PSD formulas against published values -------------------------------------------------

@pytest.mark.parametrize("wavelength, vertical, lateral", [
    (50.0, 4.0897e-4, 2.3194e-4), (10.0, 1.0863e-5, 6.1608e-6), (5.0, 1.2931e-6, 7.3333e-7)])
def test_ore_b176_high_matches_the_tabulated_spectrum(wavelength, vertical, lateral):
    """ORE B176 high level as tabulated in m²/(1/m) in the GENSYS TRC_IPSD manual (one-sided:
    S(f) = 2π·S(Ω), f = 1/λ): the formula with Ω_c = 0.8246, Ω_r = 0.0206 rad/m reproduces it."""
    om = TWO_PI / wavelength
    assert TWO_PI * ore_b176_psd(om, "high", "vertical") == pytest.approx(vertical, rel=2e-4)
    assert TWO_PI * ore_b176_psd(om, "high", "lateral") == pytest.approx(lateral, rel=2e-4)


def test_ore_b176_low_level_and_cross_level_by_hand():
    # S = A Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²)) at Ω = 1 rad/m, A_v = 4.032e-7 m·rad
    assert ore_b176_psd(1.0, "low", "vertical") == pytest.approx(
        4.032e-7 * 0.8246 ** 2 / ((1 + 0.0206 ** 2) * (1 + 0.8246 ** 2)), rel=1e-12)
    # cross-level as the height difference of the rails: 4 A_v Ω_c² Ω² / ((Ω²+Ω_r²)(Ω²+Ω_c²)(Ω²+Ω_s²))
    assert ore_b176_psd(0.5, "low", "crosslevel") == pytest.approx(
        4 * 4.032e-7 * 0.8246 ** 2 * 0.25 / ((0.25 + 0.0206 ** 2) * (0.25 + 0.8246 ** 2) * (0.25 + 0.438 ** 2)),
        rel=1e-12)
    # no cross-level at very long waves
    assert ore_b176_psd(1e-6, "low", "crosslevel") < 1e-6 * ore_b176_psd(1e-6, "low", "vertical")


@pytest.mark.parametrize("cls, direction, omega, expected", [
    # k = 0.25, Ω_c = 0.8245 rad/m, A in cm²·rad/m (× 1e-4 for m²), computed by hand:
    (4, "vertical", 1.0, 5.439049e-6),     # 0.25·0.5376e-4·0.6798 / (1·1.6798)
    (4, "lateral", 1.0, 3.062500e-6),      # 0.25·0.3027e-4·0.6798 / (1·1.6798)
    (1, "vertical", 0.1, 2.982871e-3),     # 0.25·1.2107e-4·0.6798 / (0.01·0.6898)
    (6, "vertical", 0.5, 2.478514e-6),     # 0.25·0.0339e-4·0.6798 / (0.25·0.9298)
    (6, "crosslevel", 0.5, 5.609477e-6),   # 4·0.25·0.0339e-4·0.6798 / ((0.25+0.6798)(0.25+0.4380²))
    (2, "gauge", 2.0, 3.039049e-6),        # 4·0.25·1.0181e-4·0.6798 / ((4+0.6798)(4+0.9308²))
    (5, "lateral", TWO_PI / 10, 3.052643e-6),
])
def test_fra_psd_by_hand(cls, direction, omega, expected):
    assert fra_psd(omega, cls, direction) == pytest.approx(expected, rel=1e-6)


def test_fra_classes_get_smoother_with_the_class_number():
    om = np.geomspace(TWO_PI / 100, TWO_PI / 2, 20)
    for d in ("vertical", "crosslevel"):
        levels = [fra_psd(om, c, d) for c in range(1, 7)]
        assert all(np.all(a >= b) for a, b in zip(levels, levels[1:]))


def test_spectrum_names():
    assert get_spectrum("fra4") is SPECTRA["FRA-4"] is get_spectrum("FRA class 4")
    assert get_spectrum("low") is SPECTRA["ORE-B176-low"] is get_spectrum("ore_b176_low")
    assert SPECTRA["ORE-B176-high"].gauge is None          # ORE B176 gives no gauge spectrum
    with pytest.raises(ValueError, match="FRA-6"):
        get_spectrum("FRA-7")
    with pytest.raises(ValueError, match="track class 0"):
        fra_psd(1.0, 0, "vertical")


# -- generated profiles ------------------------------------------------------------------

@pytest.mark.parametrize("name", ["ORE-B176-low", "ORE-B176-high", "FRA-4", "FRA-6"])
def test_generated_variance_is_the_integral_of_the_psd_over_the_band(name):
    irr = Irregularities(500.0, name, seed=7, wavelengths=(1.0, 70.0))
    lo, hi = TWO_PI / 70.0, TWO_PI / 1.0
    spec = get_spectrum(name)
    for d in DIRECTIONS:
        x = irr.components[d]
        if getattr(spec, d) is None:
            assert not np.any(x)
            continue
        target = quad(lambda w: spec.psd(d, w), lo, hi, limit=200)[0]
        assert np.mean(x) == pytest.approx(0.0, abs=1e-12)
        assert np.var(x) == pytest.approx(target, rel=1e-3), d
        # and band by band: the spectrum recovered from the profile (periodogram summed over
        # octaves, bins of width ΔΩ) is the PSD integrated over the same octave
        n = x.size
        X = np.fft.rfft(x)
        om = TWO_PI * np.fft.rfftfreq(n, irr.ds)
        power = 2 * np.abs(X) ** 2 / n ** 2
        for a in (TWO_PI / 64, TWO_PI / 16, TWO_PI / 4):
            sel = (om >= a) & (om < 2 * a)
            edges = om[sel].min() - irr.d_omega / 2, om[sel].max() + irr.d_omega / 2
            assert power[sel].sum() == pytest.approx(quad(lambda w: spec.psd(d, w), *edges)[0], rel=1e-3), (d, a)


def test_rails_are_the_centre_line_plus_and_minus_half_the_difference():
    irr = Irregularities(300.0, "FRA-5", seed=3)
    z_l, z_r, y_l, y_r = irr.table[:, 0], irr.table[:, 1], irr.table[:, 2], irr.table[:, 3]
    c = irr.components
    assert np.allclose(z_l - z_r, c["crosslevel"]) and np.allclose((z_l + z_r) / 2, c["vertical"])
    assert np.allclose(y_l - y_r, c["gauge"]) and np.allclose((y_l + y_r) / 2, c["lateral"])
    # slopes are the derivatives of the tabulated profiles
    assert np.allclose(np.gradient(z_l, irr.ds)[5:-5], irr.table[5:-5, 4], atol=2e-2 * np.abs(irr.table[:, 4]).max())


def test_generation_is_seeded_and_the_axles_see_the_same_track_later():
    a, b = Irregularities(200.0, "FRA-4", seed=11), Irregularities(200.0, "FRA-4", seed=11)
    assert np.array_equal(a.table, b.table)
    assert not np.array_equal(a.table, Irregularities(200.0, "FRA-4", seed=12).table)
    track = Track(TrackLayout([("tangent", 300.0)]), a)
    v = 20.0
    first = track.inputs(50.0, X_W, v)
    # the rear wheelset reaches the front wheelset's position after (x_1 - x_4) of travel
    later = track.inputs(50.0 + X_W[0] - X_W[3], X_W, v)
    assert np.allclose(later.eta_v[3], first.eta_v[0]) and np.allclose(later.eta_h[3], first.eta_h[0])
    assert np.allclose(first.eta_v_rate[0], v * a.table[np.argmin(abs(a.s - 50.0 - X_W[0])), 4:6], rtol=0.05)


def test_bad_generation_arguments():
    with pytest.raises(ValueError, match="wavelengths"):
        Irregularities(100.0, "FRA-4", wavelengths=(10.0, 5.0))
    with pytest.raises(ValueError, match="not known"):
        Irregularities(100.0, "medium")


# -- layouts ---------------------------------------------------------------------------------

def test_clothoid_curvature_and_cant_are_continuous_and_linear():
    lay = TrackLayout([("tangent", 100.0), ("transition", 60.0, 600.0, 0.1), ("curve", 300.0, 600.0, 0.1),
                       ("transition", 60.0, math.inf, 0.0), ("tangent", 50.0)])
    for joint in (100.0, 160.0, 460.0, 520.0):
        for f in (lay.curvature, lay.superelevation):
            assert f(joint - 1e-6) == pytest.approx(f(joint + 1e-6), abs=1e-7)
    s = np.linspace(100.0, 160.0, 13)
    assert np.allclose(lay.curvature(s), (s - 100.0) / 60.0 / 600.0)
    assert np.allclose(lay.superelevation(s), 0.1 * (s - 100.0) / 60.0)
    assert lay.length == 570.0 and lay.curvature(-30.0) == 0.0 and lay.curvature(1e4) == 0.0


def test_reverse_curve_changes_sign_and_cant_is_the_raise_of_the_outer_rail():
    lay = TrackLayout([{"type": "transition", "length": 50.0, "radius": 500.0, "cant": 0.08},
                       {"type": "curve", "length": 100.0, "radius": 500.0, "cant": 0.08},
                       {"type": "transition", "length": 80.0, "radius": -500.0, "cant": 0.08},
                       {"type": "curve", "length": 100.0, "radius": 500.0, "hand": "right", "cant": 0.08}])
    assert lay.curvature(100.0) == pytest.approx(1 / 500) and lay.superelevation(100.0) == pytest.approx(0.08)
    assert lay.curvature(300.0) == pytest.approx(-1 / 500) and lay.superelevation(300.0) == pytest.approx(-0.08)
    assert lay.curvature(190.0) == pytest.approx(0.0, abs=1e-12)   # mid reverse clothoid
    assert lay.superelevation(190.0) == pytest.approx(0.0, abs=1e-12)
    s = np.linspace(150.0, 230.0, 81)
    assert np.all(np.diff(lay.curvature(s)) < 0) and np.all(np.diff(lay.superelevation(s)) < 0)
    assert np.allclose(lay.outer_cant(np.array([100.0, 300.0])), 0.08)  # outer rail raised in both
    # the unbalanced acceleration v²κ - g h/(2b₀) is mirrored, as the physics requires
    v, g = 20.0, 9.81
    a_q = v ** 2 * lay.curvature(np.array([100.0, 300.0])) - g * lay.superelevation(np.array([100.0, 300.0])) / 1.6
    assert a_q[0] == pytest.approx(-a_q[1])


def test_a_curve_straight_after_a_tangent_steps():
    lay = TrackLayout([("tangent", 10.0), ("curve", 20.0, -400.0, 0.05), ("tangent", 10.0)])
    assert lay.curvature(9.999) == 0.0 and lay.curvature(10.001) == pytest.approx(-1 / 400)
    assert lay.superelevation(10.001) == pytest.approx(-0.05)
    assert lay.curvature(30.001) == 0.0


@pytest.mark.parametrize("segments, key, text", [
    ([("curve", 100.0, 30.0, 0.0)], "radius", ">= 50"),
    ([("curve", -5.0, 600.0, 0.0)], "length", "must be > 0"),
    ([("transition", 50.0, math.inf, 0.05)], "cant", "no outer rail"),
    ([("curve", 50.0, 600.0, 0.3)], "cant", "allowed"),
    ([{"type": "curve", "length": 50.0, "radius": -600.0, "hand": "left"}], "hand", "contradicts"),
    ([{"type": "curve", "length": 50.0, "radius": 600.0, "superelevation": 0.1}], "superelevation", "unknown"),
    ([{"type": "spiral", "length": 50.0}], "type", "allowed"),
    ([("tangent", 10.0, 500.0)], None, "write"),
])
def test_bad_segments_name_the_key(segments, key, text):
    with pytest.raises(LayoutError, match=text) as err:
        TrackLayout(segments)
    assert err.value.key == key and err.value.index == 0


# -- measured track CSV ----------------------------------------------------------------------

def test_measured_csv_round_trip(tmp_path):
    irr = Irregularities(120.0, "FRA-5", seed=5)
    path = tmp_path / "track.csv"
    irr.to_csv(path, s0=-10.0, s1=110.0, step=0.05, unit="mm")
    back = MeasuredIrregularities.from_csv(path)
    assert back.span == pytest.approx((-10.0, 110.0))
    s = np.linspace(-5.0, 105.0, 777)
    for name, values in irr.rails(s).items():
        assert np.allclose(back.rails(s)[name], values, atol=1e-8), name
    track_a, track_b = Track(TrackLayout([("tangent", 200.0)]), irr), Track(TrackLayout([("tangent", 200.0)]), back)
    a, b = track_a.inputs(40.0, X_W, 20.0), track_b.inputs(40.0, X_W, 20.0)
    assert np.allclose(a.values[:24], b.values[:24], atol=1e-8)
    assert np.allclose(a.values[24:], b.values[24:], rtol=0.02, atol=2e-3 * np.abs(a.values[24:]).max())


def test_measured_csv_with_comments_any_column_order_and_metres(tmp_path):
    path = tmp_path / "m.csv"
    path.write_text("# a comment\n\nlateral_right,s,vertical_left,Vertical_Right [m],gauge,lateral_left [m]\n"
                    "0.001,0,0.002,0.003,n/a,0.004\n0.001,1,0.002,0.003,,0.004\n0.003,2,0.004,0.005,1,0.006\n")
    m = MeasuredIrregularities.from_csv(path)
    r = m.rails([0.5, 1.5])
    assert r["vertical_right"] == pytest.approx([0.003, 0.004]) and r["lateral_right"] == pytest.approx([0.001, 0.002])


@pytest.mark.parametrize("text, match", [
    ("s,vertical_left,vertical_right,lateral_left\n0,0,0,0\n1,0,0,0\n", r"missing column\(s\) \['lateral_right'\]"),
    ("s,vertical_left,vertical_right,lateral_left,lateral_right\n0,0,0,0,0\n1,0,x,0,0\n",
     "line 3, column vertical_right: 'x' is not a number"),
    ("s,vertical_left,vertical_right,lateral_left,lateral_right\n0,0,0,0,0\n0,0,0,0,0\n", "increase strictly"),
    ("s,vertical_left,vertical_right,lateral_left,lateral_right\n0,0,0,0,0\n1,12,0,0,0\n",
     r"line 3, column vertical_left: 12 m is beyond .*\[mm\]"),
    ("s,vertical_left [in],vertical_right,lateral_left,lateral_right\n0,0,0,0,0\n", r"unit \[in\]"),
    ("s,vertical_left,vertical_right,lateral_left,lateral_right\n0,0,0,0,0\n1,0,0,0\n", "4 values for 5 columns"),
    ("s,vertical_left,vertical_right,lateral_left,lateral_right\n0,0,0,0,0\n", "at least 2 rows"),
    ("s,vertical_left,vertical_right,lateral_left,lateral_right\n0,0,0,0,0\n1,nan,0,0,0\n", "not finite"),
    ("# only a comment\n", "no header"),
])
def test_bad_measured_csv_errors(tmp_path, text, match):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(MeasuredTrackError, match=match):
        MeasuredIrregularities.from_csv(path)


def test_missing_measured_csv(tmp_path):
    with pytest.raises(MeasuredTrackError, match="cannot read"):
        MeasuredIrregularities.from_csv(tmp_path / "nope.csv")


def test_fmu_inputs_order_matches_the_names():
    lay = TrackLayout([("curve", 100.0, 400.0, 0.1)])
    irr = Irregularities(100.0, "FRA-6", seed=1)
    u = Track(lay, irr).fmu_inputs(20.0, X_W)
    named = dict(zip(FMU_INPUT_NAMES, u))
    rails = irr.rails(20.0 + X_W)
    assert named["track.curvature[3]"] == pytest.approx(1 / 400)
    assert named["track.superelevation[2]"] == pytest.approx(0.1)
    assert named["track.eta_v[4].right"] == pytest.approx(rails["vertical_right"][3], abs=1e-9)
    assert named["track.eta_h[1].left"] == pytest.approx(rails["lateral_left"][0], abs=1e-9)


def test_fmu_inputs_of_a_whole_run_equal_those_position_by_position():
    # a run's inputs come from one vectorised call; each row must be the single-position value
    track = Track(TrackLayout([("tangent", 20.0), ("transition", 30.0, 400.0, 0.1), ("curve", 60.0, 400.0, 0.1)]),
                  Irregularities(120.0, "FRA-6", seed=3))
    s = 7.0 + 22.2 * np.arange(0.0, 3.0, 1e-2)
    table = track.fmu_inputs(s, X_W)
    assert table.shape == (len(s), 24)
    np.testing.assert_array_equal(table, [track.fmu_inputs(x, X_W) for x in s])
    np.testing.assert_array_equal(table[:, 8:], [track.inputs(x, X_W, 0.0).values[8:24] for x in s])



def test_run_in_fades_the_irregularities_in_with_consistent_rates():
    """Run-in (s0, L): zero irregularity behind s0 (a run starts on perfect track), the full
    profile beyond s0 + L, and in between the rates are d(w eta)/dt: they match a central
    difference of the faded values as closely as the unfaded rates match theirs."""
    lay = TrackLayout([("tangent", 200.0)])
    irr = Irregularities(200.0, "ORE-B176-low", seed=2)
    s0, length, v, ds = 5.785, 20.0, 22.0, 1e-3
    faded, plain = Track(lay, irr, run_in=(s0, length)), Track(lay, irr)
    assert not np.any(faded.inputs(s0 - X_W.max(), X_W, v).values[8:])       # leading wheelset at s0
    far = s0 + length + 1.0 - X_W.min()
    np.testing.assert_array_equal(faded.inputs(far, X_W, v).values, plain.inputs(far, X_W, v).values)

    def rate_error(track):
        errs = []
        for s in np.linspace(s0 + 1.0, s0 + length - 1.0, 25):
            lo, mid, hi = (track.inputs(s + d - X_W.max(), X_W, v).values for d in (-ds, 0.0, ds))
            fd = (hi[8:24] - lo[8:24]) / (2 * ds) * v
            errs.append(np.max(np.abs(fd - mid[24:40])) / np.max(np.abs(mid[24:40])))
        return max(errs)

    baseline = rate_error(plain)          # table slopes against linear interpolation of the table
    assert baseline < 5e-2
    assert rate_error(faded) < 2 * baseline + 1e-3


@pytest.mark.parametrize("irregular, run_in", [(False, None), (True, None), (True, (10.0, 20.0))])
def test_scalar_fmu_inputs_equal_the_vectorised_ones(irregular, run_in):
    """fmu_inputs_at (TrackLayout.fmu's evaluation, one position per call) is the same
    arithmetic as fmu_inputs in scalar floats: equal bit for bit over a run from before the
    layout's start to past its end, through the steps at joints (a curve right after a tangent),
    the clothoid, the run-in and the ends of the irregularity table (tolerance stated: 1e-15
    of each input's peak, for a libm cos that rounds apart from numpy's)."""
    layout = TrackLayout([("tangent", 20.0), ("curve", 15.0, -500.0, 0.05), ("transition", 30.0, 400.0, 0.1),
                          ("curve", 60.0, 400.0, 0.1)], start=-30.0)
    track = Track(layout, Irregularities(140.0, "FRA-6", seed=3) if irregular else None, run_in)
    s = np.linspace(-40.0, 160.0, 4001)
    want = track.fmu_inputs(s, X_W)
    got = np.array([track.fmu_inputs_at(x, X_W) for x in s])
    peak = np.abs(want).max(axis=0)
    assert np.all(np.abs(got - want) <= 1e-15 * peak)
    assert np.count_nonzero(peak) == (24 if irregular else 8)
