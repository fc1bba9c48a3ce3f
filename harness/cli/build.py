"""`flatwagon build`: dist/FlatWagon.fmu, dist/TrackLayout.fmu, dist/FlexTrack.fmu (FMI 2.0
Co-Simulation, pythonfmu), dist/WagonOnTrack.ssp (SSP 1.0, FlatWagon and TrackLayout
connected) and dist/WagonOnFlexTrack.ssp (FlatWagon on FlexTrack along TrackLayout; docs/ssp.md).

The FMUs come from fmu/build.py, the SSP from fmu/ssp.py; the SSP reuses FMUs next to
--dest that were built from the current sources.
"""
from __future__ import annotations

import sys
from pathlib import Path

from ..fmu.build import (DEFAULT_SCENARIO, FLATWAGON, FLEXTRACK, FLEXTRACK_IDENTIFIER, FLEXTRACK_REFERENCE_XML, HARNESS,
                         REFERENCE_XML, REPO, TRACK_IDENTIFIER, TRACK_REFERENCE_XML, TRACKLAYOUT, build_flextrack_fmu,
                         build_fmu, build_hash, build_track_fmu, check_reference, fmu_build_id, model_description)
from ..fmu.ssp import build_flextrack_ssp, build_ssp


def add_parser(sub):
    p = sub.add_parser("build", help="build dist/FlatWagon.fmu, dist/TrackLayout.fmu, dist/FlexTrack.fmu and "
                       "dist/WagonOnTrack.ssp",
                       description=__doc__.split("\n\n")[0])
    p.add_argument("--dest", default="dist/FlatWagon.fmu", help="FlatWagon FMU to write (default %(default)s); "
                   "TrackLayout.fmu, FlexTrack.fmu and WagonOnTrack.ssp go next to it")
    p.add_argument("--only", choices=("wagon", "track", "flextrack", "ssp"), action="append",
                   help="build only this artefact (repeatable; default: all four; ssp reuses the FMUs "
                        "next to --dest when they are current)")
    p.add_argument("--scenario", default=None,
                   help=f"scenario the SSP is parameterised with (default harness/{DEFAULT_SCENARIO.relative_to(HARNESS)})")
    p.add_argument("--no-cache", action="store_true",
                   help="skip the numba warm-up (the FMU then compiles for 4-5 s at every fresh start)")
    p.add_argument("--no-status-bridge", action="store_true",
                   help="ship pythonfmu's binary as it is (no fmi2Error, messages only with loggingOn; "
                        "pythonfmu's library may corrupt the heap when the host process exits)")
    p.add_argument("--self-contained", action="store_true",
                   help="put this Python (libpython, the standard library, numpy, numba, llvmlite, pythonfmu "
                        "and the libraries they need) inside FlatWagon.fmu: it then runs on any x86-64 Linux "
                        "without a Python (docs/fmu.md, \"Portability\")")
    p.add_argument("--update-reference", action="store_true",
                   help="write the new modelDescription.xml files to modelDescription/")
    p.set_defaults(func=main)


def main(args) -> int:
    only = set(args.only or ("wagon", "track", "flextrack", "ssp"))
    wagon = Path(args.dest)
    track = wagon.with_name(f"{TRACK_IDENTIFIER}.fmu")
    bridge = not args.no_status_bridge
    built, rc = [], 0
    if "wagon" in only:
        built.append((build_fmu(wagon, warm_cache=not args.no_cache, status_bridge=bridge,
                                self_contained=args.self_contained), REFERENCE_XML))
    if "track" in only:
        built.append((build_track_fmu(track, status_bridge=bridge), TRACK_REFERENCE_XML))
    if "flextrack" in only:
        built.append((build_flextrack_fmu(wagon.with_name(f"{FLEXTRACK_IDENTIFIER}.fmu"), status_bridge=bridge),
                      FLEXTRACK_REFERENCE_XML))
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
        flex = wagon.with_name(f"{FLEXTRACK_IDENTIFIER}.fmu")
        for fmu, kind, make in ((wagon, FLATWAGON, lambda: build_fmu(wagon, warm_cache=not args.no_cache,
                                                                       status_bridge=bridge)),
                                (track, TRACKLAYOUT, lambda: build_track_fmu(track, status_bridge=bridge)),
                                (flex, FLEXTRACK, lambda: build_flextrack_fmu(flex, status_bridge=bridge))):
            if fmu_build_id(fmu) != build_hash(kind):
                print(f"{fmu} missing or not built from the current sources: building it")
                make()
        scenario = args.scenario or DEFAULT_SCENARIO
        for ssp in (build_ssp(wagon.with_name("WagonOnTrack.ssp"), scenario, wagon, track),
                    build_flextrack_ssp(wagon.with_name("WagonOnFlexTrack.ssp"), scenario, wagon, track, flex)):
            print(f"wrote {ssp}")
    return rc
