"""Track geometry seen by the wagon: layout (curvature, superelevation) and irregularities.

Pure Python and numpy, no FMI. `Track.inputs(s_centre, wheelset_x, speed)` gives the wagon's
track inputs (`TrackInput`) with the wheelsets at s_centre + wheelset_x along the track, so
every wheel samples the same profile with the delay between the axles. docs/track.md holds
the formulas, the sources of the spectra and the sign conventions.

Layout (`TrackLayout`): tangents, clothoid transitions (curvature and cant linear in s) and
circular curves. The radius is signed: positive turns left (+y), as the curvature input.
The cant is written as the raise of the *outer* rail of the curve (m, positive for a normal
cant whichever the hand of the curve); the layout turns it into the model's signed
superelevation h = cant·sign(κ) (docs/model.md §1: h > 0 raises the right rail, the outer rail
of a left-hand curve). So a right-hand curve of radius 600 m with 100 mm cant is
("curve", L, -600, 0.1), and its superelevation input is h = -0.1 m.

Irregularities: stationary random profiles from published one-sided power spectral
densities S(Ω) in m²/(rad/m), Ω = 2π/λ in rad/m, with variance σ² = ∫ S(Ω) dΩ over Ω > 0:

* ORE B176 (ERRI B176, "low" and "high" levels): vertical level, alignment and cross-level;
* FRA track classes 1–6 (Hamid & Yang, FRA): vertical profile, alignment, cross-level and
  gauge.

Four independent processes are generated per track (random phases from a seeded
generator, amplitudes √(2·∫S dΩ) over each bin of an FFT grid whose period covers the whole
track, so the profile's variance is the integral of the PSD over the band):
the vertical profile z and the alignment y of the track centre line, the cross-level c
(height difference left − right) and the gauge deviation g (widening positive). The rails
are then z ± c/2 (left +) and y ± g/2 (left rail +g/2: y points to the left). Or read from a
measured-track CSV (`MeasuredIrregularities`, format in docs/track.md).
"""
from __future__ import annotations

import bisect
import csv
import math
import re
from dataclasses import dataclass
from functools import cached_property, partial
from pathlib import Path
from typing import Callable

import numpy as np

from .model import TrackInput

# ---------------------------------------------------------------------------------------
# Power spectral densities (one-sided, m²/(rad/m), Ω in rad/m)
# ---------------------------------------------------------------------------------------

# ORE B176 / ERRI B176: A in m²·rad/m (vertical level and alignment); the cross-level PSD of
# ERRI B176 is given for the cross-level angle, S_φ = (A_v/b²)·Ω_c²Ω²/((Ω²+Ω_r²)(Ω²+Ω_c²)(Ω²+Ω_s²)),
# here as the height difference of the rails 2b·φ, whose PSD 4b²·S_φ no longer depends on b.
ORE_B176 = {"low": {"vertical": 4.032e-7, "lateral": 2.119e-7},
            "high": {"vertical": 1.080e-6, "lateral": 6.125e-7}}
OMEGA_C, OMEGA_R, OMEGA_S = 0.8246, 0.0206, 0.4380

# FRA track classes 1-6 (Hamid & Yang): A_v, A_a in cm²·rad/m, Ω_s, Ω_c in rad/m, k = 0.25
FRA_K = 0.25
FRA_CLASSES = {  # class: (A_v, A_a, Ω_s, Ω_c)
    1: (1.2107, 3.3634, 0.6046, 0.8245),
    2: (1.0181, 1.2107, 0.9308, 0.8245),
    3: (0.6816, 0.4128, 0.8520, 0.8245),
    4: (0.5376, 0.3027, 1.1312, 0.8245),
    5: (0.2095, 0.0762, 0.8209, 0.8245),
    6: (0.0339, 0.0339, 0.4380, 0.8245),
}
CM2 = 1e-4  # cm² in m²

DIRECTIONS = ("vertical", "lateral", "crosslevel", "gauge")


def ore_b176_psd(omega, level: str, direction: str):
    """ORE B176 PSD (m²/(rad/m)) at spatial frequency omega (rad/m); direction "vertical"
    (longitudinal level), "lateral" (alignment) or "crosslevel" (height difference of the rails)."""
    if level not in ORE_B176:
        raise ValueError(f"ORE B176 level {level!r}: allowed {sorted(ORE_B176)}")
    w2 = np.asarray(omega, float) ** 2
    if direction == "crosslevel":
        A = ORE_B176[level]["vertical"]
        return 4 * A * OMEGA_C ** 2 * w2 / ((w2 + OMEGA_R ** 2) * (w2 + OMEGA_C ** 2) * (w2 + OMEGA_S ** 2))
    if direction not in ("vertical", "lateral"):
        raise ValueError(f"ORE B176 gives no {direction!r} spectrum: vertical, lateral or crosslevel")
    A = ORE_B176[level][direction]
    return A * OMEGA_C ** 2 / ((w2 + OMEGA_R ** 2) * (w2 + OMEGA_C ** 2))


def fra_psd(omega, track_class: int, direction: str):
    """FRA class 1-6 PSD (m²/(rad/m)) at omega (rad/m):
    vertical S_v = k·A_v·Ω_c²/(Ω²(Ω²+Ω_c²)), lateral (alignment) S_a = k·A_a·Ω_c²/(Ω²(Ω²+Ω_c²)),
    crosslevel and gauge S_c = S_g = 4k·A_v·Ω_c²/((Ω²+Ω_c²)(Ω²+Ω_s²))."""
    if track_class not in FRA_CLASSES:
        raise ValueError(f"FRA track class {track_class!r}: allowed 1 to 6")
    Av, Aa, Os, Oc = FRA_CLASSES[track_class]
    w2 = np.asarray(omega, float) ** 2
    if direction in ("vertical", "lateral"):
        A = Av if direction == "vertical" else Aa
        return FRA_K * A * CM2 * Oc ** 2 / (w2 * (w2 + Oc ** 2))
    if direction in ("crosslevel", "gauge"):
        return 4 * FRA_K * Av * CM2 * Oc ** 2 / ((w2 + Oc ** 2) * (w2 + Os ** 2))
    raise ValueError(f"FRA spectrum direction {direction!r}: allowed {list(DIRECTIONS)}")


@dataclass(frozen=True)
class Spectrum:
    """A named set of PSDs; a direction the standard does not give is None (generated as 0)."""
    name: str
    title: str
    vertical: Callable
    lateral: Callable
    crosslevel: Callable | None
    gauge: Callable | None

    def psd(self, direction: str, omega):
        f = getattr(self, direction)
        return np.zeros_like(np.asarray(omega, float)) if f is None else f(omega)


SPECTRA: dict[str, Spectrum] = {}
for _level in ("low", "high"):
    SPECTRA[f"ORE-B176-{_level}"] = Spectrum(
        f"ORE-B176-{_level}", f"ORE B176 {_level} level",
        *(partial(ore_b176_psd, level=_level, direction=d) for d in ("vertical", "lateral", "crosslevel")),
        None)
for _cls in FRA_CLASSES:
    SPECTRA[f"FRA-{_cls}"] = Spectrum(
        f"FRA-{_cls}", f"FRA track class {_cls}",
        *(partial(fra_psd, track_class=_cls, direction=d) for d in DIRECTIONS))


def _key(name: str) -> str:
    return re.sub(r"[\s_\-.]|class|level", "", str(name).lower())


_ALIASES = {_key(n): n for n in SPECTRA}
_ALIASES.update({"low": "ORE-B176-low", "high": "ORE-B176-high",
                 "orelow": "ORE-B176-low", "orehigh": "ORE-B176-high"})


def get_spectrum(name) -> Spectrum:
    """The spectrum called `name` (case and separators ignored: "FRA-4", "fra4", "ORE-B176-low",
    "low"); ValueError listing the allowed names otherwise."""
    if isinstance(name, Spectrum):
        return name
    canonical = _ALIASES.get(_key(name)) if isinstance(name, str) else None
    if canonical is None:
        raise ValueError(f"irregularity spectrum {name!r} is not known; allowed: {', '.join(SPECTRA)}")
    return SPECTRA[canonical]


# ---------------------------------------------------------------------------------------
# Layout
# ---------------------------------------------------------------------------------------

MAX_CURVATURE = 0.02   # 1/m: the wagon's input limit (radius >= 50 m)
MAX_CANT = 0.20        # m


class LayoutError(ValueError):
    """A bad track segment; `index` (0-based), `key` and `value` say which."""

    def __init__(self, message, index=None, key=None, value=None):
        super().__init__(message)
        self.index, self.key, self.value = index, key, value


def _segment_fields(seg, index):
    """(kind, length, radius, cant, hand) of a tuple or dict segment."""
    if isinstance(seg, dict):
        allowed = {"type", "length", "radius", "cant", "hand"}
        extra = sorted(set(seg) - allowed)
        if extra:
            raise LayoutError(f"track segment {index + 1}: unknown key {extra[0]!r}; allowed "
                              f"{sorted(allowed)}", index, extra[0], seg[extra[0]])
        return seg.get("type"), seg.get("length"), seg.get("radius"), seg.get("cant"), seg.get("hand")
    seg = tuple(seg)
    if not seg:
        raise LayoutError(f"track segment {index + 1} is empty", index)
    kind = seg[0]
    if kind == "tangent" and len(seg) == 2:
        return kind, seg[1], None, None, None
    if kind in ("transition", "curve") and len(seg) in (3, 4):
        return kind, seg[1], seg[2], (seg[3] if len(seg) == 4 else None), None
    raise LayoutError(f"track segment {index + 1} {seg!r}: write ('tangent', length), "
                      "('transition', length, radius_at_end, cant_at_end) or ('curve', length, radius, cant)",
                      index)


def _number(x, index, key, what):
    if isinstance(x, bool) or not isinstance(x, (int, float, np.floating, np.integer)):
        raise LayoutError(f"track segment {index + 1}: {key} = {x!r} is not a number ({what})", index, key, x)
    x = float(x)
    if math.isnan(x):
        raise LayoutError(f"track segment {index + 1}: {key} = nan ({what})", index, key, x)
    return x


class TrackLayout:
    """Piecewise-linear curvature κ(s) (1/m) and superelevation h(s) (m) along the track.

    segments: sequence of tuples or dicts, in order from s = 0:
        ("tangent", length)
        ("transition", length, radius_at_end, cant_at_end)   # clothoid + linear cant ramp
        ("curve", length, radius, cant)
        {"type": "curve", "length": 300, "radius": 600, "cant": 0.1, "hand": "left"}
    Radius in m, signed: + left, − right, inf (or left out in a transition) for a tangent.
    cant: raise of the outer rail in m (≥ 0 normally; < 0 is an adverse cant). `hand`
    ("left"/"right", dicts only) may be given as a check, with a positive radius or one
    of the matching sign. A transition runs linearly from the end of the previous segment
    to its own end values; a curve that follows a tangent directly starts with a step.
    Before s = 0 (down to `start`) and after the last segment the track keeps its end values.
    """

    def __init__(self, segments, start: float = -50.0):
        if not start <= 0.0:
            raise LayoutError(f"layout start = {start!r} m must be <= 0")
        s, kappa, cant = [float(start), 0.0], [0.0, 0.0], [0.0, 0.0]
        self.segments = []
        for index, seg in enumerate(segments):
            kind, length, radius, c, hand = _segment_fields(seg, index)
            if kind not in ("tangent", "transition", "curve"):
                raise LayoutError(f"track segment {index + 1}: type = {kind!r}; allowed 'tangent', "
                                  "'transition', 'curve'", index, "type", kind)
            length = _number(length, index, "length", "segment length in m, > 0")
            if not length > 0:
                raise LayoutError(f"track segment {index + 1}: length = {length!r} m must be > 0",
                                  index, "length", length)
            k_end, h_end = self._end_values(kind, radius, c, hand, index)
            if kind != "transition" and (kappa[-1] != k_end or cant[-1] != h_end):
                s.append(s[-1])          # step at the joint
                kappa.append(k_end)
                cant.append(h_end)
            self.segments.append({"type": kind, "s_start": s[-1], "s_end": s[-1] + length,
                                  "curvature": k_end, "superelevation": h_end})
            s.append(s[-1] + length)
            kappa.append(k_end)
            cant.append(h_end)
        s.append(s[-1] + 1e6)
        kappa.append(kappa[-1])
        cant.append(cant[-1])
        self.s, self.kappa, self.cant = np.array(s), np.array(kappa), np.array(cant)
        self.start = float(start)
        self.length = s[-2]

    @staticmethod
    def _end_values(kind, radius, c, hand, index):
        if kind == "tangent":
            if radius is not None or (c is not None and c != 0):
                key = "radius" if radius is not None else "cant"
                raise LayoutError(f"track segment {index + 1}: a tangent has no {key}",
                                  index, key, radius if key == "radius" else c)
            return 0.0, 0.0
        if radius is None:
            if kind == "curve":
                raise LayoutError(f"track segment {index + 1}: a curve needs a radius (m, + left, - right)",
                                  index, "radius")
            radius = math.inf
        radius = _number(radius, index, "radius", "m, + left, - right, inf for a tangent")
        if radius == 0 or (math.isfinite(radius) and abs(radius) < 1 / MAX_CURVATURE):
            raise LayoutError(f"track segment {index + 1}: radius = {radius!r} m; |radius| must be >= "
                              f"{1 / MAX_CURVATURE:g} m (or inf)", index, "radius", radius)
        if hand is not None:
            if hand not in ("left", "right"):
                raise LayoutError(f"track segment {index + 1}: hand = {hand!r}; allowed 'left', 'right'",
                                  index, "hand", hand)
            if not math.isfinite(radius):
                raise LayoutError(f"track segment {index + 1}: hand = {hand!r} but the radius is infinite",
                                  index, "hand", hand)
            if radius < 0 and hand == "left":
                raise LayoutError(f"track segment {index + 1}: hand = 'left' contradicts radius = "
                                  f"{radius!r} m (negative: right-hand)", index, "hand", hand)
            radius = abs(radius) if hand == "left" else -abs(radius)
        k = 0.0 if math.isinf(radius) else 1.0 / radius
        c = 0.0 if c is None else _number(c, index, "cant", "raise of the outer rail in m")
        if abs(c) > MAX_CANT:
            raise LayoutError(f"track segment {index + 1}: cant = {c!r} m; allowed [-{MAX_CANT:g}, "
                              f"{MAX_CANT:g}] m (raise of the outer rail)", index, "cant", c)
        if k == 0.0 and c != 0.0:
            raise LayoutError(f"track segment {index + 1}: cant = {c!r} m on an infinite radius: a "
                              "tangent has no outer rail, the cant must be 0 there", index, "cant", c)
        return k, math.copysign(c, k) if k != 0 else 0.0

    def curvature(self, s):
        return np.interp(s, self.s, self.kappa)

    def superelevation(self, s):
        """Signed superelevation h (m) as the wagon's input takes it (docs/model.md §1)."""
        return np.interp(s, self.s, self.cant)

    def outer_cant(self, s):
        """Raise of the outer rail (m), ≥ 0 for a normal cant; 0 on tangents."""
        k, h = self.curvature(s), self.superelevation(s)
        return np.where(k != 0, h * np.sign(k), np.abs(h))


# ---------------------------------------------------------------------------------------
# Irregularities
# ---------------------------------------------------------------------------------------

DEFAULT_WAVELENGTHS = (1.0, 120.0)  # m, generated band by default
RAIL_COLUMNS = ("vertical_left", "vertical_right", "lateral_left", "lateral_right")
ETA_LIMIT = dict((name, lim) for name, _, _, _, lim in TrackInput.FIELDS)["eta_v"]


class _Profiles:
    """Rail profiles tabulated on a uniform grid: columns z_L, z_R, y_L, y_R and their
    slopes d/ds, sampled by linear interpolation."""

    s: np.ndarray
    table: np.ndarray
    ds: float

    @property
    def span(self) -> tuple[float, float]:
        return float(self.s[0]), float(self.s[-1])

    def sample(self, s_wheelsets) -> np.ndarray:
        """The table's 8 columns (z_L, z_R, y_L, y_R and their slopes) interpolated at the
        positions (m), any shape: shape + (8,)."""
        x = (np.asarray(s_wheelsets, float) - self.s[0]) / self.ds
        i = np.minimum(np.maximum(x.astype(np.int64), 0), self.s.size - 2)
        f = np.minimum(np.maximum(x - i, 0.0), 1.0)[..., None]     # not np.clip: see Track.fade
        lo = self.table[i]
        return lo + (self.table[i + 1] - lo) * f

    def sample_into(self, s_wheelsets, speed, values):
        """Write eta_v, eta_h (m) and their rates (m/s) at the wheelset positions (m) into
        values[8:40], laid out as TrackInput.values (wheelset-major, left then right)."""
        val = self.sample(s_wheelsets)
        values[8:16] = val[:, 0:2].ravel()
        values[16:24] = val[:, 2:4].ravel()
        values[24:32] = speed * val[:, 4:6].ravel()
        values[32:40] = speed * val[:, 6:8].ravel()

    def rails(self, s) -> dict[str, np.ndarray]:
        """Rail profiles (m) at positions s: vertical_left/right (up +), lateral_left/right (left +)."""
        s = np.asarray(s, float)
        return {name: np.interp(s, self.s, self.table[:, k]) for k, name in enumerate(RAIL_COLUMNS)}

    def max_abs(self, s0=None, s1=None) -> tuple[float, float, str]:
        """(largest |η| in m, where in m, which rail column) over [s0, s1] (default: all)."""
        sel = np.ones(self.s.size, bool)
        if s0 is not None:
            sel &= self.s >= s0
        if s1 is not None:
            sel &= self.s <= s1
        block = np.abs(self.table[sel, 0:4])
        if block.size == 0:
            return 0.0, float(s0 or 0.0), RAIL_COLUMNS[0]
        r, c = np.unravel_index(np.argmax(block), block.shape)
        return float(block[r, c]), float(self.s[sel][r]), RAIL_COLUMNS[c]

    def to_csv(self, path, s0=None, s1=None, step=None, unit="m"):
        """Write the rail profiles in the measured-track format (docs/track.md)."""
        s0 = self.s[0] if s0 is None else s0
        s1 = self.s[-1] if s1 is None else s1
        step = self.ds if step is None else step
        grid = np.arange(s0, s1 + 0.5 * step, step)
        rails = self.rails(grid)
        factor = {"m": 1.0, "mm": 1e3}[unit]
        with open(path, "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow(["s [m]"] + [f"{c} [{unit}]" for c in RAIL_COLUMNS])
            for k, x in enumerate(grid):
                w.writerow([f"{x:.6g}"] + [f"{rails[c][k] * factor:.6g}" for c in RAIL_COLUMNS])


class Irregularities(_Profiles):
    """Random rail irregularities from a standard PSD (see the module docstring).

    length: track length (m) to cover; the table runs from `start` to length + 60 m.
    level: spectrum name ("low"/"high" for ORE B176, "ORE-B176-high", "FRA-1" ... "FRA-6").
    wavelengths: (shortest, longest) wavelength generated, m (default 1-120 m; 1-70 m covers
    EN 14363's bands D1 3-25 m and D2 25-70 m). scale multiplies every profile.
    """

    def __init__(self, length: float, level: str = "low", seed: int = 0, ds: float = 0.05,
                 wavelengths=DEFAULT_WAVELENGTHS, scale: float = 1.0, start: float = -60.0):
        self.spectrum = get_spectrum(level)
        lam_min, lam_max = (float(x) for x in wavelengths)
        if not 0 < lam_min < lam_max:
            raise ValueError(f"wavelengths = {tuple(wavelengths)!r} m: need 0 < shortest < longest")
        if not lam_min >= 4 * ds:
            raise ValueError(f"shortest wavelength {lam_min:g} m needs a table step ds <= {lam_min / 4:g} m "
                             f"(ds = {ds:g} m)")
        if not (math.isfinite(scale) and scale >= 0):
            raise ValueError(f"scale = {scale!r} must be >= 0")
        if not length > start:
            raise ValueError(f"length = {length!r} m must be > start = {start!r} m")
        self.seed, self.wavelengths, self.scale = seed, (lam_min, lam_max), float(scale)
        n = _fast_len(int(math.ceil((length + 60.0 - start) / ds)) + 1)  # period n·ds covers the track
        self.ds = float(ds)
        self.s = start + ds * np.arange(n)
        om = 2 * math.pi * np.fft.rfftfreq(n, ds)
        d_om = 2 * math.pi / (n * ds)
        om_lo, om_hi = 2 * math.pi / lam_max, 2 * math.pi / lam_min
        band = (om + d_om / 2 > om_lo) & (om - d_om / 2 < om_hi) & (om > 0)
        self.omega, self.d_omega = om[band], d_om
        # each FFT bin carries the variance of the PSD over [Ω_k - ΔΩ/2, Ω_k + ΔΩ/2] ∩ band
        # (Simpson's rule), so the profile's variance is the integral of the PSD over the band
        a = np.maximum(self.omega - d_om / 2, om_lo)
        b = np.minimum(self.omega + d_om / 2, om_hi)
        rng = np.random.default_rng(seed)
        comps, slopes, self.band_variance = {}, {}, {}
        for direction in DIRECTIONS:                  # fixed order: stable realisations
            phase = rng.uniform(0.0, 2 * math.pi, self.omega.size)
            psd = partial(self.spectrum.psd, direction)
            var = (b - a) / 6 * (psd(a) + 4 * psd((a + b) / 2) + psd(b))
            amp = scale * np.sqrt(2.0 * var)
            self.band_variance[direction] = float(np.sum(amp ** 2) / 2)
            X = np.zeros(om.size, complex)
            X[band] = 0.5 * n * amp * np.exp(1j * phase)
            comps[direction] = np.fft.irfft(X, n)
            slopes[direction] = np.fft.irfft(1j * om * X, n)
        self.components = comps
        order = ("vertical", "crosslevel", "lateral", "gauge")
        z, c, y, g = (comps[d] for d in order)
        dz, dc, dy, dg = (slopes[d] for d in order)
        self.table = np.column_stack([z + c / 2, z - c / 2, y + g / 2, y - g / 2,
                                      dz + dc / 2, dz - dc / 2, dy + dg / 2, dy - dg / 2])


def _fast_len(n: int) -> int:
    """Smallest 2^a·3^b·5^c >= n (a fast FFT length)."""
    best = 1 << max(0, (n - 1).bit_length())
    p5 = 1
    while p5 < best:
        p35 = p5
        while p35 < best:
            m = p35
            while m < n:
                m *= 2
            best = min(best, m)
            p35 *= 3
        p5 *= 5
    return best


class MeasuredTrackError(ValueError):
    """A measured-track CSV that cannot be used; the message names the file, line and column."""


_HEADER = re.compile(r"^\s*([A-Za-z_]+)\s*(?:\[\s*([A-Za-z]*)\s*\])?\s*$")
_UNITS = {"m": 1.0, "mm": 1e-3}


class MeasuredIrregularities(_Profiles):
    """Rail irregularities read from a measured-track CSV (format: docs/track.md).

    Columns (any order, names case-insensitive, optional unit in brackets, default m):
    s [m], vertical_left, vertical_right, lateral_left, lateral_right; other columns are
    ignored; lines starting with # are comments. Values are interpolated linearly onto a grid of step `ds`; slopes are
    central differences. Outside the measured range the profile holds its end values, so
    check `span` against the run (the scenario loader does)."""

    def __init__(self, s, rails: dict, ds: float = 0.05, source: str = "measured track"):
        s = np.asarray(s, float)
        self.source = source
        if s.ndim != 1 or s.size < 2:
            raise MeasuredTrackError(f"{source}: need at least 2 rows of data")
        if not np.all(np.diff(s) > 0):
            k = int(np.argmax(~(np.diff(s) > 0)))
            raise MeasuredTrackError(f"{source}: s must increase strictly; row {k + 2} has s = {s[k + 1]!r} m "
                                     f"after s = {s[k]!r} m")
        missing = [c for c in RAIL_COLUMNS if c not in rails]
        if missing:
            raise MeasuredTrackError(f"{source}: missing column(s) {missing}")
        self.ds = float(ds)
        n = int(math.floor((s[-1] - s[0]) / ds)) + 1
        self.s = s[0] + ds * np.arange(n)
        cols, slopes = [], []
        for c in RAIL_COLUMNS:
            x = np.asarray(rails[c], float)
            cols.append(np.interp(self.s, s, x))
            slopes.append(np.interp(self.s, s, np.gradient(x, s)))
        self.table = np.column_stack(cols + slopes)
        self.data_s = s

    @classmethod
    def from_csv(cls, path, ds: float = 0.05) -> "MeasuredIrregularities":
        path = Path(path)
        try:
            text = path.read_text(encoding="utf-8-sig")
        except OSError as exc:
            raise MeasuredTrackError(f"measured track {path}: cannot read it ({exc.strerror or exc})") from None
        rows = [(k + 1, line) for k, line in enumerate(text.splitlines())
                if line.strip() and not line.lstrip().startswith("#")]
        if not rows:
            raise MeasuredTrackError(f"{path}: no header line (s, {', '.join(RAIL_COLUMNS)})")
        header_line, header = rows[0]
        names, factors = [], []
        for cell in next(csv.reader([header])):
            m = _HEADER.match(cell)
            if not m:
                raise MeasuredTrackError(f"{path}, line {header_line}: column name {cell!r} is not "
                                         "'name' or 'name [unit]'")
            name, unit = m.group(1).lower(), (m.group(2) or "m")
            if unit not in _UNITS or (name == "s" and unit != "m"):
                allowed = "m" if name == "s" else "m or mm"
                raise MeasuredTrackError(f"{path}, line {header_line}: unit [{unit}] of column {name!r}; "
                                         f"allowed {allowed}")
            names.append(name)
            factors.append(_UNITS[unit])
        required = ("s",) + RAIL_COLUMNS
        missing = [c for c in required if c not in names]
        if missing:
            raise MeasuredTrackError(f"{path}, line {header_line}: missing column(s) {missing}; "
                                     f"the header must name {', '.join(required)}")
        dup = sorted({c for c in names if names.count(c) > 1})
        if dup:
            raise MeasuredTrackError(f"{path}, line {header_line}: column(s) {dup} given twice")
        data = []
        for line_no, line in rows[1:]:
            cells = next(csv.reader([line]))
            if len(cells) != len(names):
                raise MeasuredTrackError(f"{path}, line {line_no}: {len(cells)} values for {len(names)} columns")
            row = []
            for name, factor, cell in zip(names, factors, cells):
                if name not in required:
                    continue                 # other columns (gauge, cross-level, ...) are ignored
                try:
                    x = float(cell)
                except ValueError:
                    raise MeasuredTrackError(f"{path}, line {line_no}, column {name}: {cell.strip()!r} is "
                                             "not a number") from None
                if not math.isfinite(x):
                    raise MeasuredTrackError(f"{path}, line {line_no}, column {name}: {cell.strip()!r} is "
                                             "not finite")
                if name != "s" and abs(x * factor) > ETA_LIMIT:
                    raise MeasuredTrackError(
                        f"{path}, line {line_no}, column {name}: {x * factor:g} m is beyond the wagon's input "
                        f"limit ±{ETA_LIMIT:g} m (values in mm? say so in the header: '{name} [mm]')")
                row.append(x * factor)
            data.append(row)
        if len(data) < 2:
            raise MeasuredTrackError(f"{path}: need at least 2 rows of data, found {len(data)}")
        arr = np.array(data)
        cols = {name: arr[:, k] for k, name in enumerate(n for n in names if n in required)}
        return cls(cols["s"], cols, ds=ds, source=str(path))


class Track:
    """Layout plus optional irregularities: the inputs of the wagon at a position.

    run_in = (s0, length) m fades the irregularities in: factor 0 up to s0, then
    (1 - cos(pi (s - s0) / length)) / 2 up to s0 + length, 1 beyond (continuous slope, so the
    irregularity rates stay continuous). A run starts with every wheelset behind s0 and thus
    on perfect track: a master that starts the wagon from zero inputs sees no jump."""

    def __init__(self, layout: TrackLayout, irregularities: _Profiles | None = None,
                 run_in: tuple[float, float] | None = None):
        self.layout, self.irregularities = layout, irregularities
        if run_in is not None:
            run_in = (float(run_in[0]), float(run_in[1]))
            if not (all(map(math.isfinite, run_in)) and run_in[1] > 0):
                raise ValueError(f"run-in (start, length) = {run_in!r} m: need a finite start and a length > 0")
        self.run_in = run_in

    def fade(self, s, slope=True):
        """(factor, d factor/ds in 1/m) of the run-in at track positions s (m); the factor alone
        without `slope`."""
        s = np.asarray(s, float)
        if self.run_in is None:
            return (np.ones_like(s), np.zeros_like(s)) if slope else np.ones_like(s)
        s0, length = self.run_in
        # minimum/maximum, not np.clip: on the few positions of one step (TrackLayout.fmu
        # evaluates one per communication step) clip's Python wrapper costs more than the work
        u = np.minimum(np.maximum((s - s0) / length, 0.0), 1.0)
        factor = 0.5 * (1 - np.cos(np.pi * u))
        if not slope:
            return factor
        inside = (u > 0) & (u < 1)
        return factor, np.where(inside, 0.5 * np.pi / length * np.sin(np.pi * u), 0.0)

    def inputs(self, s_centre: float, wheelset_x, speed: float) -> TrackInput:
        sw = s_centre + np.asarray(wheelset_x)
        values = np.zeros(40)
        values[0:4] = self.layout.curvature(sw)
        values[4:8] = self.layout.superelevation(sw)
        if self.irregularities is not None:
            self.irregularities.sample_into(sw, speed, values)
            if self.run_in is not None:
                w, dw = (np.tile(np.repeat(x, 2), 2) for x in self.fade(sw))   # as values[8:24]
                eta = values[8:24].copy()
                values[8:24] = w * eta
                values[24:40] = w * values[24:40] + speed * dw * eta           # d(w eta)/dt
        return TrackInput(values=values, rates_given=True)

    def fmu_inputs(self, s_centre, wheelset_x) -> np.ndarray:
        """The FMU's 24 inputs in the order of FMU_INPUT_NAMES with the wagon centre at s_centre
        (m); for an array of positions a row each (a whole run in one vectorised evaluation)."""
        sw = np.asarray(s_centre, float)[..., None] + np.asarray(wheelset_x, float)   # (..., 4)
        out = np.zeros(sw.shape[:-1] + (24,))
        out[..., 0:4] = self.layout.curvature(sw)
        out[..., 4:8] = self.layout.superelevation(sw)
        if self.irregularities is not None:
            val = self.irregularities.sample(sw)                                       # (..., 4, 8)
            fade = self.fade(sw, slope=False)[..., None]                               # (..., 4, 1)
            out[..., 8:16] = (fade * val[..., 0:2]).reshape(sw.shape[:-1] + (8,))
            out[..., 16:24] = (fade * val[..., 2:4]).reshape(sw.shape[:-1] + (8,))
        return out

    @cached_property
    def _scalar_tables(self):
        """The layout, the irregularity table and the run-in as Python floats for fmu_inputs_at,
        made at its first call (a native run never pays for the lists)."""
        lay, irr = self.layout, self.irregularities
        return (lay.s.tolist(), lay.kappa.tolist(), lay.cant.tolist(),
                None if irr is None else (float(irr.s[0]), float(irr.ds), irr.table[:, :4].tolist()),
                self.run_in)

    def fmu_inputs_at(self, s_centre: float, wheelset_x) -> list[float]:
        """fmu_inputs at one position as a list, in scalar Python arithmetic: the same operations
        as np.interp, _Profiles.sample and fade on floats (equal to fmu_inputs to 1e-15 of the
        values' size, tests/test_track.py; bisection instead of numpy's calls, whose per-call
        overhead, some 100 µs for the four wheelsets, was TrackLayout.fmu's cost per step)."""
        xs, kappa, cant, irr, run_in = self._scalar_tables
        last = len(xs) - 1
        if irr is not None:
            s0, ds, table = irr
            top = len(table) - 2
        out = [0.0] * 24
        s_centre = float(s_centre)
        # conditionals for numpy's clips (min(max()) costs two calls each; the inputs are finite)
        for w, x in enumerate(map(float, wheelset_x)):      # floats: numpy scalars are slower
            sw = s_centre + x
            j = bisect.bisect_right(xs, sw) - 1
            if j < 0:
                out[w], out[4 + w] = kappa[0], cant[0]
            elif j >= last:
                out[w], out[4 + w] = kappa[last], cant[last]
            else:
                x0, dx = xs[j], xs[j + 1] - xs[j]
                out[w] = (kappa[j + 1] - kappa[j]) / dx * (sw - x0) + kappa[j]
                out[4 + w] = (cant[j + 1] - cant[j]) / dx * (sw - x0) + cant[j]
            if irr is not None:
                u = (sw - s0) / ds
                i = int(u)
                i = 0 if i < 0 else top if i > top else i
                f = u - i
                f = 0.0 if f < 0.0 else 1.0 if f > 1.0 else f
                (zl, zr, yl, yr), (zl1, zr1, yl1, yr1) = table[i], table[i + 1]
                c = 1.0
                if run_in is not None:
                    v = (sw - run_in[0]) / run_in[1]
                    # the ends of the fade exactly: 0.5(1 − cos 0) = 0, 0.5(1 − cos π) = 1
                    c = 0.0 if v <= 0.0 else 1.0 if v >= 1.0 else 0.5 * (1 - math.cos(math.pi * v))
                k = 8 + 2 * w
                out[k], out[k + 1] = c * (zl + (zl1 - zl) * f), c * (zr + (zr1 - zr) * f)
                out[k + 8], out[k + 9] = c * (yl + (yl1 - yl) * f), c * (yr + (yr1 - yr) * f)
        return out


FMU_INPUT_NAMES = ([f"track.curvature[{w}]" for w in range(1, 5)]
                   + [f"track.superelevation[{w}]" for w in range(1, 5)]
                   + [f"track.eta_v[{w}].{j}" for w in range(1, 5) for j in ("left", "right")]
                   + [f"track.eta_h[{w}].{j}" for w in range(1, 5) for j in ("left", "right")])
