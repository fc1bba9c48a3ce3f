"""The SSPs in OMSimulator and in libcosim against their FMUs alone: µs per communication step.

For each SSP (default: dist/WagonOnTrack.ssp, dist/WagonOnLumpedTrack.ssp, dist/WagonOnFlexTrack.ssp)
OMSimulator runs it with `--wallTime=true` (a wall-clock column per component in the result
file), once with `--resultFile` (a row per step, flushed at once, as the FMUs alone below) and
once with the SSD's own result file (a row per output interval, buffered), and then each of its
FMUs alone (the FMU file of the SSP, inputs at their start values,
`--stepSize` the SSD's step). The cost per step is the slope of the wall-clock column over the
second half of the run (start-up and first-step compilation left out), times the step. Printed:
the SSP's total and per component, the FMUs alone, and speed ratio = (sum of the FMUs alone) /
(the SSP), which issue 23 asks to be at least 0.5. libcosim (libcosimpy, in this process): the
SSP from the file (`from_ssp_file`) and each FMU alone in an execution of its own at the SSD's
step, wall time of the steps after a first fifth (start-up) over their number. The runs
alternate SSP and FMUs, --repeat times (2); each figure is its best. OMSimulator is built from source (docs/fmu.md, "Third-party
hosts"); a lean build needs `eval "$(flatwagon fmu-env)"` first.

Run: python benchmarks/bench_omsimulator_ssp.py [SSP ...] [--duration S] [--repeat N] [--no-libcosim]
(--duration: simulated seconds per run, default 0.5).
"""
from __future__ import annotations

import re
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from perfdoc import REPO, take_option  # noqa: E402

DEFAULT = ("WagonOnTrack.ssp", "WagonOnLumpedTrack.ssp", "WagonOnFlexTrack.ssp")


def _step(ssp: Path) -> float:
    ssd = zipfile.ZipFile(ssp).read("SystemStructure.ssd").decode()
    return float(re.search(r'FixedStepMaster[^>]*stepSize="([^"]+)"', ssd).group(1))


def _wall_columns(mat: Path) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """(time, {name: wall-clock column}) of an OMSimulator result file (MATLAB v4, Modelica layout)."""
    from scipy.io import loadmat
    m = loadmat(str(mat), chars_as_strings=False)
    chars = np.asarray(m["name"])                    # (longest name, variables)
    names = ["".join(chars[:, k]).rstrip("\x00 ") for k in range(chars.shape[1])]
    info = np.asarray(m["dataInfo"])

    def column(k):
        which, index = int(info[0, k]), int(info[1, k])
        src = np.asarray(m["data_1"] if which == 1 else m["data_2"])
        return np.sign(index) * src[abs(index) - 1]
    time = column(names.index("time"))
    return time, {n: column(k) for k, n in enumerate(names) if n.endswith("$wallTime")}


def _slope_us(time, wall, step) -> float:
    half = time >= time[-1] / 2
    t, w = time[half], wall[half]
    return float(np.polyfit(t, w, 1)[0] * step * 1e6)


def _run(artefact: Path, stop: float, step: float | None, tmp: Path, own_results: bool = False):
    """(time, wall-clock columns) of one OMSimulator run; own_results: the SSD's result file
    (its loggingInterval and bufferSize), else --resultFile (a row per step, flushed at once)."""
    if own_results:
        ssd = zipfile.ZipFile(artefact).read("SystemStructure.ssd").decode()
        out = tmp / re.search(r'SimulationInformation resultFile="([^"]+)"', ssd).group(1)
    else:
        out = tmp / f"{artefact.stem}_res.mat"
    cmd = ["OMSimulator", f"--stopTime={stop!r}", "--wallTime=true", f"--tempDir={tmp / 'work'}",
           *([] if own_results else [f"--resultFile={out}"]), str(artefact)]
    if step is not None:
        cmd.insert(2, f"--stepSize={step!r}")
    proc = subprocess.run(cmd, capture_output=True, text=True, errors="replace", cwd=tmp)
    if proc.returncode != 0 or not out.exists():
        raise RuntimeError(f"{' '.join(cmd)}: exit {proc.returncode}\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    return _wall_columns(out)


def _libcosim_us(execution, n_steps) -> float:
    import time
    execution.step(max(1, n_steps // 5))
    start = time.perf_counter()
    execution.step(n_steps)
    return (time.perf_counter() - start) / n_steps * 1e6


def _libcosim(ssp: Path, fmus: list[Path], step: float, duration: float, best: dict):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimSlave import CosimLocalSlave
    log_output_level(CosimLogLevel.ERROR)
    n_steps = max(10, int(round(duration / step)))
    best["libcosim SSP"] = min(best.get("libcosim SSP", np.inf), _libcosim_us(CosimExecution.from_ssp_file(str(ssp)), n_steps))
    for fmu in fmus:
        execution = CosimExecution.from_step_size(step_size=int(round(step * 1e9)))     # ns
        execution.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name=fmu.stem))
        key = f"libcosim alone {fmu.stem}"
        best[key] = min(best.get(key, np.inf), _libcosim_us(execution, n_steps))


def main(argv) -> int:
    duration = take_option(argv, "--duration", 0.5)
    repeat = take_option(argv, "--repeat", 2, int)
    libcosim = "--no-libcosim" not in argv
    argv = [a for a in argv if a != "--no-libcosim"]
    if shutil.which("OMSimulator") is None:
        print("OMSimulator is not on PATH (docs/fmu.md, \"Third-party hosts\")")
        return 1
    ssps = [Path(a) for a in argv] or [REPO / "dist" / n for n in DEFAULT]
    for ssp in ssps:
        step = _step(ssp)
        best: dict[str, float] = {}
        with tempfile.TemporaryDirectory(prefix="bench_oms_") as tmp:
            tmp = Path(tmp)
            with zipfile.ZipFile(ssp) as z:
                fmus = [Path(z.extract(n, tmp / "fmus")) for n in z.namelist() if n.endswith(".fmu")]
            for _ in range(repeat):
                for own, prefix in ((False, "SSP "), (True, "SSD-logged SSP ")):
                    time, cols = _run(ssp, duration, None, tmp, own)
                    for name, wall in cols.items():
                        key = prefix + (name.split(".")[-2] if name.count(".") > 2 else "total")
                        best[key] = min(best.get(key, np.inf), _slope_us(time, wall, step))
                for fmu in fmus:
                    time, cols = _run(fmu, duration, step, tmp)
                    total = max(cols, key=lambda n: cols[n][-1])        # the model's whole wall time
                    best[f"alone {fmu.stem}"] = min(best.get(f"alone {fmu.stem}", np.inf),
                                                    _slope_us(time, cols[total], step))
                if libcosim:
                    _libcosim(ssp, fmus, step, duration, best)
        print(f"{ssp.name}: step {step:g} s, {duration:g} s simulated, best of {repeat}")
        for k, v in best.items():
            print(f"  {k:34s} {v:9.1f} us/step")
        for host, prefix, ssp_key in (("OMSimulator, a result row per step", "", "SSP total"),
                                      ("OMSimulator, the SSD's result file", "", "SSD-logged SSP total"),
                                      ("libcosim", "libcosim ", "libcosim SSP")):
            alone = sum(v for k, v in best.items() if k.startswith(prefix + "alone "))
            if ssp_key in best:
                total = best[ssp_key]
                print(f"  {host}: speed of the SSP / of its FMUs alone {alone / total:.2f}, real-time factor "
                      f"of the SSP {step * 1e6 / total:.3g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
