"""A relocatable CPython inside an FMU: the self-contained FMUs of `flatwagon build` (issue 22).

    add_python(entries, runtime) -> str   # into an FMU's zip entries (name -> bytes); returns the
                                          # lines of python_env.txt that tell the bridge
(build.make_self_contained applies it to a built FMU.)

The building interpreter goes into resources/python/ as a prefix of its own:
  lib/libpython3.X.so.1.0, lib/python3.X/ (the standard library without what the FMU never
  imports: tests, GUI, ...; lib-dynload without the modules that need libraries beyond
  those below), lib/python3.X/site-packages/ (the `runtime` distributions, without their
  tests), and lib/ the shared libraries those need that a bare Linux has not (everything
  but glibc, libgcc_s and libstdc++; found with ldd, loaded by the status bridge first).
The status bridge starts it isolated, with paths relative to the resource folder the host
passes, and reads none of the host's PYTHON*, FLATWAGON_* or NUMBA_* variables
(status_bridge.c, "bundle" in resources/python_env.txt).

The licence texts of everything bundled go into documentation/licenses/ (LICENSES below):
CPython's LICENSE.txt, each distribution's licence files from its installed metadata
(numpy's also covers the OpenBLAS, libgfortran and libquadmath of numpy.libs), and for each
shared library the copyright file of the Debian package that installed it (dpkg -S);
README.txt there says which file covers which bundled part. A part without a licence text
stops the build.
"""
from __future__ import annotations

import importlib.util
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path

BUNDLE = "python"                 # below resources/
VERSION = f"python{sys.version_info[0]}.{sys.version_info[1]}"
# what a bare x86-64 Linux has (the FMU's platform floor): not bundled
SYSTEM = re.compile(r"^(ld-linux-x86-64|libc|libm|libdl|libpthread|librt|libutil|libgcc_s|libstdc\+\+)\.so")
STDLIB_SKIP = {"test", "idlelib", "tkinter", "turtledemo", "ensurepip", "lib2to3", "pydoc_data", "site-packages",
               "__pycache__", "venv", "distutils", "sqlite3", "dbm", "curses", "unittest", "xmlrpc", "wsgiref"}
PACKAGE_SKIP = {"tests", "testing", "__pycache__", "f2py", "_pyinstaller"}
PACKAGE_FOLDERS = {"site-packages", "dist-packages"}   # dist-packages: Debian's Python (and its pip)
LICENSES = "documentation/licenses"
LICENSE_NAME = re.compile(r"(licen[cs]e|copying|notice|copyright)", re.I)


def _needed(path: Path) -> list[Path]:
    """The shared libraries `path` loads that are not part of a bare Linux (ldd)."""
    out = subprocess.run(["ldd", str(path)], capture_output=True, text=True).stdout
    libs = []
    for line in out.splitlines():
        m = re.match(r"\s*(\S+) => (/\S+)", line)
        if m and not SYSTEM.match(m.group(1)) and "libpython" not in m.group(1):
            libs.append(Path(m.group(2)))
    return libs


def _library(path: Path) -> bytes:
    """The shared library at `path` (the interpreter's or the system's, never a wheel's: strip
    breaks the libraries auditwheel patched) without its debug sections (`strip --strip-debug`,
    where binutils' strip is): the same code, and pyenv's libpython shrinks from 23 to 6.5 MB."""
    data = Path(os.path.realpath(path)).read_bytes()
    strip = shutil.which("strip")
    if strip is None or not data.startswith(b"\x7fELF") or b".debug_info" not in data:
        return data
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp, path.name)
        if subprocess.run([strip, "--strip-debug", "-o", str(out), str(path)], capture_output=True).returncode:
            return data
        return out.read_bytes()


def _byte_compiled(entries: dict[str, bytes], top: str):
    """An unchecked-hash .pyc (PEP 552) in __pycache__ beside every module below `top`: Python
    loads it without looking at the source's timestamp, which an extraction does not keep, so
    the FMU's Python compiles nothing it imports, also from a read-only folder."""
    from importlib._bootstrap_external import _code_to_hash_pyc
    for name in [n for n in entries if n.startswith(top) and n.endswith(".py")]:
        source = entries[name]
        try:
            code = compile(source, name[len(top):].lstrip("/"), "exec", dont_inherit=True, optimize=0)
        except SyntaxError:           # e.g. templates shipped as .py: Python never imports them
            continue
        folder, module = name.rsplit("/", 1)
        pyc = f"{folder}/__pycache__/{module[:-3]}.{sys.implementation.cache_tag}.pyc"
        entries[pyc] = bytes(_code_to_hash_pyc(code, importlib.util.source_hash(source), checked=False))


def _tree(root: Path, skip: set[str]):
    for dirpath, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if d not in skip and not d.startswith("config-"))
        for f in sorted(files):
            if not f.endswith((".pyc", ".pyo")):
                yield Path(dirpath, f)


def _distribution_files(name: str) -> list[Path]:
    """The installed files of distribution `name` (its package folders and .dist-info)."""
    from importlib.metadata import distribution
    dist = distribution(name)
    base = Path(dist.locate_file(""))
    # console scripts are recorded as ../../../bin/name: not the distribution's to carry, and
    # walking ".." would list the whole interpreter's library once per distribution
    tops = {Path(str(f)).parts[0] for f in dist.files or []} - {".."}
    files = []
    for top in sorted(tops):
        p = base / top
        if p.is_dir():
            files += list(_tree(p, PACKAGE_SKIP))
        elif p.is_file() and not p.name.endswith(".pyc"):
            files.append(p)
    return files


def with_requirements(names: tuple[str, ...]) -> list[str]:
    """`names` and the distributions they require, recursively (extras left out)."""
    from importlib.metadata import distribution
    out, todo = [], list(names)
    while todo:
        name = todo.pop(0)
        if name in out:
            continue
        out.append(name)
        for req in distribution(name).requires or []:
            if "extra ==" not in req:
                todo.append(re.match(r"[A-Za-z0-9_.-]+", req).group(0))
    return out


def _distribution_licences(name: str) -> dict[str, bytes]:
    """The licence files of installed distribution `name`, by path below its .dist-info
    (PEP 639's licenses/ folder, or License-File names / LICENSE* beside the metadata)."""
    from importlib.metadata import distribution
    dist = distribution(name)
    out = {}
    for f in dist.files or []:
        parts = Path(str(f)).parts
        if parts[0].endswith(".dist-info") and len(parts) > 1 and (
                parts[1] == "licenses" or LICENSE_NAME.search(parts[-1])):
            out["/".join(parts[1:])] = Path(dist.locate_file(f)).read_bytes()
    return out


def _debian_copyright(lib: Path) -> tuple[str, bytes] | None:
    """(package, its /usr/share/doc/<package>/copyright) of the Debian package that installed
    `lib`, or None (not a Debian system, or a library no package owns)."""
    candidates = {str(lib), os.path.realpath(lib)}
    candidates |= {c[4:] for c in candidates if c.startswith("/usr/")} | {"/usr" + c for c in candidates}
    for path in sorted(candidates):
        try:
            out = subprocess.run(["dpkg", "-S", path], capture_output=True, text=True).stdout
        except OSError:
            return None
        m = re.match(r"([^:\s]+)(:[^:]+)?: ", out)
        copyright = Path("/usr/share/doc", m.group(1) if m else "", "copyright")
        if m and copyright.is_file():
            return m.group(1), copyright.read_bytes()
    return None


def add_licences(entries: dict[str, bytes], libpython: Path, stdlib: Path, distributions: list[str],
                 libs: dict[str, Path]):
    """documentation/licenses/: the licence text of CPython, of every bundled distribution and
    of every bundled shared library, and README.txt naming which covers which part."""
    from importlib.metadata import version
    cpython = stdlib / "LICENSE.txt"            # Debian's Python has it in its package's copyright
    owner = ("CPython", cpython.read_bytes()) if cpython.is_file() else _debian_copyright(libpython)
    if owner is None:
        raise RuntimeError(f"no CPython licence at {cpython} nor from dpkg: a self-contained FMU must carry it")
    name = "LICENSE.txt" if cpython.is_file() else "copyright"
    entries[f"{LICENSES}/{owner[0]}/{name}"] = owner[1]
    index = [f"libpython, the standard library: {owner[0]}/{name} (Python {sys.version.split()[0]})"]
    for name in distributions:
        found = _distribution_licences(name)
        if not found:
            raise RuntimeError(f"the installed {name} {version(name)} carries no licence file in its metadata: "
                               "a self-contained FMU must carry its licence text")
        folder = f"{name}-{version(name)}"
        for rel, data in sorted(found.items()):
            entries[f"{LICENSES}/{folder}/{rel}"] = data
        shipped = sorted({p.name for f in _distribution_files(name) for p in f.parents if p.name.endswith(".libs")})
        index.append(f"{name} {version(name)}{' with ' + ', '.join(shipped) if shipped else ''}: "
                     + ", ".join(f"{folder}/{r}" for r in sorted(found)))
    for lib_name, path in sorted(libs.items()):
        owner = _debian_copyright(path)
        if owner is None:
            raise RuntimeError(f"no licence text found for {path} (bundled as {lib_name}): no Debian package owns it")
        entries[f"{LICENSES}/{owner[0]}/copyright"] = owner[1]
        index.append(f"{lib_name}: {owner[0]}/copyright (Debian package {owner[0]})")
    entries[f"{LICENSES}/README.txt"] = (
        "Licence texts of what this FMU carries in resources/python (written by flatwagon build from the\n"
        "installed distributions' metadata and the Debian packages' copyright files); one line per part:\n"
        + "\n".join(index) + "\n").encode("utf-8")


def add_python(entries: dict[str, bytes], runtime: tuple[str, ...]) -> str:
    """Put the building interpreter, the `runtime` distributions and the libraries they need
    into `entries` below resources/python/, their licences into documentation/licenses/;
    return the lines of resources/python_env.txt that
    tell the bridge (bundle, libpython, preload: names below resources/python/lib)."""
    libpython = Path(sysconfig.get_config_var("LIBDIR"), sysconfig.get_config_var("INSTSONAME") or "")
    if not libpython.is_file():
        raise RuntimeError(f"{sys.executable} has no shared libpython: a self-contained FMU needs a Python "
                           "built with --enable-shared")
    stdlib = Path(sysconfig.get_paths()["stdlib"])
    top = f"resources/{BUNDLE}/lib"
    libs: dict[str, Path] = {}
    entries[f"{top}/{libpython.name}"] = _library(libpython)
    for lib in _needed(libpython):
        libs[lib.name] = lib
    for f in _tree(stdlib, STDLIB_SKIP):
        rel = f.relative_to(stdlib)
        if rel.parts[0] == "lib-dynload":
            needed = _needed(f)
            if any(n.name.startswith(("libX", "libtk", "libtcl", "libncurses", "libtinfo", "libpanel",
                                      "libreadline", "libsqlite", "libssl", "libcrypto", "libnsl", "libgdbm", "libdb-", "libcrypt"))
                   for n in needed):
                continue                 # GUI, terminal, database, TLS: not the FMU's
            libs.update((n.name, n) for n in needed)
        entries[f"{top}/{VERSION}/{rel.as_posix()}"] = _library(f) if f.suffix == ".so" else f.read_bytes()
    distributions = with_requirements(runtime)
    for name in distributions:
        for f in _distribution_files(name):
            site = next(p for p in f.parents if p.name in PACKAGE_FOLDERS)
            entries[f"{top}/{VERSION}/site-packages/{f.relative_to(site).as_posix()}"] = f.read_bytes()
            if f.suffix == ".so" or ".so." in f.name:
                libs.update((n.name, n) for n in _needed(f) if not PACKAGE_FOLDERS & set(n.parts))
    for name, path in sorted(libs.items()):
        entries[f"{top}/{name}"] = _library(path)
    _byte_compiled(entries, f"{top}/{VERSION}")
    add_licences(entries, libpython, stdlib, distributions, libs)
    return f"bundle={BUNDLE}\nlibpython={libpython.name}\npreload={' '.join(sorted(libs))}\n"



# -- one runtime for the FMUs of an SSP ---------------------------------------------------------
CARRIED = ("bundle", "libpython", "preload")       # the python_env.txt keys that describe a bundle


def _env(entries: dict[str, bytes]) -> dict[str, str]:
    text = entries.get("resources/python_env.txt", b"").decode("utf-8")
    return dict(line.split("=", 1) for line in text.splitlines() if "=" in line and not line.startswith("#"))


def _covers(entries: dict[str, bytes], needs: set[str]) -> bool:
    """Whether the bundle in `entries` has each distribution of `needs` ("numpy==2.4.6") at that version."""
    have = {m.group(1).lower().replace("_", "-") + "==" + m.group(2)
            for m in (re.match(rf"resources/{BUNDLE}/lib/python[\d.]+/site-packages/([^/-]+)-([^/]+)\.dist-info/", n)
                      for n in entries) if m}
    return {n.lower().replace("_", "-") for n in needs} <= have


def share_runtime(fmus: dict[str, dict[str, bytes]]) -> dict[str, dict[str, bytes]]:
    """The FMUs of an SSP (component name -> the FMU's entries, in the SSD's order) with one
    Python among them instead of one each: the first self-contained FMU carries a bundle that
    has every package all of them need (the largest one that does, moved there if another FMU
    had it), with the licence texts; the others lose theirs, and their python_env.txt says
    `runtime=<the carrier's modelIdentifier>`: their status bridge then starts, or joins, the
    carrier's Python, found as the carrier's binary loaded in the same process
    (status_bridge.c runtimeRoot). SSP hosts load and instantiate the components in the
    SSD's order (fmpy's simulate_ssp, libcosim), so the carrier comes first. Lean FMUs and
    an SSP with a single self-contained FMU are left as they are."""
    bundled = [n for n, e in fmus.items() if "bundle" in _env(e)]
    if len(bundled) < 2:
        return fmus
    needs = {req for n in bundled for req in _env(fmus[n]).get("needs", "").split()}
    covering = [n for n in bundled if _covers(fmus[n], needs)]
    if not covering:
        raise ValueError(f"no FMU of {bundled} carries every package the others need ({' '.join(sorted(needs))}): "
                         "build them with the same Python and environment")
    carried_parts = (f"resources/{BUNDLE}/", f"{LICENSES}/")
    source = max(covering, key=lambda n: sum(len(v) for k, v in fmus[n].items() if k.startswith(carried_parts)))
    carrier = bundled[0]
    moved = {k: v for k, v in fmus[source].items() if k.startswith(carried_parts)}
    carried = {k: v for k, v in _env(fmus[source]).items() if k in CARRIED}
    identifier = re.search(rb'modelIdentifier="([^"]+)"', fmus[carrier]["modelDescription.xml"]).group(1).decode()
    out = {}
    for name, entries in fmus.items():
        if name not in bundled:
            out[name] = entries
            continue
        kept = {k: v for k, v in entries.items() if not k.startswith(carried_parts)}
        head = [line for line in entries["resources/python_env.txt"].decode("utf-8").splitlines()
                if line.startswith("#")]
        env = {k: v for k, v in _env(entries).items() if k not in CARRIED}
        if name == carrier:
            kept.update(moved)
            env = {**carried, **env}
        else:
            head = ["# written by flatwagon build: this FMU runs on the Python inside " + identifier + ".fmu of its SSP"]
            env = {"runtime": identifier, **env}
        kept["resources/python_env.txt"] = ("\n".join(head + [f"{k}={v}" for k, v in env.items()]) + "\n").encode("utf-8")
        out[name] = kept
    return out
