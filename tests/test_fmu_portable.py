"""FlatWagon.fmu away from where it was built (issue 22): at a new path, from a read-only
folder, on other x86-64 CPUs. The C host (harness/fmu/c_host.c, `run` mode) runs the
reference inputs (harness/reference/FlatWagon_in.csv) with an empty environment; the run on
this machine from a writable extraction is the normal run the others must equal bit for bit.

"Nothing compiled" is observed on numba's cache itself: the kernels ship compiled for a
generic x86-64 (flatwagon/kernels.py), and a kernel compiled at run time is saved into the
cache folder in use, so that folder must come out of the run byte for byte as it went in
(or, where nothing is writable, the save fails and so does the run).

Read-only is the kernel's (a read-only bind mount in a bubblewrap sandbox): chmod does not
stop root, which CI runs as. The other CPUs are qemu-user's emulated Nehalem (x86-64-v2)
and Haswell (v3). Both tools are Debian packages (bubblewrap, qemu-user) that .ci/run installs.
"""
from __future__ import annotations

import hashlib
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract

from flatwagon_harness.fmu.c_host import bare_root, compile_c_host, compiler, run_inputs

REPO = Path(__file__).resolve().parent.parent
INPUTS = REPO / "harness" / "reference" / "FlatWagon_in.csv"
CACHE = Path("resources") / "flatwagon_model" / "__pycache__"


def tool(name, *probe):
    """The path of the command `name`; the test is skipped when it is not installed, or when
    `name` with the arguments `probe` fails (a container that allows no namespaces)."""
    path = shutil.which(name)
    if path is None:
        pytest.skip(f"{name} is not installed (.ci/run installs it)")
    if probe:
        proc = subprocess.run([path, *probe], capture_output=True, text=True)
        if proc.returncode != 0:
            pytest.skip(f"{name} cannot run here: {proc.stderr.strip()}")
    return path


@pytest.fixture(scope="module")
def host(tmp_path_factory):
    if compiler() is None:
        pytest.skip("no C compiler")
    return compile_c_host(tmp_path_factory.mktemp("host") / "host")


def cache_files(folder: Path) -> dict[str, str]:
    """numba's cache files in `folder`: name -> sha256."""
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.glob("*.nb[ic]"))}


@pytest.fixture(scope="module")
def normal_run(host, wagon_fmu, tmp_path_factory):
    """(outputs, shipped cache files) of the run on this machine from a writable extraction."""
    unzip = Path(extract(str(wagon_fmu), unzipdir=str(tmp_path_factory.mktemp("normal"))))
    shipped = cache_files(unzip / CACHE)
    names, values, _ = run_inputs(host, unzip, INPUTS)
    assert values.shape == (len(np.loadtxt(INPUTS, delimiter=",", skiprows=1)) - 1, len(names))
    assert np.isfinite(values).all() and np.ptp(values, axis=0).max() > 0
    assert cache_files(unzip / CACHE) == shipped            # nothing compiled here either
    return values, shipped


@pytest.mark.parametrize("writable_tmp", [True, False], ids=["writable-tmp", "nothing-writable"])
def test_read_only_extraction_at_a_new_path(host, wagon_fmu, normal_run, tmp_path, writable_tmp):
    """The extraction bound read-only at a path it was never at, the whole root read-only; /tmp
    writable (the shipped cache is used through a copy there) or not (read in place)."""
    bwrap = tool("bwrap", "--ro-bind", "/", "/", "true")
    unzip = Path(extract(str(wagon_fmu), unzipdir=str(tmp_path / "fmu")))
    new = Path("/mnt/elsewhere/FlatWagon")
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    prefix = [bwrap, "--ro-bind", "/", "/", "--dev", "/dev", "--proc", "/proc", "--tmpfs", "/mnt",
              "--ro-bind", unzip, new, "--ro-bind", host, "/mnt/host"]
    prefix += ["--bind", tmp, "/tmp"] if writable_tmp else ["--ro-bind", tmp, "/tmp"]
    names, values, _ = run_inputs("/mnt/host", unzip, INPUTS, prefix=prefix, env={"HOME": "/nonexistent"},
                                  seen_at=new)
    values_normal, shipped = normal_run
    assert np.array_equal(values, values_normal)
    copies = list(tmp.glob("flatwagon-fmu-*/*"))
    if writable_tmp:
        assert len(copies) == 1 and cache_files(copies[0]) == shipped
    else:
        assert copies == []


@pytest.mark.parametrize("cpu", ["Nehalem", "Haswell"])
def test_other_cpus_compile_nothing_and_give_the_same_results(host, wagon_fmu, normal_run, tmp_path, cpu):
    """The C host and everything it loads emulated as another CPU (qemu-user): the shipped
    kernels are used as they are (nothing compiled), the outputs equal the normal run's to
    rounding (`assert_same_to_rounding`)."""
    qemu = tool("qemu-x86_64")
    unzip = Path(extract(str(wagon_fmu), unzipdir=str(tmp_path / "fmu")))
    names, values, _ = run_inputs(host, unzip, INPUTS, prefix=[qemu, "-cpu", cpu], timeout=900)
    values_normal, shipped = normal_run
    assert cache_files(unzip / CACHE) == shipped
    assert_same_to_rounding(values, values_normal, cpu)


def assert_same_to_rounding(values, values_normal, cpu):
    """The same machine code on another CPU (the numba cache unchanged) gives the same outputs
    to rounding: 1.46e-13 of a peak measured on an emulated Nehalem on the default profile pair
    with Polach's creep law, bit for bit on an emulated Haswell and, before those became the
    defaults, on the paper's variant. The likely source: glibc's libm picks its implementation
    of the transcendental functions (Polach's law calls atan, log and pow) by the CPU when it
    loads, and those may differ in the last bit. 1e-11 of each signal's peak is about 1e5 units
    in the last place: last-bit differences carried through the 2 s run stay below it, a
    different kernel or a compiled fallback would not."""
    peak = np.abs(values_normal).max(axis=0)
    worst = (np.abs(values - values_normal).max(axis=0) / np.where(peak > 0, peak, 1)).max()
    print(f"{cpu}: the outputs differ from the normal run's by {worst:.3g} of a peak")
    assert worst < 1e-11, f"differs by {worst:.3g} of a peak"


def test_the_hosts_numba_settings_change_nothing(host, wagon_fmu, normal_run, tmp_path):
    """numba settings in the host's environment that would make it look for the kernels
    elsewhere (NUMBA_CACHE_DIR) or under another CPU's key (NUMBA_CPU_NAME, _FEATURES): the
    shipped cache is used as it is, nothing is written to NUMBA_CACHE_DIR, same outputs."""
    unzip = Path(extract(str(wagon_fmu), unzipdir=str(tmp_path / "fmu")))
    elsewhere = tmp_path / "numba-cache"
    env = {"NUMBA_CACHE_DIR": str(elsewhere), "NUMBA_CPU_NAME": "skylake-avx512",
           "NUMBA_CPU_FEATURES": "+avx512f,+avx2", "NUMBA_OPT": "0"}
    names, values, _ = run_inputs(host, unzip, INPUTS, env=env)
    values_normal, shipped = normal_run
    assert cache_files(unzip / CACHE) == shipped
    assert not elsewhere.exists() or not any(elsewhere.rglob("*.nb[ic]"))
    assert np.array_equal(values, values_normal)


# -- the self-contained FMU (flatwagon build --self-contained) ---------------------------------
HOSTILE = {"PYTHONHOME": "/nonexistent", "PYTHONPATH": "/nonexistent/site-packages",
           "LD_LIBRARY_PATH": "/nonexistent/lib", "FLATWAGON_LIBPYTHON": "/nonexistent/libpython3.so",
           "NUMBA_DISABLE_JIT": "1", "NUMBA_CACHE_DIR": "/nonexistent", "NUMBA_CPU_NAME": "skylake-avx512",
           "OPENBLAS_CORETYPE": "Haswell", "PYTHONSAFEPATH": "0", "PYTHONNOUSERSITE": "0"}


def test_the_self_contained_fmu_runs_on_a_bare_root(host, self_contained, normal_run, tmp_path):
    """A root with nothing but glibc, libgcc_s and libstdc++, the extraction read-only at a new
    path, a hostile environment: the FMU's own Python starts, the outputs are the normal run's
    bit for bit (the lean FMU's, with the building machine's Python)."""
    bwrap = tool("bwrap", "--ro-bind", "/", "/", "true")
    unzip = Path(extract(str(self_contained), unzipdir=str(tmp_path / "fmu")))
    new = Path("/mnt/FlatWagon")
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    prefix = [bwrap, *bare_root(host, tmp), "--ro-bind", unzip, new, "--remount-ro", "/"]
    names, values, _ = run_inputs("/mnt/host", unzip, INPUTS, prefix=prefix, env=HOSTILE, seen_at=new)
    values_normal, shipped = normal_run
    assert np.array_equal(values, values_normal)
    copies = list(tmp.glob("flatwagon-fmu-*/*"))             # the cache, read through a copy ...
    assert len(copies) == 1 and cache_files(copies[0]) == shipped     # ... that nothing was added to


def test_a_broken_bundle_is_a_refused_instantiation(host, self_contained, tmp_path):
    """A file of the FMU's Python removed (here numba's package): fmi2Instantiate = NULL with
    a message naming it; the host goes on and exits with its own status."""
    bwrap = tool("bwrap", "--ro-bind", "/", "/", "true")
    unzip = Path(extract(str(self_contained), unzipdir=str(tmp_path / "fmu")))
    site = unzip / "resources" / "python" / "lib"
    shutil.rmtree(next(site.glob("python3.*")) / "site-packages" / "numba")
    (tmp_path / "tmp").mkdir()
    prefix = [bwrap, *bare_root(host, tmp_path / "tmp"), "--ro-bind", unzip, "/mnt/FlatWagon", "--remount-ro", "/"]
    with pytest.raises(RuntimeError) as exc:
        run_inputs("/mnt/host", unzip, INPUTS, prefix=prefix, env=HOSTILE, seen_at="/mnt/FlatWagon")
    assert "the C host failed (3)" in str(exc.value) and "needs numba" in str(exc.value), exc.value


def test_the_self_contained_fmu_on_another_cpu(host, self_contained, normal_run, tmp_path):
    """The self-contained FMU under qemu-user as an Intel Nehalem (the x86-64-v2 floor) with
    the hostile environment: the outputs of the normal run to rounding."""
    qemu = tool("qemu-x86_64")
    unzip = Path(extract(str(self_contained), unzipdir=str(tmp_path / "fmu")))
    names, values, _ = run_inputs(host, unzip, INPUTS, prefix=[qemu, "-cpu", "Nehalem"], env=HOSTILE, timeout=900)
    values_normal, shipped = normal_run
    assert cache_files(unzip / CACHE) == shipped
    assert_same_to_rounding(values, values_normal, "Nehalem")


# -- what the self-contained FMU carries besides the code: the licence texts -------------------
def test_every_bundled_part_has_its_licence_text(self_contained):
    """documentation/licenses/README.txt names a licence file for CPython, every distribution
    in the bundle's site-packages and every shared library of its lib/; each file named is
    there and not empty; the libraries a wheel carries (numpy.libs: OpenBLAS, libgfortran,
    libquadmath) are named in that distribution's licence text."""
    import zipfile
    names = zipfile.ZipFile(self_contained).namelist()
    z = zipfile.ZipFile(self_contained)
    readme = z.read("documentation/licenses/README.txt").decode()
    parts = dict(line.split(": ", 1) for line in readme.splitlines()[2:])
    for files in parts.values():
        for f in files.split(" (")[0].split(", "):
            assert len(z.read(f"documentation/licenses/{f}").strip()) > 100, f
    site = next(n for n in names if n.endswith("/site-packages/numpy/__init__.py")).rsplit("/numpy/", 1)[0]
    dists = sorted({n[len(site) + 1:].split("/")[0][:-len(".dist-info")] for n in names
                    if n.startswith(site + "/") and ".dist-info/" in n})
    assert {"numpy", "numba", "llvmlite", "pythonfmu"} <= {d.split("-")[0] for d in dists}
    for d in dists:
        name, version = d.split("-")
        line = next((k for k in parts if k.split(" ")[:2] == [name, version]), None)
        assert line is not None, f"{d} has no licence in README.txt"
        for lib in [n.rsplit("/", 1)[1] for n in names if n.startswith(f"{site}/{name}.libs/")]:
            text = " ".join(z.read(f"documentation/licenses/{f}").decode("utf-8", "replace").lower()
                            for f in parts[line].split(", "))
            assert re.sub(r"(64_)?-.*", "", lib).replace("libscipy_", "").lower() in text, lib
    libs = [n.rsplit("/", 1)[1] for n in names if re.fullmatch(r"resources/python/lib/[^/]+\.so[.\d]*", n)]
    assert libs and all(lib in parts for lib in libs if not lib.startswith("libpython")), (libs, parts)
    assert any(k.startswith("libpython") for k in parts)


# -- Python hosts: the host's interpreter runs the FMU, the bundle supplies what it lacks -------
RUN_IN_FMPY = """
import sys
import numpy as np
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave
unzip, inputs, out = sys.argv[1:]
md = read_model_description(unzip)
vr = {v.name: v.valueReference for v in md.modelVariables}
outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
with open(inputs) as f:
    names = [n.strip().strip('"') for n in f.readline().split(",")]
data = np.loadtxt(inputs, delimiter=",", skiprows=1, ndmin=2)
h = float(data[1, 0] - data[0, 0])
ins = [vr[n] for n in names[1:]]
fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                instanceName="host")
fmu.instantiate()
fmu.setupExperiment(startTime=0.0)
fmu.enterInitializationMode()
fmu.setReal(ins, list(data[0, 1:]))
fmu.exitInitializationMode()
rows = []
for k in range(1, len(data)):          # as the C host's run mode (harness/fmu/c_host.c)
    fmu.doStep((k - 1) * h, h)
    rows.append(fmu.getReal(outs))
    fmu.setReal(ins, list(data[k, 1:]))
fmu.terminate()
fmu.freeInstance()
np.save(out, np.array(rows))
"""


def only_fmpy(root: Path) -> Path:
    """A virtual environment of this Python holding fmpy and the distributions it requires,
    nothing else (linked from this environment; no numba, no pythonfmu, no flatwagon): its python."""
    import sys
    from importlib.metadata import distribution

    from flatwagon_harness.fmu.bundle import with_requirements
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(root)], check=True, capture_output=True)
    site = next((root / "lib").glob("python3.*")) / "site-packages"
    for name in with_requirements(("fmpy",)):
        dist = distribution(name)
        for top in sorted({Path(str(f)).parts[0] for f in dist.files or []} - {".."}):
            if not (site / top).exists():
                (site / top).symlink_to(Path(dist.locate_file(top)))
    return root / "bin" / "python"


def test_fmpy_from_an_environment_with_only_fmpy(self_contained, normal_run, tmp_path):
    """fmpy in a Python of the FMU's minor version that has neither numba nor pythonfmu nor the
    project: the FMU takes them from its bundle and gives the normal run's outputs bit for bit."""
    python = only_fmpy(tmp_path / "venv")
    env = {"PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "OPENBLAS_CORETYPE": "NEHALEM"}   # as tests/conftest.py
    missing = subprocess.run([str(python), "-c", "import numba"], env=env, capture_output=True, text=True)
    assert "No module named 'numba'" in missing.stderr
    unzip = Path(extract(str(self_contained), unzipdir=str(tmp_path / "fmu")))
    out = tmp_path / "outputs.npy"
    proc = subprocess.run([str(python), "-c", RUN_IN_FMPY, str(unzip), str(INPUTS), str(out)], env=env,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    values = np.load(out)
    values_normal, shipped = normal_run
    assert cache_files(unzip / CACHE) == shipped
    assert np.array_equal(values, values_normal)


INSTANTIATE_ONLY = """
import ctypes, sys
lib = ctypes.CDLL(sys.argv[1])
LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p)
class Callbacks(ctypes.Structure):
    _fields_ = [("logger", LOGGER), ("allocate", ctypes.c_void_p), ("free", ctypes.c_void_p),
                ("step_finished", ctypes.c_void_p), ("environment", ctypes.c_void_p)]
messages = []
log = LOGGER(lambda env, name, status, category, text: messages.append(text.decode()))
calloc = ctypes.cast(ctypes.CDLL(None).calloc, ctypes.c_void_p).value
free = ctypes.cast(ctypes.CDLL(None).free, ctypes.c_void_p).value
cb = Callbacks(log, calloc, free, None, None)
lib.fmi2Instantiate.restype = ctypes.c_void_p
c = lib.fmi2Instantiate(b"host", 1, sys.argv[2].encode(), sys.argv[3].encode(), ctypes.byref(cb), 0, 0)
print("NULL" if c is None else "INSTANCE")
print("\\n".join(messages))
"""


def other_pythons():
    """Pythons 3.8+ of another minor version on this machine (on PATH, or pyenv's), one per version."""
    import sys
    candidates = [shutil.which(f"python3.{minor}") for minor in range(8, 16)]
    pyenv = shutil.which("pyenv")
    if pyenv:
        root = subprocess.run([pyenv, "root"], capture_output=True, text=True).stdout.strip()
        candidates += sorted(str(p) for p in Path(root, "versions").glob("3.*/bin/python3"))
    found = {}
    for exe in filter(None, candidates):
        proc = subprocess.run([exe, "-c", "import sys; print(sys.version_info[1])"], capture_output=True, text=True)
        minor = int(proc.stdout) if proc.returncode == 0 else None     # pyenv's shims may not run
        if minor is not None and minor >= 8 and minor != sys.version_info[1]:
            found.setdefault(minor, exe)
    return [found[m] for m in sorted(found)]


def test_a_python_host_of_another_minor_version_is_refused_naming_the_version(self_contained, tmp_path):
    """The FMU's binary loaded into another Python (ctypes, as fmpy loads it): fmi2Instantiate
    is NULL and the message names the Python the FMU needs and the host's."""
    import sys
    pythons = other_pythons()
    if not pythons:
        pytest.skip("no Python of another minor version on this machine (the stub test below stands in)")
    from fmpy import read_model_description
    unzip = Path(extract(str(self_contained), unzipdir=str(tmp_path / "fmu")))
    md = read_model_description(str(unzip))
    lib = unzip / "binaries" / "linux64" / "FlatWagon.so"
    need = f"{sys.version_info[0]}.{sys.version_info[1]}"
    for python in pythons[:2]:
        proc = subprocess.run([python, "-I", "-c", INSTANTIATE_ONLY, str(lib), md.guid, (unzip / "resources").as_uri()],
                              capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0 and proc.stdout.startswith("NULL"), (python, proc.stdout, proc.stderr)
        host = subprocess.run([python, "-c", "import platform; print(platform.python_version())"],
                              capture_output=True, text=True).stdout.strip()
        assert f"carries its own Python {need}" in proc.stdout and f"this host's is Python {host}" in proc.stdout, \
            proc.stdout


STUB_PYTHON = r"""
/* what the status bridge sees of a Python host: an interpreter running, of another version */
int Py_IsInitialized(void) { return 1; }
const char* Py_GetVersion(void) { return "3.99.1 (a stub, tests/test_fmu_portable.py)"; }
"""


def test_a_python_host_of_another_version_stubbed_in_a_c_host_is_refused(host, self_contained, tmp_path):
    """Where no other Python is installed: the C host with a stub of libpython's version calls
    preloaded: the instantiation is refused with the versions named; the host goes on."""
    import sys
    stub_c = tmp_path / "stub.c"
    stub_c.write_text(STUB_PYTHON)
    stub = tmp_path / "libstubpython.so"
    subprocess.run([compiler(), "-shared", "-fPIC", str(stub_c), "-o", str(stub)], check=True)
    unzip = Path(extract(str(self_contained), unzipdir=str(tmp_path / "fmu")))
    with pytest.raises(RuntimeError) as exc:
        run_inputs(host, unzip, INPUTS, env={"LD_PRELOAD": str(stub)})
    need = f"{sys.version_info[0]}.{sys.version_info[1]}"
    assert "the C host failed (3)" in str(exc.value), exc.value
    assert f"carries its own Python {need}" in str(exc.value) and "this host's is Python 3.99.1" in str(exc.value)


# -- TrackLayout.fmu and the SSP: one Python for both FMUs --------------------------------------
def track_inputs(tmp_path: Path) -> Path:
    """TrackLayout's one input, position.s, from 0 to 1990 m in 10 m steps of 1 ms (through the
    default scenario's tangent, transition and curve)."""
    path = tmp_path / "track_in.csv"
    path.write_text("time,position.s\n" + "".join(f"{k * 1e-3!r},{10.0 * k!r}\n" for k in range(200)))
    return path


def test_the_self_contained_track_fmu_runs_on_a_bare_root(host, track_fmu, self_contained_track, tmp_path):
    """TrackLayout.fmu with its own Python (numpy, pythonfmu) on the bare root, read-only at a new
    path, hostile environment: its outputs equal the lean FMU's run on this machine bit for bit."""
    bwrap = tool("bwrap", "--ro-bind", "/", "/", "true")
    inputs = track_inputs(tmp_path)
    lean = Path(extract(str(track_fmu), unzipdir=str(tmp_path / "lean")))
    _, values_lean, _ = run_inputs(host, lean, inputs)
    assert np.ptp(values_lean, axis=0).max() > 0
    unzip = Path(extract(str(self_contained_track), unzipdir=str(tmp_path / "fmu")))
    (tmp_path / "tmp").mkdir()
    prefix = [bwrap, *bare_root(host, tmp_path / "tmp"), "--ro-bind", unzip, "/mnt/Track", "--remount-ro", "/"]
    _, values, _ = run_inputs("/mnt/host", unzip, inputs, prefix=prefix, env=HOSTILE, seen_at="/mnt/Track")
    assert np.array_equal(values, values_lean)


@pytest.fixture(scope="module")
def shared_ssp(self_contained, self_contained_track, tmp_path_factory):
    """The SSP of the default scenario around the two self-contained FMUs, and its FMUs' copies."""
    import zipfile

    from flatwagon_harness.fmu.ssp import DEFAULT_SCENARIO, build_ssp
    out = tmp_path_factory.mktemp("ssp")
    ssp = build_ssp(out / "WagonOnTrack.ssp", DEFAULT_SCENARIO, self_contained, self_contained_track)
    copies = {}
    with zipfile.ZipFile(ssp) as z:
        for name in ("FlatWagon", "TrackLayout"):
            copies[name] = out / f"{name}.fmu"
            copies[name].write_bytes(z.read(f"resources/{name}.fmu"))
    return ssp, copies


def test_the_ssp_carries_one_python(shared_ssp, self_contained, track_fmu):
    """Of the SSP's two FMUs the first (TrackLayout, which SSP hosts load first) carries the
    Python, with every package both need and the licences; FlatWagon's copy none: the SSP is
    no larger than the self-contained FlatWagon.fmu, the lean TrackLayout.fmu and 1 MB for
    the SSD, the parameter sets and the scenario (a second Python would add tens of MB)."""
    import zipfile

    from flatwagon_harness.fmu.build import is_self_contained
    ssp, copies = shared_ssp
    listing = {name: zipfile.ZipFile(path).namelist() for name, path in copies.items()}
    assert any("/site-packages/numba/" in n for n in listing["TrackLayout"])
    assert "documentation/licenses/README.txt" in listing["TrackLayout"]
    assert not any(n.startswith(("resources/python/", "documentation/licenses/")) for n in listing["FlatWagon"])
    env = zipfile.ZipFile(copies["FlatWagon"]).read("resources/python_env.txt").decode()
    assert "runtime=TrackLayout" in env and "needs=numpy==" in env
    assert all(is_self_contained(p) for p in copies.values())
    assert ssp.stat().st_size < self_contained.stat().st_size + track_fmu.stat().st_size + 1e6


def test_the_ssp_wagon_runs_on_the_track_fmus_python_in_a_c_host(host, shared_ssp, normal_run, tmp_path):
    """The SSP's FlatWagon copy on the bare root with TrackLayout's copy loaded in the process
    (preloaded, as an SSP host loads the first component first): the Python inside TrackLayout
    starts, the outputs are the normal run's bit for bit; without TrackLayout loaded the
    instantiation is refused naming it, and the host goes on."""
    bwrap = tool("bwrap", "--ro-bind", "/", "/", "true")
    _, copies = shared_ssp
    wagon = Path(extract(str(copies["FlatWagon"]), unzipdir=str(tmp_path / "wagon")))
    track = Path(extract(str(copies["TrackLayout"]), unzipdir=str(tmp_path / "track")))
    (tmp_path / "tmp").mkdir()
    prefix = [bwrap, *bare_root(host, tmp_path / "tmp"), "--ro-bind", wagon, "/mnt/FlatWagon",
              "--ro-bind", track, "/mnt/Track", "--remount-ro", "/"]
    with pytest.raises(RuntimeError) as exc:
        run_inputs("/mnt/host", wagon, INPUTS, prefix=prefix, env=HOSTILE, seen_at="/mnt/FlatWagon")
    assert "the C host failed (3)" in str(exc.value) and "runs on the Python inside TrackLayout.fmu" in str(exc.value)
    env = {**HOSTILE, "LD_PRELOAD": "/mnt/Track/binaries/linux64/TrackLayout.so"}
    _, values, _ = run_inputs("/mnt/host", wagon, INPUTS, prefix=prefix, env=env, seen_at="/mnt/FlatWagon")
    values_normal, _ = normal_run
    assert np.array_equal(values, values_normal)


SIMULATE_SSP = """
import sys
import numpy as np
from fmpy.ssp.simulation import simulate_ssp
res = simulate_ssp(sys.argv[1], stop_time=0.1, step_size=1e-3)
np.save(sys.argv[2], np.array([res[n] for n in res.dtype.names]))
"""


def test_fmpy_simulate_ssp_from_an_environment_with_only_fmpy(shared_ssp, wagon_fmu, track_fmu, tmp_path):
    """fmpy's own SSP master in a Python with only fmpy runs the SSP (both FMUs on the host's
    interpreter, numba and pythonfmu from TrackLayout's bundle) and gives what the SSP of the
    lean FMUs gives in this Python, bit for bit."""
    from fmpy.ssp.simulation import simulate_ssp

    from flatwagon_harness.fmu.ssp import DEFAULT_SCENARIO, build_ssp
    ssp, _ = shared_ssp
    python = only_fmpy(tmp_path / "venv")
    env = {"PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "OPENBLAS_CORETYPE": "NEHALEM"}
    out = tmp_path / "results.npy"
    proc = subprocess.run([str(python), "-c", SIMULATE_SSP, str(ssp), str(out)], env=env, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    got = np.load(out)
    lean = simulate_ssp(str(build_ssp(tmp_path / "lean.ssp", DEFAULT_SCENARIO, wagon_fmu, track_fmu)),
                        stop_time=0.1, step_size=1e-3)
    want = np.array([lean[n] for n in lean.dtype.names])
    assert got.shape == want.shape and np.ptp(want[1:], axis=1).max() > 0
    assert np.array_equal(got, want)
