"""Whether a loading plan may run up to a speed: the loading rules and the test programme
of docs/assessment.md ("The test programme") on the FMU, for `flatwagon check-loading`.

    res = check_loading(plan, speed_max=90.0)       # plan: cargo.mass, .shift_x, .shift_y, .height
    print(format_result(res))

The programme (tangent track up to the speed, curves of both hands at the cant-deficiency
limit and below the balance speed, tangent at 1.1 times the speed for running stability: EN
14363's instability criterion on its irregular track, and the time-domain critical speed, the
lowest of the kick, ramp-down and irregular-stretch methods, on the native model) runs as a sweep (studies/sweep.py: dask workers, one table); every run is assessed by
studies/assessment.py. The verdict is PASS only when the rules and every criterion of every
run pass, and the limiting criterion is the one of the highest utilisation.
"""
from __future__ import annotations

import json
import math
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from ..run.limits import LIMITS, G, Limits, describe_overrides
from .assessment import add_criterion, hunting_criterion
from .stability import KMH, lowest_on_grid
from .sweep import Sweep, run_sweep, write_table

DESIGN_SPEED_KMH = 120.0          # design speed of the flat wagon 13-4012
A_Q_MAX = 0.7                     # m/s², unbalanced lateral acceleration of the curve runs (≈ 114 mm cant deficiency)
CURVES = ((600.0, 0.100), (350.0, 0.120))   # radius (m), cant (m): main-line curves of 1520 mm track
EXCESS_FACTOR = 0.7               # curve runs below the balance speed (cant excess) at 0.7 × it
TANGENT_FRACTIONS = (0.5, 0.75, 1.0)
STABILITY_FACTOR = 1.1
IRREGULARITIES = {"spectrum": "ORE-B176-low", "seed": 1}
STABILITY_CRITERIA = ("run.completed", "1520.derailment", "en.instability", "stability.hunting")
HUNTING_TOP_KMH = 160.0           # the ramp-down's start (flatwagon stability's default top speed)


def programme(speed_max: float, quick: bool = False) -> list[dict]:
    """The test cases: dicts with case, speed_kmh, radius (m, sign = hand; inf on tangent), cant."""
    half_rail = 0.8
    cases = []
    fractions = (1.0,) if quick else TANGENT_FRACTIONS
    for f in fractions:
        cases.append({"case": "tangent", "speed_kmh": round(f * speed_max, 1), "radius": math.inf, "cant": 0.0})
    cases.append({"case": "stability", "speed_kmh": round(STABILITY_FACTOR * speed_max, 1), "radius": math.inf,
                  "cant": 0.0})
    for radius, cant in CURVES[1:] if quick else CURVES:
        v_bal = math.sqrt(G * cant / (2 * half_rail) * radius) * 3.6
        v_def = math.sqrt((A_Q_MAX + G * cant / (2 * half_rail)) * radius) * 3.6
        speeds = [round(EXCESS_FACTOR * v_bal, 1)] + ([] if quick else [min(speed_max, v_def)])
        for hand in ((1.0,) if quick else (1.0, -1.0)):
            for v in speeds:
                cases.append({"case": "curve", "speed_kmh": round(v, 1), "radius": hand * radius, "cant": cant})
    return cases


def scenario_dict(case: dict, plan: dict, quick: bool, limits: dict | None = None) -> dict:
    """The scenario (TOML dict, docs/scenarios.md) of one test case for the plan; `limits` the
    user's overrides of the criteria's limits (harness/run/limits.py), passed as [assessment.limits]."""
    if case["case"] == "curve":
        # the quick curve is shorter, not sharper: the same 60 m transition
        tangent, transition, curve = (10.0, 60.0, 60.0) if quick else (30.0, 60.0, 200.0)
        segs = [{"type": "tangent", "length": tangent},
                {"type": "transition", "length": transition, "radius": case["radius"], "cant": case["cant"]},
                {"type": "curve", "length": curve, "radius": case["radius"], "cant": case["cant"]}]
        distance = tangent + transition + curve - 6.0
    else:
        length = 130.0 if quick else 400.0       # ≥ the 100 m window of the instability criterion
        segs = [{"type": "tangent", "length": length}]
        distance = length - 6.0
    return {"name": f"check-loading {case['case']} {case['speed_kmh']:g} km/h",
            "run": {"speed_kmh": case["speed_kmh"], "distance": distance, "communication_step": 0.001,
                    "output_interval": 0.005},
            # the wheel forces decide the verdict: the 0.5 ms step of docs/solver.md
            "parameters": {**plan, "solver.step": 5e-4},
            "track": {"segments": segs, "irregularities": dict(IRREGULARITIES)},
            **({"assessment": {"limits": dict(limits)}} if limits else {})}


class Programme(Sweep):
    """The test programme as a sweep: its points are the cases, each with its own scenario."""

    def __init__(self, plan: dict, speed_max: float, quick: bool = False, limits: dict | None = None):
        self.plan, self.quick, self.limits, self.cases = plan, quick, limits, programme(speed_max, quick)
        super().__init__(name="check-loading", description="", base={}, base_dir=Path("."), axes={})
        self.points = [dict(c) for c in self.cases]

    def scenario_dict(self, point: dict) -> dict:
        return scenario_dict(point, self.plan, self.quick, self.limits)


def hunting(plan: dict, speed_kmh: float, quick: bool = False) -> dict:
    """stability.hunting of the stability case: the lowest of the kick, ramp-down (from
    HUNTING_TOP_KMH) and irregular-stretch methods (studies/stability.py) on the native model of
    the plan at the case's speed, next to the run's EN 14363 instability criterion on irregular
    track (quick: 5 s runs, 100 m stretch)."""
    from flatwagon import Parameters
    params = Parameters({**plan, "solver.step": 5e-4})
    speeds = sorted({speed_kmh, max(speed_kmh, HUNTING_TOP_KMH)})
    opts = {"duration": 5.0, "distance": 100.0} if quick else {}
    _, cs, _ = lowest_on_grid(params, [v * KMH for v in speeds], **opts)
    return hunting_criterion(speed_kmh * KMH, cs)


def rules(plan: dict, params, lim: Limits | None = None) -> list[dict]:
    """The loading rules' limits on the plan (rule_* of harness/run/limits.py), as criteria
    (utilisation = value/limit)."""
    lim = lim or Limits()
    m, ax, ay, h = plan["cargo.mass"], plan["cargo.shift_x"], plan["cargo.shift_y"], plan["cargo.height"]
    dp = m * abs(ax) / params["wagon.half_base"] / 1e3        # t, lever rule between the bogies
    # centre of mass of the loaded wagon: cargo, body, and the bogies at the axle height
    bogie = 2 * (params["bolster.mass"] + 2 * params["sideframe.mass"] + 2 * params["wheelset.mass"])
    masses = [(m, h), (params["body.mass"], params["body.height"]), (bogie, params["wheel.radius"])]
    hc = sum(mm * hh for mm, hh in masses) / sum(mm for mm, _ in masses)
    out = []
    for cid, name, what, value in (
            ("rules.shift_y", "rule_shift_y", "lateral shift of the cargo's centre of mass |A_y|", abs(ay)),
            ("rules.bogie_difference", "rule_bogie_difference", "load difference between the bogies m_g|A_x|/ℓ", dp),
            ("rules.height", "rule_height", "centre-of-mass height of the loaded wagon above rail", hc)):
        out.append({"id": cid, "what": what, "value": value, "limit": lim[name], "unit": LIMITS[name].unit,
                    "utilisation": value / lim[name], "passed": value <= lim[name],
                    "overridden": name in lim.overridden})
    return out


def relevant(row: dict) -> list[tuple[str, float]]:
    """(criterion, utilisation) the verdict takes from one run: all of them, or for the stability
    runs above the design speed only the instability and derailment criteria."""
    ids = [k[5:-5] for k in row if k.startswith("crit.") and k.endswith(".util")]
    if row.get("case") == "stability":
        ids = [i for i in ids if i in STABILITY_CRITERIA]
    return [(i, row[f"crit.{i}.util"]) for i in ids if row.get(f"crit.{i}.util") is not None]


def case_result(row: dict) -> dict:
    """One run of the programme: its case, status, and verdict and limiting criterion over the
    criteria that count for it (relevant)."""
    c = {k: row.get(k) for k in ("case", "speed_kmh", "radius", "cant", "status", "error")}
    items = relevant(row) if row.get("assess.verdict") is not None else []
    worst = max(items, key=lambda it: it[1], default=(None, None))
    c.update({"verdict": None if not items else ("pass" if worst[1] <= 1.0 else "fail"),
              "limiting": worst[0], "utilisation": worst[1]})
    return c


def case_label(row: dict) -> str:
    """'curve 40.4 km/h R = 350 m left': the case of a programme run, its speed and its curve."""
    r_ = row["radius"]
    return f"{row['case']} {row['speed_kmh']:g} km/h" + (
        f" R = {abs(r_):g} m {'left' if r_ > 0 else 'right'}" if math.isfinite(r_) else "")


def verdict(rows: list[dict], rule_crit: list[dict]) -> dict:
    items = [(c["id"], c["utilisation"], "loading rules") for c in rule_crit]
    for r in rows:
        where = case_label(r)
        if r.get("assess.verdict") is None:
            items.append(("run.completed", math.inf, where + f" ({r.get('error') or r['status']})"))
            continue
        items += [(cid, u, where) for cid, u in relevant(r)]
    worst = max(items, key=lambda it: it[1])
    failed = sorted({f"{cid} ({where})" for cid, u, where in items if u > 1.0})
    return {"verdict": "fail" if failed else "pass", "limiting": worst[0], "utilisation": worst[1],
            "limiting_case": worst[2], "failed": failed}


def verdict_table(rows: list[dict], rule_crit: list[dict]):
    """The verdict as a table for plots.plot_verdict: (run labels, criteria, utilisation runs ×
    criteria with nan where a criterion does not count for a run, each run's limiting column);
    the loading rules are the last row."""
    columns, util_of = ["run.completed"], []
    for r in rows:
        u = dict(relevant(r)) if r.get("assess.verdict") is not None else {"run.completed": math.inf}
        columns += [c for c in (k[5:-5] for k in r if k.startswith("crit.") and k.endswith(".util"))
                    if c not in columns]                  # in the order of the criteria, n/a ones too
        util_of.append(u)
    columns = [c for c in columns if any(c in u for u in util_of)] + [c["id"] for c in rule_crit]
    util_of.append({c["id"]: c["utilisation"] for c in rule_crit})
    util = np.array([[u.get(c, math.nan) for c in columns] for u in util_of], float)
    limiting = [None if not u else columns.index(max(u, key=u.get)) for u in util_of]
    return [case_label(r) for r in rows] + ["loading rules"], columns, util, limiting


def check_loading(plan: dict, speed_max: float, *, quick=False, workers=None, scheduler=None, client=None,
                  fmu="dist/FlatWagon.fmu", out=None, progress=True, limits: dict | None = None) -> dict:
    """Run the programme for `plan` (parameter name -> value) up to speed_max (km/h) on a new
    LocalCluster of `workers`, the cluster at `scheduler`, or a given dask `client`; `limits`
    overrides the criteria's limits (harness/run/limits.py); the stability case's native runs
    (hunting) go in a thread of this process meanwhile. With `out`, writes the runs' table,
    check_loading.json and the verdict chart verdict.png there."""
    from flatwagon import Parameters
    params = Parameters(plan)
    lim = Limits(limits)
    prog = Programme(plan, speed_max, quick, limits)
    t0 = time.perf_counter()
    # the stability case's native runs here while the workers run the FMU's, not after them
    with ThreadPoolExecutor(max_workers=1) as pool:
        pending = {c["speed_kmh"]: pool.submit(hunting, plan, c["speed_kmh"], quick)
                   for c in prog.points if c["case"] == "stability"}
        rows = run_sweep(prog, fmu, workers=workers, scheduler=scheduler, client=client, progress=progress)
        for r in rows:
            if r.get("case") == "stability" and r.get("assess.verdict") is not None:
                add_criterion(r, pending[r["speed_kmh"]].result())
    wall = time.perf_counter() - t0
    rule_crit = rules(plan, params, lim)
    res = {"plan": plan, "speed_max_kmh": speed_max, "quick": quick, "runs": len(rows), "wall_time_s": wall,
           "rules": rule_crit, **verdict(rows, rule_crit),
           "limits_overridden": describe_overrides(lim.overridden),
           "cases": [case_result(r) for r in rows]}
    if out is not None:
        out = Path(out)
        write_table(rows, out, axes=["case", "speed_kmh", "radius", "cant"])
        from ..run.summary import _clean
        (out / "check_loading.json").write_text(json.dumps(_clean(res), indent=2) + "\n", encoding="utf-8")
        from .figures import plot_verdict
        p = res["plan"]
        plot_verdict(out / "verdict.png", *verdict_table(rows, rule_crit),
                     title=f"check-loading: m_g = {p['cargo.mass'] / 1e3:g} t, A_x = {p['cargo.shift_x']:g} m, "
                           f"A_y = {p['cargo.shift_y']:g} m, h = {p['cargo.height']:g} m, up to {speed_max:g} km/h: "
                           f"{res['verdict'].upper()}")
    return res


def format_result(res: dict) -> str:
    p = res["plan"]
    lines = [f"loading plan: m_g = {p['cargo.mass'] / 1e3:g} t, A_x = {p['cargo.shift_x']:g} m, "
             f"A_y = {p['cargo.shift_y']:g} m, h = {p['cargo.height']:g} m; up to {res['speed_max_kmh']:g} km/h"
             + (" (quick programme)" if res["quick"] else ""), "loading rules:"]
    for c in res["rules"]:
        lines.append(f"  {c['what']:55s} {c['value']:7.3g} {c['unit']:2s} <= {c['limit']:g}  "
                     f"{'pass' if c['passed'] else 'FAIL'}")
    lines.append("test programme:")
    for c in res["cases"]:
        r = c["radius"]
        track = "tangent" if r is None or not math.isfinite(r) else \
            f"R = {abs(r):g} m {'left' if r > 0 else 'right'}, h = {c['cant'] * 1e3:g} mm"
        util = c["utilisation"]
        lines.append(f"  {c['case']:9s} {c['speed_kmh']:6.1f} km/h  {track:28s} "
                     f"{(c['verdict'] or c['status']).upper():5s} limiting {c['limiting']} "
                     f"({'—' if util is None else f'{util:.2f}'})")
    lines.append(f"VERDICT: {res['verdict'].upper()}; limiting criterion {res['limiting']} "
                 f"(utilisation {res['utilisation']:.2f}, {res['limiting_case']})")
    if res["failed"]:
        lines.append("failed: " + "; ".join(res["failed"]))
    if res["limits_overridden"]:
        lines.append("limits overridden by the user: " + "; ".join(res["limits_overridden"]))
    lines.append(f"{res['runs']} runs, {res['wall_time_s']:.0f} s wall time")
    return "\n".join(lines)


def default_folder(plan: dict, speed_max: float, quick: bool) -> str:
    """'check-loading_m63t_ax0.77_ay0.1_h2.3_v90': the results folder `flatwagon check-loading`
    names after the plan and the speed."""
    return (f"check-loading_m{plan['cargo.mass'] / 1e3:g}t_ax{plan['cargo.shift_x']:g}_ay{plan['cargo.shift_y']:g}"
            f"_h{plan['cargo.height']:g}_v{speed_max:g}" + ("_quick" if quick else "")
            + (f"_{plan['contact.profile']}" if "contact.profile" in plan else ""))
