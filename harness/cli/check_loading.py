"""`flatwagon check-loading --mass M --shift-x AX --shift-y AY --height H [--speed-max V]`.

May this loading plan run, up to V? The plan is checked against the loading rules (lateral
shift, load difference between the bogies, centre-of-mass height) and run through a test
programme on the FMU (docs/assessment.md, "The test programme"): tangent track at speeds up
to V, curves of both hands at the speed of the cant-deficiency limit and below the balance
speed, and tangent track at 1.1 V for running stability. Every run goes through the sweep
machinery (dask workers, one table) and is assessed against the norms
(docs/assessment.md); the verdict is PASS only when the rules and every criterion of every
run pass, and the limiting criterion is the one of the highest utilisation.
"""
from __future__ import annotations

from pathlib import Path

from flatwagon import Parameters
from flatwagon.parameters import profile_parameters

from ..run.limits import read_limits
from ..studies.check_loading import DESIGN_SPEED_KMH, STABILITY_FACTOR, check_loading, default_folder, format_result


def add_parser(sub):
    p = sub.add_parser("check-loading", help="may a loading plan run? the loading rules and the norms' test programme",
                       description=__doc__.split("\n\n")[1].replace("\n", " "),
                       epilog="Test programme and criteria: docs/assessment.md.")
    p.add_argument("--mass", type=float, required=True, metavar="M", help="cargo mass, kg")
    p.add_argument("--shift-x", type=float, required=True, metavar="AX", help="longitudinal CoM shift A_x, m (+ front)")
    p.add_argument("--shift-y", type=float, required=True, metavar="AY", help="lateral CoM shift A_y, m (+ left)")
    p.add_argument("--height", type=float, required=True, metavar="H", help="cargo centre of mass above rail, m")
    p.add_argument("--speed-max", type=float, default=DESIGN_SPEED_KMH, metavar="V",
                   help="highest running speed to check, km/h (default: the design speed, %(default)g)")
    p.add_argument("--quick", action="store_true",
                   help="reduced programme (3 short runs: tangent at V, stability, the R = 350 m curve below its "
                        "balance speed), for tests and a first look")
    p.add_argument("--out", metavar="DIR", default=None,
                   help="where to write the runs' table, check_loading.json and the verdict chart verdict.png "
                        "(default: out/check-loading_<plan>, named after the plan and the speed)")
    p.add_argument("--limits", metavar="FILE", default=None,
                   help="TOML file of limits overriding the standards' (name = value; docs/assessment.md, \"Limits\")")
    p.add_argument("--workers", type=int, default=None, metavar="N", help="worker processes (default: the CPU count)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS", help="an existing dask scheduler")
    p.add_argument("--profile", default=None, metavar="NAME",
                   help="wheel/rail profile pair (contact.profile: paper or a shipped pair; default: the model's)")
    p.add_argument("--fmu", default="dist/FlatWagon.fmu", metavar="PATH", help="FMU (default %(default)s)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=main)


def main(args) -> int:
    if not 0 < args.speed_max <= 216 / STABILITY_FACTOR:
        raise ValueError(f"--speed-max = {args.speed_max:g}: allowed (0, {216 / STABILITY_FACTOR:.0f}] km/h "
                         f"(the stability runs go {STABILITY_FACTOR:g} times faster)")
    plan = {"cargo.mass": args.mass, "cargo.shift_x": args.shift_x, "cargo.shift_y": args.shift_y,
            "cargo.height": args.height}
    if args.profile is not None:
        plan.update(profile_parameters(args.profile))
    Parameters(plan)                    # a bad value: the parameter's name and range, before any run
    limits = read_limits(args.limits) if args.limits else None
    out = Path(args.out) if args.out else Path("out") / default_folder(plan, args.speed_max, args.quick)
    res = check_loading(plan, args.speed_max, quick=args.quick, workers=args.workers, scheduler=args.scheduler,
                        fmu=args.fmu, out=out, progress=not args.no_progress, limits=limits)
    print(format_result(res))
    print(f"wrote results.parquet, check_loading.json and verdict.png in {out}")
    return 0 if res["verdict"] == "pass" else 1
