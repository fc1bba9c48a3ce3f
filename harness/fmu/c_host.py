"""The project's small C host (harness/fmu/c_host.c): compiled on demand, for the tests and
benchmarks/bench_fmu.py.

    exe = compile_c_host(tmp_dir / "host")      # RuntimeError without a C compiler
    names, outputs, stdout = run_inputs(exe, unzipdir, "harness/reference/FlatWagon_in.csv")
    prefix = ["bwrap", *bare_root(exe, tmp), "--ro-bind", unzipdir, "/mnt/FMU"]   # host at /mnt/host
"""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

SOURCE = Path(__file__).with_name("c_host.c")


def compiler() -> str | None:
    return os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")


def compile_c_host(out) -> Path:
    """The host executable at `out` (-O2; the FMI headers come with fmpy)."""
    import fmpy
    cc = compiler()
    if cc is None:
        raise RuntimeError("no C compiler (cc/gcc) for the C host")
    out = Path(out)
    cmd = [cc, "-O2", "-std=c99", "-D_POSIX_C_SOURCE=200809L", f"-I{Path(fmpy.__file__).parent / 'c-code'}",
           str(SOURCE), "-o", str(out), "-ldl", "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"compiling the C host failed:\n{' '.join(cmd)}\n{proc.stderr}")
    return out


def run_inputs(exe, unzipdir, inputs_csv, *, prefix=(), env=None, timeout=600, seen_at=None):
    """The extracted FMU at `unzipdir` run by the C host's `run` mode on the inputs of
    `inputs_csv` (a "time" column, then input variables by name, one row per step of the
    rows' spacing), in `env` (default: empty) behind the command `prefix` (an emulator, a
    sandbox, where the host may see the extraction at another path: `seen_at`). Returns
    (output names, array (rows - 1, outputs), the host's stdout)."""
    import numpy as np
    from fmpy import read_model_description
    md = read_model_description(str(unzipdir))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    with open(inputs_csv) as f:
        names = [n.strip().strip('"') for n in f.readline().split(",")]
    data = np.loadtxt(inputs_csv, delimiter=",", skiprows=1, ndmin=2)
    step = float(data[1, 0] - data[0, 0])
    seen = Path(seen_at or unzipdir)
    lib = seen / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so"
    args = [*map(str, prefix), str(exe), "run", str(lib), (seen / "resources").as_uri(), md.guid,
            repr(step), str(len(names) - 1), *(str(vr[n]) for n in names[1:]),
            str(len(outputs)), *(str(vr[n]) for n in outputs)]
    rows = "\n".join(" ".join(repr(float(x)) for x in row[1:]) for row in data) + "\n"
    proc = subprocess.run(args, input=rows, env={} if env is None else env, capture_output=True, text=True,
                          timeout=timeout)
    if proc.returncode != 0:
        raise RuntimeError(f"the C host failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    values = [[float(x) for x in line.split()[2:]] for line in proc.stdout.splitlines() if line.startswith("OUT ")]
    return outputs, np.array(values), proc.stdout


# a bare x86-64 Linux: what a self-contained FMU needs of the machine (fmu/bundle.py SYSTEM)
BARE_LIBS = ("ld-linux-x86-64.so.2", "libc.so.6", "libm.so.6", "libdl.so.2", "libpthread.so.0", "librt.so.1",
             "libgcc_s.so.1", "libstdc++.so.6")


def bare_root(host: Path, tmp: Path) -> list[str]:
    """bubblewrap arguments of a root that holds glibc, libgcc_s, libstdc++ and the C host
    only (no /usr, no Python), with /proc, /dev and the empty folder `tmp` as /tmp."""
    lib = Path("/lib/x86_64-linux-gnu")
    args = ["--tmpfs", "/", "--dir", str(lib), "--dir", "/lib64", "--dir", "/mnt", "--proc", "/proc", "--dev", "/dev",
            "--bind", str(tmp), "/tmp", "--ro-bind", str(host), "/mnt/host"]
    for name in BARE_LIBS:
        args += ["--ro-bind", str((lib / name).resolve()), str(lib / name)]
    return args + ["--symlink", str(lib / "ld-linux-x86-64.so.2"), "/lib64/ld-linux-x86-64.so.2"]
