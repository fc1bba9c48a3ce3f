import os
import sys

# numpy's OpenBLAS picks its kernels by CPU when numpy is loaded; the FMU's own interpreter (a C
# host) gets those of the x86-64-v2 baseline (status_bridge.c), so the tests that compare it with
# this process's model bit for bit pin this process to the same kernels
assert "numpy" not in sys.modules, "tests/conftest.py must pin OpenBLAS before numpy is imported"
os.environ["OPENBLAS_CORETYPE"] = "NEHALEM"

import pytest  # noqa: E402

from flatwagon import Parameters, WagonModel  # noqa: E402


@pytest.fixture(scope="session")
def shifted_params():
    """63 t cargo shifted to the loading-rule limits: A_x = 0.77 m forward, A_y = 0.1 m left."""
    return Parameters({"cargo.shift_x": 0.77, "cargo.shift_y": 0.1})


@pytest.fixture(scope="session")
def shifted_model(shifted_params):
    return WagonModel(shifted_params)


# -- the built artefacts: one build per test session ------------------------------------------
def _current(path, kind, needs_cache):
    """`path` was built lean (`flatwagon build --lean`: the tests run the FMUs in this Python;
    the self-contained ones have tests and a build of their own, tests/test_fmu_portable.py)
    from the current sources with the status bridge and, for FlatWagon, the numba cache:
    then the session may use it instead of building."""
    import zipfile

    from flatwagon_harness.fmu.build import build_hash, fmu_build_id, is_self_contained
    try:
        if fmu_build_id(path) != build_hash(kind) or is_self_contained(path):
            return False
        names = zipfile.ZipFile(path).namelist()
    except (OSError, zipfile.BadZipFile):
        return False
    bridge = "resources/binaries/linux64/pythonfmu-export.so" in names
    cache = any(n.endswith(".nbi") for n in names)
    return bridge and (cache or not needs_cache)


@pytest.fixture(scope="session")
def built(tmp_path_factory):
    """{"wagon": FlatWagon.fmu, "track": TrackLayout.fmu, "flextrack": FlexTrack.fmu, "lumpedtrack":
    LumpedTrack.fmu}, lean: dist/
    when built lean from the current sources, else built once per test run (which
    FLATWAGON_TEST_REBUILD=1 forces) into a folder the run's pytest-xdist workers share: the
    first worker to need them builds them, under a lock, the others wait and use them."""
    import fcntl
    from pathlib import Path

    try:
        from flatwagon_harness.fmu import build
    except ModuleNotFoundError as exc:
        pytest.skip(f"no FMU build module ({exc.name})")
    dist = Path(__file__).resolve().parent.parent / "dist"
    base = tmp_path_factory.getbasetemp()
    shared = (base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base) / "fmu"
    fmus = {}
    for key, kind, make, needs_cache in (("wagon", build.FLATWAGON, build.build_fmu, True),
                                         ("track", build.TRACKLAYOUT, build.build_track_fmu, False),
                                         ("flextrack", build.FLEXTRACK, build.build_flextrack_fmu, False),
                                         ("lumpedtrack", build.LUMPEDTRACK, build.build_lumpedtrack_fmu, False)):
        path = dist / f"{kind.identifier}.fmu"
        if os.environ.get("FLATWAGON_TEST_REBUILD") != "1" and _current(path, kind, needs_cache):
            fmus[key] = path
            continue
        shared.mkdir(exist_ok=True)
        with open(shared / "build.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            fmus[key] = shared / f"{kind.identifier}.fmu"
            if not fmus[key].exists():         # written whole or not at all (build writes .part, then renames)
                make(fmus[key])
    return fmus


@pytest.fixture(scope="session")
def wagon_fmu(built):
    return built["wagon"]


@pytest.fixture(scope="session")
def track_fmu(built):
    return built["track"]


@pytest.fixture(scope="session")
def self_contained(wagon_fmu, tmp_path_factory):
    """The session's FlatWagon.fmu with this Python inside (`flatwagon build`'s default), made once."""
    from flatwagon_harness.fmu.build import FLATWAGON, make_self_contained
    return make_self_contained(wagon_fmu, tmp_path_factory.mktemp("bundle") / "FlatWagon.fmu", FLATWAGON.runtime)


@pytest.fixture(scope="session")
def self_contained_track(track_fmu, tmp_path_factory):
    """The session's TrackLayout.fmu with this Python inside (numpy and pythonfmu), made once."""
    from flatwagon_harness.fmu.build import TRACKLAYOUT, make_self_contained
    return make_self_contained(track_fmu, tmp_path_factory.mktemp("bundle") / "TrackLayout.fmu", TRACKLAYOUT.runtime)
