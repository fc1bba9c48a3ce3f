"""The model's step in this tree against another tree's, interleaved in one process (A/B).

On a shared machine whose speed drifts over minutes, two benchmark runs one after the other
differ by more than a code change does; this runs both models side by side instead. The other
tree's model package (`fmu_src/flatwagon` of a checkout, e.g. a `git worktree` of an earlier
commit) is copied under another package name into a temporary directory (its numba cache is
compiled there, about a minute), and for each tree two loops run over the same ORE B176 low
inputs at 80 km/h on straight track, 1 ms communication steps, in chunks round robin (the best
chunk of each counts):

    compiled  the kernels' communication step with outputs (advance_with_outputs) in a compiled
              loop: the model and integrator alone
    native    Simulator.set_input_values + advance + output_vector from Python

Prints µs per step of each loop for both trees, their ratio (this tree / other) and the
real-time factors.

With --cases, both trees run the compiled loop on each of a list of contact cases (the same
parameters in both), all interleaved, and it prints per case both trees' µs per step, their
ratio, each tree's ratio to its own first case (the paper's profile) and the largest
difference of the two trees' states and outputs after the same steps.

Run: python benchmarks/ab_step.py OTHER_TREE [--steps N] [--chunks K] [--profile NAME]
[--cases LIST] (default 6000 steps in 20 chunks; OTHER_TREE is a checkout's root directory;
--profile runs this tree's model on that contact.profile, the other tree's on its defaults;
LIST: comma-separated PROFILE or PROFILE/CREEP_LAW, e.g. paper,gost_new_r65,gost_new_r65/1,
or `all`: every contact.profile with creep law 0, then every pair with 1).
"""
from __future__ import annotations

import functools
import importlib
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench_fmu  # noqa: E402  (the input rows)
from perfdoc import take_option  # noqa: E402

COMM_STEP = bench_fmu.COMM_STEP


@functools.cache
def compiled_loop(package: str):
    """The compiled loop of a tree's model package (one compilation per package)."""
    kn = importlib.import_module(package + ".kernels")

    @njit
    def stepping(q, v, slip, filt, inputs, rows, t, h_comm, h, reuse, fb, ib, sp, wb, ab, acc_rows, out):
        mats, work, aux = kn.unpack_mats(fb, ib, sp), kn.unpack_work(wb), kn.unpack_aux(ab, acc_rows)
        for k in range(rows.shape[0]):
            for i in range(16):          # the irregularity rates as the Simulator estimates them
                inputs[24 + i] = (rows[k, 8 + i] - inputs[8 + i]) / h_comm
            inputs[0:24] = rows[k]
            kn.advance_with_outputs(q, v, t, t + h_comm, h, reuse, inputs, slip, filt, mats, work, aux, out)
            t += h_comm
        return t
    return stepping


def loops(package: str, rows: np.ndarray, profile=None, creep_law=None):
    """(compiled, native, final): functions run(n) -> µs per step, each going on where it
    stopped, and the states reached; `profile`, `creep_law`: contact.profile and
    contact.creep_law of the model (default: the default parameters)."""
    fw = importlib.import_module(package)
    kn = importlib.import_module(package + ".kernels")
    simulator = importlib.import_module(package + ".simulator")
    stepping = compiled_loop(package)

    def new_sim():
        given = {"contact.profile": profile, "contact.creep_law": creep_law}
        params = fw.Parameters({k: x for k, x in given.items() if x is not None})
        return simulator.Simulator(params, fw.TrackInput(values=np.concatenate([rows[0], np.zeros(16)])))

    own, sim = new_sim(), new_sim()
    state = (own.q.copy(), own.v.copy(), own.slip.copy(), own.filters.copy(), own.inputs.copy())
    model = (own.step, own.reuse, *own.model.packed, own._work.copy(), own._aux, own._acc_rows, np.empty(kn.N_OUTPUTS))
    at = {"compiled": [0, 0.0], "native": [0]}
    as_lists = rows.tolist()

    def compiled(n):
        k, t = at["compiled"]
        t0 = time.perf_counter()
        t = stepping(*state, rows[k:k + n], t, COMM_STEP, *model)
        at["compiled"] = [k + n, t]
        return (time.perf_counter() - t0) / n * 1e6

    def native(n):
        k0 = at["native"][0]
        t0 = time.perf_counter()
        for k in range(k0, k0 + n):
            sim.set_input_values(as_lists[k])
            sim.advance((k + 1) * COMM_STEP)
            sim.output_vector()
        at["native"][0] = k0 + n
        return (time.perf_counter() - t0) / n * 1e6

    def final():
        """The compiled loop's and the native loop's states and outputs where they are now."""
        return np.concatenate([state[0], state[1], model[-1], sim.q, sim.v, sim.output_vector()])

    compiled(5)                 # compiled (or loaded) before timing
    native(5)
    return compiled, native, final


def parse_cases(text: str, profiles) -> list:
    """[(profile, creep law)] of --cases (see the module's docstring)."""
    if text == "all":
        return [(p, 0) for p in profiles] + [(p, 1) for p in profiles[1:]]
    cases = []
    for item in text.split(","):
        name, _, law = item.partition("/")
        cases.append((name, int(law or 0)))
    return cases


def compare_cases(trees: dict, rows: np.ndarray, cases: list, steps: int, chunks: int):
    """The compiled loop of every tree (package name -> label) on every case, interleaved."""
    runs = {(label, case): loops(package, rows, *case) for case in cases for package, label in trees.items()}
    chunk = steps // chunks
    best = dict.fromkeys(runs, np.inf)
    for _ in range(chunks):
        for key, fns in runs.items():
            best[key] = min(best[key], fns[0](chunk))
    mine, theirs = trees.values()
    print(f"{steps} steps of {COMM_STEP * 1e3:g} ms in {chunks} interleaved chunks (the best chunk counts), "
          "compiled step with outputs, the same parameters in both trees")
    print()
    print(f"| contact.profile / creep_law | this tree µs/step | other µs/step | this / other | this / this on "
          f"{cases[0][0]} | other / other on {cases[0][0]} | largest difference of states and outputs |")
    print("|---|---|---|---|---|---|---|")
    for case in cases:
        a, b = best[mine, case], best[theirs, case]
        diff = np.max(np.abs(runs[mine, case][2]() - runs[theirs, case][2]()))
        print(f"| {case[0]} / {case[1]} | {a:.2f} | {b:.2f} | {a / b:.3f} | {a / best[mine, cases[0]]:.3f} | "
              f"{b / best[theirs, cases[0]]:.3f} | {diff:.3g} |")


def main(argv):
    argv = list(argv)
    steps = take_option(argv, "--steps", 6000, int)
    chunks = take_option(argv, "--chunks", 20, int)
    profile = take_option(argv, "--profile", None, str)
    cases = take_option(argv, "--cases", None, str)
    if len(argv) != 1 or not (Path(argv[0]) / "fmu_src" / "flatwagon" / "kernels.py").is_file():
        raise SystemExit("usage: python benchmarks/ab_step.py OTHER_TREE [--steps N] [--chunks K] "
                         "(OTHER_TREE: a checkout with fmu_src/flatwagon)")
    other = Path(argv[0]).resolve()
    rows = bench_fmu.input_rows(steps + 10)
    with tempfile.TemporaryDirectory(prefix="ab_step_") as tmp:
        shutil.copytree(other / "fmu_src" / "flatwagon", Path(tmp) / "flatwagon_other",
                        ignore=shutil.ignore_patterns("__pycache__"))
        sys.path.insert(0, tmp)
        if cases:
            from flatwagon.parameters import PROFILES
            compare_cases({"flatwagon": "this tree", "flatwagon_other": f"other ({other})"}, rows,
                          parse_cases(cases, PROFILES), steps, chunks)
            return
        trees = {"this tree": loops("flatwagon", rows, profile), f"other ({other})": loops("flatwagon_other", rows)}
        chunk = steps // chunks
        best = {(tree, j): np.inf for tree in trees for j in range(2)}
        for _ in range(chunks):
            for tree, fns in trees.items():
                for j, run in enumerate(fns[:2]):
                    best[tree, j] = min(best[tree, j], run(chunk))
    mine, theirs = trees
    print(f"{steps} steps of {COMM_STEP * 1e3:g} ms in {chunks} interleaved chunks (the best chunk counts)"
          + (f"; this tree on contact.profile = {profile}, the other on its defaults" if profile else ""))
    print()
    print("| loop | this tree µs/step | other µs/step | this / other | real-time factors |")
    print("|---|---|---|---|---|")
    for j, name in enumerate(("compiled step with outputs", "native loop (Python API)")):
        a, b = best[mine, j], best[theirs, j]
        print(f"| {name} | {a:.2f} | {b:.2f} | {a / b:.3f} | {1e3 * COMM_STEP * 1e3 / a:.1f} against "
              f"{1e3 * COMM_STEP * 1e3 / b:.1f} |")
    a, b = (fns[2]() for fns in trees.values())
    print(f"\nstates and outputs after the same steps: {'bit for bit equal' if np.array_equal(a, b) else 'differ'}"
          f" (largest difference {np.max(np.abs(a - b)):.3g})")


if __name__ == "__main__":
    main(sys.argv[1:])
