"""Steady curving of one bogie: the wheelsets' angles to their track tangents, the bogie's and
side frames' yaw, the axle boxes in their pedestals, the guiding force (docs/stability.md,
"The defaults").

The paper's curve on perfect track: the 63 t cargo at A_x = 0.77 m, A_y = 0.1 m, 80 km/h, 10 m
tangent, a 60 m clothoid into a left-hand R = 600 m curve with 100 mm cant, then the circular
curve. Means over 10-30 s after the rear wheelset entered it (mrad, kN) of the leading bogie:
wheelset.yaw[1], [2] (each to its own tangent), bogie.yaw[1], sideframe.yaw[1], the warp
bogie - side frame, the pedestal deformation of each axle box of the three-piece bogie (mm along
the track, side frame - axle box: s_j b (wheelset's yaw against the bolster's)), wheel.Y[1].right
and the largest safety.max_YQ.

Run: python benchmarks/curving.py [name=value ...]   (parameter overrides, e.g. bogie.model=1
centre_plate.friction_law=1 solver.step=2.5e-4)
"""
from __future__ import annotations

import sys

import numpy as np

from flatwagon import Parameters
from flatwagon.simulator import Simulator
from flatwagon.track import Track, TrackLayout

TANGENT, TRANSITION, RADIUS, CANT, V_KMH = 10.0, 60.0, 600.0, 0.1, 80.0
WINDOW = (10.0, 30.0)   # s after the rear wheelset entered the circular curve


def main(argv):
    over = {k: float(v) for k, v in (a.split("=") for a in argv)}
    p = Parameters({"cargo.shift_x": 0.77, "cargo.shift_y": 0.1, "speed": V_KMH / 3.6, **over})
    sim = Simulator(p)
    m = sim.model
    v, x_w = m.speed, m.layout.wheelset_x
    layout = TrackLayout([("tangent", TANGENT), ("transition", TRANSITION, RADIUS, CANT),
                          ("curve", v * (WINDOW[1] + 10.0) + 20.0, RADIUS, CANT)])
    track = Track(layout)
    sim.reset(track.inputs(0.0, x_w, v))
    t_in = (TANGENT + TRANSITION - x_w.min()) / v
    ped = [k for k, n in enumerate(m.element_names) if n.startswith("axlebox_x[1") or n.startswith("axlebox_x[2")]
    dt, n, rows = 1e-3, 0, []
    names = ("wheelset.yaw[1]", "wheelset.yaw[2]", "bogie.yaw[1]", "sideframe.yaw[1]")
    while sim.t < t_in + WINDOW[1] - 1e-9:
        n += 1
        inp = track.inputs(v * sim.t + sim.q[0], x_w, v)
        sim.set_inputs(inp)
        sim.advance(n * dt)
        if sim.t >= t_in + WINDOW[0] - 1e-9 and n % 10 == 0:
            out = sim.outputs()
            c = np.concatenate([inp.curvature, inp.superelevation])
            d = (m.B[ped] @ sim.q + m.E[ped] @ c) if ped else np.zeros(0)
            rows.append([out[k] * 1e3 for k in names] + [out["wheel.Y[1].right"] / 1e3, out["safety.max_YQ"]]
                        + list(d * 1e3))
    a = np.array(rows)
    mean = a.mean(axis=0)
    print(f"# {p!r}")
    print(f"wheelset 1, 2 to tangent (mrad): {mean[0]:.3f}, {mean[1]:.3f}; bogie {mean[2]:.3f}, "
          f"side frame {mean[3]:.3f}, warp {mean[2] - mean[3]:.3f}; Y[1].right {mean[4]:.2f} kN; "
          f"max Y/Q {a[:, 5].max():.3f}")
    if ped:
        print("pedestal deformation (mm), " + ", ".join(f"{m.element_names[k]} {x:.3f}"
                                                       for k, x in zip(ped, mean[6:])))


if __name__ == "__main__":
    main(sys.argv[1:])
