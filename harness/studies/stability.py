"""Nonlinear critical speed on tangent track in the time domain (docs/stability.md).

    run = kick_run(params, speed)            # one constant-speed run after a lateral kick
    cs = critical_speed(params)               # bisection over such runs
    rows = stability_study(cases, workers=2)  # a grid of cases, with the linear analysis

The established method (Polach 2006; True 1999; the constant-speed variant of the ramp
method): on perfect tangent track the wagon starts at its equilibrium with its wheelsets
displaced laterally by `kick`, and runs at constant speed. The motion *decays* when the
lateral amplitude of the wheelsets falls over the second half of the run at a rate of at
least DECAY_RATE (or has died out below 1 % of the kick); otherwise it is a *limit cycle*
(its amplitude and the trend are kept); a run that leaves the model's domain (flange climb, wheel lift, blow-up) *derails*. The
nonlinear critical speed is the lowest speed at which the motion does not decay: a scan upward
in steps of `step` finds the first such speed, bisection narrows the bracket to `tol`.

Next to the kick, the other established methods (Polach 2006 compares them): the ramp-down
(ramp_down: a limit cycle started at a high speed, the speed stepped down with the Simulator's
state carried from speed to speed, until it dies at the fold) and an irregular stretch
(irregular_run: ORE B176 irregularities, then ideal track on which the verdict is given). The
kick starts from a consistent state (kicked_state: the vertical coordinates settled for the
displacement, so no wheel leaves its rail at t = 0). study_case reports each method's value
and the lowest of them.

Runs use the native model (flatwagon.simulator.Simulator); cases go to worker processes.
"""
from __future__ import annotations

import concurrent.futures
import csv
import math
import multiprocessing
from dataclasses import asdict, dataclass, field

import numpy as np

from flatwagon import Parameters, TrackInput, linear
from flatwagon.simulator import DivergenceError, Simulator
from flatwagon.topology import frame_y, wheelset_y
from flatwagon.track import Irregularities, Track, TrackLayout

KMH = 1 / 3.6
SAMPLE = 0.01          # s between amplitude samples
DIED_OUT = 0.01        # of the kick: below this the motion has died out
DECAY_RATE = 0.02      # 1/s: the amplitude must fall at least this fast over the second half
                       # of the run (time constant ≤ 50 s) to count as decaying
VERDICTS = ("decays", "limit cycle", "derails")


@dataclass
class Run:
    speed: float            # m/s
    verdict: str            # one of VERDICTS
    amplitude: float        # m: half peak-to-peak of the wheelsets' lateral motion, last window
                            # (derails: largest over the run so far)
    trend: float            # amplitude at the end over that at mid-run (nan if derailed early)
    time: float             # s simulated
    message: str = ""


def window_length(params: Parameters, speed: float) -> float:
    """Amplitude window (s): two periods of the rigid-bogie kinematic motion v/L, at least 1 s."""
    return max(1.0, 2 * linear.bogie_kinematic_wavelength(params) / speed)


def kicked_state(sim: Simulator, kick: float) -> None:
    """Displace the wheelsets and both side-frame pairs of `sim` laterally by `kick` (m) from
    where they are, settle every vertical coordinate on the springs and the wheels for that
    displacement (model.settled: the wheelsets roll by ≈ μ₀ y/b₂ on their coned wheels and the
    side frames follow them, so no wheel leaves its rail) and start from rest there, the
    friction relaxed."""
    state = sim.get_state()
    q = np.array(state["q"])
    for w in range(4):
        q[wheelset_y(w)] += kick
    for i in range(2):
        q[frame_y(i)] += kick
    q = sim.model.settled(q, sim.track)
    state.update(q=q.tolist(), v=[0.0] * len(q), slip=sim.model.friction_deformation(q, sim.track).tolist())
    sim.set_state(state)


def observe(sim: Simulator, duration: float, scale: float, track=None) -> Run:
    """Run `sim` on for `duration` (s) (on `track`, a flatwagon.track.Track, or on the inputs
    it holds) and give the verdict on the wheelsets' lateral motion: it decays when its
    amplitude over the last window falls below DIED_OUT·scale (m) or has fallen at least at
    DECAY_RATE since mid-run; a limit cycle otherwise; derails when the run leaves the
    model's domain."""
    params = sim.model.params
    speed = params["speed"]
    t0 = sim.t
    n = int(round(duration / SAMPLE))
    ys = np.empty((n, 4))
    names = [f"wheelset.y[{w + 1}]" for w in range(4)]
    win = min(int(round(window_length(params, speed) / SAMPLE)), n // 2)
    x_w = sim.model.layout.wheelset_x
    for k in range(n):
        try:
            if track is not None:
                sim.set_inputs(track.inputs(speed * sim.t, x_w, speed))
            sim.advance(t0 + (k + 1) * SAMPLE)
        except DivergenceError as exc:
            amp = float(np.max(np.ptp(ys[:max(k, 1)], axis=0)) / 2) if k else scale
            return Run(speed, "derails", amp, float("nan"), exc.time - t0, str(exc))
        out = sim.outputs()
        ys[k] = [out[name] for name in names]

    t = np.arange(win) * SAMPLE

    def amplitude(end):
        """Half the peak-to-peak of the oscillation, a straight line through the window taken
        off: a stuck suspension relaxing slowly is a drift, not an oscillation."""
        y = ys[end - win:end]
        slope, offset = np.polyfit(t, y, 1)
        return float(np.max(np.ptp(y - np.outer(t, slope) - offset, axis=0)) / 2)

    mid = max(win, n // 2)
    a_end, a_mid = amplitude(n), amplitude(mid)
    trend = a_end / a_mid if a_mid > 0 else 0.0
    decays = a_end < DIED_OUT * scale or trend <= np.exp(-DECAY_RATE * (n - mid) * SAMPLE)
    return Run(speed, "decays" if decays else "limit cycle", a_end, trend, duration)


def kick_run(params: Parameters, speed: float, kick: float = 5e-3, duration: float = 20.0) -> Run:
    """One run at constant `speed` (m/s) on perfect tangent track for `duration` (s) after all
    four wheelsets and both side-frame pairs are displaced laterally by `kick` (m) from the
    equilibrium (kicked_state)."""
    sim = Simulator(params.replace(speed=speed))
    kicked_state(sim, kick)
    return observe(sim, duration, kick)


def at_speed(sim: Simulator, speed: float) -> Simulator:
    """A Simulator of the same parameters at another `speed` (m/s) that carries on from the
    state of `sim` (coordinates, rates, friction slips, filters; time from 0)."""
    new = Simulator(sim.model.params.replace(speed=speed))
    state, old = new.get_state(), sim.get_state()
    state.update({key: old[key] for key in ("q", "v", "slip", "filters")})
    new.set_state(state)
    return new


@dataclass
class Fold:
    """Ramp-down result: the speed (m/s) where the limit cycle dies, bracketed."""
    speed: float | None         # midpoint of the bracket; None: no limit cycle at the start speed
    bracket: tuple              # (dies, persists) m/s
    runs: list = field(default_factory=list)

    def __str__(self):
        if self.speed is None:
            return f"no limit cycle at {self.bracket[1] * 3.6:.0f} km/h to ramp down from"
        lo, hi = self.bracket
        if lo is None:
            return f"≤ {hi * 3.6:.0f} km/h (the limit cycle persists at the lowest speed)"
        return f"{self.speed * 3.6:.1f} km/h (the limit cycle dies at {lo * 3.6:.1f}, persists at {hi * 3.6:.1f})"


def ramp_down(params: Parameters, v_start: float, v_min: float = 40 * KMH, step: float = 10 * KMH,
              tol: float = 2 * KMH, kick: float = 5e-3, duration: float = 20.0) -> Fold:
    """Step-down method: a limit cycle is started at `v_start` (m/s) by a kick, then the speed
    is stepped down by `step`, each speed for `duration` (s), the Simulator's state carried
    from speed to speed, until the motion decays; bisection between the last two speeds (from
    the state at the higher one) narrows the fold, the speed below which no limit cycle
    exists, to `tol`. On a subcritical bifurcation it lies below the speed where the rest
    position loses stability."""
    sim = Simulator(params.replace(speed=v_start))
    kicked_state(sim, kick)
    run = observe(sim, duration, kick)
    runs = [run]
    if run.verdict != "limit cycle":
        return Fold(None, (None, v_start), runs)
    hi, sim_hi, lo = v_start, sim, None
    v = v_start - step
    while v >= v_min - 1e-9 * v_start:
        trial = at_speed(sim_hi, v)
        run = observe(trial, duration, runs[-1].amplitude)
        runs.append(run)
        if run.verdict == "decays":
            lo = v
            break
        if run.verdict == "derails":
            break
        hi, sim_hi = v, trial
        v -= step
    if lo is None:
        return Fold(hi, (None, hi), runs)
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        trial = at_speed(sim_hi, mid)
        run = observe(trial, duration, runs[-1].amplitude)
        runs.append(run)
        if run.verdict == "limit cycle":
            hi, sim_hi = mid, trial
        else:
            lo = mid
    return Fold(0.5 * (lo + hi), (lo, hi), sorted(runs, key=lambda r: r.speed))


class FadedOut:
    """A Track whose irregularities end: multiplied by 1 up to `end` (m), then by a
    half-cosine down to 0 over `length` (m) (the mirror image of the Track's run-in, continuous
    slope), 0 beyond: ideal track after an irregular stretch."""

    def __init__(self, track, end: float, length: float):
        self.track, self.end, self.length = track, float(end), float(length)
        self.mirror = Track(track.layout, run_in=(self.end, self.length))

    def inputs(self, s_centre: float, wheelset_x, speed: float):
        values = self.track.inputs(s_centre, wheelset_x, speed).values.copy()
        sw = s_centre + np.asarray(wheelset_x)
        w, dw = (np.tile(np.repeat(x, 2), 2) for x in self.mirror.fade(2 * self.end + self.length - sw))
        eta = values[8:24].copy()
        values[8:24] = w * eta
        values[24:40] = w * values[24:40] - speed * dw * eta        # d(w η)/dt, w' = −fade'
        return TrackInput(values=values, rates_given=True)


def irregular_run(params: Parameters, speed: float, distance: float = 500.0, duration: float = 20.0,
                  level: str = "low", seed: int = 1, scale: float = 1.0) -> Run:
    """Irregular-track method: from the equilibrium, `distance` (m) of tangent track with `level`
    irregularities (flatwagon.track spectra, ORE B176 "low" by default, times `scale`), faded in and out over
    20 m, then `duration` (s) of ideal track once the last wheelset has left them, on which
    the verdict is given (observe, scale: the wheelsets' amplitude when they left)."""
    sim = Simulator(params.replace(speed=speed))
    fade, x_w = 20.0, sim.model.layout.wheelset_x
    start = float(np.max(x_w)) + 1.0            # every wheelset on perfect track at t = 0
    end = start + fade + distance
    total = end + fade - float(np.min(x_w)) + speed * duration + 100.0
    track = FadedOut(Track(TrackLayout([("tangent", total)]), Irregularities(end + fade, level, seed=seed, scale=scale),
                           run_in=(start, fade)), end, fade)
    excite = observe(sim, (end + fade - float(np.min(x_w))) / speed, 1.0, track)
    if excite.verdict == "derails":
        return excite
    return observe(sim, duration, max(excite.amplitude, 1e-4), track)


@dataclass
class CriticalSpeed:
    speed: float | None         # m/s, midpoint of the bracket; None: decays over the whole range
    bracket: tuple              # (decays, does not decay) m/s; (None, v_min) below the range
    runs: list = field(default_factory=list)   # every Run, by speed

    @property
    def below_range(self):
        return self.bracket[0] is None

    def hunts(self, v: float) -> bool | None:
        """Whether the motion after the kick does not decay at `v` (m/s), as far as the bracket
        tells (one threshold: decay below it, none above); None inside the bracket or above a
        range that decayed throughout."""
        lo, hi = self.bracket
        eps = 1e-9 * max(abs(v), 1.0)
        if self.speed is None:
            return False if v <= hi + eps else None
        if v >= hi - eps:
            return True
        return False if lo is not None and v <= lo + eps else None

    def __str__(self):
        if self.speed is None:
            return f"decays up to {self.bracket[1] * 3.6:.0f} km/h"
        if self.below_range:
            return f"≤ {self.bracket[1] * 3.6:.0f} km/h (no decay already at the lowest speed)"
        lo, hi = self.bracket
        return f"{self.speed * 3.6:.1f} km/h (decays at {lo * 3.6:.1f}, not at {hi * 3.6:.1f})"


def critical_speed(params: Parameters, v_min: float = 40 * KMH, v_max: float = 160 * KMH,
                   step: float = 20 * KMH, tol: float = 2 * KMH, kick: float = 5e-3,
                   duration: float = 20.0, method: str = "kick", distance: float = 500.0) -> CriticalSpeed:
    """Lowest speed in [v_min, v_max] (m/s) at which the motion after the kick (method "kick",
    kick_run) or after `distance` (m) of irregular track (method "irregular", irregular_run)
    does not decay: scan upward in `step`, then bisect to `tol`. (A scan can step over a
    window of stability or instability narrower than `step`.)"""
    if method not in ("kick", "irregular"):
        raise ValueError(f"method must be 'kick' or 'irregular', not {method!r}")
    if not 0 < v_min < v_max:
        raise ValueError(f"need 0 < v_min < v_max (m/s), got v_min = {v_min!r}, v_max = {v_max!r}")
    if not (step > 0 and tol > 0):
        raise ValueError(f"step and tol must be > 0 (m/s), got {step!r}, {tol!r}")
    runs = []

    def unstable(v):
        run = (kick_run(params, v, kick, duration) if method == "kick"
               else irregular_run(params, v, distance, duration))
        runs.append(run)
        return run.verdict != "decays"

    lo = None
    for v in np.append(np.arange(v_min, v_max, step), v_max):
        if unstable(float(v)):
            hi = float(v)
            break
        lo = float(v)
    else:
        return CriticalSpeed(None, (v_min, v_max), sorted(runs, key=lambda r: r.speed))
    if lo is None:
        return CriticalSpeed(hi, (None, hi), runs)
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if unstable(mid):
            hi = mid
        else:
            lo = mid
    return CriticalSpeed(0.5 * (lo + hi), (lo, hi), sorted(runs, key=lambda r: r.speed))


def critical_speed_on_grid(params: Parameters, speeds, kick: float = 5e-3,
                           duration: float = 20.0) -> CriticalSpeed:
    """The critical speed bracketed between two neighbours of the grid `speeds` (m/s, sorted),
    by bisection: the two ends first, then, if the lowest decays and the highest does not,
    halving the index interval; 2 + ⌈log₂(n − 1)⌉ runs at most for n speeds. Every grid speed
    gets a verdict under the assumption of one threshold (decay at every speed below the
    critical one, at none above): ends that both decay mean decay throughout, a lowest speed
    that does not decay means no decay anywhere (conservative if the highest did decay). Unlike
    the upward scan of critical_speed, this can miss a window of the other verdict."""
    speeds = [float(v) for v in speeds]
    if not speeds or any(b <= a for a, b in zip(speeds, speeds[1:])) or speeds[0] <= 0:
        raise ValueError(f"speeds must be positive and increasing (m/s), got {speeds!r}")
    runs = []

    def decays(i):
        runs.append(kick_run(params, speeds[i], kick, duration))
        return runs[-1].verdict == "decays"

    lo, hi = 0, len(speeds) - 1     # indices: decays at lo, not at hi
    top_decays = hi == 0 or decays(hi)
    if not decays(lo):
        cs = CriticalSpeed(speeds[0], (None, speeds[0]), runs)
    elif top_decays:
        cs = CriticalSpeed(None, (speeds[0], speeds[-1]), runs)
    else:
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if decays(mid):
                lo = mid
            else:
                hi = mid
        cs = CriticalSpeed(0.5 * (speeds[lo] + speeds[hi]), (speeds[lo], speeds[hi]), runs)
    runs.sort(key=lambda r: r.speed)
    return cs


@dataclass
class Case:
    name: str
    params: Parameters


def cases(shift_x=(0.0, 0.77), shift_y=(0.0, 0.1, 0.2), base: Parameters | None = None, profiles=()) -> list[Case]:
    """The empty wagon and the loaded one on an (A_x, A_y) grid; (0, 0) is 'loaded centred'.
    With `profiles` (contact.profile names) every case on each of them, named '... on <profile>'."""
    base = base or Parameters()
    out = []
    for profile in profiles or (None,):
        b = base if profile is None else base.updated({"contact.profile": profile})
        on = "" if profile is None else f" on {profile}"
        out.append(Case("empty" + on, linear.empty(b)))
        for ax in shift_x:
            for ay in shift_y:
                name = "loaded centred" if ax == 0 and ay == 0 else f"loaded A_x={ax:g} A_y={ay:g}"
                out.append(Case(name + on, b.updated({"cargo.shift_x": ax, "cargo.shift_y": ay})))
    return out


def _linear(params, v_min, v_max, step, tol, friction):
    n_scan = max(1, int(math.ceil((v_max - v_min) / step - 1e-9)))
    c = linear.critical_speed(params, v_min, v_max, friction=friction, n_scan=n_scan, tol=tol)
    if c is None:
        return None, f"stable to {v_max * 3.6:.0f} km/h"
    return c.speed, ("≤ " if c.below_range else "") + f"{c.speed * 3.6:.1f} km/h"


METHODS = ("kick", "ramp", "irregular")


def method_speed(params: Parameters, method: str, options: dict):
    """(critical speed (m/s) or None, bracket, text, runs) of one method: the kick and the
    irregular stretch by critical_speed, the ramp-down from a limit cycle started at v_max by
    ramp_down (its fold)."""
    opts = dict(options)
    if method == "ramp":
        fold = ramp_down(params, opts.pop("v_max", 160 * KMH), **{k: v for k, v in opts.items() if k != "distance"})
        return fold.speed, fold.bracket, str(fold), fold.runs
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, not {method!r}")
    cs = critical_speed(params, method=method, **opts)
    return cs.speed, cs.bracket, str(cs), cs.runs


def study_case(case: Case, options: dict, methods=("kick",)) -> dict:
    """Time-domain critical speed of one case by each of `methods` and the lowest of them (the
    nonlinear critical speed), and the linear values (sliding limit: friction free; stuck
    limit: friction stuck) with the same speed range, scan step and tolerance."""
    by_method, runs = {}, []
    for method in methods:
        speed, bracket, text, method_runs = method_speed(case.params, method, options)
        by_method[method] = {"critical_speed": speed, "bracket": bracket, "text": text}
        runs += [{**asdict(r), "method": method} for r in method_runs]
    found = [(m["critical_speed"], name) for name, m in by_method.items() if m["critical_speed"] is not None]
    lowest = min(found) if found else (None, None)
    grid = [options.get(k, d) for k, d in (("v_min", 40 * KMH), ("v_max", 160 * KMH), ("step", 20 * KMH),
                                            ("tol", 2 * KMH))]
    sliding, sliding_text = _linear(case.params, *grid, "sliding")
    stuck, stuck_text = _linear(case.params, *grid, "stuck")
    text = (f"{lowest[0] * 3.6:.1f} km/h ({lowest[1]})" if lowest[0] is not None
            else "; ".join(m["text"] for m in by_method.values()))
    return {"case": case.name, "cargo_mass": case.params["cargo.mass"],
            "shift_x": case.params["cargo.shift_x"], "shift_y": case.params["cargo.shift_y"],
            "critical_speed": lowest[0], "lowest_method": lowest[1], "text": text,
            "methods": by_method, "runs": runs,
            "linear_sliding": sliding, "linear_sliding_text": sliding_text,
            "linear_stuck": stuck, "linear_stuck_text": stuck_text}


def stability_study(case_list: list[Case], workers: int | None = None, methods=("kick",), **options) -> list[dict]:
    """study_case for every case by `methods`, in `workers` processes (1: in this process)."""
    if workers == 1:
        return [study_case(c, options, methods) for c in case_list]
    ctx = multiprocessing.get_context("spawn")   # numba and fork do not mix
    with concurrent.futures.ProcessPoolExecutor(workers, mp_context=ctx) as pool:
        n = len(case_list)
        return list(pool.map(study_case, case_list, [options] * n, [methods] * n))


def write_runs(rows, path):
    """stability.csv of `flatwagon stability`: one row per run of every case and method (speed km/h,
    amplitude mm)."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", "cargo_mass", "shift_x", "shift_y", "method", "speed_kmh", "verdict", "amplitude_mm",
                    "trend", "time_s", "message"])
        for r in rows:
            for run in r["runs"]:
                w.writerow([r["case"], r["cargo_mass"], r["shift_x"], r["shift_y"], run["method"],
                            round(run["speed"] * 3.6, 3),
                            run["verdict"], round(run["amplitude"] * 1e3, 4), round(run["trend"], 4),
                            run["time"], run["message"]])
