"""`flatwagon demo --out DIR [--quick]`: the paper's headline study on the FMU (docs/study.md).

63 t cargo, R = 600 m curve with 100 mm cant, ORE B176 low, 50-90 km/h, CoM shifts within and
beyond the loading rules, through the sweep machinery (dask), and for every shift the
tangent-track stability map (kick runs at 50-120 km/h, docs/stability.md). Writes into DIR
the sweep table (results.parquet, with --csv results.csv, scenarios/), body.png, bogies.png,
safety.png, admissible.png, stability_map.png, comparison.md (the paper's findings vs this
model, computed) and study.json.
"""
from __future__ import annotations

from pathlib import Path

from ..run.simulation import DEFAULT_FMU, check_fmu
from ..studies.study import run_study


def add_parser(sub):
    p = sub.add_parser("demo", help="the paper's study: curve, 50-90 km/h, CoM shifts (plots, comparison)",
                       description=__doc__.split("\n\n")[0].split(": ", 1)[1])
    p.add_argument("--out", metavar="DIR", required=True, help="output folder (created if needed)")
    p.add_argument("--quick", action="store_true", help="a 4-run grid for CI (well under 2 minutes)")
    p.add_argument("--workers", metavar="N", type=int, default=None, help="LocalCluster processes (default: CPUs)")
    p.add_argument("--scheduler", metavar="ADDRESS", default=None, help="an existing dask scheduler")
    p.add_argument("--fmu", metavar="PATH", default=str(DEFAULT_FMU), help="FMU (default %(default)s)")
    p.add_argument("--csv", action="store_true", help="write the sweep table as results.csv too")
    p.add_argument("--profile", default=None, metavar="NAME",
                   help="wheel/rail profile pair (contact.profile: paper or a shipped pair; default: the model's)")
    p.add_argument("--paper", action="store_true",
                   help="on the paper's variant (flatwagon.PAPER_VARIANT: constant centre-plate moment, square bogie, "
                        "the profile formula with Carter's creep) instead of the defaults")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=main)


def main(args) -> int:
    fmu = check_fmu(args.fmu)
    rows, found, wall = run_study(args.out, fmu=fmu, quick=args.quick, workers=args.workers,
                                  scheduler=args.scheduler, progress=not args.no_progress, with_csv=args.csv,
                                  profile=args.profile, paper=args.paper)
    failed = sum(r["status"] != "ok" for r in rows)
    print(f"headline study{' (quick)' if args.quick else ''}: {len(rows)} runs, {failed} failed; wall time "
          f"{wall['sweep']:.1f} s curve sweep + {wall['stability_map']:.1f} s stability map = {wall['total']:.1f} s; "
          f"wrote {Path(args.out)}")
    for f in found:
        print(f"  {f['verdict']:>10s}: {f['finding']}")
    return 0
