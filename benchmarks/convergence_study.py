"""Step-size and Jacobian-reuse convergence study behind the solver defaults.

Two runs of 3 s with the 63 t cargo shifted (A_x = 0.77 m, A_y = 0.1 m) at 80 km/h, outputs
every 10 ms: (a) straight track with ORE B176 low irregularities, (b) a curve entry (25 m
clothoid into R = 400 m, h = 0.1 m) with the same irregularities. Errors are RMS differences
from a reference at 1/32 of the default step, relative to the RMS variation of the reference
signal; wheel forces Q and Y are compared after a 20 Hz low-pass (a 50 ms moving average,
the bandwidth of ride and safety assessment), and also raw.

Then the default step with the iteration matrix renewed every step (reuse 1) against the
default reuse, same error measure. Prints Markdown tables (copied into docs/solver.md).

Long runs (issue 7, item 9; tables in docs/study.md, "Convergence"):

* `study`: the headline study's runs (harness/studies/study.py, on the FMU through the sweep) with the
  curve lengthened so that the steady window lasts ≥ 30 s, at 50 and 90 km/h (cant excess and
  deficiency) × A_y = −0.2, 0, 0.1, 0.2 m (A_x = 0.77 m), at the study's step 5e-4 s and at
  1.25e-4 s.
  Per figure of the study (the steady means and mean ± 2σ band edges of docs/study.md's
  plots, the stds of its oscillation table, the findings, the assessment utilisations) the largest change between
  the two steps in % of the figure's scale (its largest magnitude over the runs), and whether
  any assessment verdict changes.
* `stability`: for every case of a `flatwagon stability` run (its stability.json) the two
  runs that bracket the critical speed, repeated at the step 1.25e-4 s (20 s) and over 40 s
  (step 5e-4 s): does any verdict change?

* `stability_methods STABILITY_JSON [--params FILE]`: for every case and method of a
  `flatwagon stability --method ...` run (`--params`: the parameters it ran with), the runs at
  the two ends of the method's bracket (no critical speed: its top speed; the ramp: the whole
  ramp-down from the top speed) repeated at half the step: the same verdicts?

* `points V,AX,AY ...`: single points of the study's grid (speed km/h, A_x, A_y in m), each
  at both steps: verdict, limiting criterion and utilisation, largest change of any
  utilisation (for a point whose verdict is close, such as the study's one inadmissible point).

* `extremes`: do one long run's extremes converge? The study's run at 50 km/h, A_x = 0,
  A_y = 0.1 m, its curve lengthened to a steady window of ≥ 30 s, on the FMU at the steps
  5e-4, 2.5e-4, 1.25e-4 and 6.25e-5 s: per step the window's std, minimum and maximum of
  Y[1].right and body roll, the largest RMS difference of Y[1].right to the finest run over
  any 3 s of the window (% of its std); then at 5e-4 s with the cargo mass changed by 1e-8 of
  its value, the RMS difference over 3 s around t = 12 ... 36 s (fraction of the std): does the
  motion amplify a small difference?

Run: python benchmarks/convergence_study.py [short] [study] [stability STABILITY_JSON]
     [stability_methods STABILITY_JSON [--params FILE]]
     [points V,AX,AY ...] [extremes] [--fmu dist/FlatWagon.fmu] [--workers 2]
     (no section named: short only)
"""
from __future__ import annotations

import time

import numpy as np

from flatwagon import Parameters
from flatwagon.scenario import run
from flatwagon.track import Irregularities, Track, TrackLayout
from perfdoc import take_option

SIGNALS = ("body.y", "body.roll", "body.yaw", "wheelset.y[1]", "bogie.yaw[1]", "wheel.Q[1].left", "wheel.Y[1].right")
TRACKS = {
    "straight": TrackLayout([("tangent", 400.0)]),
    "curve entry": TrackLayout([("tangent", 5.0), ("transition", 25.0, 400.0, 0.1), ("curve", 300.0, 400.0, 0.1)]),
}


def simulate(track, step, reuse=4, duration=3.0):
    p = Parameters({"cargo.shift_x": 0.77, "cargo.shift_y": 0.1, "solver.step": step,
                    "solver.jacobian_reuse": reuse})
    t0 = time.perf_counter()
    res = run(p, Track(track, Irregularities(400.0, "low", seed=1)), duration, output_interval=1e-3)
    wall = time.perf_counter() - t0
    assert res.error is None, res.error
    return res, wall


def smooth(x, n=50):
    return np.convolve(x, np.ones(n) / n, mode="valid")


def errors(res, ref):
    out = {}
    for k in SIGNALS:
        a, b = res.outputs[k][::10], ref.outputs[k][::10]
        out[k] = np.sqrt(np.mean((a - b) ** 2)) / np.std(b)
        if k.startswith("wheel."):
            a, b = smooth(res.outputs[k]), smooth(ref.outputs[k])
            out[k + " 20 Hz"] = np.sqrt(np.mean((a - b) ** 2)) / np.std(b)
    return out


def short():
    print("## Step size (Jacobian reuse up to 4 steps)\n")
    for name, track in TRACKS.items():
        ref, _ = simulate(track, 5e-4 / 32, reuse=1)
        rows = []
        for step in (1e-3, 5e-4, 2.5e-4, 1.25e-4):
            res, wall = simulate(track, step)
            rows.append((step, wall, errors(res, ref)))
        keys = list(rows[0][2])
        print(f"### {name}\n")
        print("| step (s) | wall (s) for 3 s | " + " | ".join(keys) + " |")
        print("|---" * (len(keys) + 2) + "|")
        for step, wall, err in rows:
            print(f"| {step:g} | {wall:.2f} | " + " | ".join(f"{err[k]:.2e}" for k in keys) + " |")
        print()
    print("## Jacobian reuse (step 5e-4 s): default reuse against reuse 1\n")
    keys = None
    for name, track in TRACKS.items():
        err = errors(simulate(track, 5e-4)[0], simulate(track, 5e-4, reuse=1)[0])
        if keys is None:
            keys = list(err)
            print("| track | " + " | ".join(keys) + " |")
            print("|---" * (len(keys) + 1) + "|")
        print(f"| {name} | " + " | ".join(f"{err[k]:.2e}" for k in keys) + " |")


# -- long runs: the study's figures and the stability verdicts --------------------------------------

STEPS = (5e-4, 1.25e-4)          # the study's step and a 4× finer one
STEADY_S = 30.0                  # s of steady curve at least
SPEEDS_KMH = (50.0, 90.0)
STUDY_AXES = {"cargo.shift_x": [0.77], "cargo.shift_y": [-0.2, 0.0, 0.1, 0.2], "solver.step": list(STEPS)}


def plotted_outputs():
    from flatwagon_harness.studies.figures import STUDY_FIGURES
    return [n for _, panels in STUDY_FIGURES.values() for n, _, _ in panels]


def add_band_edges(rows):
    """Each plotted output's band edges (mean ∓ 2σ, as the study's figures draw them) as columns."""
    from flatwagon_harness.studies.figures import band_edge
    for r in rows:
        for n in plotted_outputs():
            if r.get(f"{n}.mean") is not None:
                r[f"{n}.band_lo"], r[f"{n}.band_hi"] = band_edge(r, n, -1), band_edge(r, n, +1)


def study_figures():
    """Sweep-table columns of every steady figure the study plots (mean and its mean ± 2σ band)
    or tabulates (the stds of its findings and oscillation table)."""
    cols = [f"{n}.{stat}" for n in plotted_outputs() for stat in ("mean", "band_lo", "band_hi")]
    cols += [f"{n}.std" for n in ("body.yaw", "wheelset.y[1]", "cargo.y", "body.y")]   # findings, oscillation table
    return cols


def _change(a, b, scale):
    """|a − b| in % of scale (same unit as a, b)."""
    return 100.0 * abs(a - b) / scale if scale > 0 else (0.0 if a == b else float("inf"))


def study(fmu, workers):
    """The `study` section: prints the tables of the module docstring."""
    from flatwagon_harness.studies.study import findings, study_sweep
    from flatwagon_harness.studies.sweep import make_client, run_sweep
    t0 = time.perf_counter()
    client, cluster = make_client(workers=workers)
    rows, windows = [], []
    try:
        for v in SPEEDS_KMH:
            # the steady window starts 20 m (settle) after the rear wheelset enters the curve and
            # ends when the front one leaves it: 30 s plus 20 m plus the wheelset spread (≈ 12 m)
            curve = round(STEADY_S * v / 3.6 + 40.0)
            sweep = study_sweep(curve=curve, axes={"speed_kmh": [v], **STUDY_AXES})
            part = run_sweep(sweep, fmu, client=client, progress=False)
            rows += part
            windows += [(r["steady.s1_m"] - r["steady.s0_m"]) / (v / 3.6) for r in part if r["status"] == "ok"]
    finally:
        client.close()
        cluster.close()
    wall = time.perf_counter() - t0
    bad = [r for r in rows if r["status"] != "ok"]
    assert not bad, [r["error"] for r in bad]
    add_band_edges(rows)
    by_step = {h: sorted((r for r in rows if r["solver.step"] == h),
                         key=lambda r: (r["speed_kmh"], r["cargo.shift_y"])) for h in STEPS}
    coarse, fine = by_step[STEPS[0]], by_step[STEPS[1]]
    print(f"## The study's figures, step {STEPS[0]:g} s against {STEPS[1]:g} s ({len(rows)} runs on the FMU, "
          f"steady windows {min(windows):.1f}–{max(windows):.1f} s; {wall:.0f} s wall time, {workers} workers)\n")
    print(f"Steady figures: largest change over the {len(coarse)} loadings and speeds, % of the figure's scale (its "
          "largest |value| over them); crit.*: the assessment's utilisations, % of 1.\n")
    cols = study_figures() + sorted(k for k in coarse[0] if k.startswith("crit.") and k.endswith(".util"))
    print("| figure | scale | max change (%) | at |")
    print("|---|---|---|---|")
    worst = 0.0
    for c in cols:
        vals = [(a.get(c), b.get(c), a) for a, b in zip(coarse, fine)]
        vals = [(x, y, r) for x, y, r in vals if x is not None and y is not None and np.isfinite(x) and np.isfinite(y)]
        if not vals:
            continue
        scale = 1.0 if c.startswith("crit.") else max(abs(y) for _, y, _ in vals)
        ch = [(_change(x, y, scale), r) for x, y, r in vals]
        m, r = max(ch, key=lambda t: t[0])
        worst = max(worst, m)
        print(f"| {c} | {scale:.4g} | {m:.2f} | {r['speed_kmh']:g} km/h, A_y = {r['cargo.shift_y']:g} m |")
    verdicts = [(a["assess.verdict"], b["assess.verdict"], a["assess.limiting"], b["assess.limiting"])
                for a, b in zip(coarse, fine)]
    print(f"\nlargest change of a steady figure: {worst:.2f} %; assessment verdicts changed: "
          f"{sum(v[0] != v[1] for v in verdicts)} of {len(verdicts)}, limiting criterion changed: "
          f"{sum(v[2] != v[3] for v in verdicts)}\n")
    print("Findings (docs/study.md's comparison table) from each step's runs: change in % of the value\n")
    print("| finding | value | step 5e-4 | step 1.25e-4 | change (%) |")
    print("|---|---|---|---|---|")
    for fa, fb in zip(findings(coarse), findings(fine)):
        for k, va in fa["values"].items():
            vb = fb["values"][k]
            if isinstance(va, (int, float)):
                print(f"| {fa['finding'][:40]} | {k} | {va:g} | {vb:g} | {_change(va, vb, abs(vb)):.2f} |")
        print(f"| {fa['finding'][:40]} | verdict | {fa['verdict']} | {fb['verdict']} | |")
    print()


def _in_processes(fn, workers, *columns):
    """([fn(*row) for the rows of `columns`], wall time in s), in `workers` spawned processes."""
    import concurrent.futures
    import multiprocessing
    t0 = time.perf_counter()
    with concurrent.futures.ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        res = list(pool.map(fn, *columns))
    return res, time.perf_counter() - t0


def _verdict(case, speed, step, duration, kick):
    """kick_run of the default `flatwagon stability` case named `case` at `speed` (m/s) with
    `step` (s) over `duration` (s) after `kick` (m)."""
    from flatwagon_harness.studies.stability import cases, kick_run
    params = {c.name: c.params for c in cases()}[case]
    return kick_run(params.updated({"solver.step": step}), speed, kick, duration)


def stability(path, workers):
    """The `stability` section for the `flatwagon stability` output `path` (stability.json)."""
    import json
    data = json.loads(open(path).read())
    jobs = []
    for c in data["cases"]:
        runs = {round(r["speed"], 9): r for r in c["runs"]}
        lo, hi = c["bracket"]
        for v in (lo, hi):
            if v is not None:
                base = runs[round(v, 9)]
                jobs += [(c["case"], v, base, STEPS[1], data["options"]["duration"]),
                         (c["case"], v, base, STEPS[0], 2 * data["options"]["duration"])]
    res, wall = _in_processes(_verdict, workers, [j[0] for j in jobs], [j[1] for j in jobs], [j[3] for j in jobs],
                              [j[4] for j in jobs], [data["options"]["kick"]] * len(jobs))
    print(f"## Stability verdicts at the bracket ends of {path}: step and run length ({len(jobs)} runs, "
          f"{wall:.0f} s wall time, {workers} workers)\n")
    print("| case | speed (km/h) | 5e-4 s, 20 s | 1.25e-4 s, 20 s | 5e-4 s, 40 s |")
    print("|---|---|---|---|---|")
    changed = 0
    for k in range(0, len(jobs), 2):
        case, v, base = jobs[k][:3]
        fine, long_ = res[k], res[k + 1]
        changed += (fine.verdict != base["verdict"]) + (long_.verdict != base["verdict"])
        cell = lambda verdict, amp: f"{verdict} {amp * 1e3:.2f} mm"   # noqa: E731
        print(f"| {case} | {v * 3.6:.1f} | {cell(base['verdict'], base['amplitude'])} | "
              f"{cell(fine.verdict, fine.amplitude)} | {cell(long_.verdict, long_.amplitude)} |")
    print(f"\nverdicts changed: {changed} of {len(jobs)}\n")


def _method_check(case, method, speeds, options, base, profiles):
    """The runs of `method` at `speeds` (m/s) for the `flatwagon stability` case named `case`
    (base parameters `base`, the profiles of that run) at half its step: kick and irregular
    stretch one run per speed, the ramp the whole ramp-down from `speeds[-1]` (its fold)."""
    from flatwagon_harness.studies import stability as st
    params = {c.name: c.params for c in st.cases(base=base, profiles=profiles)}[case]
    params = params.updated({"solver.step": params["solver.step"] / 2})
    if method == "ramp":
        opts = {k: options[k] for k in ("v_min", "step", "tol", "kick", "duration")}
        return [str(st.ramp_down(params, speeds[-1], **opts))]
    if method == "kick":
        return [st.kick_run(params, v, options["kick"], options["duration"]).verdict for v in speeds]
    return [st.irregular_run(params, v, options["distance"], options["duration"]).verdict for v in speeds]


def stability_methods(path, workers, params_file=None):
    """The `stability_methods` section for a `flatwagon stability --method ...` output `path`
    (stability.json; `--params FILE` the parameters it ran with): per case and method, the runs
    at the two ends of its bracket (none found: its top speed; the ramp: its whole ramp-down)
    repeated at half the step: the same verdicts?"""
    import json
    from flatwagon import Parameters
    data = json.loads(open(path).read())
    opts = data["options"]
    base = Parameters.from_toml(params_file) if params_file else Parameters()
    profiles = sorted({c["case"].split(" on ")[1] for c in data["cases"] if " on " in c["case"]})
    jobs = []
    for c in data["cases"]:
        for method, m in c["methods"].items():
            mine = sorted((r for r in c["runs"] if r["method"] == method), key=lambda r: r["speed"])
            if method == "ramp":
                speeds = [opts["v_max"]]
                before = [m["text"]]
            else:
                lo, hi = m["bracket"]
                speeds = [v for v in (lo, hi) if v is not None and m["critical_speed"] is not None] or [mine[-1]["speed"]]
                at = {round(r["speed"], 9): r["verdict"] for r in mine}
                before = [at[round(v, 9)] for v in speeds]
            jobs.append((c["case"], method, speeds, before))
    res, wall = _in_processes(_method_check, workers, [j[0] for j in jobs], [j[1] for j in jobs],
                              [j[2] for j in jobs], [opts] * len(jobs), [base] * len(jobs),
                              [tuple(profiles)] * len(jobs))
    print(f"## Stability verdicts of {path} at half the step ({len(jobs)} checks, {wall:.0f} s wall time, "
          f"{workers} workers)\n")
    print("| case | method | speeds (km/h) | at the step | at half the step |")
    print("|---|---|---|---|---|")
    changed = 0
    for (case, method, speeds, before), after in zip(jobs, res):
        changed += before != after
        print(f"| {case} | {method} | {', '.join(f'{v * 3.6:.1f}' for v in speeds)} | {'; '.join(before)} | "
              f"{'; '.join(after)} |")
    print(f"\nchecks changed: {changed} of {len(jobs)}\n")


def points(specs, fmu, workers):
    """The `points` section: single points of the study's grid (speed km/h, A_x m, A_y m; its
    curve and track) at both steps: the verdict, the limiting criterion with its utilisation,
    and the largest change of any criterion's utilisation."""
    from flatwagon_harness.studies.study import study_sweep
    from flatwagon_harness.studies.sweep import make_client, run_sweep
    t0 = time.perf_counter()
    client, cluster = make_client(workers=workers)
    try:
        rows = [run_sweep(study_sweep(axes={"speed_kmh": [v], "cargo.shift_x": [ax], "cargo.shift_y": [ay],
                                            "solver.step": list(STEPS)}), fmu, client=client, progress=False)
                for v, ax, ay in specs]
    finally:
        client.close()
        cluster.close()
    print(f"## Points of the study's grid, step {STEPS[0]:g} s against {STEPS[1]:g} s "
          f"({2 * len(specs)} runs, {time.perf_counter() - t0:.0f} s wall time, {workers} workers)\n")
    print(f"| point | verdict, limiting (utilisation) at {STEPS[0]:g} s | at {STEPS[1]:g} s | "
          "largest change of a utilisation (criterion) |")
    print("|---|---|---|---|")
    for (v, ax, ay), pair in zip(specs, rows):
        coarse, fine = sorted(pair, key=lambda r: -r["solver.step"])
        cell = lambda r: f"{r['assess.verdict']}, {r['assess.limiting']} ({r['assess.utilisation']:.3f})"  # noqa: E731
        utils = [k for k in coarse if k.startswith("crit.") and k.endswith(".util")
                 and coarse[k] is not None and fine.get(k) is not None]
        worst = max(utils, key=lambda k: abs(coarse[k] - fine[k]))
        print(f"| {v:g} km/h, A_x = {ax:g} m, A_y = {ay:g} m | {cell(coarse)} | {cell(fine)} | "
              f"{abs(coarse[worst] - fine[worst]):.3f} ({worst[5:-5]}) |")
    print()


def extremes(fmu):
    """The `extremes` section (module docstring); prints a Markdown table and the sensitivity line."""
    import copy

    from flatwagon_harness.run.scenario_file import parse_scenario, steady_window
    from flatwagon_harness.run.simulation import run_fmu
    from flatwagon_harness.studies.study import study_sweep
    v = 50.0
    sweep = study_sweep(curve=round(STEADY_S * v / 3.6 + 40.0))
    point = {"speed_kmh": v, "cargo.shift_x": 0.0, "cargo.shift_y": 0.1}
    steps = (5e-4, 2.5e-4, 1.25e-4, 6.25e-5)

    def run_with(**parameters):
        data = copy.deepcopy(sweep.scenario_dict(point))
        data["parameters"].update(parameters)
        scenario = parse_scenario(data, source="extremes", base_dir=str(sweep.base_dir))
        result = run_fmu(fmu, scenario)
        assert result.error is None, result.error
        return scenario, result

    t0 = time.perf_counter()
    pairs = {h: run_with(**{"solver.step": h}) for h in steps}
    runs = {h: result for h, (_, result) in pairs.items()}
    scenario, finest = pairs[steps[-1]]
    s0, s1 = steady_window(scenario, sweep.settle, sweep.window)
    t = finest.time
    position = scenario.start + finest.outputs["position.s"]
    window = (position >= s0) & (position <= s1)
    starts = np.arange(t[window][0], t[window][-1] - 3.0, 0.5)

    def worst_rms(y, ref):
        return max(np.sqrt(np.mean((y[m] - ref[m]) ** 2)) for m in (window & (t >= a) & (t < a + 3.0) for a in starts))

    y_ref = finest.outputs["wheel.Y[1].right"]
    std_ref = y_ref[window].std()
    print(f"## One long run's extremes under step refinement (50 km/h, A_x = 0, A_y = 0.1 m; steady window "
          f"{t[window][0]:.1f}–{t[window][-1]:.1f} s, outputs every {t[1] - t[0]:g} s; "
          f"{time.perf_counter() - t0:.0f} s wall time)\n")
    print("| step (s) | Y[1].right std (kN) | min (kN) | max (kN) | largest 3 s RMS difference to the finest "
          "(% of std) | body roll std (mrad) | min (mrad) | max (mrad) |")
    print("|---|---|---|---|---|---|---|---|")
    for h, r in runs.items():
        y, roll = r.outputs["wheel.Y[1].right"][window], r.outputs["body.roll"][window]
        print(f"| {h:g} | {y.std() / 1e3:.3f} | {y.min() / 1e3:.2f} | {y.max() / 1e3:.2f} | "
              f"{100 * worst_rms(r.outputs['wheel.Y[1].right'], y_ref) / std_ref:.2f} | {roll.std() * 1e3:.3f} | "
              f"{roll.min() * 1e3:.3f} | {roll.max() * 1e3:.3f} |")
    mass = sweep.scenario_dict(point)["parameters"]["cargo.mass"]
    _, moved = run_with(**{"cargo.mass": mass * (1 + 1e-8), "solver.step": steps[0]})
    y0, y1 = runs[steps[0]].outputs["wheel.Y[1].right"], moved.outputs["wheel.Y[1].right"]
    growth = []
    for tt in (12.0, 18.0, 24.0, 30.0, 36.0):
        m = window & (t >= tt - 1.5) & (t < tt + 1.5)
        growth.append(f"{tt:g} s: {np.sqrt(np.mean((y1[m] - y0[m]) ** 2)) / y0[window].std():.1e}")
    print(f"\ncargo mass changed by 1e-8 of its value (step {steps[0]:g} s), RMS difference of Y[1].right "
          f"over 3 s / its std, around " + ", ".join(growth) + "\n")


def main(argv):
    fmu = take_option(argv, "--fmu", "dist/FlatWagon.fmu", str)
    workers = take_option(argv, "--workers", 2, int)
    if not argv or "short" in argv:
        short()
    if "study" in argv:
        study(fmu, workers)
    if "stability" in argv:
        stability(argv[argv.index("stability") + 1], workers)
    if "stability_methods" in argv:
        stability_methods(argv[argv.index("stability_methods") + 1], workers, take_option(argv, "--params", None, str))
    if "points" in argv:
        specs = []
        for arg in argv[argv.index("points") + 1:]:
            try:
                specs.append(tuple(float(x) for x in arg.split(",")))
            except ValueError:
                break
        if not specs or any(len(spec) != 3 for spec in specs):
            raise SystemExit("points: give one or more SPEED_KMH,A_X,A_Y (km/h, m, m), e.g. points 50,1.5,0.2")
        points(specs, fmu, workers)
    if "extremes" in argv:
        extremes(fmu)


if __name__ == "__main__":
    import sys
    main(sys.argv[1:])
