"""Steady-curve forces and how they hold over a long run (issue 7's curving figures).

The 63 t cargo shifted to the loading-rule limits (A_x = 0.77 m, A_y = 0.1 m) at 80 km/h on
perfect track: 10 m tangent, a 60 m clothoid into a left-hand R = 600 m curve with 100 mm cant,
then 50 s on the circular curve. Prints, at 10 s, 30 s and 50 s after the last wheelset entered
the curve: the guiding force Y of the leading outer (right) wheel of each bogie (wheel.Y[1].right,
wheel.Y[3].right) and the centre-plate moments of both bogies (body–bolster yaw friction). A
stuck friction element holds its force, so these stay constant once the curve is steady.

Run: python benchmarks/curve_forces.py [name=value ...]   (parameter overrides, e.g. solver.step=2.5e-4)
"""
from __future__ import annotations

import sys

import numpy as np

from flatwagon import Parameters
from flatwagon.simulator import Simulator
from flatwagon.track import Track, TrackLayout

TANGENT, TRANSITION, RADIUS, CANT = 10.0, 60.0, 600.0, 0.1
PROBES = (10.0, 30.0, 50.0)   # s after the rear wheelset entered the circular curve


def centre_plate_moments(sim: Simulator) -> np.ndarray:
    """Body–bolster friction moments of the two bogies (N·m)."""
    m = sim.model
    rows = [k for k, name in enumerate(m.element_names) if name.startswith("centre_plate")]
    if hasattr(sim, "element_forces"):
        return sim.element_forces()[rows]
    return m.element_forces(sim.q, sim.v, sim.track)[rows]


def main(argv):
    over = {k: float(v) for k, v in (a.split("=") for a in argv)}
    p = Parameters({"cargo.shift_x": 0.77, "cargo.shift_y": 0.1, **over})
    sim = Simulator(p)
    v, x_w = sim.model.speed, sim.model.layout.wheelset_x
    layout = TrackLayout([("tangent", TANGENT), ("transition", TRANSITION, RADIUS, CANT),
                          ("curve", v * (max(PROBES) + 10.0) + 20.0, RADIUS, CANT)])
    track = Track(layout)
    sim.reset(track.inputs(0.0, x_w, v))
    t_in = (TANGENT + TRANSITION - x_w.min()) / v     # rear wheelset on the circular curve
    print(f"# {p!r}")
    print("| t after entry (s) | wheel.Y[1].right (kN) | wheel.Y[3].right (kN) | centre plate 1, 2 (kN·m) |")
    print("|---|---|---|---|")
    dt = 1e-3
    n = 0
    for probe in PROBES:
        while sim.t < t_in + probe - 1e-9:
            n += 1
            sim.set_inputs(track.inputs(v * sim.t + sim.q[0], x_w, v))
            sim.advance(n * dt)
        out = sim.outputs()
        mp = centre_plate_moments(sim)
        print(f"| {probe:.0f} | {out['wheel.Y[1].right'] / 1e3:.2f} | {out['wheel.Y[3].right'] / 1e3:.2f} | "
              f"{mp[0] / 1e3:.2f}, {mp[1] / 1e3:.2f} |", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
