"""`flatwagon build`: dist/FlatWagon.fmu, dist/TrackLayout.fmu, dist/FlexTrack.fmu, dist/LumpedTrack.fmu
(FMI 2.0 Co-Simulation, pythonfmu), dist/WagonOnTrack.ssp (SSP 1.0, FlatWagon and TrackLayout
connected), dist/WagonOnFlexTrack.ssp and dist/WagonOnLumpedTrack.ssp (FlatWagon on FlexTrack, on
LumpedTrack, along TrackLayout; docs/ssp.md).

The FMUs come from fmu/build.py, the SSP from fmu/ssp.py; the SSP reuses FMUs next to
--dest that were built from the current sources.
"""
from __future__ import annotations

import sys
from pathlib import Path

from ..fmu.build import (DEFAULT_SCENARIO, FLATWAGON, FLEXTRACK, FLEXTRACK_IDENTIFIER, FLEXTRACK_REFERENCE_XML, HARNESS,
                         LUMPEDTRACK, LUMPEDTRACK_IDENTIFIER, LUMPEDTRACK_REFERENCE_XML, REFERENCE_XML, REPO,
                         TRACK_IDENTIFIER, TRACK_REFERENCE_XML, TRACKLAYOUT, build_flextrack_fmu, build_fmu, build_hash,
                         build_lumpedtrack_fmu, build_track_fmu, check_reference, fmu_build_id, is_self_contained,
                         model_description)
from ..fmu.ssp import build_flextrack_ssp, build_lumpedtrack_ssp, build_ssp


def add_parser(sub):
    p = sub.add_parser("build", help="build dist/FlatWagon.fmu, dist/TrackLayout.fmu, dist/FlexTrack.fmu, "
                       "dist/LumpedTrack.fmu and the three SSPs",
                       description=__doc__.split("\n\n")[0])
    p.add_argument("--dest", default="dist/FlatWagon.fmu", help="FlatWagon FMU to write (default %(default)s); "
                   "the other FMUs and the SSPs go next to it")
    p.add_argument("--only", choices=("wagon", "track", "flextrack", "lumpedtrack", "ssp"), action="append",
                   help="build only this artefact (repeatable; default: all; ssp: the three SSPs, reusing the FMUs "
                        "next to --dest when they are current)")
    p.add_argument("--scenario", default=None,
                   help=f"scenario the SSP is parameterised with (default harness/{DEFAULT_SCENARIO.relative_to(HARNESS)})")
    p.add_argument("--no-cache", action="store_true",
                   help="skip the numba warm-up (the FMU then compiles for 4-5 s at every fresh start)")
    p.add_argument("--no-status-bridge", action="store_true",
                   help="ship pythonfmu's binary as it is (no fmi2Error, messages only with loggingOn; "
                        "pythonfmu's library may corrupt the heap when the host process exits)")
    p.add_argument("--lean", action="store_true",
                   help="for development: leave this Python out of the FMUs (built in about 30 s less, a "
                        "few MB instead of about 100; they then run only where this Python with numpy, numba "
                        "and pythonfmu is; docs/fmu.md, \"Portability\"). Default: self-contained FMUs "
                        "(libpython, the standard library, the packages and libraries they need inside), "
                        "which run on any x86-64 Linux without a Python")
    p.add_argument("--update-reference", action="store_true",
                   help="write the new modelDescription.xml files to modelDescription/")
    p.set_defaults(func=main)


def main(args) -> int:
    only = set(args.only or ("wagon", "track", "flextrack", "lumpedtrack", "ssp"))
    wagon = Path(args.dest)
    track = wagon.with_name(f"{TRACK_IDENTIFIER}.fmu")
    flex = wagon.with_name(f"{FLEXTRACK_IDENTIFIER}.fmu")
    lumped = wagon.with_name(f"{LUMPEDTRACK_IDENTIFIER}.fmu")
    bridge = not args.no_status_bridge
    whole = not args.lean
    if whole and not bridge:
        print("a self-contained FMU needs the status bridge: use --lean with --no-status-bridge", file=sys.stderr)
        return 2

    def make_wagon():
        return build_fmu(wagon, warm_cache=not args.no_cache, status_bridge=bridge, self_contained=whole)

    def make_track():
        return build_track_fmu(track, status_bridge=bridge, self_contained=whole)

    def make_flextrack():
        return build_flextrack_fmu(flex, status_bridge=bridge, self_contained=whole)

    def make_lumpedtrack():
        return build_lumpedtrack_fmu(lumped, status_bridge=bridge, self_contained=whole)

    built, rc = [], 0
    if "wagon" in only:
        built.append((make_wagon(), REFERENCE_XML))
    if "track" in only:
        built.append((make_track(), TRACK_REFERENCE_XML))
    if "flextrack" in only:
        built.append((make_flextrack(), FLEXTRACK_REFERENCE_XML))
    if "lumpedtrack" in only:
        built.append((make_lumpedtrack(), LUMPEDTRACK_REFERENCE_XML))
    for fmu, ref in built:
        print(f"wrote {fmu}")
        if args.update_reference:
            ref.parent.mkdir(exist_ok=True)
            ref.write_text(model_description(fmu), encoding="utf-8")
            print(f"updated {ref}")
            continue
        diff = check_reference(fmu, ref)
        if diff:
            print(f"modelDescription.xml differs from {ref} (run with --update-reference "
                  f"if the change is intended):\n{diff}", file=sys.stderr)
            rc = 1
        else:
            print(f"modelDescription.xml matches {ref.relative_to(REPO)}")
    if "ssp" in only:
        for fmu, make, kind in ((wagon, make_wagon, FLATWAGON), (track, make_track, TRACKLAYOUT),
                                (flex, make_flextrack, FLEXTRACK), (lumped, make_lumpedtrack, LUMPEDTRACK)):
            if fmu_build_id(fmu) != build_hash(kind) or is_self_contained(fmu) != whole:
                print(f"{fmu} missing, or not built {'self-contained' if whole else 'lean'} from the current "
                      "sources: building it")
                make()
        scenario = args.scenario or DEFAULT_SCENARIO
        for ssp in (build_ssp(wagon.with_name("WagonOnTrack.ssp"), scenario, wagon, track),
                    build_flextrack_ssp(wagon.with_name("WagonOnFlexTrack.ssp"), scenario, wagon, track, flex),
                    build_lumpedtrack_ssp(wagon.with_name("WagonOnLumpedTrack.ssp"), scenario, wagon, track, lumped)):
            print(f"wrote {ssp}")
    return rc
