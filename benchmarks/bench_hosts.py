"""The FMUs and the SSP in the third-party FMI hosts on PATH: step cost and real-time factor.

Hosts, each skipped when it is not on PATH (they are built from source, docs/fmu.md,
"Third-party hosts"; none installs from the package registries, so this is no test):

- FMU Compliance Checker (`fmuCheck.linux64`): FlatWagon.fmu, TrackLayout.fmu (inputs at
  their start values);
- fmusim (Reference-FMUs): FlatWagon.fmu, TrackLayout.fmu (the same), no output file;
- OMSimulator: FlatWagon.fmu, TrackLayout.fmu and WagonOnTrack.ssp (its fixed-step master,
  the SSD's step), writing its default result file (every variable at every step), as a
  user's run does.

Each case runs twice, to a short and to the full stop time, 1 ms communication steps; the
difference of the wall times over the difference of the steps is the cost per step, without
the start-up (which is printed: the short run's wall time); the best of --repeat runs (3)
counts, so that other load on the machine distorts it less. Real-time factor = simulated /
wall time of the steps. A host that fails prints its exit status and last line of output.

Run: python benchmarks/bench_hosts.py [DIST] [--duration S] [--repeat N] [--empty-env]
(DIST: the folder with FlatWagon.fmu, TrackLayout.fmu, WagonOnTrack.ssp, default dist/;
10 s simulated; --empty-env: the hosts get only PATH=/usr/bin:/bin, as a self-contained FMU
needs; else this process's environment, which a lean FMU needs from `flatwagon fmu-env`).
"""
from __future__ import annotations

import itertools
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from perfdoc import REPO, take_option  # noqa: E402

STEP = 1e-3
SHORT = 0.01          # s simulated by the run that measures the start-up


def _fmucheck(exe, artefact, stop, tmp):
    return [exe, "-h", repr(STEP), "-s", repr(stop), "-n", "100", "-t", tmp, "-o", os.devnull, artefact]


def _fmusim(exe, artefact, stop, tmp):
    return [exe, "--interface-type", "cs", "--output-interval", repr(STEP), "--stop-time", repr(stop),
            "--output-file", os.devnull, artefact]


def _omsimulator(exe, artefact, stop, tmp):
    step = [] if artefact.endswith(".ssp") else [f"--stepSize={STEP!r}"]   # the SSP: the SSD's own
    return [exe, f"--stopTime={stop!r}", *step, f"--tempDir={tmp}", artefact]    # results: <model>_res.mat


HOSTS = {  # host: (executables tried, command line, artefacts)
    "fmuCheck": (("fmuCheck.linux64", "fmuCheck"), _fmucheck, ("FlatWagon.fmu", "TrackLayout.fmu")),
    "fmusim": (("fmusim",), _fmusim, ("FlatWagon.fmu", "TrackLayout.fmu")),
    "OMSimulator": (("OMSimulator",), _omsimulator, ("FlatWagon.fmu", "TrackLayout.fmu", "WagonOnTrack.ssp")),
}


def _run(cmd, env, cwd):
    """(wall time s, exit status, last line of output) of one host run in folder cwd."""
    start = time.perf_counter()
    proc = subprocess.run(cmd, env=env, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          errors="replace")
    wall = time.perf_counter() - start
    lines = [ln for ln in proc.stdout.splitlines() if ln.strip()]
    return wall, proc.returncode, lines[-1] if lines else ""


def main(argv):
    duration = take_option(argv, "--duration", 10.0)
    repeat = take_option(argv, "--repeat", 3, int)
    empty = "--empty-env" in argv
    argv = [a for a in argv if a != "--empty-env"]
    dist = Path(argv[0] if argv else REPO / "dist").resolve()
    env = {"PATH": "/usr/bin:/bin"} if empty else dict(os.environ)
    print(f"{dist}, {duration:g} s simulated, {STEP * 1e3:g} ms steps, "
          f"{'empty environment' if empty else 'this environment'}")
    print(f"{'host':12s} {'artefact':18s} {'start-up s':>10s} {'us/step':>9s} {'RTF':>7s}  status")
    for host, (names, command, artefacts) in HOSTS.items():
        exe = next((shutil.which(n) for n in names if shutil.which(n)), None)
        if exe is None:
            print(f"{host:12s} not on PATH, skipped")
            continue
        if empty:
            env["PATH"] = f"{Path(exe).parent}:/usr/bin:/bin"
        for name in artefacts:
            artefact = dist / name
            if not artefact.exists():
                print(f"{host:12s} {name:18s} missing, skipped")
                continue
            walls = {SHORT: math.inf, duration: math.inf}
            for _, stop in itertools.product(range(repeat), walls):
                with tempfile.TemporaryDirectory() as tmp:
                    wall, rc, last = _run(command(exe, str(artefact), stop, tmp), env, tmp)
                if rc != 0:
                    print(f"{host:12s} {name:18s} exit {rc} at stop {stop:g} s: {last[:100]}")
                    break
                walls[stop] = min(walls[stop], wall)
            else:
                walls = list(walls.values())
                per_step = (walls[1] - walls[0]) / round((duration - SHORT) / STEP)
                cost = (f"{per_step * 1e6:9.0f} {STEP / per_step:7.1f}" if per_step > 0
                        else f"{'< noise':>9s} {'':7s}")          # steps cheaper than start-up jitter
                print(f"{host:12s} {name:18s} {walls[0]:10.2f} {cost}  exit 0")


if __name__ == "__main__":
    main(sys.argv[1:])
