"""The FlatWagon FMU's variable contract (docs/fmu.md), and a check of a built FMU against it.

    problems, passed = check("dist/FlatWagon.fmu")

The names, causalities and units here are what hosts, scripts and track models depend on.
They are written out on purpose, not taken from the slave's declarations, so a change of the
slave that breaks the interface fails the check. Names carry no commas: one index per bracket
and the side as a field (`wheel.Q[1].right`), because CSV tools split names at commas.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile

WHEELSETS, BOGIES, SECURING, SIDES = range(1, 5), range(1, 3), range(1, 5), ("left", "right")


def _contract() -> dict[str, tuple[str, str]]:
    """name -> (causality, unit)."""
    c = {}
    for w in WHEELSETS:
        c[f"track.curvature[{w}]"] = ("input", "1/m")
        c[f"track.superelevation[{w}]"] = ("input", "m")
        for side in SIDES:
            c[f"track.eta_v[{w}].{side}"] = ("input", "m")
            c[f"track.eta_h[{w}].{side}"] = ("input", "m")
            c[f"wheel.Q[{w}].{side}"] = ("output", "N")
            c[f"wheel.Y[{w}].{side}"] = ("output", "N")
            c[f"wheel.YQ[{w}].{side}"] = ("output", "1")
            # an external track's rail (track.model = 1) and what the wheel puts on it
            for q, unit in (("z", "m"), ("vz", "m/s"), ("y", "m"), ("vy", "m/s")):
                c[f"rail.{q}[{w}].{side}"] = ("input", unit)
            c[f"rail.Q[{w}].{side}"] = ("output", "N")
            c[f"rail.Y[{w}].{side}"] = ("output", "N")
        c[f"wheelset.y[{w}]"] = ("output", "m")
        c[f"wheelset.yaw[{w}]"] = ("output", "rad")
        c[f"wheelset.roll[{w}]"] = ("output", "rad")
        c[f"wheelset.frame_force[{w}]"] = ("output", "N")
        c[f"wheelset.s[{w}]"] = ("output", "m")
    for i in BOGIES:
        c[f"bogie.yaw[{i}]"] = ("output", "rad")
        c[f"sideframe.yaw[{i}]"] = ("output", "rad")
        c[f"body.ay_bogie[{i}]"] = ("output", "m/s2")
        c[f"body.az_bogie[{i}]"] = ("output", "m/s2")
    for n in SECURING:
        c[f"cargo.force[{n}]"] = ("output", "N")
    for name, unit in (("body.x", "m"), ("body.y", "m"), ("body.z", "m"), ("body.roll", "rad"),
                       ("body.pitch", "rad"), ("body.yaw", "rad"), ("body.ay", "m/s2"), ("body.az", "m/s2"),
                       ("body.ay_filtered", "m/s2"), ("body.az_filtered", "m/s2"),
                       ("cargo.y", "m"), ("cargo.yaw", "rad"), ("safety.derailment_coefficient", "1"),
                       ("safety.max_YQ", "1"), ("position.s", "m")):
        c[name] = ("output", unit)
    for name, unit in (("speed", "m/s"), ("cargo.mass", "kg"), ("cargo.shift_x", "m"), ("cargo.shift_y", "m"),
                       ("cargo.height", "m"), ("wheel.conicity", "1"), ("contact.friction", "1"),
                       ("contact.profile", "1"), ("contact.creep_law", "1"), ("solver.step", "s"),
                       ("track.model", "1"), ("contact.rail_crown_radius", "m")):
        c[name] = ("parameter", unit)
    return c


CONTRACT = _contract()
CAPABILITIES = ("canHandleVariableCommunicationStepSize", "canGetAndSetFMUstate", "canSerializeFMUstate")


def check(fmu_path) -> tuple[list[str], int]:
    """(problems, number of contract items that hold) for the FMU at `fmu_path`."""
    with zipfile.ZipFile(fmu_path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    problems, passed = [], 0
    if root.get("fmiVersion") != "2.0":
        problems.append(f"fmiVersion is {root.get('fmiVersion')!r}, not '2.0'")
    cs = root.find("CoSimulation")
    if cs is None:
        problems.append("no CoSimulation element")
    else:
        problems += [f"CoSimulation/@{flag} is not true" for flag in CAPABILITIES if cs.get(flag) != "true"]
    if root.get("variableNamingConvention") != "structured":
        problems.append("variableNamingConvention is not 'structured'")
    if root.find("UnitDefinitions") is None:
        problems.append("no UnitDefinitions")
    declared = {}
    for sv in root.iter("ScalarVariable"):
        real = sv.find("Real")
        declared[sv.get("name")] = (sv.get("causality", "local"), None if real is None else real.get("unit"))
    problems += [f"variable name with a comma: {n}" for n in declared if "," in n]
    for name, (causality, unit) in CONTRACT.items():
        if name not in declared:
            problems.append(f"missing variable {name}")
        elif declared[name][0] != causality:
            problems.append(f"{name}: causality {declared[name][0]}, expected {causality}")
        elif declared[name][1] != unit:
            problems.append(f"{name}: unit {declared[name][1]!r}, expected {unit!r}")
        else:
            passed += 1
    return problems, passed
