"""Where one 1 ms communication step goes: model, integrator, FMI glue (and the Python API's cost).

The native loop of bench_fmu.py (straight track, ORE B176 low irregularities, 80 km/h, the
default solver.step) is run once to count the Jacobian renewals; then every kernel a step
calls is timed on its own inside a compiled loop (no Python per call; the best of 5
repetitions), at a state of that run, and multiplied by how often a step calls it:

    model       the input part of the forces (1 per communication step: the inputs are held),
                the state part with the stage's tangent-stiffness product (stage_forces, 2 per
                internal step), the slips' return mapping, the
                body-acceleration filters and check_state (1 each), contact_tangent (per
                renewal), output_vector (1 per communication step)
    integrator  the rest of ros2_advance: assemble + LU factorisation (per renewal), the
                LU solves, the mass product and vector updates
    FMI glue    fmpy FMU2Slave (24 inputs set, doStep, 3 outputs read) minus the compiled
                loop: fmpy's ctypes calls and the status bridge, which answers the gets and
                sets and calls the model's compiled communication step itself (no Python)
    Python API  (not on the FMU's path) Simulator.set_input_values + advance + output_vector
                minus the compiled loop (argument unboxing, Python code)

The compiled, native and fmpy loops run in interleaved chunks (bench_fmu.interleaved: the
best chunk of each counts), so that other load on the machine distorts their differences less.

Run: python benchmarks/profile_step.py [path/to/FlatWagon.fmu] [--duration S] [--write-doc]
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
from numba import njit

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench_fmu  # noqa: E402  (input rows, the fmpy loop)
from perfdoc import Lines, take_option, take_write_doc, write_section  # noqa: E402

from flatwagon import Parameters, TrackInput  # noqa: E402
from flatwagon import kernels as kn  # noqa: E402
from flatwagon.simulator import Simulator  # noqa: E402

SECTION = "## One communication step (benchmarks/profile_step.py)"


@njit
def _time_kernels(n, q, v, inputs, slip, filt, fb, ib, sp, wb, ab, acc_rows, tau, gt, out):
    """ns per call of each kernel a ROS2 step uses, each repeated n times."""
    mats = kn.unpack_mats(fb, ib, sp)
    S, Kc, Cc, info, _ = kn.unpack_work(wb)
    aux = kn.unpack_aux(ab, acc_rows)
    c, ev, eh, dev, deh = inputs[0:8], inputs[8:16], inputs[16:24], inputs[24:32], inputs[32:40]
    m = q.shape[0]
    rhs = np.empty(m)
    b = np.empty(m)
    x = np.full(m, 1e-3)
    x0 = np.empty(3)
    x1 = np.empty(3)
    sl = slip.copy()
    fl = filt.copy()
    res = np.zeros(8)
    t = np.empty(10, dtype=np.int64)
    f_in = np.empty(m)
    wheels = np.empty((8, 3))
    tmp = np.empty(18)
    # model
    t[0] = _now()
    for _ in range(n):
        kn.input_forces(c, mats, f_in)
    t[1] = _now()
    for _ in range(n):
        rhs[:] = f_in
        kn.stage_forces(q, v, x, c, ev, eh, dev, deh, slip, mats, Kc, b, rhs, wheels)
    t[2] = _now()
    for _ in range(n):
        kn.update_slip(q, c, mats, sl)
        kn.filter_inputs(q, v, c, mats, x0)
        kn.filter_inputs(q, v, c, mats, x1)
        kn.filter_step(x0, x1, tau, fl)
        kn.check_state(q, v, ev, eh, dev, deh, mats)
    t[3] = _now()
    for _ in range(n):
        kn.contact_tangent(q, v, c, ev, eh, dev, deh, mats[17], mats[18], mats[19], Kc, Cc, tmp, mats[32], mats[33])
    t[4] = _now()
    for _ in range(n):
        kn.output_vector(q, v, 0.0, c, ev, eh, dev, deh, slip, filt, mats, aux, out)
    # integrator
    t[5] = _now()
    for _ in range(n):
        kn.assemble(gt, gt * gt, mats, Kc, Cc, S, True)
        kn.lu_factor(S, mats[20], mats[21], mats[22])
    t[6] = _now()
    for _ in range(n):
        b[:] = rhs
        kn.lu_solve(S, mats[20], mats[21], mats[22], b)
    t[7] = _now()
    for _ in range(n):
        kn.csr_matvec_sub(mats[0], mats[1], mats[2], x, b)
    t[8] = _now()
    for _ in range(n):        # the vector updates of one ROS2 step
        for a in range(m):
            b[a] = q[a] + tau * x[a]
            rhs[a] = v[a] + tau * x[a] - 2.0 * b[a]
            res[a % 8] += 1.5 * b[a] + 0.5 * rhs[a]
    t[9] = _now()
    return (t[1:] - t[:-1]) / n, res.sum()


@njit
def _native_compiled(q, v, slip, filt, inputs, rows, first, t, h_comm, h, reuse, fb, ib, sp, wb, ab, acc_rows, out):
    """The native loop without Python over `rows`, from time t: inputs of each step copied in
    (rates as the Simulator estimates them, zero at the very first row), ros2_advance + outputs.
    Returns ns per step."""
    mats = kn.unpack_mats(fb, ib, sp)
    work = kn.unpack_work(wb)
    aux = kn.unpack_aux(ab, acc_rows)
    start = _now()
    for k in range(rows.shape[0]):
        for i in range(16):
            inputs[24 + i] = 0.0 if first and k == 0 else (rows[k, 8 + i] - inputs[8 + i]) / h_comm
        inputs[0:24] = rows[k]
        kn.advance_with_outputs(q, v, t, t + h_comm, h, reuse, inputs, slip, filt, mats, work, aux, out)
        t += h_comm
    return (_now() - start) / rows.shape[0]


class CompiledLoop:
    """_native_compiled on a fresh Simulator's arrays; `run(n)` as bench_fmu.NativeLoop.run."""

    def __init__(self, rows, h_comm):
        sim = Simulator(Parameters(), TrackInput(values=np.concatenate([rows[0], np.zeros(16)])))
        self.state = (sim.q, sim.v, sim.slip, sim.filters, np.zeros(40))
        self.model = (sim.step, sim.reuse, *sim.model.packed, sim._work, sim._aux, sim._acc_rows,
                      np.empty(kn.N_OUTPUTS))
        self.rows, self.h_comm, self.k = rows, h_comm, 0

    def run(self, n):
        k0 = self.k
        ns = _native_compiled(*self.state, self.rows[k0:k0 + n], k0 == 0, k0 * self.h_comm, self.h_comm, *self.model)
        self.k += n
        return ns / 1e3

    def close(self):
        pass


@njit
def _now():
    return _clock()


def _clock_ns():
    return time.perf_counter_ns()


from numba import objmode  # noqa: E402


@njit
def _clock():
    with objmode(t="int64"):
        t = _clock_ns()
    return t


def main(argv):
    write_doc, argv = take_write_doc(argv)
    duration = take_option(argv, "--duration", 10.0)
    fmu_path = Path(argv[0]) if argv else bench_fmu.REPO / "dist" / "FlatWagon.fmu"
    h_comm = bench_fmu.COMM_STEP
    steps = int(round(duration / h_comm))
    rows = bench_fmu.input_rows(steps)

    sim = Simulator(Parameters(), TrackInput(values=np.concatenate([rows[0], np.zeros(16)])))
    h = sim.step
    sub = int(np.ceil(h_comm / h - 1e-9))
    renewals, info = 0, kn.unpack_work(sim._work)[3]
    for k, row in enumerate(rows):
        before = info[0]
        sim.set_input_values(row)
        sim.advance((k + 1) * h_comm)
        renewals += info[0] != before + sub           # a renewal restarts the count
    renew_per_step = renewals / steps                 # communication steps with a renewal (≥ 1 renewal)
    CompiledLoop(rows[:10], h_comm).run(10)           # compiled before it is timed

    tau = h_comm / sub
    kargs = (sim.q, sim.v, sim.inputs, sim.slip, sim.filters, *sim.model.packed, sim._work.copy(), sim._aux,
             sim._acc_rows, tau, 0.2928932188134524 * tau, np.empty(kn.N_OUTPUTS))
    _time_kernels(10, *kargs)
    ns = np.min([_time_kernels(2000, *kargs)[0] for _ in range(bench_fmu.REPEATS)], axis=0)  # least disturbed
    in_forces, forces, slip_check, tangent, outputs, factor, solve, matvec, vector = ns / 1e3   # µs
    model = in_forces + 2 * sub * forces + sub * slip_check + renew_per_step * tangent + outputs
    integrator = renew_per_step * factor + 2 * sub * solve + sub * matvec + sub * vector

    fmu = bench_fmu.Fmu(fmu_path.resolve())
    best = bench_fmu.interleaved({"compiled": CompiledLoop(rows, h_comm),
                                  "native": bench_fmu.NativeLoop(rows.tolist()),
                                  "fmpy": bench_fmu.FmpyLoop(fmu, rows.tolist(), "3")}, steps)
    compiled_us, native_us, fmpy_us = best["compiled"], best["native"], best["fmpy"]
    compiled_rest = compiled_us - model - integrator

    out_lines = Lines()
    say, lines = out_lines.say, out_lines.lines

    import os
    say(f"{duration:g} s simulated, {h_comm * 1e3:g} ms communication step = {sub} internal steps of "
        f"{h * 1e3:g} ms, Jacobian renewed in {renew_per_step:.2f} of the communication steps; "
        f"load average {os.getloadavg()[0]:.1f}")
    say()
    say("| part | µs per communication step | what |")
    say("|---|---|---|")
    say(f"| model | {model:.1f} | input forces {in_forces:.2f} µs × 1, stage forces {forces:.2f} × {2 * sub}, slips + filters + check_state "
        f"{slip_check:.2f} × {sub}, contact_tangent {tangent:.2f} × {renew_per_step:.2f}, output_vector {outputs:.2f} |")
    say(f"| integrator | {integrator:.1f} | assemble + LU {factor:.2f} × {renew_per_step:.2f}, LU solve "
        f"{solve:.2f} × {2 * sub}, M product {matvec:.2f} × {sub}, vector updates {vector:.2f} × {sub} |")
    say(f"| compiled step, not attributed | {compiled_rest:.1f} | the compiled loop ({compiled_us:.1f} µs) "
        "minus the parts above (call and cache effects) |")
    say(f"| FMI glue | {fmpy_us - compiled_us:.1f} | fmpy loop minus the compiled loop (fmpy, the status "
        "bridge; no Python in the FMU) |")
    say(f"| total (fmpy loop) | {fmpy_us:.1f} | real-time factor {1e3 * h_comm * 1e3 / fmpy_us:.1f} |")
    say()
    say(f"Not on the FMU's path: the Python API's native loop (Simulator.set_input_values + advance + "
        f"output_vector) takes {native_us:.1f} µs, {native_us - compiled_us:.1f} µs of Python over the "
        "compiled loop.")
    if write_doc:
        command = "python benchmarks/profile_step.py" + (f" --duration {duration:g}" if duration != 10.0 else "")
        write_section(SECTION, command, lines)


if __name__ == "__main__":
    main(sys.argv[1:])
