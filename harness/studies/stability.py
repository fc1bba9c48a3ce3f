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
from flatwagon.parameters import profile_parameters
from flatwagon.simulator import DivergenceError, Simulator
from flatwagon.topology import frame_y, wheelset_y
from flatwagon.track import Irregularities, Track, TrackLayout

KMH = 1 / 3.6
SAMPLE = 0.01          # s between amplitude samples
DIED_OUT = 0.01        # of the kick: below this the motion has died out
DECAY_RATE = 0.02      # 1/s: the amplitude must fall at least this fast over the second half
                       # of the run (time constant ≤ 50 s) to count as decaying
VERDICTS = ("decays", "limit cycle", "derails", "lifts")
METHODS = ("kick", "ramp", "irregular")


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


def observe(sim: Simulator, duration: float, scale: float, inputs=None) -> Run:
    """Run `sim` on for `duration` (s) and give the verdict on the wheelsets' lateral motion: it
    decays when its amplitude over the last window falls below DIED_OUT·scale (m) or has fallen
    at least at DECAY_RATE since mid-run; a limit cycle otherwise; derails when the run leaves
    the model's domain. `inputs`: the track input values (rows of 40, TrackInput layout), each
    held for an equal part of `duration` (a whole number of them per sample), else the inputs
    `sim` holds."""
    params = sim.model.params
    speed = params["speed"]
    t0 = sim.t
    n = int(round(duration / SAMPLE))
    per = 0 if inputs is None else len(inputs) // n
    if inputs is not None and per * n != len(inputs):
        raise ValueError(f"{len(inputs)} input rows do not divide into {n} samples of {SAMPLE} s")
    ys = np.empty((n, 4))
    names = [f"wheelset.y[{w + 1}]" for w in range(4)]
    win = min(int(round(window_length(params, speed) / SAMPLE)), n // 2)
    held = (np.arange(per) + 1) / per
    for k in range(n):
        try:
            if per:
                sim.advance_rows(inputs[k * per:(k + 1) * per], t0 + (k + held) * SAMPLE)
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


def kicked_run(params: Parameters, speed: float, kick: float = 5e-3, duration: float = 20.0) -> tuple:
    """(Run, Simulator): one run at constant `speed` (m/s) on perfect tangent track for
    `duration` (s) after all four wheelsets and both side-frame pairs are displaced laterally by
    `kick` (m) from the equilibrium (kicked_state), and the Simulator at its end (a ramp-down
    carries on from it)."""
    sim = Simulator(params.replace(speed=speed))
    kicked_state(sim, kick)
    return observe(sim, duration, kick), sim


def kick_run(params: Parameters, speed: float, kick: float = 5e-3, duration: float = 20.0) -> Run:
    """The Run of kicked_run."""
    return kicked_run(params, speed, kick, duration)[0]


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
              tol: float = 2 * KMH, kick: float = 5e-3, duration: float = 20.0, speeds=None, start=None) -> Fold:
    """Step-down method: a limit cycle is started at `v_start` (m/s) by a kick, then the speed
    is stepped down by `step`, each speed for `duration` (s), the Simulator's state carried
    from speed to speed, until the motion decays; bisection between the last two speeds (from
    the state at the higher one) narrows the fold, the speed below which no limit cycle
    exists, to `tol`. On a subcritical bifurcation it lies below the speed where the rest
    position loses stability. `speeds` (m/s): step down through these instead, no bisection
    (the fold bracketed between two of them). `start`: the kicked_run at v_start, if already run."""
    run, sim = start or kicked_run(params, v_start, kick, duration)
    runs = [run]
    if run.verdict != "limit cycle":
        return Fold(None, (None, v_start), runs)
    hi, sim_hi, lo = v_start, sim, None
    if speeds is None:
        ladder = np.arange(v_start - step, v_min - 1e-9 * v_start, -step)
    else:
        ladder = sorted((float(v) for v in speeds if v < v_start), reverse=True)
    for v in ladder:
        trial = at_speed(sim_hi, v)
        run = observe(trial, duration, runs[-1].amplitude)
        runs.append(run)
        if run.verdict == "decays":
            lo = v
            break
        if run.verdict == "derails":
            break
        hi, sim_hi = v, trial
    if lo is None:
        return Fold(hi, (None, hi), runs)
    while speeds is None and hi - lo > tol:
        mid = 0.5 * (lo + hi)
        trial = at_speed(sim_hi, mid)
        run = observe(trial, duration, runs[-1].amplitude)
        runs.append(run)
        if run.verdict == "limit cycle":
            hi, sim_hi = mid, trial
        else:
            lo = mid
    return Fold(0.5 * (lo + hi), (lo, hi), sorted(runs, key=lambda r: r.speed))


def stretch_inputs(irregularities, start: float, end: float, fade: float, s_centre, wheelset_x,
                   speed: float) -> np.ndarray:
    """Track input values (rows of 40, TrackInput layout) of tangent track whose
    `irregularities` are faded in by a half-cosine over `fade` (m) from `start` (m) and out
    over `fade` from `end` (continuous slope both ways; ideal track beyond), with the wagon's
    centre at the positions `s_centre` (m) and its wheelsets at `wheelset_x` (m) from it."""
    sw = np.asarray(s_centre, float)[:, None] + np.asarray(wheelset_x, float)        # (n, 4)
    w_in, dw_in = Track(None, run_in=(start, fade)).fade(sw)
    w_out, dw_out = Track(None, run_in=(end, fade)).fade(2 * end + fade - sw)          # mirror image
    w, dw = (np.repeat(x, 2, axis=1) for x in (w_in * w_out, dw_in * w_out - w_in * dw_out))
    val = irregularities.sample(sw)                                                    # (n, 4, 8)
    out = np.zeros((sw.shape[0], 40))
    for lo, col in ((8, 0), (16, 2)):           # eta_v (z_L, z_R), eta_h (y_L, y_R); wheelset-major
        eta = val[:, :, col:col + 2].reshape(-1, 8)
        slope = val[:, :, col + 4:col + 6].reshape(-1, 8)
        out[:, lo:lo + 8] = w * eta
        out[:, lo + 16:lo + 24] = speed * (w * slope + dw * eta)                        # d(w eta)/dt
    return out


def irregular_run(params: Parameters, speed: float, distance: float = 500.0, duration: float = 20.0,
                  level: str = "low", seed: int = 1, scale: float = 1.0) -> Run:
    """Irregular-track method: from the equilibrium, `distance` (m) of tangent track with `level`
    irregularities (flatwagon.track spectra, ORE B176 "low" by default, times `scale`), faded
    in and out over 20 m, then `duration` (s) of ideal track once the last wheelset has left
    them, on which the verdict is given (observe, scale: the wheelsets' amplitude when they
    left). The irregularities are held over one solver step (solver.step), so they converge
    with it; held over 10 ms (0.2 m at 72 km/h) their staircase lifted a wheel of the empty
    wagon. A wheel that leaves its rail on the stretch is the verdict "lifts" (its message
    kept), not hunting: the stretch's answer on running safety, not on stability."""
    sim = Simulator(params.replace(speed=speed))
    fade, x_w = 20.0, sim.model.layout.wheelset_x
    start = float(np.max(x_w)) + 1.0            # every wheelset on perfect track at t = 0
    end = start + fade + distance
    stretch = int(math.ceil((end + fade - float(np.min(x_w))) / speed / SAMPLE)) * SAMPLE
    per = max(1, int(round(SAMPLE / sim.step)))
    t = (np.arange(int(round(stretch / SAMPLE)) * per) + 0.5) * (SAMPLE / per)   # mid-hold times
    inputs = stretch_inputs(Irregularities(end + fade, level, seed=seed, scale=scale), start, end, fade,
                            speed * t, x_w, speed)
    excite = observe(sim, stretch, 1.0, inputs)
    if excite.verdict == "derails":
        return Run(speed, "lifts", excite.amplitude, excite.trend, excite.time, excite.message)
    sim.set_input_values(np.zeros(40))
    return observe(sim, duration, max(excite.amplitude, 1e-4))


@dataclass
class CriticalSpeed:
    speed: float | None         # m/s, midpoint of the bracket; None: no hunting found in the range
    bracket: tuple              # (decays, does not decay) m/s; (None, v_min) below the range
    runs: list = field(default_factory=list)   # every Run, by speed
    lift: float | None = None   # m/s: a wheel leaves its rail on the irregular stretch from here
                                # (midpoint of the bracket (decays, lifts)); no verdict above

    @property
    def below_range(self):
        return self.bracket[0] is None

    def hunts(self, v: float) -> bool | None:
        """Whether the motion does not decay at `v` (m/s), as far as the bracket tells (one
        threshold: decay below it, none above); None inside the bracket, above a range that
        decayed throughout, or above a wheel lift (no verdict on hunting there)."""
        lo, hi = self.bracket
        eps = 1e-9 * max(abs(v), 1.0)
        if self.speed is None:
            top = hi if self.lift is None else lo
            return False if top is not None and v <= top + eps else None
        if v >= hi - eps:
            return True
        return False if lo is not None and v <= lo + eps else None

    def __str__(self):
        if self.lift is None:
            return self._hunting()
        lift = f"a wheel leaves its rail on the irregular stretch from {self.lift * 3.6:.1f} km/h"
        if self.speed is not None:
            return f"{self._hunting()}; {lift}"
        below = "at every speed below" if self.below_range else f"up to {self.bracket[0] * 3.6:.1f} km/h"
        return f"no hunting {below}; {lift} (at {self.bracket[1] * 3.6:.1f})"

    def _hunting(self):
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
    window of stability or instability narrower than `step`.) When the bracket's upper run is
    a wheel lift on the irregular stretch, that is the result (CriticalSpeed.lift), not a
    critical speed."""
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
    while lo is not None and hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if unstable(mid):
            hi = mid
        else:
            lo = mid
    runs.sort(key=lambda r: r.speed)
    return bracketed(lo, hi, runs)


def bracketed(lo: float | None, hi: float, runs: list) -> CriticalSpeed:
    """The CriticalSpeed of a bracket (`lo` decays or None, `hi` does not decay; m/s): a
    critical speed, or a wheel lift when the run at `hi` is one (no verdict on hunting there)."""
    top = next(r for r in runs if r.speed == hi)
    mid = hi if lo is None else 0.5 * (lo + hi)
    if top.verdict == "lifts":
        return CriticalSpeed(None, (lo, hi), runs, lift=mid)
    return CriticalSpeed(mid, (lo, hi), runs)


def critical_speed_on_grid(params: Parameters, speeds, kick: float = 5e-3, duration: float = 20.0,
                           method: str = "kick", distance: float = 500.0, top=None) -> CriticalSpeed:
    """The critical speed bracketed between two neighbours of the grid `speeds` (m/s, sorted).
    Methods "kick" and "irregular" by bisection: the two ends first, then, if the lowest
    decays and the highest does not, halving the index interval; 2 + ⌈log₂(n − 1)⌉ runs at most
    for n speeds. Every grid speed gets a verdict under the assumption of one threshold (decay
    at every speed below the critical one, at none above): ends that both decay mean decay
    throughout, a lowest speed that does not decay means no decay anywhere (conservative if the
    highest did decay). Unlike the upward scan of critical_speed, this can miss a window of
    the other verdict. Method "ramp": a limit cycle kicked at the highest speed, stepped down
    the grid with its state (ramp_down) until it dies; no limit cycle there: decay throughout.
    `top`: a dict that holds the kicked_run at the highest speed once run, which kick and ramp
    share (lowest_on_grid)."""
    speeds = [float(v) for v in speeds]
    if not speeds or any(b <= a for a, b in zip(speeds, speeds[1:])) or speeds[0] <= 0:
        raise ValueError(f"speeds must be positive and increasing (m/s), got {speeds!r}")

    def top_run():
        if "run" not in top:
            top["run"] = kicked_run(params, speeds[-1], kick, duration)
        return top["run"]

    if method == "ramp":
        steps = [b - a for a, b in zip(speeds, speeds[1:])]
        fold = ramp_down(params, speeds[-1], v_min=speeds[0], step=max(steps, default=1.0), tol=min(steps, default=1.0),
                         kick=kick, duration=duration, speeds=speeds,
                         start=None if top is None else top_run())
        if fold.speed is None:
            return CriticalSpeed(None, (speeds[0], speeds[-1]), fold.runs)
        return CriticalSpeed(fold.speed, fold.bracket, fold.runs)
    if method not in ("kick", "irregular"):
        raise ValueError(f"method must be one of {METHODS}, not {method!r}")
    runs = []

    def decays(i):
        if method == "kick" and top is not None and i == len(speeds) - 1:
            runs.append(top_run()[0])
        else:
            runs.append(kick_run(params, speeds[i], kick, duration) if method == "kick"
                        else irregular_run(params, speeds[i], distance, duration))
        return runs[-1].verdict == "decays"

    lo, hi = 0, len(speeds) - 1     # indices: decays at lo, not at hi
    top_decays = hi == 0 or decays(hi)
    if not decays(lo):
        return bracketed(None, speeds[0], sorted(runs, key=lambda r: r.speed))
    if top_decays:
        return CriticalSpeed(None, (speeds[0], speeds[-1]), sorted(runs, key=lambda r: r.speed))
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if decays(mid):
            lo = mid
        else:
            hi = mid
    return bracketed(speeds[lo], speeds[hi], sorted(runs, key=lambda r: r.speed))


def lowest(by_method: dict) -> tuple[str | None, CriticalSpeed]:
    """(method, CriticalSpeed) of the lowest critical speed among `by_method` (name →
    CriticalSpeed): the nonlinear critical speed of the case. No method found one: the lowest
    wheel lift if any method met one, else decay throughout (the first method's range). The
    lowest lift of any method is kept in `lift` either way."""
    found = [(cs.speed, name) for name, cs in by_method.items() if cs.speed is not None]
    lifts = [(cs.lift, name) for name, cs in by_method.items() if cs.lift is not None]
    if found:
        name = min(found)[1]
    elif lifts:
        name = min(lifts)[1]
    else:
        name = next(iter(by_method))
    cs = by_method[name]
    best = CriticalSpeed(cs.speed, cs.bracket, cs.runs, min(lifts)[0] if lifts else None)
    return (name if (found or lifts) else None), best


def lowest_on_grid(params: Parameters, speeds, methods=METHODS, **options) -> tuple[str | None, CriticalSpeed, dict]:
    """critical_speed_on_grid by each of `methods` (options: kick, duration, distance) and the
    lowest of them (lowest): (its method, its CriticalSpeed, {method: CriticalSpeed}). Kick and
    ramp both start with the kick at the highest speed: one run for both."""
    top = {}
    by_method = {m: critical_speed_on_grid(params, speeds, method=m, top=top, **options) for m in methods}
    return (*lowest(by_method), by_method)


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
        b = base if profile is None else base.updated(profile_parameters(profile))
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



def method_speed(params: Parameters, method: str, options: dict) -> tuple[CriticalSpeed, str]:
    """(CriticalSpeed, text) of one method: the kick and the irregular stretch by
    critical_speed, the ramp-down from a limit cycle started at v_max by ramp_down (its fold;
    no limit cycle at v_max: decay throughout, as far as this method tells)."""
    opts = dict(options)
    if method == "ramp":
        v_max = opts.pop("v_max", 160 * KMH)
        fold = ramp_down(params, v_max, **{k: v for k, v in opts.items() if k != "distance"})
        if fold.speed is None:
            return CriticalSpeed(None, (opts.get("v_min", 40 * KMH), v_max), fold.runs), str(fold)
        return CriticalSpeed(fold.speed, fold.bracket, fold.runs), str(fold)
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, not {method!r}")
    cs = critical_speed(params, method=method, **opts)
    return cs, str(cs)


def study_case(case: Case, options: dict, methods=("kick",), with_linear: bool = True) -> dict:
    """Time-domain critical speed of one case by each of `methods` and the lowest of them (the
    nonlinear critical speed; a wheel lift on the irregular stretch reported apart), and the
    linear values (sliding limit: friction free; stuck limit: friction stuck) with the same
    speed range, scan step and tolerance (unless `with_linear` is false)."""
    by_method, found, runs = {}, {}, []
    for method in methods:
        cs, text = method_speed(case.params, method, options)
        found[method] = cs
        by_method[method] = {"critical_speed": cs.speed, "bracket": cs.bracket, "text": text, "lift": cs.lift}
        runs += [{**asdict(r), "method": method} for r in cs.runs]
    name, best = lowest(found)
    grid = [options.get(k, d) for k, d in (("v_min", 40 * KMH), ("v_max", 160 * KMH), ("step", 20 * KMH),
                                            ("tol", 2 * KMH))]
    sliding, sliding_text = _linear(case.params, *grid, "sliding") if with_linear else (None, "")
    stuck, stuck_text = _linear(case.params, *grid, "stuck") if with_linear else (None, "")
    text = (f"{best.speed * 3.6:.1f} km/h ({name})" if best.speed is not None
            else "; ".join(m["text"] for m in by_method.values()))
    return {"case": case.name, "cargo_mass": case.params["cargo.mass"],
            "shift_x": case.params["cargo.shift_x"], "shift_y": case.params["cargo.shift_y"],
            "critical_speed": best.speed, "lowest_method": name if best.speed is not None else None,
            "lift": best.lift, "text": text, "methods": by_method, "runs": runs,
            "linear_sliding": sliding, "linear_sliding_text": sliding_text,
            "linear_stuck": stuck, "linear_stuck_text": stuck_text}


def stability_study(case_list: list[Case], workers: int | None = None, methods=("kick",), with_linear: bool = True,
                    **options) -> list[dict]:
    """study_case for every case by `methods`, in `workers` processes (1: in this process)."""
    if workers == 1:
        return [study_case(c, options, methods, with_linear) for c in case_list]
    ctx = multiprocessing.get_context("spawn")   # numba and fork do not mix
    with concurrent.futures.ProcessPoolExecutor(workers, mp_context=ctx) as pool:
        n = len(case_list)
        return list(pool.map(study_case, case_list, [options] * n, [methods] * n, [with_linear] * n))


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


# the estimated (E) parameters that can move the critical speed (docs/stability.md, "Sensitivity")
SENSITIVITY = ("central.preslip_stiffness_z", "central.preslip_stiffness_y", "central.preslip_stiffness_yaw",
               "centre_plate.preslip_stiffness", "pedestal.preslip_stiffness", "central.stiffness_yaw",
               "central.wedge_lever", "centre_plate.friction_coefficient", "side_bearer.friction_coefficient",
               "side_bearer.gap", "pedestal.clearance", "pedestal.friction_coefficient")


def sensitivity(base: Parameters | None = None, parameters=SENSITIVITY, factors=(0.5, 2.0),
                methods=("ramp", "irregular"), workers: int | None = 2, **options) -> list[dict]:
    """The critical speed of the empty and the loaded centred wagon, the lowest of `methods`
    (options as for stability_study), on `base` and with each of `parameters` times each of
    `factors`: one row per (parameter, factor, case), the base first (parameter None, factor 1).
    The default pair: the ramp-down finds the fold of the bogie's hunting (below the kick's
    value), the irregular stretch the empty body's lower mode, which neither kick nor ramp
    starts (docs/stability.md)."""
    base = base or Parameters()
    variants = [(None, 1.0)] + [(name, f) for name in parameters for f in factors]
    tasks = []
    for name, f in variants:
        p = base if name is None else base.updated({name: f * base[name]})
        tasks += [(name, f, Case("empty", linear.empty(p))), (name, f, Case("loaded centred", p))]
    rows = stability_study([c for _, _, c in tasks], workers, methods=tuple(methods), with_linear=False, **options)
    return [{"parameter": name, "factor": f, "value": None if name is None else f * base[name], **r}
            for (name, f, _), r in zip(tasks, rows)]


def sensitivity_table(rows) -> str:
    """The markdown table of sensitivity(): per parameter and factor the critical speed (km/h) of
    the empty and the loaded centred wagon, the lowest of the methods (its method, and each
    method's value), or "> v" when none found hunting up to v (a wheel lift noted)."""
    def value(m):
        return "—" if m["critical_speed"] is None else f"{m['critical_speed'] * 3.6:.1f}"

    def cell(r):
        each = ", ".join(f"{name} {value(m)}" for name, m in r["methods"].items())
        top = max(b for m in r["methods"].values() for b in m["bracket"] if b is not None)
        head = (f"**{r['critical_speed'] * 3.6:.1f}**" if r["critical_speed"] is not None
                else f"> {top * 3.6:.0f}")
        lift = "" if r.get("lift") is None else f"; lift from {r['lift'] * 3.6:.1f}"
        return f"{head} ({each}{lift})"
    by = {}
    for r in rows:
        by.setdefault((r["parameter"], r["factor"], r["value"]), {})[r["case"]] = cell(r)
    lines = ["| parameter | factor | value | empty (km/h) | loaded centred (km/h) |", "|---|---|---|---|---|"]
    for (name, f, value), c in by.items():
        lines.append(f"| {name or 'as estimated'} | {f:g} | {'' if value is None else f'{value:g}'} | "
                     f"{c.get('empty', '')} | {c.get('loaded centred', '')} |")
    return "\n".join(lines) + "\n"
