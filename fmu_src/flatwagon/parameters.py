"""Model parameters: one table with the paper's symbols, units, defaults, sources and ranges.

Every parameter has a dotted self-explaining name (the FMU exposes the same names), the
paper's symbol, an SI unit, a default for the flat wagon 13-4012 on two 18-100 bogies with a
63 t cargo, a source tag and an allowed range:

    S  published data sheet or standard      D  derived from S values
    E  engineering estimate                  N  numerical setting of this implementation

Per-element values (stiffness, damping, friction) are per spring set, axle box, securing
element or rail under one wheel, as in docs/model.md.
"""
from __future__ import annotations

import numbers
import tomllib
from dataclasses import dataclass
from pathlib import Path

# contact.profile's values: the paper's formula, then profiles.PAIRS in its order (contact_tables
# checks the two agree; this module stays free of the profiles for the track FMUs, which ship
# it alone)
PROFILES = ("paper", "s1002_uic60", "gost_new_r65", "gost_hollow2_r65", "gost_hollow4_r65")


class ParameterError(ValueError):
    """An invalid parameter value; the message names the parameter and its allowed range."""


@dataclass(frozen=True)
class Parameter:
    """A parameter and its allowed closed range [minimum, maximum], finite: the FMU declares
    the same bounds as min/max (FMI 2.0 has no open bounds) and accepts every value in them."""
    name: str
    symbol: str
    unit: str
    default: float
    tag: str
    minimum: float
    maximum: float
    description: str
    choices: tuple = ()   # an enumeration: its values' names, value k the k-th (names accepted)

    def range_text(self) -> str:
        if self.choices:
            return "one of " + ", ".join(f"{k} ({name})" for k, name in enumerate(self.choices))
        return f"[{self.minimum:g}, {self.maximum:g}] {self.unit}".rstrip()

    def check(self, value) -> float:
        if self.choices:
            if isinstance(value, str) and value in self.choices:
                return float(self.choices.index(value))
            if isinstance(value, numbers.Real) and not isinstance(value, bool) and float(value) in range(len(self.choices)):
                return float(value)
            raise ParameterError(f"{self.name} = {value!r} is not {self.range_text()} ({self.description})")
        try:
            x = float(value)
        except (TypeError, ValueError):
            raise ParameterError(f"{self.name} = {value!r} is not a number; allowed range "
                                 f"{self.range_text()}") from None
        if not self.minimum <= x <= self.maximum:      # also refuses nan and ±inf
            raise ParameterError(f"{self.name} = {x!r} is outside the allowed range "
                                 f"{self.range_text()} ({self.description})")
        return x


def _p(name, symbol, unit, default, tag, lo, hi, description, choices=()):
    return Parameter(name, symbol, unit, float(default), tag, float(lo), float(hi), description, tuple(choices))


# the wagon's wheels, as the track models (flextrack.py, lumpedtrack.py) take their forces:
# two bogies of two wheelsets, a wheel on each rail
N_WHEELSETS, N_WHEELS = 4, 8

TABLE: tuple[Parameter, ...] = (
    # running conditions
    _p("speed", "v", "m/s", 80 / 3.6, "paper", 1, 60, "running speed"),
    _p("gravity", "g", "m/s2", 9.81, "S", 9.7, 9.9, "gravitational acceleration"),
    # geometry
    _p("wagon.half_base", "ℓ", "m", 4.86, "S", 1.0, 15.0, "half the wagon base 2ℓ = 9.72 m"),
    _p("bogie.half_wheelbase", "ℓ₁", "m", 0.925, "S", 0.5, 2.0, "half the bogie wheelbase 2ℓ₁ = 1.85 m"),
    _p("bogie.model", "", "1", 1, "N", 0, 1,
       "bogie model: 0 the paper's (eq. 9: both wheelsets yaw with the bolster; the warp restrained "
       "elastically), 1 three-piece (each wheelset yaws in its pedestals: clearance, friction and "
       "jaws; the wedges restrain the warp by friction, φ_y·a_w times the spring-set force)"),
    _p("suspension.half_spacing", "b, b₁", "m", 1.018, "S", 0.5, 1.5,
       "half the lateral distance of spring sets and axle boxes (2b = 2b₁ = 2.036 m)"),
    _p("wheel.half_contact_spacing", "b₂", "m", 0.79, "S", 0.6, 1.0,
       "half the distance between wheel rolling circles (2b₂ = 1.58 m)"),
    _p("track.half_rail_spacing", "b₀", "m", 0.8, "S", 0.6, 1.0,
       "half the rail-centre distance used for the cant angle (2b₀ = 1.6 m)"),
    _p("wheel.radius", "r", "m", 0.475, "S", 0.3, 0.6, "wheel rolling radius (new 950 mm wheel)"),
    _p("body.height", "", "m", 1.05, "E", 0.5, 3.0, "body centre of mass above rail"),
    _p("body.height_above_springs", "h_w", "m", 0.55, "E", 0.0, 2.0,
       "body centre of mass above the bolster spring plane"),
    # body and cargo
    _p("body.mass", "m", "kg", 11800, "D", 1000, 1e5, "body mass (tare minus two bogies)"),
    _p("body.inertia_x", "I_x", "kg*m2", 8.0e3, "E", 1000, 1e6, "body roll inertia"),
    _p("body.inertia_y", "I_y", "kg*m2", 1.77e5, "E", 10000, 1e7, "body pitch inertia"),
    _p("body.inertia_z", "I_z", "kg*m2", 1.84e5, "E", 10000, 1e7, "body yaw inertia"),
    _p("cargo.mass", "m_g", "kg", 63000, "paper", 1, 1e5,
       "cargo mass (1 kg: the empty wagon; the cargo's own coordinates need a mass)"),
    _p("cargo.inertia_x", "I_xg", "kg*m2", 5.4e4, "E", 0.1, 1e7, "cargo roll inertia"),
    _p("cargo.inertia_y", "I_yg", "kg*m2", 3.57e5, "E", 0.1, 1e7, "cargo pitch inertia"),
    _p("cargo.inertia_z", "I_zg", "kg*m2", 3.69e5, "E", 0.1, 1e7, "cargo yaw inertia"),
    _p("cargo.shift_x", "A_x", "m", 0.0, "paper", -4.0, 4.0,
       "longitudinal shift of the cargo centre of mass, + toward the front"),
    _p("cargo.shift_y", "A_y", "m", 0.0, "paper", -0.5, 0.5,
       "lateral shift of the cargo centre of mass, + to the left"),
    _p("cargo.height", "", "m", 2.30, "E", 0.5, 5.0, "cargo centre of mass above rail"),
    _p("securing.stiffness", "k_g", "N/m", 5e6, "E", 10000, 1e9,
       "lateral stiffness of each of the 4 cargo securing elements"),
    _p("securing.damping", "β_g", "N*s/m", 2e4, "E", 0, 1e7, "damping of each securing element"),
    _p("securing.half_spacing", "ℓ_g", "m", 3.0, "E", 0.1, 10.0,
       "half the distance 2ℓ_g between front and rear securing elements"),
    # bogie bodies
    _p("bolster.mass", "m_bl", "kg", 600, "E", 50, 5000, "bolster mass"),
    _p("bolster.inertia_x", "I_xbl", "kg*m2", 290, "E", 1, 10000, "bolster roll inertia"),
    _p("bolster.inertia_y", "I_ybl", "kg*m2", 30, "E", 1, 10000, "bolster pitch inertia"),
    _p("bolster.inertia_z", "I_zbl", "kg*m2", 290, "E", 1, 10000, "bolster yaw inertia"),
    _p("sideframe.mass", "m_f", "kg", 400, "E", 50, 5000, "side frame mass"),
    _p("sideframe.inertia_y", "I_yf", "kg*m2", 230, "E", 1, 10000, "side frame pitch inertia"),
    _p("sideframe.inertia_z", "I_zf", "kg*m2", 230, "E", 1, 10000, "side frame yaw inertia"),
    _p("wheelset.mass", "m_k", "kg", 1550, "E", 200, 5000, "wheelset with axle boxes"),
    _p("wheelset.inertia_x", "I_xk = I_zk", "kg*m2", 850, "E", 50, 10000,
       "wheelset roll and yaw inertia"),
    _p("wheelset.inertia_y", "I_yk", "kg*m2", 110, "E", 10, 10000, "wheelset spin inertia"),
    # central suspension (per spring set), eq. (51)
    _p("central.stiffness_z", "k_cz", "N/m", 3.93e6, "D", 1e6, 1e8, "vertical stiffness per spring set"),
    _p("central.stiffness_y", "k_cy", "N/m", 2.0e6, "E", 10000, 1e8, "lateral stiffness per spring set"),
    _p("central.stiffness_yaw", "k_cψ", "N*m/rad", 1.0e6, "E", 0, 1e8,
       "bolster-side frame yaw (warp) stiffness per side"),
    _p("central.friction_law", "", "1", 1, "N", 0, 1,
       "wedge friction law: 1 load-proportional (φ times the spring-set force, the 18-100's "
       "spring-loaded wedges), 0 constant (F_cz, F_cy as in the paper's eq. 51)"),
    _p("central.friction_z", "F_cz", "N", 18.6e3, "D", 0, 2e5,
       "wedge dry friction per spring set, vertical (constant law; the load-proportional law gives it "
       "at the loaded static load)"),
    _p("central.friction_y", "F_cy", "N", 10e3, "E", 0, 2e5, "wedge dry friction per spring set, lateral (constant law)"),
    # loaded static force per spring set: (body + cargo + 2 bolsters) g / 4 = 76 000·9.81/4 = 186.4 kN
    _p("central.friction_coefficient_z", "φ_z", "1", round(18.6e3 / (76000 * 9.81 / 4), 12), "D", 0, 1,
       "relative wedge friction, vertical: friction limit / compressive spring-set force (load-proportional "
       "law); F_cz at the loaded static 186.4 kN, within the 0.08-0.12 of the 18-100 wedge damper"),
    _p("central.friction_coefficient_y", "φ_y", "1", round(10e3 / (76000 * 9.81 / 4), 12), "D", 0, 1,
       "relative wedge friction, lateral (load-proportional law): F_cy at the loaded static set force"),
    _p("central.friction_yaw", "F_cψ", "N*m", 0.0, "E", 0, 1e5, "bolster-side frame yaw dry friction per side"),
    _p("central.wedge_lever", "a_w", "m", 0.2, "E", 0, 0.5,
       "half the longitudinal distance of a spring set's two wedges: the lever of their lateral "
       "friction against the warp of a three-piece bogie (the ≈ ±0.2 m of k_cψ,ps)"),
    _p("central.preslip_stiffness_z", "k_cz,ps", "N/m", 1e8, "E", 1e4, 1e11,
       "wedge pre-slip stiffness, vertical: the wedge, column wear plates and bolster pocket deflect "
       "≈ 0.2 mm before the wedge slides at F_cz (18.6 kN / 0.2 mm ≈ 1e8)"),
    _p("central.preslip_stiffness_y", "k_cy,ps", "N/m", 5e7, "E", 1e4, 1e11,
       "wedge pre-slip stiffness, lateral: ≈ 0.2 mm at F_cy (10 kN / 0.2 mm)"),
    _p("central.preslip_stiffness_yaw", "k_cψ,ps", "N*m/rad", 4e6, "E", 1e4, 1e11,
       "bolster-side frame yaw pre-slip stiffness: the two wedges' lateral pre-slip stiffness at their "
       "≈ ±0.2 m lever arm (2·5e7·0.2²)"),
    _p("central.damping_z", "β_cz", "N*s/m", 10e3, "E", 0, 1e6, "viscous damping per spring set, vertical"),
    _p("central.damping_y", "β_cy", "N*s/m", 10e3, "E", 0, 1e6, "viscous damping per spring set, lateral"),
    _p("central.damping_yaw", "β_cψ", "N*m*s/rad", 1e3, "E", 0, 1e6, "viscous yaw damping per side"),
    _p("centre_plate.friction_law", "", "1", 1, "N", 0, 1,
       "centre-plate turning resistance: 0 the constant S_ψ of eq. (53), 1 follows the loads "
       "(μ_cp·N_plate·⅔r_cp of the bowl under its instantaneous load plus μ_sb·N_sb·b_sb of a closed side bearer)"),
    _p("centre_plate.friction_moment", "S_ψ", "N*m", 9e3, "D", 0, 1e5,
       "centre-plate and side-bearing friction moment per bogie, eq. (53) (constant law; the "
       "load-following law gives it at the loaded static plate load)"),
    # loaded static plate load: (body + cargo) g / 2 = 74 800·9.81/2 = 366.9 kN; a flat bowl under
    # uniform pressure turns at μ N ⅔ r_cp (⅔·0.15 m = 0.1 m)
    _p("centre_plate.friction_coefficient", "μ_cp", "1", round(9e3 / (74800 * 9.81 / 2 * 0.1), 12), "D", 0, 1,
       "bowl friction coefficient (load-following law): S_ψ at the loaded static plate load with the "
       "friction radius ⅔ r_cp of a uniformly pressed flat plate; 0.245, dry steel on steel"),
    _p("centre_plate.preslip_stiffness", "k_ψ,ps", "N*m/rad", 2e7, "E", 1e4, 1e11,
       "centre-plate pre-slip stiffness: ≈ 0.07 mm of elastic slip at the plate's ≈ 0.15 m friction "
       "radius (0.45 mrad) before it turns at S_ψ (9 kN·m / 0.45 mrad)"),
    # centre plate and side bearers in roll: 18-100 data sheet (GOST 9246 bogie, maker's catalogue:
    # centre bowl Ø 300 mm, its bearing surface 806 mm above rail unloaded, side bearers 1524 mm apart)
    _p("centre_plate.height", "", "m", 0.806, "S", 0.3, 1.5,
       "centre-plate bearing surface above rail (the pivot of the body on the bolster)"),
    _p("centre_plate.radius", "r_cp", "m", 0.15, "S", 0.01, 0.5,
       "centre-bowl radius: the plate's face starts to lift at a roll moment of load times r_cp/3, the body tips about the bowl's edge at load times r_cp"),
    _p("centre_plate.roll_stiffness", "k_cp", "N*m/rad", 3e7, "E", 1e5, 1e9,
       "roll stiffness of the centre plate with its whole face bearing (contact and bolster flexure)"),
    _p("centre_plate.roll_damping", "β_cp", "N*m*s/rad", 4e4, "E", 0, 1e7,
       "viscous roll damping of body on bolster (≈ 20 % of critical for the bolster's roll on k_cp)"),
    _p("side_bearer.half_spacing", "b_sb", "m", 0.762, "S", 0.3, 1.2, "half the side-bearer spacing 2b_sb = 1.524 m"),
    _p("side_bearer.gap", "", "m", 0.005, "E", 0, 0.05,
       "vertical clearance between body and bogie side bearer, per side"),
    _p("side_bearer.stiffness", "k_sb", "N/m", 5e7, "E", 1e5, 1e10,
       "contact stiffness of a closed side bearer (rigid cap on the bolster)"),
    _p("side_bearer.friction_coefficient", "μ_sb", "1", 0.25, "E", 0, 1,
       "friction coefficient of a closed side bearer (steel cap on the body's wear plate): its "
       "turning resistance μ_sb·N_sb·b_sb about the centre plate (load-following law)"),
    # axle box suspension (per axle box), eq. (52)
    _p("axlebox.stiffness_z", "k_fz", "N/m", 2.0e9, "E", 1e7, 1e10, "axle box vertical stiffness"),
    _p("axlebox.stiffness_y", "k_fy", "N/m", 5e6, "E", 1e5, 1e9, "axle box lateral stiffness"),
    _p("axlebox.stiffness_yaw", "k_fψ", "N*m/rad", 5e6, "E", 0, 1e9, "side frame-wheelset yaw stiffness"),
    _p("axlebox.friction_z", "F_fz", "N", 0.0, "E", 0, 2e5, "axle box vertical dry friction"),
    _p("axlebox.friction_y", "F_fy", "N", 0.0, "E", 0, 2e5, "axle box lateral dry friction"),
    _p("axlebox.friction_yaw", "F_fψ", "N*m", 0.0, "E", 0, 1e5, "axle box yaw dry friction"),
    _p("axlebox.preslip_stiffness_z", "k_fz,ps", "N/m", 2e9, "E", 1e4, 1e11,
       "axle box vertical pre-slip stiffness (as stiff as the nearly rigid axle box, k_fz)"),
    _p("axlebox.preslip_stiffness_y", "k_fy,ps", "N/m", 1e8, "E", 1e4, 1e11,
       "axle box lateral pre-slip stiffness (adapter-pedestal contact, 20 k_fy)"),
    _p("axlebox.preslip_stiffness_yaw", "k_fψ,ps", "N*m/rad", 5e7, "E", 1e4, 1e11,
       "axle box yaw pre-slip stiffness (10 k_fψ)"),
    _p("axlebox.damping_z", "β_fz", "N*s/m", 200e3, "E", 0, 1e7,
       "axle box vertical damping (≈ 15 % of critical for the nearly rigid axle box mode)"),
    _p("axlebox.damping_y", "β_fy", "N*s/m", 5e3, "E", 0, 1e6, "axle box lateral damping"),
    _p("axlebox.damping_yaw", "β_fψ", "N*m*s/rad", 1e3, "E", 0, 1e6, "axle box yaw damping"),
    # three-piece bogie (bogie.model = 1): the axle box in its side-frame pedestal, along the track
    _p("pedestal.friction_coefficient", "μ_ped", "1", 0.2, "E", 0, 1,
       "friction of the axle box sliding along the side frame's pedestal roof under its vertical load"),
    _p("pedestal.clearance", "c_ped", "m", 0.003, "E", 0, 0.02,
       "longitudinal clearance between axle box and pedestal jaw, per side"),
    _p("pedestal.stop_stiffness", "k_ped", "N/m", 5e7, "E", 1e5, 1e9,
       "stiffness of a pedestal jaw against the axle box once the clearance has closed (not above "
       "the pre-slip stiffness: the stepper's iteration matrix carries that one)"),
    _p("pedestal.preslip_stiffness", "k_ped,ps", "N/m", 1e8, "E", 1e4, 1e11,
       "pre-slip stiffness of the axle box on its pedestal roof (as the lateral one, k_fy,ps)"),
    _p("pedestal.damping", "β_ped", "N*s/m", 5e3, "E", 0, 1e6,
       "longitudinal viscous damping of the axle box in its pedestal (as the lateral β_fy)"),
    # wheel and contact
    # on a profile pair the contact reads the pair's tables, not μ₀; the pair's equivalent
    # conicity is a derived figure (`flatwagon profiles`: 0.0532 for gost_new_r65, 1-8 mm)
    _p("wheel.conicity", "μ₀", "1", 0.05, "S", 1e-2, 5e-1,
       "tread conicity of the paper's profile (contact.profile = 0, new 1:20 tread); on a profile pair the "
       "contact does not use it (only the linear analysis' kinematic wavelength and the stability "
       "verdict's amplitude window)"),
    _p("wheel.flange_clearance", "δ", "m", 0.007, "D", 0, 0.02, "flange clearance per side"),
    _p("wheel.flange_coefficient", "α₁", "1/m2", 6e4, "paper", 0, 1e7,
       "cubic flange-stiffening coefficient of eq. (24)"),
    _p("wheel.flange_height", "", "m", 0.028, "S", 0.01, 0.05,
       "flange height: a radius gain beyond it is a wheel climb (derailment)"),
    _p("wheel.flange_angle", "β", "deg", 60.0, "S", 30, 85,
       "flange angle for the derailment stability coefficient"),
    _p("contact.friction", "f_fr", "1", 0.25, "E", 1e-2, 1, "wheel-rail friction coefficient"),
    _p("contact.creep_scale", "", "1", 1.0, "N", 1e-2, 2,
       "multiplier on the creep coefficient of eq. (29) (1 = the paper's formula)"),
    _p("contact.profile", "", "1", 2, "N", 0, len(PROFILES) - 1,
       "wheel/rail profile pair: 0 the paper's formula (eq. 24, wheel.conicity ...), else a shipped pair's "
       "contact tables (wheel.radius and wheel.half_contact_spacing then the pair's)", PROFILES),
    _p("contact.creep_law", "", "1", 1, "N", 0, 1,
       "creep law: 0 Carter / eq. (29), 1 Hertz ellipse + Kalker coefficients + Polach saturation "
       "(needs a profile pair)", ("carter", "polach")),
    # track, eqs. (31)-(32)
    _p("track.stiffness_z", "k_z", "N/m", 70e6, "D", 1e7, 1e9,
       "vertical track stiffness per rail under one wheel (from 10 MN/m, a very soft track: below it "
       "the static wheel load sinks the rail by more than 10 mm, which the rigid profile pair's "
       "contact does not describe; at 2 MN/m the default pair has no static equilibrium)"),
    _p("track.stiffness_y", "k_y", "N/m", 30e6, "E", 1e6, 1e9, "lateral track stiffness per rail under one wheel"),
    _p("track.dissipation", "χ", "s", 1.5e-3, "E", 0, 0.1, "track dissipation: damping = χ·stiffness"),
    _p("track.inertia_z", "a_pz", "kg", 500, "E", 0, 1e4, "vertical inertial track coefficient"),
    _p("track.inertia_y", "a_py", "kg", 200, "E", 0, 1e4, "lateral inertial track coefficient"),
    _p("track.rail_mass", "m_p", "kg", 150, "E", 10, 10000, "lateral rail mass under one wheel"),
    _p("track.model", "", "1", 0, "N", 0, 1,
       "track model: 0 internal (the rail masses and track springs above), 1 external (a track model "
       "coupled through the rail.* inputs and outputs; the wheel meets its rail through the Hertz "
       "contact stiffness, docs/fmu.md)"),
    _p("contact.rail_crown_radius", "R_r", "m", 0.3, "S", 0.05, 2.0,
       "transverse radius of the rail head's running surface (R65, GOST R 51685: 300 mm), for the "
       "Hertz contact stiffness of the external track"),
    # numerics
    _p("solver.step", "", "s", 5e-4, "N", 1e-6, 5e-3, "internal integration step"),
    _p("solver.jacobian_reuse", "", "1", 2, "N", 1, 1000,
       "steps an iteration matrix is reused (renewed earlier only when the step changes)"),
    _p("solver.max_communication_step", "", "s", 60.0, "N", 1e-3, 3600,
       "longest communication step the FMU accepts: a longer one is refused instead of "
       "blocking the host (at ~20x real time, 60 s of simulated time take ~3 s)"),
)

BY_NAME = {p.name: p for p in TABLE}

# The paper's variant: its constant centre-plate moment S_ψ (eq. 53), its square bogie (eq. 9),
# its profile formula (eq. 24) with Carter's creep (eq. 29); the rest as the defaults. It ran as
# the defaults until the physics of issues 19 and 20 became them (the bowl's moment under its
# instantaneous load, the 1520 mm network's new wheel on R65 at 1:20, Hertz + Kalker + Polach).
PAPER_VARIANT = {"centre_plate.friction_law": 0.0, "bogie.model": 0.0, "contact.profile": 0.0,
                 "contact.creep_law": 0.0}


def profile_parameters(profile) -> dict:
    """The parameters that put the wagon on the contact.profile `profile` (a name or number,
    kept as given; checked): the profile, and with the paper's formula (no contact-point
    curvatures for the contact patch) Carter's creep law, the only one it has."""
    paper = BY_NAME["contact.profile"].check(profile) == 0.0
    return {"contact.profile": profile, **({"contact.creep_law": 0.0} if paper else {})}


class Parameters:
    """A complete, validated set of model parameters, indexed by dotted name.

    >>> p = Parameters({"cargo.shift_y": 0.1})
    >>> p["cargo.mass"]
    63000.0
    """

    def __init__(self, values: dict | None = None, **kwargs):
        self._values = {p.name: p.default for p in TABLE}
        merged = dict(values or {})
        merged.update({k.replace("__", "."): v for k, v in kwargs.items()})
        for name, value in merged.items():
            self._values[name] = _lookup(name).check(value)

    def __getitem__(self, name: str) -> float:
        return self._values[name]

    def replace(self, **changes) -> "Parameters":
        """A copy with some values changed; keys may use '__' for '.' (cargo__mass=...)."""
        return self.updated({k.replace("__", "."): v for k, v in changes.items()})

    def updated(self, values: dict) -> "Parameters":
        """A copy with the values of a dict of dotted names changed."""
        return Parameters({**self._values, **values})

    def as_dict(self) -> dict[str, float]:
        return dict(self._values)

    def __eq__(self, other):
        return isinstance(other, Parameters) and self._values == other._values

    def __repr__(self):
        changed = {k: v for k, v in self._values.items() if v != BY_NAME[k].default}
        return f"Parameters({changed})"

    # TOML: [group] tables of the dotted names, e.g. [cargo] mass = 63000.0
    @classmethod
    def from_toml(cls, path: str | Path) -> "Parameters":
        with open(path, "rb") as f:
            data = tomllib.load(f)
        return cls(flatten(data))

    def to_toml(self, path: str | Path) -> None:
        Path(path).write_text(to_toml_text(self._values))


def _lookup(name: str) -> Parameter:
    try:
        return BY_NAME[name]
    except KeyError:
        raise ParameterError(f"unknown parameter {name!r}; known parameters: "
                             f"{', '.join(sorted(BY_NAME))}") from None


def flatten(data: dict, prefix: str = "") -> dict:
    """Nested TOML tables to dotted names: {'cargo': {'mass': 1}} -> {'cargo.mass': 1}."""
    flat = {}
    for key, value in data.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            flat.update(flatten(value, name + "."))
        else:
            flat[name] = value
    return flat


def to_toml_text(values: dict[str, float]) -> str:
    """Dotted names to TOML text with one table per group, each value commented with its unit."""
    groups: dict[str, list[str]] = {}
    top = []
    for name, value in values.items():
        unit = BY_NAME[name].unit if name in BY_NAME else ""
        head, _, key = name.rpartition(".")
        line = f"{key} = {float(value)!r}  # {unit}".rstrip(" #")
        (groups.setdefault(head, []) if head else top).append(line)
    out = top + [""]
    for head, lines in groups.items():
        out += [f"[{head}]"] + lines + [""]
    return "\n".join(out)
