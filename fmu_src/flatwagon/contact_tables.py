"""The contact tables the compiled step interpolates (kernels.contact_lookup), for the shipped
profile pairs, and what `contact.profile` selects.

The tables cost ~10 s of CPU per pair to compute (contact_geometry, scipy), so they are
computed once and shipped as `profiles/step_tables.npz`, written by

    python -m flatwagon.contact_tables

(its entry `provenance` says so); tests/test_contact_tables.py recomputes one pair and
compares. Reading them needs numpy only: the FMU's self-contained bundle carries no scipy.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from . import kernels as kn
from .contact_patch import E_STEEL, NU_STEEL
from .parameters import PROFILES, ParameterError
from .profiles import PAIRS

if PROFILES != ("paper", *PAIRS):
    raise ImportError(f"parameters.PROFILES {PROFILES} are not 'paper' and profiles.PAIRS {tuple(PAIRS)}")
TABLES = Path(__file__).parent / "profiles" / "step_tables.npz"
ROLLS = np.linspace(-0.015, 0.015, 7)   # rad: the tables' roll axis ϑ (docs/model.md §11)
U_MAX, DU = 0.02, 1e-4                  # m: the u grid, −U_MAX..U_MAX
HERTZ_X = np.log(500.0)                 # the Hertz table over ln(B/A) in [−HERTZ_X, HERTZ_X]
KALKER_X = np.log(20.0)                 # Kalker's over ln(a/b) in [−KALKER_X, KALKER_X]


def profile_name(params) -> str:
    return PROFILES[int(params["contact.profile"])]


def _read():
    with np.load(TABLES, allow_pickle=False) as z:
        return {k: z[k] for k in z.files}


# read at import (≈ 0.05 s, once per process), not at the first model on a pair: an FMU's
# package stays imported after its unzipped folder is gone (fmpy deletes it after a run), and a
# later instance in the same process would find no file to read
_SHIPPED = _read()


def _shipped():
    return _SHIPPED


# margin (m) of the intervals' lift bounds over the rounding of the lookup's arithmetic
BOUND_MARGIN = 1e-9


def pack(arr, du) -> np.ndarray:
    """The step's table (kernels.contact_lookup) of a pair's (K, 8, n_u, n_ϑ) tables on a u grid
    of step du (m): node by node (j, then m), at each the candidates' 8 quantities adjacent (a
    lookup reads four runs of 8 values, not 24 values strewn over 6 quantities' tables), then per interval (lower nodes j, m)
    and candidate the bound of its lift and its kind (kernels.CELL_*), 2K values, so that the
    step skips a candidate that cannot press there without looking it up. The cubic Hermite on
    [0, 1] is p0 h00 + p1 h01 + d0 h10 + d1 h11 with h00 + h01 = 1, h00, h01 ≥ 0, 0 ≤ h10 ≤ 4/27,
    −4/27 ≤ h11 ≤ 0 (d = du·tan γ), and linear in ϑ: its range on an interval lies within the
    bounds of both roll nodes' [min(p0, p1) − 4/27(|d0| + |d1|), max(p0, p1) + 4/27(|d0| + |d1|)]."""
    K, _, nu, nth = arr.shape
    lift, d = arr[:, 0], 4.0 / 27.0 * du * np.abs(arr[:, 1])
    swing = d[:, :-1] + d[:, 1:]                              # over j → j + 1, at each roll node
    hi = np.maximum(lift[:, :-1], lift[:, 1:]) + swing
    lo = np.minimum(lift[:, :-1], lift[:, 1:]) - swing
    hi = np.maximum(hi[:, :, :-1], hi[:, :, 1:]) + BOUND_MARGIN        # over m → m + 1
    lo = np.minimum(lo[:, :, :-1], lo[:, :, 1:]) - BOUND_MARGIN
    none = lift < kn.NO_CONTACT
    none = none[:, :-1, :-1] | none[:, 1:, :-1] | none[:, :-1, 1:] | none[:, 1:, 1:]
    floor = np.where(none, -np.inf, lo).max(axis=0)           # the highest candidate's lift is above it
    if np.any((floor <= kn.NO_CONTACT) & ~none.all(axis=0)):
        raise ValueError("a contact interval's lift bound is below kernels.NO_CONTACT")
    kind = np.where(none, kn.CELL_NONE, np.where(hi < floor, kn.CELL_LOW, kn.CELL_TOP))
    cells = np.full((nu, nth, 2 * K), kn.CELL_NONE)
    cells[:-1, :-1, :K] = np.moveaxis(np.where(none, 0.0, hi), 0, -1)
    cells[:-1, :-1, K:] = np.moveaxis(kind, 0, -1)
    return np.concatenate([np.ascontiguousarray(np.transpose(arr, (2, 3, 0, 1))).ravel(), cells.ravel()])


def step_arrays(params):
    """(table, header) of kernels.contact_lookup for the parameters' contact.profile: the
    shipped pair's tables (pack), or for the paper's formula an empty table and a header of
    zeros (the step does not read them)."""
    name = profile_name(params)
    if name == "paper":
        return np.zeros(1), np.zeros(kn.HEADER_SIZE)
    z = _shipped()
    header = np.concatenate([z[f"{name}.header"], [-HERTZ_X, 2 * HERTZ_X / (kn.N_PATCH - 1)], z["hertz_alpha"],
                             z["hertz_beta"], [-KALKER_X, 2 * KALKER_X / (kn.N_PATCH - 1)], z["kalker_c11"],
                             z["kalker_c22"]])
    assert header.size == kn.HEADER_SIZE
    return pack(z[f"{name}.table"], header[kn.HDR_DU]), header


def pair_parameters(params):
    """The parameters as the model runs them: with a profile pair, wheel.radius and
    wheel.half_contact_spacing are the pair's (the centred wheel's rolling radius and the
    taping lines' half spacing); the contact patch's creep law needs a pair."""
    name = profile_name(params)
    if name == "paper":
        if params["contact.creep_law"] != 0.0:
            raise ParameterError("contact.creep_law = 1 (polach) needs the contact points' curvatures of a "
                                 "profile pair: set contact.profile to one of "
                                 + ", ".join(f"{k} ({n})" for k, n in enumerate(PROFILES) if k) +
                                 ", or contact.creep_law = 0 (carter) with contact.profile = 0 (paper)")
        return params
    h = _shipped()[f"{name}.header"]
    return params.updated({"wheel.radius": float(h[kn.HDR_R0]), "wheel.half_contact_spacing": float(h[kn.HDR_BT])})


def build(names=None) -> dict:
    """The npz's arrays, computed from the profiles (contact_geometry: scipy): per pair
    `<name>.table` (K, 8, n_u, n_ϑ; d_radius from the centred wheel's rolling radius, the
    header's r0) and `<name>.header` (the 12 geometry entries of HDR_*),
    the contact patch's tables and the provenance."""
    from .contact_geometry import NO_CONTACT_LIFT, PairGeometry, wheel_tables
    from .contact_patch import hertz_semi_axes, kalker_coefficients

    out = {}
    for name in names or PAIRS:
        geom = PairGeometry(name)
        tabs = wheel_tables(geom, ROLLS, U_MAX, DU, keep_edge=True)
        arr = np.stack([t.arrays for t in tabs], axis=-1)
        # Δr from the centred wheel's rolling radius r0 + Δr(0) (its contact point is off the
        # taping line): a centred wheelset then rolls without creepage
        j, m = arr.shape[2] // 2, ROLLS.size // 2
        d0 = arr[int(np.argmax(arr[:, 0, j, m])), 2, j, m]
        arr[:, 2] = np.where(arr[:, 0] > NO_CONTACT_LIFT, arr[:, 2] - d0, 0.0)
        p = geom.pair
        out[f"{name}.table"] = arr
        out[f"{name}.header"] = np.array([-U_MAX, DU, arr.shape[2], arr.shape[0], ROLLS[0], ROLLS[1] - ROLLS[0],
                                          ROLLS.size, geom.r0 + d0, geom.taping, p.gauge, p.back_to_back, p.cant])
    # Hertz's semi-axes at N = 1 N and A + B = 1/m: a = α (N/(A + B))^(1/3)
    x = np.linspace(-HERTZ_X, HERTZ_X, kn.N_PATCH)
    ab = np.array([hertz_semi_axes(1.0, 1.0 / (1.0 + np.exp(t)), np.exp(t) / (1.0 + np.exp(t))) for t in x])
    out["hertz_alpha"], out["hertz_beta"] = ab[:, 0], ab[:, 1]
    g = np.linspace(-KALKER_X, KALKER_X, kn.N_PATCH)
    c = np.array([kalker_coefficients(np.exp(t), 1.0, NU_STEEL)[:2] for t in g])
    out["kalker_c11"], out["kalker_c22"] = c[:, 0], c[:, 1]
    out["provenance"] = np.array(
        "computed by `python -m flatwagon.contact_tables` from the profiles of flatwagon/profiles "
        "(contact_geometry.wheel_tables, edges kept, on u in [-0.02, 0.02] m step 0.1 mm, roll -15..15 mrad in 7 nodes; "
        "contact_patch.hertz_semi_axes and kalker_coefficients, steel E = 2.1e11 Pa, nu = 0.28)")
    return out


def main(argv=None):
    path = Path((argv or sys.argv[1:] or [str(TABLES)])[0])
    np.savez_compressed(path, **build())
    print(f"wrote {path} ({path.stat().st_size / 1e6:.2f} MB)")


if __name__ == "__main__":
    main()
