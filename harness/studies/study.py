"""The headline study (the paper's findings, docs/study.md) redone on the FMU through the sweep machinery.

    rows, findings = run_study("out/demo", fmu="dist/FlatWagon.fmu", quick=False)

63 t cargo, a left-hand curve R = 600 m with 100 mm cant (a normal main-line freight curve on
1520 mm track: the balance speed √(g·h·R/2s) = 69 km/h lies inside the 50–90 km/h range,
so the runs go from a_q = −0.29 m/s² at 50 km/h to +0.43 m/s² at 90 km/h),
ORE B176 low irregularities, speeds 50–90 km/h, longitudinal shifts A_x ∈ {0, 0.77, 1.5} m
(centred, the 10 t bogie-difference limit, twice it) × lateral A_y from −0.2 to +0.2 m
(+ = left = toward the inner rail; the rule allows ≤ 0.1 m). Each run is evaluated over the
steady part of the curve (every wheelset on the circular curve, 20 m after entry): mean, std,
min, max. Every loading of the grid also gets a tangent-track stability map: the lowest of the
critical speeds of the kick, the ramp-down and the irregular-stretch methods (studies/stability.py)
bracketed on the grid 50–120 km/h; a point of the curve grid whose speed hunts on tangent track is
not admissible (criterion `stability.hunting`). The findings of the paper are checked against
these numbers by `findings(rows, stability)`.
"""
from __future__ import annotations

import json
import math
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np

from flatwagon import PAPER_VARIANT, Parameters
from flatwagon.parameters import profile_parameters

from ..run.limits import LIMITS
from .assessment import add_criterion, hunting_criterion
from .stability import KMH, METHODS, CriticalSpeed, lowest_on_grid
from .sweep import make_client, parse_sweep, run_sweep, write_table

RADIUS, CANT = 600.0, 0.100
AY_RULE, AX_RULE = 0.10, 0.77
# the study's model at a fixed step, whatever the default: at 0.5 ms the window statistics,
# the comparison table and the verdicts are within 2 % of a 4× finer step (docs/study.md,
# "Convergence")
PARAMETERS = {"cargo.mass": 63000.0, "solver.step": 5e-4}

FULL = {"speed_kmh": [50.0, 60.0, 70.0, 80.0, 90.0], "cargo.shift_x": [0.0, 0.77, 1.5],
        "cargo.shift_y": [-0.2, -0.15, -0.1, -0.05, 0.0, 0.05, 0.1, 0.15, 0.2]}
QUICK = {"speed_kmh": [50.0, 90.0], "cargo.shift_x": [0.77], "cargo.shift_y": [-0.1, 0.1]}
# tangent-track stability map: speeds (km/h), simulated time per run on ideal track (s) and the
# irregular stretch before it (m)
MAP_SPEEDS, MAP_DURATION, MAP_DISTANCE = [50.0, 60.0, 70.0, 80.0, 90.0, 100.0, 110.0, 120.0], 20.0, 500.0
QUICK_MAP_SPEEDS, QUICK_MAP_DURATION, QUICK_MAP_DISTANCE = [50.0, 90.0], 5.0, 100.0


def study_sweep(quick: bool = False, seed: int = 1, curve: float | None = None, axes: dict | None = None,
                profile: str | None = None, paper: bool = False):
    """The study's sweep (quick: the 4-run CI grid on a 60 m curve); `curve` (m) and `axes`
    override the curve length and the grid (the convergence study runs longer curves);
    `profile` a contact.profile name (default: the model's); `paper`: on the paper's variant."""
    tangent, transition, length = (10.0, 30.0, 60.0) if quick else (30.0, 60.0, 250.0)
    curve = length if curve is None else curve
    base = {"name": "headline study",
            "run": {"start": 0.0, "distance": tangent + transition + curve - 6.0,
                    "communication_step": 0.001, "output_interval": 0.01},
            "parameters": study_parameters(profile, paper),
            "track": {"segments": [{"type": "tangent", "length": tangent},
                                   {"type": "transition", "length": transition, "radius": RADIUS, "cant": CANT},
                                   {"type": "curve", "length": curve, "radius": RADIUS, "cant": CANT}],
                      "irregularities": {"spectrum": "ORE-B176-low", "seed": seed}}}
    return parse_sweep({"name": "headline study" + (" (quick)" if quick else ""), "base": base,
                        "axes": axes or (QUICK if quick else FULL), "steady": {"settle": 10.0 if quick else 20.0}},
                       source="study")


# -- tangent-track stability map ------------------------------------------------------------------

def study_parameters(profile: str | None = None, paper: bool = False) -> dict:
    """The study's parameters, on the paper's variant (flatwagon.PAPER_VARIANT) if `paper`, on
    the contact.profile `profile` if given."""
    return {**PARAMETERS, **(PAPER_VARIANT if paper else {}), **(profile_parameters(profile) if profile else {})}


def map_point(shift_x: float, shift_y: float, speeds_kmh, duration: float, distance: float = MAP_DISTANCE,
              profile: str | None = None, paper: bool = False) -> dict:
    """The study's loaded wagon with the CoM at (shift_x, shift_y) (m) on tangent track at the
    grid speeds (km/h), by each method of the stability study (kick, ramp-down, `distance` (m)
    of irregular stretch; critical_speed_on_grid) and the lowest of them, on the contact.profile
    `profile` (default the model's; `paper`: the paper's variant): the critical speed's bracket
    (m/s), each method's result and every run."""
    params = Parameters({**study_parameters(profile, paper), "cargo.shift_x": shift_x, "cargo.shift_y": shift_y})
    name, cs, by_method = lowest_on_grid(params, [v * KMH for v in speeds_kmh], duration=duration,
                                         distance=distance)
    return {"cargo.shift_x": shift_x, "cargo.shift_y": shift_y, "critical_speed": cs.speed,
            "bracket": list(cs.bracket), "lift": cs.lift, "method": name, "text": str(cs),
            "methods": {m: {"critical_speed": c.speed, "bracket": list(c.bracket), "lift": c.lift, "text": str(c)}
                        for m, c in by_method.items()},
            "runs": [{**asdict(r), "method": m} for m, c in by_method.items() for r in c.runs]}


def stability_map(client, loadings, speeds_kmh, duration, distance=MAP_DISTANCE, progress=True,
                  profile=None, paper=False) -> list[dict]:
    """map_point for every (A_x, A_y) of `loadings` on the dask client, in loading order."""
    from dask.distributed import as_completed
    futures = {client.submit(map_point, ax, ay, list(speeds_kmh), duration, distance, profile, paper, pure=False): i
               for i, (ax, ay) in enumerate(loadings)}
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(futures), unit="loading", desc="stability map", disable=None)
    out = [None] * len(futures)
    for fut in as_completed(futures):
        out[futures[fut]] = fut.result()
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    return out


def _bracket(entry) -> CriticalSpeed:
    return CriticalSpeed(entry["critical_speed"], tuple(entry["bracket"]), lift=entry.get("lift"))


def with_hunting(rows, smap) -> None:
    """Add the criterion stability.hunting to every assessed row of the curve grid: the verdict
    of the stability map at the row's speed and loading (docs/assessment.md)."""
    by_loading = {(e["cargo.shift_x"], e["cargo.shift_y"]): _bracket(e) for e in smap}
    for r in rows:
        cs = by_loading.get((r["cargo.shift_x"], r["cargo.shift_y"]))
        if cs is not None and r.get("assess.verdict") is not None:
            add_criterion(r, hunting_criterion(r["speed_kmh"] * KMH, cs))


# -- evaluation ------------------------------------------------------------------------------------

def _ok(rows):
    return [r for r in rows if r["status"] == "ok" and r.get("body.y.mean") is not None]


def _ax_ref(rows):
    xs = sorted({r["cargo.shift_x"] for r in rows})
    return min(xs, key=lambda x: abs(x - AX_RULE))


def _line(rows, speed, ax, col):
    pts = sorted((r["cargo.shift_y"], r[col]) for r in rows
                 if r["speed_kmh"] == speed and r["cargo.shift_x"] == ax and r.get(col) is not None)
    return np.array([p[0] for p in pts]), np.array([p[1] for p in pts])


def _fit(x, y):
    """slope and value at A_y = 0 of a least-squares line."""
    if len(x) < 2:
        return math.nan, math.nan
    a, b = np.polyfit(x, y, 1)
    return float(a), float(b)


def bogie_rel(r, i):
    """Bogie i's yaw relative to the body (rad, + left): its track-frame yaw plus the angle κ·x_i
    of its local track tangent to the body centre's, minus the body yaw."""
    half_base = 4.86
    x = half_base if i == 1 else -half_base
    return r[f"bogie.yaw[{i}].mean"] + x / RADIUS - r["body.yaw.mean"]


def findings(rows, stability: list[dict] | None = None) -> list[dict]:
    """The paper's five findings checked against the runs (and, for the body's instability,
    the tangent-track stability map `stability` when given): each with the computed numbers,
    the verdict (agree / differ / partly) and why. Nothing here is hard-coded."""
    ok = _ok(rows)
    for r in ok:
        r["bogie.rel[1]"], r["bogie.rel[2]"] = bogie_rel(r, 1), bogie_rel(r, 2)
    speeds = sorted({r["speed_kmh"] for r in ok})
    ax = _ax_ref(ok)
    out = []

    slopes = {v: _fit(*_line(ok, v, ax, "body.y.mean"))[0] for v in speeds}
    n_pos = sum(s > 0 for s in slopes.values())
    out.append({"finding": "body moves laterally toward the side of the CoM shift",
                "measure": f"slope d(body.y mean)/dA_y at A_x = {ax:g} m, per speed (mm per 100 mm)",
                "values": {f"{v:g}": round(s * 100, 3) for v, s in slopes.items()},
                "verdict": "agree" if n_pos == len(speeds) else ("partly" if n_pos else "differ"),
                "why": f"body.y grows with A_y at {n_pos}/{len(speeds)} speeds: the shifted cargo loads one "
                       "side's springs, the body rolls and its centre moves toward the shift"})

    out.append(_instability_finding(ok, speeds, ax, stability))

    rs = {v: _fit(*_line(ok, v, ax, "body.roll.mean"))[0] for v in speeds}
    roll_range = np.ptp([r["body.roll.mean"] for r in ok if r["cargo.shift_x"] == ax])
    roll_speed = np.mean([np.ptp([r["body.roll.mean"] for r in ok if r["cargo.shift_x"] == ax
                                  and r["cargo.shift_y"] == y]) for y in sorted({r["cargo.shift_y"] for r in ok})])
    pos = sum(s > 0 for s in rs.values())
    out.append({"finding": "roll strongly dependent on the shift; CoM toward the outer rail → roll toward the inner",
                "measure": "slope d(body.roll mean)/dA_y (mrad per 100 mm; roll + = left side up, so the "
                           "paper's claim means a positive slope)",
                "values": {f"{v:g}": round(s * 0.1 * 1e3, 3) for v, s in rs.items()},
                "verdict": ("agree" if pos == len(speeds) else
                            "differ (direction); agree (strong dependence)" if roll_range > 2 * roll_speed else "differ"),
                "why": f"roll spans {roll_range * 1e3:.2f} mrad over the shifts vs {roll_speed * 1e3:.2f} mrad over "
                       f"the speeds; slope positive at {pos}/{len(speeds)} speeds. A negative slope means the body "
                       "rolls toward the side the CoM is shifted to (the loaded springs compress), the quasi-static "
                       "expectation"})

    r1 = float(np.mean([r["bogie.rel[1]"] for r in ok]))
    r2 = float(np.mean([r["bogie.rel[2]"] for r in ok]))
    t1 = float(np.mean([r["bogie.yaw[1].mean"] for r in ok]))
    t2 = float(np.mean([r["bogie.yaw[2].mean"] for r in ok]))
    opp_body, opp_track = r1 * r2 < 0, t1 * t2 < 0
    out.append({"finding": "front and rear bogies yaw in opposite directions",
                "measure": "steady bogie yaw, mean over all runs (mrad): relative to the body, and relative to the "
                           "local track tangent (the FMU output)",
                "values": {"front/body": round(r1 * 1e3, 3), "rear/body": round(r2 * 1e3, 3),
                           "front/track": round(t1 * 1e3, 3), "rear/track": round(t2 * 1e3, 3)},
                "verdict": ("agree (relative to the body)" if opp_body and not opp_track else
                            "agree" if opp_body else "differ"),
                "why": "relative to the body the bogies follow the curve, ±κℓ = ±8.1 mrad (geometry); relative to "
                       "their own track tangent both " + ("yaw the same way (under-radial steering, "
                                                          "wheelsets toward the outer rail)" if not opp_track
                                                          else "yaw opposite ways")})

    g = {}
    for v in speeds:
        a, b = _fit(*_line(ok, v, ax, "wheel.Y[1].right.mean"))
        g[v] = 100 * a * AY_RULE / b if b else math.nan
    falls = sum(c < -20 for c in g.values())
    rises = sum(c > 0 for c in g.values())
    out.append({"finding": "guiding force falls 30–50 % when the CoM is shifted toward the inner rail",
                "measure": f"change of the steady guiding force Y[1].right (leading outer wheel) from A_y = 0 to "
                           f"+{AY_RULE:g} m (inner), % (linear fit at A_x = {ax:g} m)",
                "values": {f"{v:g}": round(c, 1) for v, c in g.items()},
                "verdict": "agree" if falls == len(speeds) else ("differ" if rises == len(speeds) else "partly"),
                "why": f"falls > 20 % at {falls}, rises at {rises} of {len(speeds)} speeds. Moving load to the "
                       "inner wheels raises their creep forces, which the outer flange must balance"})
    return out


def _instability_finding(ok, speeds, ax, stability) -> dict:
    """The paper's 'body yaw unstable and large at the top speed', in the curve (growth of the
    body-yaw fluctuation from the lowest to the top speed) and on tangent track (the loadings at
    A_x = ax whose motion does not decay at the top speed by the lowest of the methods, from the
    stability map)."""
    top = speeds[-1]
    yaw_std = {v: float(np.mean([r["body.yaw.std"] for r in ok if r["speed_kmh"] == v])) for v in speeds}
    lo = yaw_std[speeds[0]]
    ratio = yaw_std[top] / lo if lo > 0 else math.inf
    curve = ratio > 2
    values = {f"{v:g}": round(s * 1e3, 4) for v, s in yaw_std.items()}
    why = (f"curve: body-yaw fluctuation at {top:g} km/h is {ratio:.2f}x that at {speeds[0]:g} km/h ("
           + ("growing: a self-excited oscillation" if curve else "no self-excited oscillation") + ")")
    measure = "std of body yaw over the steady curve, mean over shifts (mrad), per speed"
    entries = [e for e in stability or [] if e["cargo.shift_x"] == ax]
    if not entries:
        verdict = "agree" if curve else ("partly" if ratio > 1.2 else "differ")
        return {"finding": f"body yaw unstable and large at {top:g} km/h", "measure": measure,
                "values": values, "verdict": verdict, "why": why + "; no tangent-track stability map given"}
    hunts = [e for e in entries if _bracket(e).hunts(top * KMH)]
    crit = [e["critical_speed"] for e in entries if e["critical_speed"] is not None]
    values["tangent: hunting at %g km/h" % top] = f"{len(hunts)}/{len(entries)}"
    if crit:
        values["tangent: v_crit (km/h)"] = f"{min(crit) / KMH:.0f}–{max(crit) / KMH:.0f}"
    measure += (f"; tangent track (stability map at A_x = {ax:g} m): loadings whose motion does not decay at "
                f"{top:g} km/h (lowest of kick, ramp-down, irregular stretch), and the range of the critical speed "
                "(bracket midpoints)")
    tangent = len(hunts) == len(entries)
    verdict = ("agree" if curve and tangent else "partly (tangent track)" if hunts and not curve
               else "partly (curve)" if curve else "differ")
    above = [e for e in entries if e["critical_speed"] is None]
    why += (f"; tangent track (docs/stability.md): the motion does not decay at {top:g} km/h for "
            f"{len(hunts)} of {len(entries)} lateral shifts at A_x = {ax:g} m"
            + (f", and decays at every speed of the map up to {max(e['bracket'][1] for e in above) / KMH:.0f} "
               f"km/h for {len(above)} of them (the dry friction damps it)" if above else ""))
    return {"finding": f"body yaw unstable and large at {top:g} km/h", "measure": measure, "values": values,
            "verdict": verdict, "why": why}


def oscillation(rows) -> dict:
    """std of the lateral motions over the steady curve per speed (mean over shifts): the
    self-excited oscillation above the critical speed."""
    ok = _ok(rows)
    res = {}
    for v in sorted({r["speed_kmh"] for r in ok}):
        sel = [r for r in ok if r["speed_kmh"] == v]
        res[f"{v:g}"] = {k: round(float(np.mean([r[f"{k}.std"] for r in sel])) * 1e3, 3)
                         for k in ("wheelset.y[1]", "cargo.y", "body.y", "body.yaw")}
    return res


def admissible(r) -> bool:
    """Every criterion of studies/assessment.py (docs/assessment.md) passes over the run."""
    return r["status"] == "ok" and r.get("assess.verdict") == "pass"


def comparison_markdown(found: list[dict]) -> str:
    lines = ["| paper | measure | this model | verdict | why |", "|---|---|---|---|---|"]
    for f in found:
        vals = ", ".join(f"{k}: {v}" for k, v in f["values"].items())
        lines.append(f"| {f['finding']} | {f['measure']} | {vals} | **{f['verdict']}** | {f['why']} |")
    return "\n".join(lines) + "\n"


def run_study(out, fmu="dist/FlatWagon.fmu", quick=False, workers=None, scheduler=None, progress=True, with_csv=False,
              profile=None, paper=False):
    """The curve sweep and the stability map on one dask cluster (on the contact.profile
    `profile`, default the model's; on the paper's variant if `paper`), then the hunting criterion, the findings, the figures,
    comparison.md and study.json in `out`. Returns (rows, findings, wall times in s:
    {"sweep", "stability_map", "total"})."""
    from . import figures
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    if profile is not None:
        profile_parameters(profile)                  # a bad name: the allowed ones, before any run
    sweep = study_sweep(quick, profile=profile, paper=paper)
    loadings = [(ax, ay) for ax in sweep.axes["cargo.shift_x"] for ay in sweep.axes["cargo.shift_y"]]
    speeds, duration, distance = ((QUICK_MAP_SPEEDS, QUICK_MAP_DURATION, QUICK_MAP_DISTANCE) if quick
                                  else (MAP_SPEEDS, MAP_DURATION, MAP_DISTANCE))
    t0 = time.perf_counter()
    client, cluster = make_client(scheduler, workers)
    try:
        rows = run_sweep(sweep, fmu, out=out, client=client, progress=progress)
        t1 = time.perf_counter()
        smap = stability_map(client, loadings, speeds, duration, distance, progress=progress, profile=profile,
                             paper=paper)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    t2 = time.perf_counter()
    wall = {"sweep": t1 - t0, "stability_map": t2 - t1, "total": t2 - t0}
    with_hunting(rows, smap)
    write_table(rows, out, axes=list(sweep.axes), with_csv=with_csv)     # the table with the hunting criterion
    found = findings(rows, smap)
    osc = oscillation(rows)
    figures.plot_study(rows, out, ax_ref=_ax_ref(_ok(rows)) if _ok(rows) else AX_RULE,
                       k_min=LIMITS["k_min"].value, yq_max=LIMITS["yq"].value, ay_rule=AY_RULE, ax_rule=AX_RULE,
                       admissible=admissible)
    figures.plot_stability_map(smap, speeds, out / "stability_map.png", ay_rule=AY_RULE, study_speeds=sweep.axes["speed_kmh"])
    (out / "comparison.md").write_text(comparison_markdown(found), encoding="utf-8")
    with open(out / "study.json", "w", encoding="utf-8") as f:
        json.dump({"runs": len(rows), "failed": sum(r["status"] != "ok" for r in rows), "wall_time_s": wall,
                   "quick": quick, "profile": profile or "default", "paper_variant": paper, "radius_m": RADIUS, "cant_m": CANT,
                   "axes": sweep.axes,
                   "criteria": "every criterion of docs/assessment.md, and stability.hunting from the stability map",
                   "stability_map": {"speeds_kmh": speeds, "duration_s": duration, "distance_m": distance,
                                     "methods": list(METHODS), "loadings": smap},
                   "findings": found, "oscillation_mm_mrad": osc,
                   "admissible": [{k: r.get(k) for k in ("speed_kmh", "cargo.shift_x", "cargo.shift_y")}
                                  | {"admissible": admissible(r), "limiting": r.get("assess.limiting"),
                                     "utilisation": r.get("assess.utilisation")} for r in rows]},
                  f, indent=2, default=float)
    return rows, found, wall
