"""Start-up and step speed of the lean and the self-contained FlatWagon.fmu in the C host,
side by side in one run (docs/fmu.md, "Portability", quotes it).

Start-up: process start to the end of the first communication step (instantiate, initialise,
one 1 ms step of harness/reference/FlatWagon_in.csv) in the project's C host
(harness/fmu/c_host.c, `run` mode, empty environment), the median of --repeats runs each:
- fresh: the FMU extracted to a new folder first (the extraction counted);
- warm: the same extraction run again (files in the page cache);
- sandbox: the self-contained FMU in a bubblewrap root holding only glibc, libgcc_s and
  libstdc++, extracted read-only (as tests/test_fmu_portable.py runs it).
Step: the C host's `bench` mode (24 inputs set, doStep, all outputs read), the lean and the
self-contained FMU alternating --rounds times; the best chunk of each counts.

Run: python benchmarks/bench_portable.py LEAN.fmu SELF_CONTAINED.fmu [--repeats 3] [--rounds 3]
(`flatwagon build --lean --dest X/FlatWagon.fmu` and `flatwagon build` make the two).
"""
from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description

from flatwagon_harness.fmu.c_host import bare_root, compile_c_host, run_inputs

REPO = Path(__file__).resolve().parents[1]
INPUTS = REPO / "harness" / "reference" / "FlatWagon_in.csv"


def first_step(host, unzip, inputs, prefix=(), seen_at=None) -> float:
    t0 = time.perf_counter()
    run_inputs(host, unzip, inputs, prefix=prefix, seen_at=seen_at)
    return time.perf_counter() - t0


def start_up(host, fmu, inputs, tmp: Path, repeats: int, sandbox: bool) -> dict[str, float]:
    fresh, warm, boxed = [], [], []
    for k in range(repeats):
        t0 = time.perf_counter()
        unzip = Path(extract(str(fmu), unzipdir=str(tmp / f"{fmu.stem}-{k}")))
        fresh.append(time.perf_counter() - t0 + first_step(host, unzip, inputs))
        warm.append(first_step(host, unzip, inputs))
        if sandbox:
            (tmp / f"tmp{k}").mkdir()
            prefix = ["bwrap", *bare_root(host, tmp / f"tmp{k}"), "--ro-bind", unzip, "/mnt/FMU", "--remount-ro", "/"]
            boxed.append(first_step("/mnt/host", unzip, inputs, prefix=prefix, seen_at="/mnt/FMU"))
    out = {"fresh": statistics.median(fresh), "warm": statistics.median(warm)}
    if boxed:
        out["sandbox"] = statistics.median(boxed)
    return out


def step_us(host, unzip: Path, steps=4000, repeats=4) -> float:
    md = read_model_description(str(unzip))
    ins = [v.valueReference for v in md.modelVariables if v.causality == "input"]
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    lib = unzip / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so"
    proc = subprocess.run([str(host), "bench", str(lib), (unzip / "resources").as_uri(), md.guid, str(steps), "1e-3",
                           str(repeats), str(len(ins)), *map(str, ins), str(len(outs)), *map(str, outs)],
                          env={}, capture_output=True, text=True, check=True)
    return float(next(line.split()[1] for line in proc.stdout.splitlines() if line.startswith("one ")))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("lean", type=Path)
    parser.add_argument("self_contained", type=Path)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--rounds", type=int, default=3)
    a = parser.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="bench_portable_") as tmp:
        tmp = Path(tmp)
        host = compile_c_host(tmp / "host")
        inputs = tmp / "first_step.csv"
        inputs.write_text("".join(INPUTS.read_text().splitlines(keepends=True)[:3]))   # header, rows 0 and 1
        sandbox = shutil.which("bwrap") is not None
        for fmu in (a.lean, a.self_contained):
            times = start_up(host, fmu, inputs, tmp, a.repeats, sandbox and fmu is a.self_contained)
            print(f"{fmu.name} ({fmu.stat().st_size / 1e6:.1f} MB) {'self-contained' if fmu is a.self_contained else 'lean'}"
                  f": start to first step " + ", ".join(f"{k} {v:.2f} s" for k, v in times.items()))
        unzips = [Path(extract(str(f), unzipdir=str(tmp / f"bench-{i}"))) for i, f in enumerate((a.lean, a.self_contained))]
        best = [np.inf, np.inf]
        for _ in range(a.rounds):
            for i, unzip in enumerate(unzips):
                best[i] = min(best[i], step_us(host, unzip))
        print(f"step (1 ms communication step, C host): lean {best[0]:.1f} us, self-contained {best[1]:.1f} us "
              f"({best[1] / best[0]:.3f}x)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
