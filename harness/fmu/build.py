"""The FMUs of `flatwagon build`: dist/FlatWagon.fmu and dist/TrackLayout.fmu (FMI 2.0
Co-Simulation, pythonfmu); fmu/ssp.py connects the two in dist/WagonOnTrack.ssp. And the
track models to couple the wagon's external track to: dist/FlexTrack.fmu, the rails on discrete
supports (docs/flextrack.md), and dist/LumpedTrack.fmu, the wagon's internal track as a model
of its own (docs/ssp.md); both slaves are slave_support.py's RailTrack.

    build_fmu("dist/FlatWagon.fmu", self_contained=True) -> Path
    build_track_fmu("dist/TrackLayout.fmu", self_contained=True) -> Path
    build_flextrack_fmu("dist/FlexTrack.fmu") -> Path
    build_lumpedtrack_fmu("dist/LumpedTrack.fmu") -> Path

self_contained (`flatwagon build`'s default, off here: the tests and benchmarks build lean):
the building Python inside the FMU, fmu/bundle.py.

Both FMUs go through the same machinery (`_build_pythonfmu` with an `FmuKind`): unique
module names, private package, status bridge, reproducible zip; FlatWagon adds the numba
warm-up, TrackLayout (no numba) the XML post-processing of `postprocess_model_description`
(units, dependencies, InitialUnknowns; FlatWagon's slave does its own in `to_xml`).

Steps (each pythonfmu/numba step in a subprocess, so the caller's sys.modules stays clean):
1. stage the slave script under a name unique to the build (`flatwagon_fmu_slave_<hash>`,
   hash of the slave and model sources), next to it the support module both slaves share
   (fmu_src/flatwagon_fmu/slave_support.py as `flatwagon_fmu_slave_<hash>_support`), the
   whole model package (subpackages and their data, e.g. the profiles) as `flatwagon_model/`
   and `flatwagon_build.json` (private package name, source stamps, version);
2. pythonfmu builds the FMU; the slave's `to_xml` writes the complete modelDescription.xml;
3. warm-up: the FMU is extracted and run from fmpy, which compiles the numba kernels into
   the extraction's cache; the cache (and the .pyc files) go into the final FMU, so that a
   freshly extracted FMU starts without compiling (the slave resets the source stamps that
   numba's cache index keys on);
4. the final zip is written with sorted entries and fixed timestamps.

The expected modelDescription.xml is kept in modelDescription/; `flatwagon build` says
whether the new one matches it (GUID and generation time aside) and `--update-reference`
rewrites it.
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

HARNESS = Path(__file__).resolve().parents[1]
REPO = HARNESS.parent
FMU_SRC = REPO / "fmu_src"
SLAVE_SRC = FMU_SRC / "flatwagon_fmu" / "flatwagon_fmu_slave.py"
BRIDGE_SRC = FMU_SRC / "flatwagon_fmu" / "status_bridge.c"
SUPPORT_SRC = FMU_SRC / "flatwagon_fmu" / "slave_support.py"   # both slaves': <slave module>_support
MODEL_SRC = FMU_SRC / "flatwagon"
REFERENCE_XML = REPO / "modelDescription" / "modelDescription.xml"
MODEL_IDENTIFIER = "FlatWagon"
SOURCE_STAMP = 1_600_000_000          # mtime given to the shipped model sources (numba cache key)
ZIP_DATE = (2020, 9, 13, 12, 26, 40)  # the same instant, for reproducible archives
BUILD_FORMAT = "3"                    # 3: python_env.txt with `needs`, linux64 binary only
PYTHON_ENV = "python_env.txt"         # below resources/, read by status_bridge.c
TRACK_SLAVE_SRC = FMU_SRC / "tracklayout_fmu" / "tracklayout_fmu_slave.py"
TRACK_REFERENCE_XML = REPO / "modelDescription" / "TrackLayout.modelDescription.xml"
TRACK_IDENTIFIER = "TrackLayout"
SCENARIO_FILE_SRC = HARNESS / "run" / "scenario_file.py"
LIMITS_SRC = HARNESS / "run" / "limits.py"    # scenario_file checks [assessment.limits] against it
SCENARIO_EXAMPLES = HARNESS / "scenarios"
DEFAULT_SCENARIO = SCENARIO_EXAMPLES / "paper_curve.toml"   # the track's scenario unless one is given
# the model modules the track FMU ships (model.py replaced by its TrackInput alone: no numba)
TRACK_MODEL_FILES = ("parameters.py", "track.py")
TRACK_PACKED_SCENARIO = "scenarios/scenario.toml"   # below resources/: track.scenario's default, the SSP's own
FLEXTRACK_SLAVE_SRC = FMU_SRC / "flextrack_fmu" / "flextrack_fmu_slave.py"
FLEXTRACK_REFERENCE_XML = REPO / "modelDescription" / "FlexTrack.modelDescription.xml"
FLEXTRACK_IDENTIFIER = "FlexTrack"
FLEXTRACK_MODEL_FILES = ("flextrack.py", "kernels.py", "parameters.py")   # kernels.py: the numba decorator
LUMPEDTRACK_SLAVE_SRC = FMU_SRC / "lumpedtrack_fmu" / "lumpedtrack_fmu_slave.py"
LUMPEDTRACK_REFERENCE_XML = REPO / "modelDescription" / "LumpedTrack.modelDescription.xml"
LUMPEDTRACK_IDENTIFIER = "LumpedTrack"
LUMPEDTRACK_MODEL_FILES = ("lumpedtrack.py", "parameters.py")   # no numba


@dataclass
class FmuKind:
    """What differs between the FMUs built here; the machinery is shared."""
    identifier: str               # modelIdentifier = FMU file stem = slave class name
    slave_src: Path
    model_dir: str                # resources/<model_dir>/: the private model package
    build_info: str               # resources/<build_info>: package name, build hash, stamps
    sources: Callable[[], list[Path]]     # what the build hash covers (besides slave, bridge)
    stage_model: Callable[[Path], dict]   # fill the model folder, return the source stamps
    reference: Path               # checked-in modelDescription.xml
    warmup: str | None = None     # run in the extracted FMU; then ship <model_dir>/__pycache__
    extra_resources: Callable[[], dict] = dict   # name below resources/ -> bytes
    postprocess: Callable[[str], str] | None = None   # modelDescription.xml text -> text
    runtime: tuple[str, ...] = ("numpy", "pythonfmu")  # distributions its Python code imports


def _sources():
    """The whole model package: its modules, its subpackages and their data (the profiles),
    without the caches of a local run."""
    model = sorted(p for p in MODEL_SRC.rglob("*") if p.is_file() and "__pycache__" not in p.parts
                   and p.suffix not in (".pyc", ".nbi", ".nbc"))
    if not model or not SLAVE_SRC.is_file():
        raise RuntimeError(f"FMU sources not found under {FMU_SRC} (build from a source checkout)")
    return model


def _stage_flatwagon_model(model: Path) -> dict:
    stamps = {}
    for src in _sources():
        name = src.relative_to(MODEL_SRC).as_posix()
        (model / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src, model / name)
        os.utime(model / name, (SOURCE_STAMP, SOURCE_STAMP))
        stamps[name] = SOURCE_STAMP
    return stamps


def _track_sources():
    files = [MODEL_SRC / n for n in (*TRACK_MODEL_FILES, "model.py")] + [SCENARIO_FILE_SRC, LIMITS_SRC]
    missing = [str(f) for f in files + [TRACK_SLAVE_SRC] if not f.is_file()]
    if missing:
        raise RuntimeError(f"TrackLayout FMU sources not found: {missing} (build from a source checkout)")
    return files + sorted(SCENARIO_EXAMPLES.glob("*.toml")) + sorted(SCENARIO_EXAMPLES.glob("*.csv"))


def _track_input_module() -> str:
    """model.py of the track package: the TrackInput class of flatwagon/model.py, nothing else."""
    import ast
    text = (MODEL_SRC / "model.py").read_text(encoding="utf-8")
    for node in ast.parse(text).body:
        if isinstance(node, ast.ClassDef) and node.name == "TrackInput":
            return ('"""TrackInput of flatwagon/model.py alone (generated by harness/fmu/build.py)."""\n'
                    "from __future__ import annotations\n\nimport numpy as np\n\n\n"
                    + ast.get_source_segment(text, node) + "\n")
    raise RuntimeError("no class TrackInput in flatwagon/model.py")


def _stage_track_model(model: Path) -> dict:
    for name in TRACK_MODEL_FILES:
        shutil.copyfile(MODEL_SRC / name, model / name)
    (model / "model.py").write_text(_track_input_module(), encoding="utf-8")
    text = SCENARIO_FILE_SRC.read_text(encoding="utf-8")
    text = re.sub(r"^from flatwagon\.(\w+) import", r"from .\1 import", text, flags=re.M)
    text = re.sub(r"^from flatwagon import", "from . import", text, flags=re.M)
    if re.search(r"^\s*(from|import) flatwagon", text, re.M):
        raise RuntimeError(f"{SCENARIO_FILE_SRC.name} imports flatwagon in a way the track FMU build cannot relocate")
    (model / "scenario_file.py").write_text(text, encoding="utf-8")
    shutil.copyfile(LIMITS_SRC, model / LIMITS_SRC.name)
    (model / "__init__.py").write_text(
        '"""The track model of FlatWagon for the TrackLayout FMU (generated by harness/fmu/build.py)."""\n'
        "from .parameters import Parameter, ParameterError, Parameters, TABLE\n"
        "from .model import TrackInput\n", encoding="utf-8")
    return {}


def _track_examples() -> dict:
    """The example scenarios, and DEFAULT_SCENARIO again as scenario.toml: the scenario the
    FMU runs when track.scenario keeps its default (the SSP replaces it by its own)."""
    files = {f"scenarios/{p.name}": p.read_bytes()
             for p in sorted(SCENARIO_EXAMPLES.glob("*")) if p.suffix in (".toml", ".csv")}
    files[TRACK_PACKED_SCENARIO] = DEFAULT_SCENARIO.read_bytes()
    return files


def _rail_track_sources(slave_src: Path, files: tuple[str, ...]):
    """The sources of a track model's FMU (FlexTrack, LumpedTrack): its model modules."""
    paths = [MODEL_SRC / n for n in files]
    missing = [str(f) for f in paths + [slave_src] if not f.is_file()]
    if missing:
        raise RuntimeError(f"{slave_src.stem} sources not found: {missing} (build from a source checkout)")
    return paths


def _rail_track_stage(files: tuple[str, ...], module: str, cls: str):
    """stage_model of a track model's FMU: its modules and an __init__ giving TABLE and `cls`."""
    def stage(model: Path) -> dict:
        for name in files:
            shutil.copyfile(MODEL_SRC / name, model / name)
        (model / "__init__.py").write_text(
            f'"""{cls} of FlatWagon for the {cls} FMU (generated by harness/fmu/build.py)."""\n'
            f"from .{module} import TABLE, {cls}\n", encoding="utf-8")
        return {}
    return stage


# -- modelDescription.xml post-processing (what pythonfmu leaves out) -------------------------
BASE_UNITS = {"1": {}, "m": {"m": 1}, "1/m": {"m": -1}, "s": {"s": 1}, "m/s": {"m": 1, "s": -1},
              "N": {"kg": 1, "m": 1, "s": -2}, "Pa": {"kg": 1, "m": -1, "s": -2}, "m4": {"m": 4},
              "kg": {"kg": 1}, "kg/m": {"kg": 1, "m": -1}, "N/m": {"kg": 1, "s": -2},
              "N s/m": {"kg": 1, "s": -1}}


def postprocess_model_description(text: str, units: dict[str, str],
                                  dependencies: dict[str, list[str]]) -> str:
    """Add UnitDefinitions and `unit` (units: variable name -> unit of BASE_UNITS), output
    `dependencies` (output name -> the input names it depends on directly; every output must
    be listed) and InitialUnknowns (the outputs, with the same dependencies) to pythonfmu's
    modelDescription.xml. String/Integer/Boolean variables get variability fixed or discrete."""
    import xml.etree.ElementTree as ET
    root = ET.fromstring(text)
    variables = root.find("ModelVariables")
    index = {sv.get("name"): k + 1 for k, sv in enumerate(variables)}
    used = sorted({units[n] for n in index if n in units})
    defs = ET.Element("UnitDefinitions")
    for u in used:
        unit = ET.SubElement(defs, "Unit", name=u)
        ET.SubElement(unit, "BaseUnit", {k: str(x) for k, x in BASE_UNITS[u].items()})
    root.insert(list(root).index(root.find("CoSimulation")) + 1, defs)
    for sv in variables:
        real = sv.find("Real")
        if real is not None and sv.get("name") in units:
            start = real.attrib.pop("start", None)
            real.set("unit", units[sv.get("name")])
            if start is not None:
                real.set("start", start)
        elif real is None and sv.get("variability") == "continuous":
            sv.set("variability", "fixed" if sv.get("causality") == "parameter" else "discrete")
    structure = root.find("ModelStructure")
    for el in list(structure):
        if el.tag == "InitialUnknowns":
            structure.remove(el)
    outputs = structure.find("Outputs")
    initial = ET.SubElement(structure, "InitialUnknowns")
    for el in outputs:
        name = list(variables)[int(el.get("index")) - 1].get("name")
        deps = " ".join(str(index[d]) for d in dependencies[name])
        el.set("dependencies", deps)
        ET.SubElement(initial, "Unknown", index=el.get("index"), dependencies=deps)
    ET.indent(root, "  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _track_postprocess(text: str) -> str:
    names = ([f"track.curvature[{w}]" for w in range(1, 5)] + [f"track.superelevation[{w}]" for w in range(1, 5)]
             + [f"track.eta_{d}[{w}].{j}" for d in "vh" for w in range(1, 5) for j in ("left", "right")])
    units = {n: ("1/m" if "curvature" in n else "m") for n in names}
    units.update({"position.s": "m", "wagon.half_base": "m", "bogie.half_wheelbase": "m", "track.run_in": "m"})
    return postprocess_model_description(text, units, {n: ["position.s"] for n in names})


TRACKLAYOUT = FmuKind(TRACK_IDENTIFIER, TRACK_SLAVE_SRC, "tracklayout_model", "tracklayout_build.json",
                      _track_sources, _stage_track_model, TRACK_REFERENCE_XML,
                      extra_resources=_track_examples, postprocess=_track_postprocess)


def _rail_track_postprocess(table_module: str, feedthrough: bool):
    """postprocess of a track model's FMU: units of its variables (by their names in pythonfmu's
    XML, the parameters' from the model's TABLE); the outputs of wheelset w depend directly on
    its position wheelset.s[w] when `feedthrough` (FlexTrack reads its rail there), else on no
    input (LumpedTrack's rail masses travel with their wheels)."""
    def postprocess(text: str) -> str:
        import importlib
        import xml.etree.ElementTree as ET
        units = {p.name: p.unit for p in importlib.import_module(table_module).TABLE}
        deps = {}
        for sv in ET.fromstring(text).find("ModelVariables"):
            name, causality = sv.get("name"), sv.get("causality")
            if causality == "input":
                units[name] = "m" if name.startswith("wheelset.s[") else "N"
            elif causality == "output":
                units[name] = "m/s" if name.startswith(("rail.vz[", "rail.vy[")) else "m"
                deps[name] = ["wheelset.s[" + name.split("[", 1)[1].split("]", 1)[0] + "]"] if feedthrough else []
        return postprocess_model_description(text, units, deps)
    return postprocess


FLEXTRACK = FmuKind(FLEXTRACK_IDENTIFIER, FLEXTRACK_SLAVE_SRC, "flextrack_model", "flextrack_build.json",
                    lambda: _rail_track_sources(FLEXTRACK_SLAVE_SRC, FLEXTRACK_MODEL_FILES),
                    _rail_track_stage(FLEXTRACK_MODEL_FILES, "flextrack", "FlexTrack"), FLEXTRACK_REFERENCE_XML,
                    postprocess=_rail_track_postprocess("flatwagon.flextrack", True),
                    runtime=("numpy", "numba", "pythonfmu"))
LUMPEDTRACK = FmuKind(LUMPEDTRACK_IDENTIFIER, LUMPEDTRACK_SLAVE_SRC, "lumpedtrack_model", "lumpedtrack_build.json",
                      lambda: _rail_track_sources(LUMPEDTRACK_SLAVE_SRC, LUMPEDTRACK_MODEL_FILES),
                      _rail_track_stage(LUMPEDTRACK_MODEL_FILES, "lumpedtrack", "LumpedTrack"),
                      LUMPEDTRACK_REFERENCE_XML, postprocess=_rail_track_postprocess("flatwagon.lumpedtrack", False))


def build_hash(kind: FmuKind | None = None) -> str:
    """Identity of the code an FMU runs: the slave and the model sources."""
    kind = kind or globals()["FLATWAGON"]
    h = hashlib.sha256(BUILD_FORMAT.encode())
    for path in [kind.slave_src, SUPPORT_SRC, BRIDGE_SRC, *kind.sources()]:
        h.update(path.relative_to(REPO).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()[:12]


def _version() -> str:
    try:
        from importlib.metadata import version
        return version("flatwagon")
    except Exception:
        text = (REPO / "pyproject.toml").read_text()
        m = re.search(r'^version\s*=\s*"([^"]+)"', text, re.M)
        return m.group(1) if m else "0"


def _run(code: str, *args, cwd=None, timeout=600):
    env = {k: v for k, v in os.environ.items()
           if not k.startswith("NUMBA_") and k not in ("PYTHONPATH",)}
    proc = subprocess.run([sys.executable, "-c", code, *map(str, args)], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0:
        raise RuntimeError(f"FMU build step failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}")
    return proc.stdout


PYTHONFMU_STEP = """
import sys
from pythonfmu import FmuBuilder
script, out, *files = sys.argv[1:]
print(FmuBuilder.build_FMU(script, dest=out, project_files=files))
"""

# Run the FMU as a host would, over every code path that calls a compiled kernel.
WARMUP_STEP = """
import math, sys
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave
unzip = sys.argv[1]
md = read_model_description(unzip)
vr = {v.name: v.valueReference for v in md.modelVariables}
outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
def run(params, curve, irregular, n=300, h=1e-3):
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip, instanceName="warmup",
                    modelIdentifier=md.coSimulation.modelIdentifier)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for k, x in params.items():
        fmu.setReal([vr[k]], [x])
    for w in range(1, 5):
        fmu.setReal([vr[f"track.curvature[{w}]"], vr[f"track.superelevation[{w}]"]], [curve, 0.1 * curve / 0.002])
    fmu.exitInitializationMode()
    fmu.getReal(outs)
    for k in range(n):
        t = k * h
        if irregular:
            vals = [0.002 * min(1.0, t / 0.05) * math.sin(7 * t + i) for i in range(16)]   # faded in: no jump
            fmu.setReal([vr[f"track.eta_{d}[{w}].{j}"] for d in "vh" for w in range(1, 5) for j in ("left", "right")], vals)
        fmu.doStep(t, h)
        if k % 10 == 0:
            fmu.getReal(outs)
    st = fmu.getFMUstate()
    fmu.setFMUstate(fmu.deSerializeFMUstate(fmu.serializeFMUstate(st)))
    fmu.freeFMUstate(st)
    fmu.doStep(n * h, h)
    fmu.getReal(outs)
    fmu.terminate()
    fmu.freeInstance()
run({}, 0.0, False)
run({"cargo.shift_y": 0.2, "cargo.shift_x": 1.0}, 1 / 600, True)
run({"track.model": 1}, 0.0, True, n=50)    # the external track's kernels (its inputs at zero)
# without the status bridge the FMU's binary is pythonfmu's library, whose interpreter teardown
# runs after its own static objects are destroyed (heap corruption at exit, status_bridge.c):
# run it first, as the bridge does (a bridge's binary has no such function)
import atexit, ctypes, glob, os
for so in glob.glob(os.path.join(unzip, "binaries", "linux64", "*.so")):
    finalize = getattr(ctypes.CDLL(so), "finalizePythonInterpreter", None)
    if finalize is not None:
        atexit.register(finalize)
print("warm")
"""


FLATWAGON = FmuKind(MODEL_IDENTIFIER, SLAVE_SRC, "flatwagon_model", "flatwagon_build.json", _sources,
                    _stage_flatwagon_model, REFERENCE_XML, warmup=WARMUP_STEP,
                    runtime=("numpy", "numba", "pythonfmu"))


def _stage(stage: Path, h: str, kind: FmuKind | None = None) -> tuple[Path, list[Path]]:
    kind = kind or FLATWAGON
    slave = stage / f"{kind.slave_src.stem}_{h}.py"
    shutil.copy2(kind.slave_src, slave)
    support = stage / f"{slave.stem}_support.py"
    shutil.copy2(SUPPORT_SRC, support)
    model = stage / kind.model_dir
    model.mkdir()
    stamps = kind.stage_model(model)
    info = {"package": f"_{kind.identifier.lower()}_fmu_{h}", "slave_module": slave.stem, "build": h,
            "version": _version(), "stamps": stamps}
    if kind is FLATWAGON:
        info["package"] = f"_flatwagon_fmu_{h}"
    (stage / kind.build_info).write_text(json.dumps(info, indent=1, sort_keys=True) + "\n")
    return slave, [support, model, stage / kind.build_info]


def normalised_xml(text: str) -> str:
    """modelDescription.xml text without what changes at every build (GUID, generation time)."""
    text = re.sub(r'guid="[^"]*"', 'guid="{GUID}"', text)
    return re.sub(r'generationDateAndTime="[^"]*"', 'generationDateAndTime="{DATE}"', text)


def model_description(fmu: str | Path) -> str:
    with zipfile.ZipFile(fmu) as z:
        return z.read("modelDescription.xml").decode("utf-8")


def read_entries(fmu) -> dict[str, bytes]:
    """An FMU's (or any zip's: a path or a file object) files, name -> bytes, folders left out."""
    with zipfile.ZipFile(fmu) as z:
        return {n: z.read(n) for n in z.namelist() if not n.endswith("/")}


def write_zip(entries: dict[str, bytes], out):
    """An FMU's entries (name -> bytes) as a reproducible zip into the file object `out`:
    sorted names, fixed timestamps, binaries executable."""
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        for name in sorted(entries):
            info = zipfile.ZipInfo(name, ZIP_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = (0o755 if name.startswith("binaries/") else 0o644) << 16
            z.writestr(info, entries[name])


def _write_zip(entries: dict[str, bytes], dest: Path):
    tmp = dest.with_suffix(dest.suffix + ".part")
    with open(tmp, "wb") as out:
        write_zip(entries, out)
    os.replace(tmp, dest)


def compile_status_bridge(out: Path) -> Path:
    """The linux64 binary: fmu_src/flatwagon_fmu/status_bridge.c around pythonfmu's library.
    It takes PyConfig's layout from this Python's headers (it calls the C API through dlsym)."""
    import sysconfig
    import fmpy
    headers = Path(fmpy.__file__).parent / "c-code"
    python_h = Path(sysconfig.get_paths()["include"])
    if not (python_h / "Python.h").is_file():
        raise RuntimeError(f"no Python.h in {python_h}: the status bridge needs this Python's C headers "
                           f"(Debian: apt-get install python{sys.version_info[0]}-dev)")
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if not cc:
        raise RuntimeError("no C compiler (cc/gcc) for the status bridge: install one, or build "
                           "with --lean --no-status-bridge (statuses then degrade to pythonfmu's)")
    cmd = [cc, "-shared", "-fPIC", "-O2", "-Wall", "-std=c99", f"-I{python_h}",
           f"-I{headers}", str(BRIDGE_SRC), "-o", str(out), "-ldl"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"compiling the status bridge failed:\n{' '.join(cmd)}\n{proc.stderr}")
    return out


def python_env_record(runtime: tuple[str, ...] = (), bundled: str | None = None) -> str:
    """resources/python_env.txt: the Python the status bridge starts in a non-Python host
    (libpython, PYTHONHOME, PYTHONPATH of the building interpreter; fmu/env.py) and what the
    FMU's Python code imports (`needs`: the `runtime` distributions at this Python's versions),
    which the bridge checks at the first instantiation in any host."""
    from importlib.metadata import version
    from .env import environment
    head = ("# written by flatwagon build: the Python this FMU embeds in a non-Python host; the\n"
            "# environment's FLATWAGON_LIBPYTHON, PYTHONHOME and PYTHONPATH take precedence (docs/fmu.md)\n")
    needs = f"needs={' '.join(f'{name}=={version(name)}' for name in runtime)}\n" if runtime else ""
    if bundled is not None:          # fmu/bundle.py: the FMU's own Python, the environment ignored
        return "# written by flatwagon build: the Python inside this FMU (resources/python)\n" + bundled + needs
    try:
        env = environment()
    except RuntimeError as exc:     # e.g. a Python without a shared libpython: Python hosts only
        return head + f"# nothing recorded: {exc}\n" + needs
    return head + f"libpython={env['LD_PRELOAD']}\nhome={env['PYTHONHOME']}\npath={env['PYTHONPATH']}\n" + needs


def _build_pythonfmu(kind: FmuKind, dest, *, warm_cache: bool = True, status_bridge: bool = True,
                     self_contained: bool = False) -> Path:
    if self_contained and not status_bridge:
        raise ValueError("a self-contained FMU needs the status bridge (it starts the FMU's Python)")
    dest = Path(dest)
    dest.parent.mkdir(parents=True, exist_ok=True)
    h = build_hash(kind)
    with tempfile.TemporaryDirectory(prefix=f"{kind.identifier.lower()}_build_") as tmp:
        tmp = Path(tmp)
        stage = tmp / "stage"
        stage.mkdir()
        slave, files = _stage(stage, h, kind)
        raw = tmp / f"{kind.identifier}.fmu"
        _run(PYTHONFMU_STEP, slave, raw, *files, cwd=tmp)
        entries = read_entries(raw)
        for name, data in kind.extra_resources().items():
            entries[f"resources/{name}"] = data
        if kind.postprocess is not None:
            entries["modelDescription.xml"] = kind.postprocess(
                entries["modelDescription.xml"].decode("utf-8")).encode("utf-8")
        # the status bridge reads the GUID and the variables from it: hosts such as fmpy's
        # simulate_fmu extract only resources/ and binaries/
        entries["resources/modelDescription.xml"] = entries["modelDescription.xml"]
        linux = f"binaries/linux64/{kind.identifier}.so"
        if status_bridge and linux in entries:
            entries["resources/binaries/linux64/pythonfmu-export.so"] = entries[linux]
            entries[linux] = compile_status_bridge(tmp / "bridge.so").read_bytes()
            entries[f"resources/{PYTHON_ENV}"] = python_env_record(kind.runtime).encode("utf-8")
        for name in [n for n in entries if n.startswith("binaries/") and not n.startswith("binaries/linux64/")]:
            del entries[name]     # only the linux64 binary is built and tested here (README)
        if warm_cache and kind.warmup:
            with zipfile.ZipFile(raw, "w") as z:         # the warm-up runs the final binaries
                for name, data in entries.items():
                    z.writestr(name, data)
            unzip = tmp / "warm"
            with zipfile.ZipFile(raw) as z:
                z.extractall(unzip)
            _run(kind.warmup, unzip, cwd=tmp)
            cache = unzip / "resources" / kind.model_dir / "__pycache__"
            found = sorted(p for p in cache.glob("*") if p.suffix in (".nbi", ".nbc", ".pyc"))
            if not any(p.suffix == ".nbi" for p in found):
                raise RuntimeError(f"the warm-up left no numba cache in {cache}")
            for p in found:
                entries[f"resources/{kind.model_dir}/__pycache__/{p.name}"] = p.read_bytes()
        if self_contained:
            _add_runtime(entries, kind.runtime)
        _write_zip(entries, dest)
    return dest


def build_fmu(dest: str | Path = "dist/FlatWagon.fmu", *, warm_cache: bool = True,
              status_bridge: bool = True, self_contained: bool = False) -> Path:
    """Build the FlatWagon FMU at `dest` (parent folders created) and return its path.

    warm_cache: ship the compiled numba kernels (start-up ~0.5 s instead of 4-8 s).
    status_bridge: linux64 binary = the C status bridge around pythonfmu's library
    (fmi2Error and always-forwarded error messages; see status_bridge.c).
    self_contained: the building Python inside the FMU (fmu/bundle.py; with the bridge only;
    `flatwagon build`'s default, the lean FMU is for development and the tests)."""
    return _build_pythonfmu(FLATWAGON, dest, warm_cache=warm_cache, status_bridge=status_bridge,
                            self_contained=self_contained)


def _add_runtime(entries: dict[str, bytes], runtime: tuple[str, ...]):
    """This Python and the `runtime` distributions into an FMU's entries (built with the
    status bridge); its python_env.txt then names the bundle."""
    from .bundle import add_python
    if "resources/binaries/linux64/pythonfmu-export.so" not in entries:
        raise ValueError("the FMU has no status bridge: it cannot start a Python of its own")
    entries[f"resources/{PYTHON_ENV}"] = python_env_record(runtime, add_python(entries, runtime)).encode("utf-8")


def make_self_contained(fmu: Path, dest: Path, runtime: tuple[str, ...]) -> Path:
    """`fmu` (built with the status bridge) with this Python and the `runtime` distributions
    inside, written to `dest` (may be `fmu`)."""
    entries = read_entries(fmu)
    _add_runtime(entries, runtime)
    _write_zip(entries, Path(dest))
    return Path(dest)


def shared_runtime(fmus: dict[str, dict[str, bytes]]) -> dict[str, bytes]:
    """An SSP's FMUs (component name -> the FMU's entries, read_entries, in the SSD's order) as
    FMU archives with one Python for all of them (fmu/bundle.py share_runtime); each archive is
    written once, after the sharing."""
    import io

    from .bundle import share_runtime
    out = {}
    for name, entries in share_runtime(fmus).items():
        buf = io.BytesIO()
        write_zip(entries, buf)
        out[name] = buf.getvalue()
    return out


def is_self_contained(fmu: str | Path) -> bool:
    """Whether a built FMU carries a Python of its own (or uses the one another FMU of its SSP
    carries, fmu/bundle.py share_runtime)."""
    try:
        with zipfile.ZipFile(fmu) as z:
            env = z.read(f"resources/{PYTHON_ENV}").decode("utf-8")
    except (OSError, KeyError, zipfile.BadZipFile):
        return False
    return bool(re.search(r"^(bundle|runtime)=", env, re.M))


def existing_or_built(dest: str | Path) -> Path:
    """`dest` when it exists, else the FlatWagon FMU built there (for the benchmarks)."""
    dest = Path(dest)
    if not dest.exists():
        print(f"building {dest} ...")
        build_fmu(dest)
    return dest


def build_track_fmu(dest: str | Path = "dist/TrackLayout.fmu", *, status_bridge: bool = True,
                    self_contained: bool = False) -> Path:
    """Build the TrackLayout FMU (fmu_src/tracklayout_fmu) at `dest` and return its path
    (self_contained: as build_fmu's, with numpy and pythonfmu only)."""
    return _build_pythonfmu(TRACKLAYOUT, dest, status_bridge=status_bridge, self_contained=self_contained)


def build_flextrack_fmu(dest: str | Path = "dist/FlexTrack.fmu", *, status_bridge: bool = True,
                        self_contained: bool = False) -> Path:
    """Build the FlexTrack FMU (fmu_src/flextrack_fmu) at `dest` and return its path. Its numba
    kernels compile at the first instantiation in a process (no warm-up shipped yet)."""
    return _build_pythonfmu(FLEXTRACK, dest, status_bridge=status_bridge, self_contained=self_contained)


def build_lumpedtrack_fmu(dest: str | Path = "dist/LumpedTrack.fmu", *, status_bridge: bool = True,
                          self_contained: bool = False) -> Path:
    """Build the LumpedTrack FMU (fmu_src/lumpedtrack_fmu: the wagon's internal track as a track
    model, numpy only) at `dest` and return its path."""
    return _build_pythonfmu(LUMPEDTRACK, dest, status_bridge=status_bridge, self_contained=self_contained)


def fmu_build_id(fmu: str | Path) -> str | None:
    """The build hash recorded in a built FMU (None if it has none)."""
    try:
        with zipfile.ZipFile(fmu) as z:
            for info_name in (FLATWAGON.build_info, TRACKLAYOUT.build_info, FLEXTRACK.build_info,
                              LUMPEDTRACK.build_info):
                if f"resources/{info_name}" in z.namelist():
                    return json.loads(z.read(f"resources/{info_name}")).get("build")
    except (OSError, ValueError, zipfile.BadZipFile):
        return None
    return None


def check_reference(fmu: str | Path, reference: Path = REFERENCE_XML) -> str | None:
    """None when the FMU's modelDescription.xml matches the checked-in one, else a diff."""
    import difflib
    got = normalised_xml(model_description(fmu)).splitlines()
    want = normalised_xml(reference.read_text(encoding="utf-8")).splitlines() if reference.exists() else []
    if got == want:
        return None
    return "\n".join(difflib.unified_diff(want, got, str(reference), f"{fmu}!modelDescription.xml", lineterm=""))
