"""FMU speed in the loops real hosts run, side by side in one run, each against its host's floor.

Every loop runs FlatWagon (1 ms communication steps, straight track, irregularity inputs of
ORE B176 low at 80 km/h) and the same loop on a trivial pythonfmu FMU built on the fly (one
input, one output, `do_step` one line, get_real/set_real one line each; the same number of
calls, on its one input and output), which is what the host and pythonfmu cost by themselves. Loops:

- fmpy FMU2Slave: 24 inputs set, doStep, then 3 outputs read / all outputs in one call /
  all Real variables in one call / each output in its own call;
- libcosim (libcosimpy, optional: `pip install -e '.[bench]'`): execution of 1 ms steps
  (inputs held), without and with its last-value observer (reads every variable every step);
- the project's C host (harness/fmu/c_host.c): 24 inputs set, doStep, 3 outputs in one call /
  each output in its own call, and the cost of one fmi2GetReal of one variable;
- the native model loop (Simulator.set_input_values + advance + output_vector).

The in-process loops (fmpy, native) run in chunks, round robin, each instance going on where
its last chunk stopped; libcosim and the C host alternate their loops in chunks likewise; the
best chunk of each loop counts, so that other load on the machine distorts the comparison
less. Prints per loop the real-time factor (simulated / wall time) of FlatWagon and of the trivial
FMU, FlatWagon's own cost per step above the floor, and that cost over the native loop's cost
per step; then the targets of issue 10. With --write-doc the figures go into
docs/performance.md (its section of this benchmark, headed by the command).

With --contact PROFILE/LAW (e.g. gost_new_r65/1) the native loop and the fmpy 3-output loop
run also with that contact.profile and contact.creep_law, interleaved with the others, and their
real-time factors are printed against the same loops on the defaults.

Run: python benchmarks/bench_fmu.py [path/to/FlatWagon.fmu] [--duration S] [--contact PROFILE/LAW]
[--write-doc] (default dist/FlatWagon.fmu, built first when missing; 10 s simulated per loop).
First line: the start-up of a freshly extracted FMU (instantiate, initialise, first step) in a
new process.
"""
from __future__ import annotations

import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from perfdoc import REPO, Lines, take_option, take_write_doc, write_section  # noqa: E402

COMM_STEP = 1e-3
REPEATS = 5          # each loop runs in this many chunks, interleaved with the others; the best counts
READ = ["safety.derailment_coefficient", "body.ay", "wheel.Q[1].left"]
SECTION = "## FMU in FMI hosts (benchmarks/bench_fmu.py)"

TRIVIAL_SLAVE = '''
from pythonfmu import Fmi2Causality, Fmi2Slave, Real


class Trivial(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = 0.0
        self.y = 0.0
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("y", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        self.y = self.u
        return True

    # the cheapest Python answers (pythonfmu's own loop over its variable objects costs more)
    def get_real(self, vrs):
        return [self.y] * len(vrs)

    def set_real(self, vrs, values):
        self.u = values[-1]
'''


STARTUP = """
import sys, time
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
unzip = extract(sys.argv[1])
md = read_model_description(unzip)
t0 = time.perf_counter()
fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                instanceName="startup")
fmu.instantiate()
fmu.setupExperiment(startTime=0.0)
fmu.enterInitializationMode()
fmu.exitInitializationMode()
fmu.doStep(0.0, 1e-3)
print(time.perf_counter() - t0)
"""


def startup_time(fmu_path) -> float:
    out = subprocess.run([sys.executable, "-c", STARTUP, str(fmu_path)], capture_output=True, text=True, check=True)
    return float(out.stdout.strip().splitlines()[-1])


def build_trivial(folder: Path) -> Path:
    """The floor FMU: pythonfmu's own binary, no status bridge."""
    script = folder / "trivial.py"
    script.write_text(TRIVIAL_SLAVE)
    code = "import sys\nfrom pythonfmu import FmuBuilder\nprint(FmuBuilder.build_FMU(sys.argv[1], dest=sys.argv[2]))"
    subprocess.run([sys.executable, "-c", code, str(script), str(folder)], check=True, capture_output=True)
    return folder / "Trivial.fmu"


class Fmu:
    """An FMU's extraction and the value references a loop uses: `inputs` (24 for FlatWagon,
    the one input 24 times for the trivial FMU), `read` (3), `outputs` (all), `variables` (all Real)."""

    def __init__(self, path: Path, like: "Fmu | None" = None):
        from fmpy import extract, read_model_description
        self.path = path
        self.unzip = extract(str(path))
        self.md = read_model_description(self.unzip)
        vars_ = [v for v in self.md.modelVariables if v.type == "Real"]
        vr = {v.name: v.valueReference for v in vars_}
        if like is None:
            from flatwagon.track import FMU_INPUT_NAMES
            self.inputs = [vr[n] for n in FMU_INPUT_NAMES]
            self.read = [vr[n] for n in READ]
            self.outputs = [v.valueReference for v in vars_ if v.causality == "output"]
            self.variables = [v.valueReference for v in vars_]
        else:                                  # the same number of calls on the one input/output
            u, y = vr["u"], vr["y"]
            self.inputs = [u] * len(like.inputs)
            self.read, self.outputs, self.variables = ([y] * len(x) for x in (like.read, like.outputs, like.variables))
        self.library = Path(self.unzip) / "binaries" / "linux64" / f"{self.md.coSimulation.modelIdentifier}.so"


def input_rows(n) -> np.ndarray:
    """(n, 24) FMU inputs along straight track with ORE B176 low irregularities at 80 km/h."""
    from flatwagon import Parameters
    from flatwagon.model import WagonModel
    from flatwagon.track import Irregularities, Track, TrackLayout
    model = WagonModel(Parameters())
    x_w, v = model.layout.wheelset_x, model.speed
    length = n * COMM_STEP * v + 50.0
    track = Track(TrackLayout([("tangent", length)]), Irregularities(length, "low", seed=1))
    return np.array([track.fmu_inputs(v * k * COMM_STEP, x_w) for k in range(n)])


class FmpyLoop:
    """fmpy's FMU2Slave loop on one instance: set inputs, doStep, read as `mode` says; `run(n)`
    goes on for n more steps and returns their µs per step."""

    def __init__(self, fmu: Fmu, rows: list, mode: str, params: dict | None = None):
        from fmpy.fmi2 import FMU2Slave
        self.slave = FMU2Slave(guid=fmu.md.guid, unzipDirectory=fmu.unzip, instanceName="bench",
                               modelIdentifier=fmu.md.coSimulation.modelIdentifier)
        self.slave.instantiate()
        if params:                                  # Real parameters by name, before initialisation
            vr = {v.name: v.valueReference for v in fmu.md.modelVariables}
            self.slave.setReal([vr[name] for name in params], [float(x) for x in params.values()])
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        self.slave.setReal(fmu.inputs, rows[0])
        self.slave.exitInitializationMode()
        self.fmu, self.rows, self.mode, self.k = fmu, rows, mode, 0

    def run(self, n: int) -> float:
        slave, fmu, h = self.slave, self.fmu, COMM_STEP
        set_real, do_step, get_real, inputs = slave.setReal, slave.doStep, slave.getReal, fmu.inputs
        k0 = self.k
        rows = self.rows[k0:k0 + n]
        t0 = time.perf_counter()
        if self.mode == "each":
            single = [[vr] for vr in fmu.outputs]
            for k, row in enumerate(rows, k0):
                set_real(inputs, row)
                do_step(k * h, h)
                for vr in single:
                    get_real(vr)
        else:
            read = {"3": fmu.read, "outputs": fmu.outputs, "variables": fmu.variables}[self.mode]
            for k, row in enumerate(rows, k0):
                set_real(inputs, row)
                do_step(k * h, h)
                get_real(read)
        wall = time.perf_counter() - t0
        self.k += len(rows)
        return wall / len(rows) * 1e6

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()


LIBCOSIM_LOOP = """
import sys, time
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave
fmu, steps, observe = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1"
log_output_level(CosimLogLevel.ERROR)
ex = CosimExecution.from_step_size(step_size=int(round({h} * 1e9)))
ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu, instance_name="bench"))
if observe:
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer=observer)
ex.step(step_count=10)                       # initialisation and the first steps outside the timing
best = None
for _ in range({repeats}):                    # the best of the chunks: the least disturbed by other load
    t0 = time.perf_counter()
    if not ex.step(step_count=steps // {repeats}):
        print("us_per_step failed")
        sys.exit(1)
    us = (time.perf_counter() - t0) / (steps // {repeats}) * 1e6
    best = us if best is None else min(best, us)
print("us_per_step", best)
""".format(h=COMM_STEP, repeats=REPEATS)


def libcosim_loop(fmu: Fmu, steps: int, observer: bool) -> float | None:
    """µs per step in libcosim (own process: libcosim keeps its FMU cache and thread pool)."""
    proc = subprocess.run([sys.executable, "-c", LIBCOSIM_LOOP, str(fmu.path), str(steps), str(int(observer))],
                          capture_output=True, text=True, timeout=600)
    try:
        return float([x for x in proc.stdout.splitlines() if x.startswith("us_per_step ")][-1].split()[1])
    except (IndexError, ValueError):
        print(f"  libcosim failed on {fmu.path.name}: {(proc.stdout + proc.stderr)[-400:]}", file=sys.stderr)
        return None


def c_host_loops(fmu: Fmu, exe: Path, steps: int) -> dict | None:
    """{"one": µs/step, "each": µs/step, "get1": ns per fmi2GetReal of one variable} in the C host."""
    from flatwagon_harness.fmu.env import environment
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "VIRTUAL_ENV"))}
    env.update(environment())
    args = [str(exe), "bench", str(fmu.library), (Path(fmu.unzip) / "resources").as_uri(), fmu.md.guid,
            str(steps), repr(COMM_STEP), str(REPEATS), str(len(fmu.inputs)), *map(str, fmu.inputs),
            str(len(fmu.read)), *map(str, fmu.read)]
    proc = subprocess.run(args, env=env, capture_output=True, text=True, timeout=600)
    got = {}
    for line in proc.stdout.splitlines():
        key, _, value = line.partition(" ")
        if key in ("one", "each", "get1"):
            got[key] = float(value)
    if proc.returncode != 0 or len(got) != 3:
        print(f"  C host failed on {fmu.path.name} ({proc.returncode}): {(proc.stdout + proc.stderr)[-400:]}",
              file=sys.stderr)
        return None
    return got


class NativeLoop:
    """Simulator.set_input_values + advance + output_vector; `run(n)` as FmpyLoop.run."""

    def __init__(self, rows: list, params: dict | None = None):
        from flatwagon import Parameters, TrackInput
        from flatwagon.simulator import Simulator
        self.sim = Simulator(Parameters(params or {}), TrackInput(values=np.concatenate([rows[0], np.zeros(16)])))
        self.rows, self.k = rows, 0

    def run(self, n: int) -> float:
        sim, k0 = self.sim, self.k
        rows = self.rows[k0:k0 + n]
        t0 = time.perf_counter()
        for k, row in enumerate(rows, k0):
            sim.set_input_values(row)
            sim.advance((k + 1) * COMM_STEP)
            sim.output_vector()
        self.k += len(rows)
        return (time.perf_counter() - t0) / len(rows) * 1e6

    def close(self):
        pass


def interleaved(loops: dict, steps: int) -> dict:
    """{key: best µs per step}: every loop runs its steps in REPEATS chunks, round robin, so
    that a burst of other load on the machine hits every loop alike; the best chunk counts."""
    best = {key: math.inf for key in loops}
    chunk = steps // REPEATS
    for _ in range(REPEATS):
        for key, loop in loops.items():
            best[key] = min(best[key], loop.run(chunk))
    for loop in loops.values():
        loop.close()
    return best


def rtf(us):
    return COMM_STEP * 1e6 / us if us else math.nan


def main(argv):
    write_doc, argv = take_write_doc(argv)
    duration = take_option(argv, "--duration", 10.0)
    contact = take_option(argv, "--contact", None, str)
    if contact:
        from flatwagon.parameters import PROFILES
        name, _, law = contact.partition("/")
        contact = {"contact.profile": PROFILES.index(name), "contact.creep_law": int(law or 0)}
    from flatwagon_harness.fmu.build import existing_or_built
    fmu_path = existing_or_built(argv[0] if argv else REPO / "dist" / "FlatWagon.fmu")
    steps = int(round(duration / COMM_STEP))
    out_lines = Lines()
    say, lines = out_lines.say, out_lines.lines

    startups = [startup_time(fmu_path) for _ in range(3)]
    say(f"start-up of a freshly extracted FMU (instantiate, initialise, first step), new process: "
        f"{min(startups):.2f} s best, {max(startups):.2f} s worst of {len(startups)}")
    say()

    with tempfile.TemporaryDirectory(prefix="bench_fmu_") as tmp:
        tmp = Path(tmp)
        wagon = Fmu(fmu_path.resolve())
        trivial = Fmu(build_trivial(tmp), like=wagon)
        rows = input_rows(steps).tolist()
        triv_rows = [row[:1] * len(trivial.inputs) for row in rows]
        n_out, n_var = len(wagon.outputs), len(wagon.variables)
        modes = (("3", f"fmpy: {len(wagon.inputs)} inputs set, {len(READ)} outputs read"),
                 ("outputs", f"fmpy: all {n_out} outputs read in one call"),
                 ("variables", f"fmpy: all {n_var} Real variables read in one call"),
                 ("each", f"fmpy: each of the {n_out} outputs read in its own call"))
        in_process = {"native": NativeLoop(rows)}
        for mode, _ in modes:
            in_process[mode, "wagon"] = FmpyLoop(wagon, rows, mode)
            in_process[mode, "trivial"] = FmpyLoop(trivial, triv_rows, mode)
        if contact:
            in_process["native", "contact"] = NativeLoop(rows, contact)
            in_process["3", "contact"] = FmpyLoop(wagon, rows, "3", contact)
        best = interleaved(in_process, steps)
        native = best["native"]
        loops = [(name, best[mode, "wagon"], best[mode, "trivial"]) for mode, name in modes]
        try:
            import libcosimpy  # noqa: F401
            have_cosim = True
        except ImportError:
            have_cosim = False
            say("libcosim: not installed (pip install -e '.[bench]'), its loops skipped")
        if have_cosim:
            for obs, name in ((False, "libcosim without observer (inputs held)"),
                              (True, "libcosim with its last-value observer (inputs held)")):
                loops.append((name, libcosim_loop(wagon, steps, obs), libcosim_loop(trivial, steps, obs)))
        get1 = None
        try:
            from flatwagon_harness.fmu.c_host import compile_c_host
            exe = compile_c_host(tmp / "host")
        except RuntimeError as exc:
            say(f"C host: {exc}; its loops skipped")
            exe = None
        if exe is not None:
            cw, ct = c_host_loops(wagon, exe, steps), c_host_loops(trivial, exe, steps)
            if cw and ct:
                loops.append((f"C host: {len(wagon.inputs)} inputs set, {len(READ)} outputs read in one call",
                              cw["one"], ct["one"]))
                loops.append((f"C host: each of {len(READ)} outputs read in its own call", cw["each"], ct["each"]))
                get1 = (cw["get1"], ct["get1"])
        loops.append(("native model loop (Simulator.set_input_values + advance + output_vector)", native, None))

    say(f"{duration:g} s simulated per loop in {REPEATS} interleaved chunks (the best chunk counts), "
        f"{COMM_STEP * 1e3:g} ms communication step, straight track, {os.cpu_count()} cores, "
        f"load average {os.getloadavg()[0]:.1f} at the end")
    say()
    say("| host loop | FlatWagon real-time factor | trivial FMU real-time factor | FlatWagon µs/step above the floor "
        "| above the floor / native µs/step |")
    say("|---|---|---|---|---|")
    above = {}
    for name, w, t in loops:
        if w is None:
            say(f"| {name} | failed | | | |")
            continue
        if t is None:
            say(f"| {name} | {rtf(w):.1f} | — | {w:.1f} (whole step) | 1.00 |")
            continue
        above[name] = w - t
        say(f"| {name} | {rtf(w):.1f} | {rtf(t):.1f} | {w - t:.1f} | {(w - t) / native:.2f} |")
    if get1:
        say()
        say(f"one fmi2GetReal of one variable in the C host: FlatWagon {get1[0]:.0f} ns, "
            f"trivial pythonfmu FMU {get1[1]:.0f} ns")
    if contact:
        say()
        say(f"with {', '.join(f'{k} = {x}' for k, x in contact.items())} (the same loops, interleaved with those above):")
        say()
        say("| loop | real-time factor | on the defaults | µs/step | on the defaults | ratio |")
        say("|---|---|---|---|---|---|")
        for key, name in ((("native", "contact"), "native"), (("3", "contact"), ("3", "wagon"))):
            label = "native model loop" if key[0] == "native" else modes[0][1]
            a, b = best[key], best[name]
            say(f"| {label} | {rtf(a):.1f} | {rtf(b):.1f} | {a:.1f} | {b:.1f} | {a / b:.3f} |")
    say()
    say("targets (issue 10):")
    by = {name: w for name, w, _ in loops}
    k3, kout = loops[0][0], loops[1][0]
    say(f"- fmpy, all {n_out} outputs each step: real-time factor {rtf(by[kout]):.1f} (target >= 20), "
        f"{by[k3] / by[kout]:.2f} of the 3-output loop (target >= 0.8)")
    obs = [n for n in above if "last-value" in n]
    if obs:
        say(f"- libcosim with observer: cost above its floor {above[obs[0]]:.1f} µs = "
            f"{above[obs[0]] / above[k3]:.2f} x that of fmpy's 3-output loop ({above[k3]:.1f} µs; target <= 1.2)")
    if get1:
        say(f"- one fmi2GetReal in the C host: {get1[0] / 1e3:.3f} µs (target <= 0.5)")
    say(f"- native loop: real-time factor {rtf(native):.1f} (target >= 40)")
    if write_doc:
        command = "python benchmarks/bench_fmu.py" + (f" --duration {duration:g}" if duration != 10.0 else "")
        write_section(SECTION, command, lines)


if __name__ == "__main__":
    main(sys.argv[1:])
