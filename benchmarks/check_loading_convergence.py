"""Is the check-loading verdict converged under step refinement?

Runs the test programme of `flatwagon check-loading` (docs/assessment.md) for one loading plan
twice, at the programme's internal step (solver.step = 5e-4 s) and at a step `--factor` times
finer, and prints per run and criterion the utilisation at both steps and their difference, the
limiting criterion of each run at both steps, and the verdicts. A verdict that changes, or a
utilisation near 1 that moves across it, is a defect of the step, not of the plan.

    python benchmarks/check_loading_convergence.py --shift-y 0.1 [--factor 4] [--quick] [--profile NAME]
"""
from __future__ import annotations

import argparse
import math
import time

from flatwagon.parameters import profile_parameters
from flatwagon_harness.studies import check_loading as cl
from flatwagon_harness.studies.sweep import run_sweep

DEFAULT_STEP = 5e-4


class RefinedProgramme(cl.Programme):
    """The programme with every run's internal step replaced."""

    def __init__(self, plan, speed_max, quick, step):
        super().__init__(plan, speed_max, quick)
        self.step = step

    def scenario_dict(self, point):
        d = super().scenario_dict(point)
        d["parameters"]["solver.step"] = self.step
        return d


def run(plan, speed_max, quick, step):
    t0 = time.perf_counter()
    rows = run_sweep(RefinedProgramme(plan, speed_max, quick, step), "dist/FlatWagon.fmu", progress=False)
    return rows, time.perf_counter() - t0


def utilisations(row):
    return {k[5:-5]: v for k, v in row.items() if k.startswith("crit.") and k.endswith(".util") and v is not None}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--mass", type=float, default=63000.0, help="cargo mass, kg")
    ap.add_argument("--shift-x", type=float, default=0.77, help="A_x, m")
    ap.add_argument("--shift-y", type=float, default=0.1, help="A_y, m")
    ap.add_argument("--height", type=float, default=2.3, help="cargo centre of mass above rail, m")
    ap.add_argument("--speed-max", type=float, default=90.0, help="km/h")
    ap.add_argument("--factor", type=int, default=4, help="refinement of the step")
    ap.add_argument("--quick", action="store_true", help="the 3-run programme")
    ap.add_argument("--profile", default=None, help="contact.profile (default: the model's), as check-loading's")
    a = ap.parse_args(argv)
    plan = {"cargo.mass": a.mass, "cargo.shift_x": a.shift_x, "cargo.shift_y": a.shift_y, "cargo.height": a.height}
    if a.profile is not None:
        plan.update(profile_parameters(a.profile))
    fine_step = DEFAULT_STEP / a.factor
    coarse, t_c = run(plan, a.speed_max, a.quick, DEFAULT_STEP)
    fine, t_f = run(plan, a.speed_max, a.quick, fine_step)
    print(f"plan {plan}, up to {a.speed_max:g} km/h; steps {DEFAULT_STEP:g} s ({t_c:.0f} s wall) and "
          f"{fine_step:g} s ({t_f:.0f} s wall)\n")
    print("| run | limiting at 5e-4 s (utilisation) | limiting at the fine step | largest change of a "
          "utilisation (criterion) |")
    print("|---|---|---|---|")
    worst = 0.0
    verdicts = []
    for rc, rf in zip(coarse, fine):
        lc = cl.case_result(rc)
        where = cl.case_label(rc)
        uc, uf = utilisations(rc), utilisations(rf)
        diffs = {k: abs(uc[k] - uf[k]) for k in uc.keys() & uf.keys()}
        k_max = max(diffs, key=diffs.get, default=None)
        worst = max(worst, diffs.get(k_max, 0.0))
        lf = cl.case_result(rf)
        verdicts.append((lc["verdict"], lf["verdict"]))
        print(f"| {where} | {lc['limiting']} ({lc['utilisation']:.3f}) | {lf['limiting']} "
              f"({lf['utilisation']:.3f}) | {diffs.get(k_max, math.nan):.3f} ({k_max}) |")
    print(f"\nlargest change of any utilisation: {worst:.3f}; run verdicts changed: "
          f"{sum(a != b for a, b in verdicts)} of {len(verdicts)}")


if __name__ == "__main__":
    main()
