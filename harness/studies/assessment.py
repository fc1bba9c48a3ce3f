"""Assessment of a run against the running-safety norms and the cargo securing (docs/assessment.md).

    criteria = assess(result, scenario)            # list of criterion dicts
    verdict = overall(criteria)                    # {"verdict": "pass"|"fail", "limiting": ...}

Every criterion is a dict: id, group (1520 / EN 14363 / securing), what, source (document and
clause), processing (filter, window, percentile), value, limit, sense ("<=" or ">="), unit,
utilisation (value/limit, or limit/value for a lower bound: > 1 fails), where and when (the
signal, time, track position), passed (None when the run gives nothing to assess, e.g. Y/Q in
curves on a tangent). The processing primitives are module functions so that tests can check
each against a hand-computed signal.
"""
from __future__ import annotations

import math

import numpy as np

from ..run.limits import AXLE_LOAD_HEAVY, AXLE_LOAD_MAX, G, Limits
from ..run.processing import FILTER_HZ, bandpass, derailment_coefficient, flange_ward, lowpass, nadal_factor
from ..run.scenario_file import steady_window

WHEELS = [(w, j) for w in range(1, 5) for j in ("left", "right")]

# -- processing (the limits, with their sources, are in harness/run/limits.py and docs/assessment.md;
# the filters and the derailment coefficient, which a run's summary shares, in harness/run/processing.py)
SLIDE_M, SLIDE_STEP_M = 2.0, 0.5     # EN 14363 sliding mean of ΣY and Y/Q
RMS_M, RMS_STEP_M = 100.0, 10.0      # EN 14363 instability: sliding rms of ΣY
P_HIGH = 99.85                   # EN 14363 percentile of the maximum values
DESIGN_LATERAL = (0.33, 0.44)    # loading rules: lateral force a_p = 0.33 + 0.44 l_c/l_w (t-force per t)
# one-third-octave bands of the ride index, base 10 (IEC 61260-1: centres 10^(n/10) Hz, edges a
# factor 10^(±1/20) from the centre): the 20 bands with centres 0.50 .. 39.8 Hz
RIDE_BANDS = 10.0 ** (np.arange(-3, 17) / 10.0)
RIDE_BAND_EDGE = 10.0 ** (1.0 / 20.0)


# -- processing primitives ------------------------------------------------------------------------

def sliding(s, x, length: float, step: float, rms: bool = False):
    """Sliding mean (or rms) of x over windows of `length` m of the distance s, centres every
    `step` m: (centres, values). Integrates x (or x²) over distance by the trapezoid rule, so an
    uneven sampling in s is handled."""
    s, x = np.asarray(s, float), np.asarray(x, float)
    y = x * x if rms else x
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(s))])
    if s[-1] - s[0] < length:
        return np.array([]), np.array([])
    centres = np.arange(s[0] + length / 2, s[-1] - length / 2 + 1e-9, step)
    val = (np.interp(centres + length / 2, s, cum) - np.interp(centres - length / 2, s, cum)) / length
    return centres, np.sqrt(np.maximum(val, 0.0)) if rms else val


def two_sided_max(x, p: float = P_HIGH):
    """The larger magnitude of the p and (100 − p) percentiles (EN 14363's F2/F1 values) and
    the index of the sample closest to it."""
    x = np.asarray(x, float)
    hi, lo = np.percentile(x, p), np.percentile(x, 100.0 - p)
    v = hi if abs(hi) >= abs(lo) else lo
    return abs(float(v)), int(np.argmin(np.abs(x - v)))


def upper_percentile(x, p: float = P_HIGH):
    """The p percentile of x (EN 14363's F2 value of a one-sided quantity, e.g. the flange-ward
    Y/Q) and the index of the sample closest to it."""
    x = np.asarray(x, float)
    v = float(np.percentile(x, p))
    return v, int(np.argmin(np.abs(x - v)))


def dominant_frequency(x, dt: float, f_lo: float = 0.5, f_hi: float = 10.0) -> float:
    """Frequency (Hz) of the largest peak of the amplitude spectrum of x between f_lo and f_hi."""
    x = np.asarray(x, float) - np.mean(x)
    f = np.fft.rfftfreq(len(x), dt)
    a = np.abs(np.fft.rfft(x * np.hanning(len(x))))
    band = (f >= f_lo) & (f <= f_hi)
    return float(f[band][np.argmax(a[band])]) if band.any() else math.nan


def sperling_weight(f, direction: str):
    """Sperling's frequency weighting F(f): vertical 0.325 f² (0.5–5.9 Hz), 400/f² (5.9–20 Hz),
    1 above; lateral 0.8 f² (0.5–5.4 Hz), 650/f² (5.4–26 Hz), 1 above; 0 below 0.5 Hz."""
    f = np.asarray(f, float)
    a, f1, b, f2 = (0.325, 5.9, 400.0, 20.0) if direction == "vertical" else (0.8, 5.4, 650.0, 26.0)
    return np.where(f < 0.5, 0.0, np.where(f <= f1, a * f * f, np.where(f <= f2, b / np.maximum(f, 1e-9) ** 2, 1.0)))


def band_amplitudes(x, dt: float, centres=RIDE_BANDS):
    """Amplitude of the harmonic of the same rms as x in each one-third-octave band around
    `centres` (Hz, edges a factor RIDE_BAND_EDGE from the centre): √2 × the rms of x in the band,
    its mean square summed over the FFT lines in the band (Parseval); mean removed; units of x.
    For a stationary signal the band's rms does not depend on the record length, an FFT line's
    amplitude falls as 1/√length."""
    a = np.asarray(x, float) - np.mean(x)
    n = len(a)
    f = np.fft.rfftfreq(n, dt)
    ms = 2.0 * np.abs(np.fft.rfft(a)) ** 2 / n ** 2        # mean square of each one-sided line
    ms[0] = 0.0
    if n % 2 == 0:
        ms[-1] /= 2.0                                         # the Nyquist line has no mirror
    cum = np.concatenate([[0.0], np.cumsum(ms)])
    centres = np.asarray(centres, float)
    lo, hi = np.searchsorted(f, centres / RIDE_BAND_EDGE), np.searchsorted(f, centres * RIDE_BAND_EDGE)
    return np.sqrt(2.0 * (cum[hi] - cum[lo]))


def sperling(acc, dt: float, direction: str) -> float:
    """Sperling's ride index W = (Σ W_k¹⁰)^0.1 over the one-third-octave bands k of RIDE_BANDS
    below the Nyquist frequency, W_k = 0.896 (b_k³ F(f_k)/f_k)^0.1 with b_k the band amplitude
    (band_amplitudes, cm/s²) and f_k its centre (Hz): the whole record, but a value that does
    not fall with its length."""
    if len(acc) < 4:
        return math.nan
    c = RIDE_BANDS[RIDE_BANDS * RIDE_BAND_EDGE <= 0.5 / dt]
    b = band_amplitudes(acc, dt, c) * 100.0                   # cm/s²
    return float(np.sum(0.896 ** 10 * b ** 3 * sperling_weight(c, direction) / c) ** 0.1)


# -- the run's signals ----------------------------------------------------------------------------

class Signals:
    """A run's outputs with what the criteria need: sampling step, the track position of the
    wagon centre, the static values (first sample: the equilibrium the run starts from)."""

    def __init__(self, result, scenario):
        self.t = np.asarray(result.time, float)
        self.out = result.outputs
        self.dt = float(np.median(np.diff(self.t))) if len(self.t) > 1 else math.nan
        self.start = scenario.start
        self.s = scenario.start + np.asarray(self.out["position.s"], float)
        self.scenario = scenario
        self.error = result.error
        self._filtered = {}

    def __getitem__(self, name):
        return np.asarray(self.out[name], float)

    def filtered(self, name):
        """The signal low-passed at FILTER_HZ, filtered once per signal (read-only: the
        criteria share it)."""
        if name not in self._filtered:
            y = lowpass(self[name], self.dt)
            y.setflags(write=False)
            self._filtered[name] = y
        return self._filtered[name]

    def at(self, k: int, signal: str) -> dict:
        return {"signal": signal, "time_s": float(self.t[k]), "track_s_m": float(self.s[k])}

    def static(self, name) -> float:
        return float(self[name][0])

    def axle_loads(self) -> list[float]:
        """Static axle load 2Q0 of wheelsets 1..4, N."""
        return [self.static(f"wheel.Q[{w}].left") + self.static(f"wheel.Q[{w}].right") for w in range(1, 5)]

    def curve_mask(self):
        """Samples on the steady part of the last circular curve (steady_window), or None."""
        win = steady_window(self.scenario, settle=20.0)
        if win is None:
            return None
        m = (self.s >= win[0]) & (self.s <= win[1])
        return m if m.sum() > 10 else None


def _crit(cid, group, what, source, processing, value, limit, sense, unit, where, note=None, overridden=()):
    """A criterion dict (module docstring); `overridden`: the limits (names of harness/run/limits.py)
    it uses that the user overrode."""
    if value is None or not math.isfinite(value):
        util, passed = None, None
    else:
        util = (value / limit) if sense == "<=" else (limit / value if value > 0 else math.inf)
        passed = bool(util <= 1.0)
    c = {"id": cid, "group": group, "what": what, "source": source, "processing": processing,
         "value": value, "limit": limit, "sense": sense, "unit": unit, "utilisation": util,
         "where": where, "passed": passed, "overridden": sorted(overridden)}
    if note:
        c["note"] = note
    return c


def _max_over(sig: Signals, names, transform=None):
    """(max |x| over the low-passed signals, where): transform maps (name, filtered) -> values."""
    best, where = -math.inf, None
    for name in names:
        x = sig.filtered(name)
        y = np.abs(transform(name, x) if transform else x)
        k = int(np.argmax(y))
        if y[k] > best:
            best, where = float(y[k]), sig.at(k, name)
    return best, where


def _used(lim: Limits, *names) -> list[str]:
    return [n for n in names if n in lim.overridden]


# -- criteria ------------------------------------------------------------------------------------

def criteria_1520(sig: Signals, lim: Limits) -> list[dict]:
    g1520 = "1520 mm"
    out = []
    # derailment stability coefficient K = (tan β − μ)/(1 + μ tan β) · Q/Y_f of flanging wheels
    nadal = nadal_factor()
    kmin, where = math.inf, None
    for w, j in WHEELS:
        K = derailment_coefficient(sig.filtered(f"wheel.Q[{w}].{j}"), sig.filtered(f"wheel.Y[{w}].{j}"), j, nadal)
        k = int(np.argmin(K))
        if K[k] < kmin:
            kmin, where = float(K[k]), sig.at(k, f"wheel[{w}].{j}")
    out.append(_crit("1520.derailment", g1520, "derailment stability coefficient K (flanging wheels)",
                     lim.source("k_min", "GOST 33211-2014, sect. 4 (limit) and 5.1.6 (μ = 0.30 on the flange); "
                                "β = 60°"),
                     f"Y, Q low-pass {FILTER_HZ:g} Hz; K per sample for Y toward the flange; minimum",
                     kmin if math.isfinite(kmin) else None, lim["k_min"], ">=", "1", where,
                     None if math.isfinite(kmin) else "no wheel pressed a flange", _used(lim, "k_min")))
    # vertical dynamics coefficient of the body on its suspension: the dynamic part of the spring
    # force over the static, = the body's vertical acceleration over the pivot / g
    v, where = _max_over(sig, [f"body.az_bogie[{i}]" for i in (1, 2)], lambda n, x: (x - sig.static(n)) / G)
    out.append(_crit("1520.kdv_body", g1520, "vertical dynamics coefficient, body suspension (K_dv)",
                     lim.source("kdv_body", "GOST 33211-2014, sect. 4"), f"body vertical acceleration over each "
                     f"pivot, low-pass {FILTER_HZ:g} Hz, minus its static value, / g; maximum", v, lim["kdv_body"],
                     "<=", "1", where, overridden=_used(lim, "kdv_body")))
    # unsprung side frames: load of a side frame = its two wheels' Q
    best, where = -math.inf, None
    for i in (1, 2):
        for j in ("left", "right"):
            P = sig.filtered(f"wheel.Q[{2 * i - 1}].{j}") + sig.filtered(f"wheel.Q[{2 * i}].{j}")
            p0 = P[0]
            x = np.abs(P - p0) / p0
            k = int(np.argmax(x))
            if x[k] > best:
                best, where = float(x[k]), sig.at(k, f"side frame [{i}].{j}")
    out.append(_crit("1520.kdv_frame", g1520, "vertical dynamics coefficient, unsprung side frames (K_dv)",
                     lim.source("kdv_frame", "GOST 33211-2014, sect. 4"), f"side-frame load Q(w1) + Q(w2) per side, "
                     f"low-pass {FILTER_HZ:g} Hz, |P − P_st|/P_st; maximum", best, lim["kdv_frame"], "<=", "1", where,
                     overridden=_used(lim, "kdv_frame")))
    # lateral (horizontal) dynamics coefficient: frame force / static axle load
    p_st = sig.axle_loads()
    v, where = _max_over(sig, [f"wheelset.frame_force[{w}]" for w in range(1, 5)],
                         lambda n, x: x / p_st[int(n[-2]) - 1])
    out.append(_crit("1520.kdg", g1520, "lateral dynamics coefficient K_dg = H_r / P_st",
                     lim.source("kdg", "GOST 33211-2014, sect. 4"), f"frame force H_r of each wheelset, low-pass "
                     f"{FILTER_HZ:g} Hz, / its static axle load; maximum", v, lim["kdg"], "<=", "1", where,
                     overridden=_used(lim, "kdg")))
    # frame force against the track-shift limit of its own wheelset's static axle load
    def frame_force(w):
        x = np.abs(sig.filtered(f"wheelset.frame_force[{w}]"))
        k = int(np.argmax(x))
        return float(x[k]), sig.s[k]

    v, limit, where = _per_axle_max(sig, lim, frame_force, "frame force")
    out.append(_crit("1520.frame_force", g1520, "frame force H_r against the track-shift limit α(10 + P_st/3) kN",
                     lim.source("alpha_freight", "GOST 33211-2014, sect. 4 (frame force); limit in the form of "
                                "Prud'homme's track-shift criterion with EN 14363's α"),
                     f"frame force, low-pass {FILTER_HZ:g} Hz; maximum; the limit of each wheelset from its own "
                     f"static axle load P_st ({_axle_text(p_st)}); the wheelset of the highest utilisation",
                     v, limit, "<=", "N", where, overridden=_used(lim, "alpha_freight")))
    for direction, key in (("vertical", "az"), ("lateral", "ay")):
        best, where = -math.inf, None
        for i in (1, 2):
            name = f"body.{key}_bogie[{i}]"
            w_idx = sperling(sig[name], sig.dt, direction)
            if w_idx > best:
                best, where = w_idx, {"signal": name, "time_s": None, "track_s_m": None}
        out.append(_crit(f"1520.ride_{key[1]}", g1520, f"ride index W (Sperling), {direction}, over the pivots",
                         lim.source("ride_index", "GOST 33211-2014, sect. 4 (limit); Sperling's index as in "
                                    "GOST 33788-2016 (unconfirmed: band method chosen, docs/assessment.md)"),
                         f"{direction} body acceleration over each pivot, whole run, mean removed; band amplitudes "
                         f"(√2 × rms) in the one-third-octave bands 0.5–40 Hz, Sperling weighting at the band "
                         f"centres; larger of the two pivots", best, lim["ride_index"], "<=", "1", where,
                         overridden=_used(lim, "ride_index")))
    best, where = -math.inf, None
    for i in (1, 2):
        for j in ("left", "right"):
            P = sig.filtered(f"wheel.Q[{2 * i - 1}].{j}") + sig.filtered(f"wheel.Q[{2 * i}].{j}")
            x = (P[0] - P) / P[0]
            k = int(np.argmax(x))
            if x[k] > best:
                best, where = float(x[k]), sig.at(k, f"bogie {i} {j} side")
    out.append(_crit("1520.overturning", g1520, "stability against overturning: unloading of a bogie side",
                     lim.source("overturning", "GOST 33211-2014, sect. 4 (overturning stability coefficient)"),
                     f"vertical force of a bogie side (2 wheels), low-pass {FILTER_HZ:g} Hz, (P_st − P)/P_st; maximum",
                     best, lim["overturning"], "<=", "1", where, overridden=_used(lim, "overturning")))
    v, where = _max_over(sig, ["body.az"], lambda n, x: x - sig.static(n))
    out.append(_crit("1520.acc_z", g1520, "body vertical acceleration (centre of mass)",
                     lim.source("acc_z", "GOST 33211-2014, sect. 4"),
                     f"body.az − static, low-pass {FILTER_HZ:g} Hz; maximum", v, lim["acc_z"], "<=", "m/s2", where,
                     overridden=_used(lim, "acc_z")))
    v, where = _max_over(sig, ["body.ay"])
    out.append(_crit("1520.acc_y", g1520, "body lateral acceleration (centre of mass)",
                     lim.source("acc_y", "GOST 33211-2014, sect. 4"),
                     f"body.ay, low-pass {FILTER_HZ:g} Hz; maximum", v, lim["acc_y"], "<=", "m/s2", where,
                     overridden=_used(lim, "acc_y")))
    return out


def sum_y_limit(axle_load_n: float, alpha: float) -> float:
    """Prud'homme's track-shift limit ΣY_max,lim = α(10 + 2Q0/3) kN, 2Q0 the static axle load in
    kN (N in, N out)."""
    return alpha * (10e3 + axle_load_n / 3.0)


def q_qst_limit(axle_loads_n, lim: Limits) -> tuple[float, str]:
    """EN 14363's Q_qst,lim for the vehicle's largest static axle load 2Q0 (N) and the class it
    falls in: q_qst up to 225 kN, q_qst_heavy above (the freight vehicles of 225–250 kN)."""
    a = max(axle_loads_n)
    if a <= AXLE_LOAD_HEAVY:
        return lim["q_qst"], f"largest static axle load 2Q0 = {a / 1e3:.1f} kN <= {AXLE_LOAD_HEAVY / 1e3:g} kN"
    beyond = "" if a <= AXLE_LOAD_MAX else f"; above {AXLE_LOAD_MAX / 1e3:g} kN, beyond the standard's freight vehicles"
    return lim["q_qst_heavy"], (f"largest static axle load 2Q0 = {a / 1e3:.1f} kN > {AXLE_LOAD_HEAVY / 1e3:g} kN: "
                                f"the limit of freight vehicles of 225–250 kN{beyond}")


def _axle_text(p_st) -> str:
    return "2Q0 = " + " / ".join(f"{p / 1e3:.1f}" for p in p_st) + " kN"


def _per_axle_max(sig: Signals, lim: Limits, measure, label: str):
    """(value, its limit, where) of the wheelset of the highest utilisation value/limit, each
    against the track-shift limit of its own static axle load. `measure(w)` -> (value, track
    position) of wheelset w, or None when the run gives none."""
    p_st = sig.axle_loads()
    best = None
    for w in range(1, 5):
        m = measure(w)
        if m is None:
            continue
        limit = sum_y_limit(p_st[w - 1], lim["alpha_freight"])
        if best is None or m[0] / limit > best[0] / best[1]:
            best = (m[0], limit, sig.at(int(np.argmin(np.abs(sig.s - m[1]))), f"wheelset [{w}] {label}"))
    return best or (None, sum_y_limit(max(p_st), lim["alpha_freight"]), None)


def _windowed(sig: Signals, x, length, step, extreme, rms=False):
    """(extreme of the sliding mean or rms of x over windows of `length` m, its window's centre),
    or None when the run is shorter than a window."""
    c, m = sliding(sig.s, x, length, step, rms=rms)
    if len(m) == 0:
        return None
    v, k = extreme(m)
    return v, c[k]


def criteria_en(sig: Signals, lim: Limits) -> list[dict]:
    ge = "EN 14363"
    out = []
    p_st = sig.axle_loads()
    axles = _axle_text(p_st)
    v, limit, where = _per_axle_max(
        sig, lim, lambda w: _windowed(sig, sig.filtered(f"wheel.Y[{w}].left") + sig.filtered(f"wheel.Y[{w}].right"),
                                      SLIDE_M, SLIDE_STEP_M, two_sided_max), "ΣY")
    out.append(_crit("en.sum_y", ge, "track-shift force (ΣY)_2m against Prud'homme's limit",
                     lim.source("alpha_freight", "EN 14363:2016 (limit values) (limit α(10 + 2Q0/3) kN, α = 0.85 "
                                "for freight wagons)"),
                     f"ΣY per wheelset low-pass {FILTER_HZ:g} Hz, sliding mean {SLIDE_M:g} m every {SLIDE_STEP_M:g} m, "
                     f"{P_HIGH:g} % / {100 - P_HIGH:.2f} % percentiles; each wheelset against the limit of its own "
                     f"static axle load ({axles}); the wheelset of the highest utilisation",
                     v, limit, "<=", "N", where, overridden=_used(lim, "alpha_freight")))
    mask = sig.curve_mask()
    s = sig.s
    best, where, yqst, wq, qqst, wqq = -math.inf, None, -math.inf, None, -math.inf, None
    if mask is not None:
        span = [float(s[mask][0]), float(s[mask][-1])]
        for w, j in WHEELS:
            Y, Q = sig.filtered(f"wheel.Y[{w}].{j}"), sig.filtered(f"wheel.Q[{w}].{j}")
            c, m = sliding(s[mask], flange_ward(Y, j)[mask] / np.maximum(Q[mask], 1.0), SLIDE_M, SLIDE_STEP_M)
            if len(m):
                v, k = upper_percentile(m)
                if v > best:
                    best, where = v, sig.at(int(np.argmin(np.abs(s - c[k]))), f"wheel[{w}].{j}")
            med = float(np.median(flange_ward(Y, j)[mask]))
            if med > yqst:
                yqst, wq = med, {"signal": f"wheel.Y[{w}].{j}", "time_s": None, "track_s_m": span}
            med = float(np.median(Q[mask]))
            if med > qqst:
                qqst, wqq = med, {"signal": f"wheel.Q[{w}].{j}", "time_s": None, "track_s_m": span}
    note = None if mask is not None else "no circular curve in the run"
    yq_note = note if note or best > 0 else "no wheel pressed toward its flange"
    out.append(_crit("en.yq", ge, "(Y/Q)_2m in curves, toward the flange",
                     lim.source("yq", "EN 14363:2016 (limit values) (limit 0.8 for R ≥ 250 m)"),
                     f"Y toward the wheel's flange / Q, low-pass {FILTER_HZ:g} Hz, sliding mean {SLIDE_M:g} m, "
                     f"{P_HIGH:g} % percentile (one-sided: a wheel pushed away from its flange does not count), over "
                     "the steady curve; largest wheel", max(best, 0.0) if math.isfinite(best) else None,
                     lim["yq"], "<=", "1", where, yq_note, _used(lim, "yq")))
    out.append(_crit("en.y_qst", ge, "quasi-static guiding force Y_qst in curves",
                     lim.source("y_qst", "EN 14363:2016 (limit values) (Y_qst,lim = 60 kN)"),
                     f"Y toward the wheel's flange, low-pass {FILTER_HZ:g} Hz, median (50 % percentile) over the "
                     "steady curve; largest wheel (the guiding one)", max(yqst, 0.0) if math.isfinite(yqst) else None,
                     lim["y_qst"], "<=", "N", wq, note, _used(lim, "y_qst")))
    q_lim, q_class = q_qst_limit(p_st, lim)
    q_name = "q_qst" if max(p_st) <= AXLE_LOAD_HEAVY else "q_qst_heavy"
    out.append(_crit("en.q_qst", ge, "quasi-static vertical wheel force Q_qst in curves",
                     lim.source(q_name, "EN 14363:2016 (limit values) (Q_qst,lim = 145 kN; 155 kN for static axle "
                                "loads 225–250 kN, formerly EN 15687:2010; values unconfirmed, docs/assessment.md)"),
                     f"Q low-pass {FILTER_HZ:g} Hz, median (50 % percentile) over the steady curve; largest wheel; "
                     f"{q_class}", qqst if math.isfinite(qqst) else None, q_lim, "<=", "N", wqq, note,
                     _used(lim, q_name)))
    best, where = -math.inf, None
    q0 = max(sig.static(f"wheel.Q[{w}].{j}") for w, j in WHEELS)
    for w, j in WHEELS:
        v, k = two_sided_max(sig.filtered(f"wheel.Q[{w}].{j}"))
        if v > best:
            best, where = v, sig.at(k, f"wheel.Q[{w}].{j}")
    out.append(_crit("en.q_max", ge, "maximum vertical wheel force Q_max",
                     lim.source("q_max_add", "EN 14363:2016 (limit values) (Q_max,lim = 90 kN + Q0)"),
                     f"Q low-pass {FILTER_HZ:g} Hz, {P_HIGH:g} % percentile; Q0 = {q0 / 1e3:.1f} kN (largest static "
                     "wheel force)", best, lim["q_max_add"] + q0, "<=", "N", where, overridden=_used(lim, "q_max_add")))
    # instability: sliding rms of ΣY over 100 m, band-pass f0 ± 2 Hz, against half the limit
    f0s = []

    def instability(w):
        if sig.s[-1] - sig.s[0] < RMS_M:
            return None
        sy = sig[f"wheel.Y[{w}].left"] + sig[f"wheel.Y[{w}].right"]
        f0 = dominant_frequency(sy, sig.dt)
        f0s.append(f0)
        return _windowed(sig, bandpass(sy, sig.dt, max(0.2, f0 - 2.0), f0 + 2.0), RMS_M, RMS_STEP_M,
                         lambda r: (float(np.max(r)), int(np.argmax(r))), rms=True)

    v, limit, where = _per_axle_max(sig, lim, instability, "ΣY rms")
    out.append(_crit("en.instability", ge, "running instability: rms of ΣY over 100 m",
                     lim.source("alpha_freight", "EN 14363:2016 (limit values) (limit ΣY_max,lim / 2)"),
                     f"ΣY per wheelset band-pass f0 ± 2 Hz (f0 = peak of its spectrum in 0.5–10 Hz: "
                     f"{', '.join(f'{f:.2f}' for f in f0s) or '—'} Hz), sliding rms over {RMS_M:g} m every "
                     f"{RMS_STEP_M:g} m; each wheelset against half the ΣY limit of its own static axle load "
                     f"({axles}); the wheelset of the highest utilisation", v, limit / 2, "<=", "N", where,
                     None if f0s else f"run shorter than {RMS_M:g} m", _used(lim, "alpha_freight")))
    return out


def design_lateral_force(params) -> float:
    """Loading rules' lateral design force on the cargo, N: a_p m_g g with
    a_p = 0.33 + 0.44 l_c/l_w (t-force per t), l_c = |A_x| from the wagon centre, l_w = 2ℓ."""
    a, b = DESIGN_LATERAL
    return (a + b * abs(params["cargo.shift_x"]) / (2 * params["wagon.half_base"])) * params["cargo.mass"] * G


def criteria_securing(sig: Signals, allowable: float | None, lim: Limits) -> list[dict]:
    design = design_lateral_force(sig.scenario.parameters)
    share = design / 4.0
    limit = allowable if allowable is not None else share
    src = ("allowable force given (securing_allowable of the scenario's [assessment] or of the limits)"
           if allowable is not None else "no allowable force given: the loading rules' design share F_p/4")
    out = []
    for n in range(1, 5):
        name = f"cargo.force[{n}]"
        v, where = _max_over(sig, [name])
        out.append(_crit(f"securing.{n}", "cargo securing", f"largest force in securing element {n}",
                         "Technical conditions of cargo placement and securing (1520 mm), ch. 1, lateral design "
                         f"force F_p = {design / 1e3:.1f} kN (share per element {share / 1e3:.1f} kN); limit: {src}",
                         f"{name} low-pass {FILTER_HZ:g} Hz; maximum |S|", v, limit, "<=", "N", where,
                         overridden=_used(lim, "securing_allowable")))
    return out


def assess(result, scenario, *, securing_allowable: float | None = None, limits: dict | None = None) -> list[dict]:
    """All criteria for one run (securing_allowable, N, overrides the scenario's; `limits`, name ->
    value of harness/run/limits.py, the scenario's [assessment.limits]). A run that stopped
    (derailment, divergence) also fails the criterion `run.completed`."""
    sig = Signals(result, scenario)
    lim = Limits(scenario.assessment.get("limits") if limits is None else limits)
    if securing_allowable is None:
        securing_allowable = lim["securing_allowable"] if "securing_allowable" in lim.overridden else \
            scenario.assessment.get("securing_allowable")
    stopped = result.error is not None
    crit = [{"id": "run.completed", "group": "run", "what": "the run completed (no derailment or divergence)",
             "source": "—", "processing": "status of the run", "value": float(stopped), "limit": 0.0,
             "sense": "<=", "unit": "1", "utilisation": math.inf if stopped else 0.0, "passed": not stopped,
             "where": {"signal": result.error, "time_s": float(sig.t[-1]) if len(sig.t) else None,
                       "track_s_m": float(sig.s[-1]) if len(sig.s) else None}, "overridden": []}]
    if len(sig.t) < 10:
        return crit
    return crit + criteria_1520(sig, lim) + criteria_en(sig, lim) + criteria_securing(sig, securing_allowable, lim)


def overall(criteria: list[dict]) -> dict:
    """Verdict (pass when every applicable criterion passes), the limiting criterion (the one of
    the highest utilisation) and the criteria whose limit the user overrode."""
    applicable = [c for c in criteria if c["passed"] is not None]
    worst = max(applicable, key=lambda c: c["utilisation"], default=None)
    return {"verdict": "pass" if all(c["passed"] for c in applicable) else "fail",
            "limiting": None if worst is None else worst["id"],
            "utilisation": None if worst is None else worst["utilisation"],
            "failed": [c["id"] for c in applicable if not c["passed"]],
            "overridden": [c["id"] for c in criteria if c.get("overridden")]}


def hunting_criterion(speed: float, cs) -> dict:
    """stability.hunting at `speed` (m/s) from the tangent-track critical speed `cs`
    (studies/stability.py, CriticalSpeed, bracketed on a grid of speeds, the lowest of the
    kick, ramp-down and irregular-stretch methods): passes where the motion decays. Utilisation = speed / critical speed (the bracket's midpoint; inf
    when the motion decays at none of the grid's speeds); None when it decays over the whole
    grid (the critical speed lies above it: nothing to rank) or the speed lies in the bracket."""
    hunts = cs.hunts(speed)
    util = None if hunts is None or cs.speed is None else (math.inf if cs.below_range else speed / cs.speed)
    return {"id": "stability.hunting", "group": "stability",
            "what": "running stability: the motion on tangent track decays (after a kick, as a limit cycle is "
                    "ramped down, after an irregular stretch)",
            "source": "time-domain nonlinear critical speed (Polach 2006; docs/stability.md); EN 14363:2016 "
                      "running stability asks for a stable run at the test speeds",
            "processing": "constant-speed runs after a 5 mm kick of the wheelsets, stepped down from a limit cycle, "
                          "and after 500 m of ORE B176 low; amplitude of the wheelsets' lateral motion over two "
                          "kinematic periods, decay rate over the second half (harness/studies/stability.py), "
                          "bisected on the grid's speeds, the lowest of the three",
            "value": speed * 3.6, "limit": None if cs.speed is None else cs.speed * 3.6, "sense": "<=",
            "unit": "km/h", "utilisation": util, "passed": None if hunts is None else not hunts,
            "where": {"signal": str(cs), "time_s": None, "track_s_m": None}}


def add_criterion(row: dict, c: dict) -> None:
    """Fold one more criterion into the flat columns of an assessed row (assessment_row): its
    value and utilisation, the verdict and failed list, and the limiting criterion when its
    utilisation is the highest."""
    row[f"crit.{c['id']}"] = c["value"]
    row[f"crit.{c['id']}.util"] = c["utilisation"]
    if c["passed"] is False:
        row["assess.verdict"] = "fail"
        row["assess.failed"] = " ".join(filter(None, [row.get("assess.failed"), c["id"]]))
    util = c["utilisation"]
    if c["passed"] is not None and util is not None and (row.get("assess.utilisation") is None
                                                          or util > row["assess.utilisation"]):
        row["assess.limiting"], row["assess.utilisation"] = c["id"], util


def assessment_row(criteria: list[dict]) -> dict:
    """Flat columns of a sweep row: the verdict, the limiting criterion and every criterion's
    value and utilisation (`crit.<id>`, `crit.<id>.util`)."""
    v = overall(criteria)
    row = {"assess.verdict": v["verdict"], "assess.limiting": v["limiting"], "assess.utilisation": v["utilisation"],
           "assess.failed": " ".join(v["failed"])}
    for c in criteria:
        row[f"crit.{c['id']}"] = c["value"]
        row[f"crit.{c['id']}.util"] = c["utilisation"]
    return row
