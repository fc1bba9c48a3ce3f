"""Figures of the studies: the headline study's (studies/study.py, docs/study.md), the
stability cases' of `flatwagon stability` (studies/stability.py, docs/stability.md), and the
verdict chart of an assessment (`flatwagon assess`, `flatwagon check-loading`)."""
from __future__ import annotations

from pathlib import Path

import matplotlib.patches
import numpy as np

from ..run.plots import plt
from .stability import KMH, CriticalSpeed

STUDY_FIGURES = {
    "body.png": ("body, steady curve (mean; band: mean ± 2σ)",
                 (("body.y", 1e3, "lateral y (mm)"), ("body.z", 1e3, "vertical z (mm)"),
                  ("body.yaw", 1e3, "yaw ψ (mrad)"), ("body.pitch", 1e3, "pitch φ (mrad)"),
                  ("body.roll", 1e3, "roll θ (mrad, + left up)"))),
    "bogies.png": ("bogies and first wheelset, steady curve (track frame; mean, band: mean ± 2σ)",
                   (("bogie.yaw[1]", 1e3, "front bogie yaw (mrad)"), ("bogie.yaw[2]", 1e3, "rear bogie yaw (mrad)"),
                    ("wheelset.yaw[1]", 1e3, "wheelset 1 yaw (mrad)"),
                    ("wheel.Y[1].right", 1e-3, "guiding force Y[1].right (kN)"))),
    "safety.png": ("safety, steady curve (mean; band: mean ± 2σ)",
                   (("safety.max_YQ", 1.0, "max Y/Q"), ("safety.derailment_coefficient", 1.0, "K (clipped at 5)"))),
}

BAND_SIGMAS = 2.0
# the verdicts of a stability run (studies/stability.py, VERDICTS), mildest first
VERDICT_COLOURS = {"decays": "tab:green", "limit cycle": "tab:orange", "lifts": "tab:purple", "derails": "tab:red"}


def band_edge(row, name, sign):
    """Edge of a study figure's band: the window mean ± BAND_SIGMAS window std (unit of the output)."""
    return row[f"{name}.mean"] + sign * BAND_SIGMAS * row[f"{name}.std"]


def plot_study(rows, out, *, ax_ref, k_min, yq_max, ay_rule, ax_rule, admissible):
    """The study's figures against the lateral shift A_y (at A_x = ax_ref), one curve per speed,
    and the map of admissible shifts over (A_y, A_x) per speed."""
    out = Path(out)
    ok = [r for r in rows if r["status"] == "ok" and r.get("body.y.mean") is not None]
    speeds = sorted({r["speed_kmh"] for r in rows})
    files = []
    for fname, (title, panels) in STUDY_FIGURES.items():
        fig, axes = plt.subplots(len(panels), 1, figsize=(7, 2.3 * len(panels) + 0.6), sharex=True, squeeze=False)
        for ax, (name, scale, label) in zip(axes[:, 0], panels):
            for c, v in enumerate(speeds):
                sel = sorted((r for r in ok if r["speed_kmh"] == v and r["cargo.shift_x"] == ax_ref),
                             key=lambda r: r["cargo.shift_y"])
                if not sel:
                    continue
                x = np.array([r["cargo.shift_y"] for r in sel]) * 1e3
                clip = 5.0 if name == "safety.derailment_coefficient" else np.inf
                # mean ± 2σ, not min–max: one long run's extremes belong to one sample path and do
                # not converge with the step (docs/study.md, "Convergence"); the window's σ does
                m = np.array([min(r[f"{name}.mean"], clip) for r in sel]) * scale
                lo = np.array([min(band_edge(r, name, -1), clip) for r in sel]) * scale
                hi = np.array([min(band_edge(r, name, +1), clip) for r in sel]) * scale
                ax.plot(x, m, "o-", color=f"C{c}", lw=1.2, ms=3, label=f"{v:g} km/h")
                ax.fill_between(x, lo, hi, color=f"C{c}", alpha=0.12)
            if name == "safety.derailment_coefficient":
                ax.axhline(k_min, color="k", ls="--", lw=0.8)
            if name == "safety.max_YQ":
                ax.axhline(yq_max, color="k", ls="--", lw=0.8)
            for s in (-ay_rule, ay_rule):
                ax.axvline(s * 1e3, color="grey", ls=":", lw=0.8)
            ax.set_ylabel(label, fontsize=8)
            ax.grid(alpha=0.3)
        axes[0, 0].legend(fontsize=7, ncol=len(speeds))
        axes[-1, 0].set_xlabel(f"lateral CoM shift A_y (mm, + toward the inner rail), A_x = {ax_ref:g} m; "
                               "dotted: loading-rule limit", fontsize=8)
        fig.suptitle(f"{title}\n63 t cargo, R = 600 m, h = 100 mm, ORE B176 low", fontsize=9)
        fig.tight_layout()
        fig.savefig(out / fname, dpi=100)
        plt.close(fig)
        files.append(out / fname)

    fig, axes = plt.subplots(1, len(speeds), figsize=(2.6 * len(speeds) + 0.5, 3.2), sharey=True, squeeze=False)
    for ax, v in zip(axes[0], speeds):
        sel = [r for r in rows if r["speed_kmh"] == v]
        for r in sel:
            good = admissible(r)
            ax.scatter(r["cargo.shift_y"] * 1e3, r["cargo.shift_x"], s=60, marker="o" if good else "x",
                       color="tab:green" if good else ("tab:red" if r["status"] == "ok" else "k"))
            lim, util = r.get("assess.limiting"), r.get("assess.utilisation")
            if lim is not None and util is not None:
                ax.annotate(f"{lim.split('.', 1)[1]} {util:.2f}", (r["cargo.shift_y"] * 1e3, r["cargo.shift_x"]),
                            fontsize=4, xytext=(0, 5), textcoords="offset points", ha="center")
        ax.add_patch(matplotlib.patches.Rectangle((-ay_rule * 1e3, -ax_rule), 2 * ay_rule * 1e3, 2 * ax_rule,
                                                  fill=False, ls="--", color="grey"))
        ax.set_title(f"{v:g} km/h", fontsize=9)
        ax.set_xlabel("A_y (mm, + inner)", fontsize=8)
        ax.grid(alpha=0.3)
    axes[0, 0].set_ylabel("A_x (m, + front)", fontsize=8)
    fig.suptitle("admissible shifts (o: every criterion of docs/assessment.md and no hunting on tangent track; "
                 "x red: one fails; x black: run failed;\nlabels: the limiting criterion and its utilisation; "
                 "dashed: loading rules)", fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "admissible.png", dpi=100)
    plt.close(fig)
    files.append(out / "admissible.png")
    return files


def plot_stability_map(smap, speeds_kmh, path, *, ay_rule, study_speeds):
    """The tangent-track stability map: one panel per A_x, the verdict at every grid speed over
    A_y (filled: the worst verdict of the runs of any method there; hollow: implied by the
    bracket of the lowest method), the critical speed (bracket midpoint) as a line, the study's
    speed range shaded."""
    rank = list(VERDICT_COLOURS)
    xs = sorted({e["cargo.shift_x"] for e in smap})
    fig, axes = plt.subplots(1, len(xs), figsize=(3.2 * len(xs) + 0.6, 3.6), sharey=True, squeeze=False)
    for ax, x in zip(axes[0], xs):
        entries = sorted((e for e in smap if e["cargo.shift_x"] == x), key=lambda e: e["cargo.shift_y"])
        ax.axhspan(min(study_speeds), max(study_speeds), color="grey", alpha=0.08)
        crit = []
        for e in entries:
            ay = e["cargo.shift_y"] * 1e3
            cs = CriticalSpeed(e["critical_speed"], tuple(e["bracket"]), lift=e.get("lift"))
            ran = {}
            for r in e["runs"]:
                v = round(r["speed"] / KMH, 6)
                ran[v] = max(ran.get(v, "decays"), r["verdict"], key=rank.index)
            for v in speeds_kmh:
                verdict = ran.get(round(v, 6))
                if verdict is not None:
                    ax.scatter(ay, v, s=36, color=VERDICT_COLOURS[verdict], zorder=3)
                else:
                    hunts = cs.hunts(v * KMH)
                    if hunts is not None:
                        ax.scatter(ay, v, s=36, facecolors="none", zorder=3,
                                   edgecolors=VERDICT_COLOURS["limit cycle" if hunts else "decays"])
            crit.append((ay, None if cs.speed is None else cs.speed / KMH))
        ax.plot([a for a, c in crit if c is not None], [c for a, c in crit if c is not None], "k-", lw=1)
        for s_ in (-ay_rule, ay_rule):
            ax.axvline(s_ * 1e3, color="grey", ls=":", lw=0.8)
        ax.set_title(f"A_x = {x:g} m", fontsize=9)
        ax.set_xlabel("A_y (mm, + left)", fontsize=8)
        ax.grid(alpha=0.3)
    axes[0, 0].set_ylabel("speed (km/h)", fontsize=8)
    handles = [plt.Line2D([], [], marker="o", ls="", color=c, label=v) for v, c in VERDICT_COLOURS.items()]
    handles += [plt.Line2D([], [], marker="o", ls="", mfc="none", color="grey", label="implied by the bracket"),
                plt.Line2D([], [], color="k", lw=1, label="critical speed (bracket midpoint)")]
    axes[0, -1].legend(handles=handles, fontsize=6, loc="lower right")
    fig.suptitle("tangent track, 63 t: lowest of kick (5 mm), ramp-down and irregular stretch (grey band: the curve "
                 "study's speeds; dotted: loading rules)", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def plot_stability(rows, path, options):
    """Per case: every run (colour = verdict, size ∝ amplitude), the time-domain critical speed
    and the two linear values."""
    fig, ax = plt.subplots(figsize=(9, 0.6 * len(rows) + 2))
    for i, r in enumerate(rows):
        for run in r["runs"]:
            ax.scatter(run["speed"] * 3.6, i, s=20 + 8 * min(run["amplitude"] * 1e3, 20),
                       color=VERDICT_COLOURS[run["verdict"]], alpha=0.7, zorder=2)
        if r["critical_speed"] is not None:
            ax.scatter(r["critical_speed"] * 3.6, i, marker="|", s=400, color="k", zorder=3)
        for key, marker in (("linear_sliding", "v"), ("linear_stuck", "^")):
            if r[key] is not None:
                ax.scatter(r[key] * 3.6, i + 0.25, marker=marker, color="tab:blue" if marker == "v" else "tab:purple",
                           zorder=3)
    handles = [plt.Line2D([], [], marker="o", ls="", color=c, label=f"run: {v}") for v, c in VERDICT_COLOURS.items()]
    handles += [plt.Line2D([], [], marker="|", ls="", color="k", ms=15, label="time-domain critical speed"),
                plt.Line2D([], [], marker="v", ls="", color="tab:blue", label="linear, sliding limit"),
                plt.Line2D([], [], marker="^", ls="", color="tab:purple", label="linear, stuck limit")]
    ax.legend(handles=handles, fontsize=7, loc="best")
    ax.set_yticks(range(len(rows)), [r["case"] for r in rows], fontsize=8)
    ax.set_xlim(options["v_min"] * 3.6 - 10, options["v_max"] * 3.6 + 10)
    ax.set_xlabel("speed (km/h)")
    ax.grid(alpha=0.3)
    ax.set_title(f"tangent track, kick {options['kick'] * 1e3:g} mm, {options['duration']:g} s runs; "
                 "| the lowest of the methods", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_verdict(path, rows, columns, util, limiting, title=""):
    """Utilisation of each criterion (columns) in each run (rows) as coloured cells, the value
    written in; > 1 fails. `util`: rows × columns, nan where a criterion is not assessed in a
    run; `limiting`: per row the column of its limiting criterion (None: none), framed, and the
    overall limiting cell (the highest utilisation) marked with a star."""
    from matplotlib.colors import Normalize

    util = np.asarray(util, float)
    fig, ax = plt.subplots(figsize=(2.5 + 0.5 * len(columns), max(2.8, 1.6 + 0.38 * len(rows))))
    shown = np.where(np.isfinite(util), np.minimum(util, 1.5), np.nan)
    cmap = plt.get_cmap("RdYlGn_r").with_extremes(bad="0.9")
    im = ax.imshow(np.ma.masked_invalid(shown), cmap=cmap, norm=Normalize(0.0, 1.25), aspect="auto")
    for (i, j), u in np.ndenumerate(util):
        text = "—" if not np.isfinite(u) else ("inf" if np.isinf(u) else f"{u:.2f}")
        ax.text(j, i, text, ha="center", va="center", fontsize=6.5,
                fontweight="bold" if np.isfinite(u) and u > 1.0 else "normal")
    for i, j in enumerate(limiting):
        if j is not None:
            ax.add_patch(matplotlib.patches.Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, lw=1.4, ec="black"))
    finite = np.where(np.isnan(util), -np.inf, util)
    if np.isfinite(finite).any() or np.isinf(finite).any():
        i, j = np.unravel_index(np.argmax(finite), util.shape)
        ax.plot(j + 0.36, i - 0.28, marker="*", ms=8, color="black")
    ax.set_xticks(range(len(columns)), columns, rotation=60, ha="right", fontsize=7)
    ax.set_yticks(range(len(rows)), rows, fontsize=7)
    fig.colorbar(im, ax=ax, fraction=0.025, pad=0.01).set_label("utilisation (> 1 fails)", fontsize=7)
    ax.set_title(title + ("\n" if title else "") + "framed: each run's limiting criterion; ★ the overall limiting one; "
                 "— not assessed", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
