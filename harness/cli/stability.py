"""`flatwagon stability --out DIR`: nonlinear critical speed on tangent track (docs/stability.md).

For the empty wagon and the loaded one on an (A_x, A_y) grid: the lowest speed at which the
motion after a lateral kick of the wheelsets (or after an irregular stretch, --method irregular)
does not decay (bisection over constant-speed runs of the native model), or at which a limit
cycle dies as the speed is stepped down (--method ramp); with --method all each of them and the
lowest; next to the linear critical speeds of flatwagon.linear (sliding limit:
dry friction left out; stuck limit: the friction elements stuck on their pre-slip stiffness). Prints the table and
writes into DIR stability.csv (every run: speed, verdict, amplitude), stability.json and
stability.png.
"""
from __future__ import annotations

import json
import time
from pathlib import Path

from flatwagon import Parameters
from flatwagon.parameters import BY_NAME

from ..studies.figures import plot_stability
from ..studies.stability import (DECAY_RATE, KMH, METHODS, SENSITIVITY, cases, sensitivity, sensitivity_table,
                                 stability_study, write_runs)


def _floats(text):
    try:
        return tuple(float(x) for x in text.split(","))
    except ValueError:
        raise ValueError(f"expected comma-separated numbers, got {text!r}") from None


def profile_list(text) -> tuple[str, ...]:
    """--profile's comma-separated contact.profile names, each checked (ParameterError naming
    the allowed ones); () for None."""
    if text is None:
        return ()
    names = tuple(x.strip() for x in text.split(","))
    for name in names:
        Parameters({"contact.profile": name})
    return names


def add_parser(sub):
    p = sub.add_parser("stability", help="nonlinear critical speed on tangent track (time domain) next to the linear one",
                       description=__doc__.split("\n\n")[1].replace("\n", " "))
    p.add_argument("--out", metavar="DIR", required=True, help="output folder (created if needed)")
    p.add_argument("--shift-x", metavar="LIST", default="0,0.77", help="A_x values, m (default %(default)s)")
    p.add_argument("--shift-y", metavar="LIST", default="0,0.1,0.2", help="A_y values, m (default %(default)s)")
    p.add_argument("--v-min", type=float, default=40.0, help="lowest speed, km/h (default %(default)s)")
    p.add_argument("--v-max", type=float, default=160.0, help="highest speed, km/h (default %(default)s)")
    p.add_argument("--step", type=float, default=20.0, help="scan step, km/h (default %(default)s)")
    p.add_argument("--tol", type=float, default=2.0, help="bisection tolerance, km/h (default %(default)s)")
    p.add_argument("--kick", type=float, default=5.0, help="lateral kick of the wheelsets, mm (default %(default)s)")
    p.add_argument("--duration", type=float, default=20.0, help="simulated time per run, s (default %(default)s)")
    p.add_argument("--method", metavar="M[,M...]", default=None,
                   help="kick, ramp (down from a limit cycle), irregular (stretch then ideal track), a comma-separated "
                        "list of them or all; the lowest of them reported (default kick; ramp,irregular with "
                        "--sensitivity)")
    p.add_argument("--sensitivity", action="store_true",
                   help="instead of the grid: the empty and the loaded centred wagon with each estimated parameter "
                        "that moves the critical speed at x0.5 and x2 (sensitivity.md, sensitivity.json)")
    p.add_argument("--parameters", metavar="LIST", default=",".join(SENSITIVITY),
                   help="with --sensitivity: the parameters varied, comma-separated (default: every estimated one "
                        "that moves the critical speed, %(default)s)")
    p.add_argument("--distance", type=float, default=500.0,
                   help="irregular stretch (ORE B176 low) before the ideal track, m (default %(default)s)")
    p.add_argument("--params", default=None, help="parameters TOML (default: the defaults)")
    p.add_argument("--profile", metavar="LIST", default=None,
                   help="contact.profile names, comma-separated: every case on each (default: the parameters')")
    p.add_argument("--workers", metavar="N", type=int, default=2, help="worker processes (default %(default)s)")
    p.set_defaults(func=main)


def main(args) -> int:
    if not 0 < args.kick < 20:
        raise ValueError(f"--kick = {args.kick!r} mm is outside (0, 20) mm")
    if not args.duration >= 2:
        raise ValueError(f"--duration = {args.duration!r} s must be at least 2 s")
    base = Parameters.from_toml(args.params) if args.params else Parameters()
    case_list = cases(_floats(args.shift_x), _floats(args.shift_y), base, profile_list(args.profile))
    options = {"v_min": args.v_min * KMH, "v_max": args.v_max * KMH, "step": args.step * KMH,
               "tol": args.tol * KMH, "kick": args.kick * 1e-3, "duration": args.duration,
               "distance": args.distance}
    methods = _methods(args.method or ("ramp,irregular" if args.sensitivity else "kick"))
    if args.sensitivity:
        return _sensitivity(args, base, options, methods)
    t0 = time.time()
    rows = stability_study(case_list, workers=args.workers, methods=methods, **options)
    wall = time.time() - t0
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_runs(rows, out / "stability.csv")
    (out / "stability.json").write_text(json.dumps({"options": options, "methods": methods, "cases": rows}, indent=1))
    plot_stability(rows, out / "stability.png", options)
    print(format_table(rows, options))
    print(f"{sum(len(r['runs']) for r in rows)} runs, {wall:.0f} s wall time; wrote {out}")
    return 0


def _methods(text: str) -> tuple:
    methods = METHODS if text == "all" else tuple(m.strip() for m in text.split(","))
    bad = [m for m in methods if m not in METHODS]
    if bad or not methods:
        raise ValueError(f"--method = {text!r}: allowed {', '.join(METHODS)}, a comma-separated list of them, or all")
    return methods


def _sensitivity(args, base, options, methods) -> int:
    t0 = time.time()
    names = tuple(n.strip() for n in args.parameters.split(",") if n.strip())
    unknown = [n for n in names if n not in BY_NAME]
    if unknown or not names:
        raise ValueError(f"--parameters = {args.parameters!r}: {', '.join(unknown) or 'empty'} not a parameter "
                         f"(the estimated ones that move the critical speed: {', '.join(SENSITIVITY)})")
    rows = sensitivity(base, names, methods=methods, workers=args.workers, **options)
    wall = time.time() - t0
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    table = sensitivity_table(rows)
    (out / "sensitivity.md").write_text(
        f"Critical speed, the lowest of {' and '.join(methods)}, {options['v_min'] / KMH:g}-{options['v_max'] / KMH:g} km/h, "
        f"tolerance {options['tol'] / KMH:g} km/h, {options['duration']:g} s per speed "
        f"(`flatwagon stability --sensitivity`; {wall:.0f} s wall time, {args.workers} workers):\n\n" + table,
        encoding="utf-8")
    (out / "sensitivity.json").write_text(json.dumps({"options": options, "methods": methods, "wall_time_s": wall,
                                                       "rows": rows}, indent=1))
    print(table + f"{sum(len(r['runs']) for r in rows)} runs, {wall:.0f} s wall time; wrote {out}")
    return 0


def format_table(rows, options) -> str:
    head = (f"critical speed on tangent track, kick {options['kick'] * 1e3:g} mm, {options['duration']:g} s "
            f"per run ('decays': amplitude falls at ≥ {DECAY_RATE:g} 1/s over the second half)")
    lines = [head, f"{'case':28s} {'time domain (nonlinear, lowest)':44s} {'linear, sliding limit':22s} "
                   "linear, stuck limit"]
    for r in rows:
        lines.append(f"{r['case']:28s} {r['text']:44s} {r['linear_sliding_text']:22s} {r['linear_stuck_text']}")
        for method, m in r["methods"].items():
            lines.append(f"    {method}: {m['text']}; runs: " + "; ".join(
                f"{run['speed'] * 3.6:.1f} {run['verdict']} {run['amplitude'] * 1e3:.2f} mm"
                for run in r["runs"] if run["method"] == method))
    return "\n".join(lines)
