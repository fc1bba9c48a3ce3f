"""The step's cost on the defaults against the paper's variant and single departures from the
defaults, in one sitting.

Per variant a Simulator at 80 km/h on straight track, 1 ms communication steps with smooth
irregularity inputs (1 mm at 2 Hz, a phase per input), Simulator.set_input_values + advance +
output_vector; the variants run round robin in chunks of 1 s simulated, each going on where its
last chunk stopped, and the best chunk counts, so that other load distorts the comparison less.
Prints each variant's real-time factor, its cost per step and its ratio to the paper's variant.
Run: python benchmarks/bench_variants.py [--chunks N] (default 5)
"""
from __future__ import annotations

import os
import sys
import time

import numpy as np

from flatwagon import PAPER_VARIANT, Parameters
from flatwagon.simulator import Simulator

VARIANTS = {"defaults": {}, "defaults, solver.jacobian_reuse 4": {"solver.jacobian_reuse": 4},
            "defaults, square bogie": {"bogie.model": 0}, "paper's variant": dict(PAPER_VARIANT)}
H, STEPS = 1e-3, 1000         # communication step (s), steps per chunk


def chunk(sim: Simulator) -> float:
    """Wall time (s) of STEPS communication steps from where `sim` stands."""
    k0 = int(round(sim.t / H))
    rows = 1e-3 * np.sin(2 * np.pi * 2.0 * H * np.outer(k0 + np.arange(STEPS), np.ones(16)) + np.arange(16))
    start = time.perf_counter()
    for i in range(STEPS):
        sim.set_input_values(np.concatenate([np.zeros(8), rows[i]]))
        sim.advance((k0 + i + 1) * H)
        sim.output_vector()
    return time.perf_counter() - start


def main(argv: list[str]) -> int:
    chunks = int(argv[argv.index("--chunks") + 1]) if "--chunks" in argv else 5
    sims = {name: Simulator(Parameters({"speed": 80 / 3.6, **v})) for name, v in VARIANTS.items()}
    best = {name: float("inf") for name in sims}
    for _ in range(chunks):
        for name, sim in sims.items():
            best[name] = min(best[name], chunk(sim))
    paper = best["paper's variant"]
    print(f"{chunks} interleaved chunks of {STEPS} steps of {H * 1e3:g} ms, the best counting; "
          f"load average {os.getloadavg()[0]:.1f} at the end")
    for name, t in best.items():
        print(f"{name:36s} real-time factor {STEPS * H / t:6.1f}   {t / STEPS * 1e6:6.1f} µs/step   "
              f"{t / paper:5.2f} × the paper's variant")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
