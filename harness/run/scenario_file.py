"""Scenario files (TOML): load, validate, and turn into a `Scenario` the runners take.

    scenario = load_scenario("harness/scenarios/paper_curve.toml")

The schema is documented in docs/scenarios.md. Every mistake in a file raises a
`ScenarioError` (a ValueError) whose message names the file, the key (as a dotted path,
e.g. `track.segments[2].radius`), the value found and what is allowed. A parameter
value outside its range raises `ScenarioParameterError`, which is both a ScenarioError
and the model's `ParameterError` (the message names the parameter and its range).
"""
from __future__ import annotations

import difflib
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from flatwagon import TABLE, ParameterError, Parameters
from flatwagon.parameters import BY_NAME, flatten
from flatwagon.track import (DEFAULT_WAVELENGTHS, ETA_LIMIT, SPECTRA, Irregularities, LayoutError,
                             MeasuredIrregularities, MeasuredTrackError, Track, TrackLayout, get_spectrum)

from .limits import LimitsError, check_limits

PARAMETER_NAMES = [p.name for p in TABLE]
DEFAULTS = {"communication_step": 1e-3, "output_interval": 1e-2, "start": 0.0}
TOP_KEYS = ("name", "description", "run", "parameters", "track", "assessment")
ASSESSMENT_KEYS = ("securing_allowable", "limits")
RUN_KEYS = ("speed_kmh", "distance", "duration", "start", "communication_step", "output_interval")
TRACK_KEYS = ("start", "segments", "irregularities")
SEGMENT_KEYS = ("type", "length", "radius", "cant", "hand")
PSD_KEYS = ("spectrum", "seed", "wavelengths", "scale", "run_in")
FILE_KEYS = ("file", "scale", "run_in")
MAX_STEPS = 50_000_000


class ScenarioError(ValueError):
    """A scenario file that cannot be run; `key` is the dotted path of the bad entry."""

    def __init__(self, message, key=None, value=None):
        super().__init__(message)
        self.key, self.value = key, value


class ScenarioParameterError(ScenarioError, ParameterError):
    """A vehicle parameter outside its allowed range (the message comes from flatwagon.Parameters)."""


@dataclass
class Scenario:
    """Everything a run needs, in SI units."""
    name: str
    description: str
    parameters: Parameters
    overrides: dict[str, float]      # the parameter values the file sets (FMU start values)
    speed: float                     # m/s
    duration: float                  # s
    start: float                     # m, wagon centre at t = 0
    communication_step: float        # s
    output_interval: float           # s
    layout: TrackLayout
    irregularities: object | None
    track: Track
    wheelset_x: np.ndarray           # m, wheelset offsets from the wagon centre, front first
    path: Path | None = None
    track_info: dict = field(default_factory=dict)
    assessment: dict = field(default_factory=dict)   # settings of `flatwagon assess` (docs/assessment.md)

    @property
    def distance(self) -> float:
        return self.speed * self.duration

    def describe(self) -> dict:
        """A JSON-able account of the scenario as it will run."""
        return {"name": self.name, "description": self.description,
                "file": None if self.path is None else str(self.path),
                "speed_kmh": self.speed * 3.6, "duration_s": self.duration, "distance_m": self.distance,
                "start_m": self.start, "communication_step_s": self.communication_step,
                "output_interval_s": self.output_interval, "parameters": dict(self.overrides),
                "track": self.track_info}


def _fmt(value) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


class _Checker:
    def __init__(self, source: str):
        self.source = source

    def fail(self, key, value, problem, cls=ScenarioError):
        shown = f" = {_fmt(value)}" if value is not _MISSING else ""
        raise cls(f"scenario {self.source}: {key}{shown}: {problem}", key, None if value is _MISSING else value)

    def keys(self, table, allowed, where):
        if not isinstance(table, dict):
            self.fail(where, table, "must be a table")
        for k in table:
            if k not in allowed:
                hint = difflib.get_close_matches(k, allowed, 1)
                did = f"; did you mean {hint[0]!r}?" if hint else ""
                self.fail(f"{where}.{k}" if where else k, table[k],
                          f"unknown key{did} Allowed keys{' in [' + where + ']' if where else ''}: "
                          f"{', '.join(allowed)}")

    def number(self, table, key, where, *, default=None, lo=None, hi=None,
               lo_open=False, what=""):
        if key not in table:
            return default
        x = table[key]
        path = f"{where}.{key}" if where else key
        if isinstance(x, bool) or not isinstance(x, (int, float)):
            self.fail(path, x, f"must be a number{what and ' (' + what + ')'}")
        x = float(x)
        bad = math.isnan(x) or (lo is not None and (x <= lo if lo_open else x < lo)) or (hi is not None and x > hi)
        if bad:
            lo_s = "-inf" if lo is None else f"{lo:g}"
            hi_s = "inf" if hi is None else f"{hi:g}"
            self.fail(path, x, f"allowed {'(' if lo_open else '['}{lo_s}, {hi_s}]{what and ' (' + what + ')'}")
        return x


_MISSING = object()


def _parameters(raw, check: _Checker) -> dict[str, float]:
    if not isinstance(raw, dict):
        check.fail("parameters", raw, "must be a table of model parameters ([parameters] or [parameters.cargo])")
    flat = flatten(raw)
    values = {}
    for name, v in flat.items():
        key = f"parameters.{name}"
        if name not in PARAMETER_NAMES:
            hint = difflib.get_close_matches(name, PARAMETER_NAMES, 3)
            check.fail(key, v, f"no model parameter {name!r}"
                       + (f"; did you mean {', '.join(repr(h) for h in hint)}?" if hint else "")
                       + " Allowed: the names of flatwagon.TABLE (docs/scenarios.md lists them)")
        choices = BY_NAME[name].choices
        if isinstance(v, str) and choices:    # an enumeration by the name of its value
            if v not in choices:
                check.fail(key, v, f"must be {BY_NAME[name].range_text()}", ScenarioParameterError)
            v = choices.index(v)
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            check.fail(key, v, "must be a number (SI units, see flatwagon.TABLE)"
                       + (f" or a name: {', '.join(choices)}" if choices else ""))
        values[name] = float(v)
    return values


def _segments(raw, check: _Checker):
    if not isinstance(raw, list) or not raw:
        check.fail("track.segments", raw, "must be a non-empty array of tables ([[track.segments]] with "
                                          "type = 'tangent' | 'transition' | 'curve', length, radius, cant)")
    segs = []
    for k, seg in enumerate(raw):
        where = f"track.segments[{k}]"
        if not isinstance(seg, dict):
            check.fail(where, seg, "must be a table with type, length, radius, cant")
        if "superelevation" in seg:
            check.fail(f"{where}.superelevation", seg["superelevation"],
                       "not a segment key: write the cant as cant = raise of the outer rail in m (>= 0 for a "
                       "normal cant, left- or right-hand alike); the signed superelevation the wagon's input "
                       "takes follows from the sign of the radius")
        check.keys(seg, SEGMENT_KEYS, where)
        c = seg.get("cant")
        if isinstance(c, (int, float)) and not isinstance(c, bool) and c < 0:
            check.fail(f"{where}.cant", c, "the cant is the raise of the OUTER rail and is >= 0 in a scenario "
                                           "file, in a right-hand curve too: write the radius negative (or "
                                           "hand = 'right') and the cant positive (an adverse cant, the inner "
                                           "rail higher, needs flatwagon.track.TrackLayout in Python)")
        if "type" not in seg:
            check.fail(f"{where}.type", _MISSING, "missing; allowed 'tangent', 'transition', 'curve'")
        if "length" not in seg:
            check.fail(f"{where}.length", _MISSING, "missing (segment length in m)")
        segs.append(dict(seg))
    return segs


def _layout(segs, start, check: _Checker) -> TrackLayout:
    try:
        return TrackLayout(segs, start=start)
    except LayoutError as exc:
        if exc.index is None:
            check.fail("track.start", start, str(exc))
        key = f"track.segments[{exc.index}]" + (f".{exc.key}" if exc.key else "")
        value = exc.value if exc.key else _MISSING
        text = str(exc).split(": ", 1)[-1]
        check.fail(key, value, text)


def _irregularities(raw, check: _Checker, base: Path, length: float, span: tuple[float, float]):
    where = "track.irregularities"
    if not isinstance(raw, dict):
        check.fail(where, raw, "must be a table with spectrum = ... or file = ...")
    if ("spectrum" in raw) == ("file" in raw):
        check.fail(where, raw, "give exactly one of spectrum = '<name>' (generated from a PSD: "
                               f"{', '.join(SPECTRA)}) or file = '<measured track CSV>'")
    scale = check.number(raw, "scale", where, default=1.0, lo=0.0, hi=10.0, what="factor on every profile")
    run_in = check.number(raw, "run_in", where, default=0.0, lo=0.0, hi=1e4, what="m of fade-in")
    if "spectrum" in raw:
        check.keys(raw, PSD_KEYS, where)
        try:
            spectrum = get_spectrum(raw["spectrum"])
        except ValueError:
            check.fail(f"{where}.spectrum", raw["spectrum"], f"allowed {', '.join(SPECTRA)}")
        seed = raw.get("seed", 0)
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            check.fail(f"{where}.seed", seed, "must be an integer >= 0")
        band = raw.get("wavelengths", list(DEFAULT_WAVELENGTHS))
        if (not isinstance(band, list) or len(band) != 2
                or any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in band)
                or not 0.2 <= band[0] < band[1] <= 1000):
            check.fail(f"{where}.wavelengths", band, "must be [shortest, longest] in m with "
                                                     "0.2 <= shortest < longest <= 1000")
        irr = Irregularities(length, spectrum.name, seed=seed, wavelengths=tuple(band), scale=scale,
                             start=min(-60.0, span[0] - 10.0))
        info = {"spectrum": spectrum.name, "title": spectrum.title, "seed": seed,
                "wavelengths_m": [float(band[0]), float(band[1])], "scale": scale}
        key_for_limit = f"{where}.spectrum"
    else:
        check.keys(raw, FILE_KEYS, where)
        f = raw["file"]
        if not isinstance(f, str) or not f:
            check.fail(f"{where}.file", f, "must be the path of a measured-track CSV (relative to the scenario)")
        path = (base / f).resolve()
        try:
            irr = MeasuredIrregularities.from_csv(path)
        except MeasuredTrackError as exc:
            check.fail(f"{where}.file", f, str(exc))
        if scale != 1.0:
            irr.table = irr.table * scale
        lo, hi = irr.span
        if lo > span[0] or hi < span[1]:
            check.fail(f"{where}.file", f, f"the data cover s = {lo:g} ... {hi:g} m but the run needs "
                                           f"{span[0]:g} ... {span[1]:g} m (wheelsets included): shorten the "
                                           "run or extend the file")
        info = {"file": str(path), "s_range_m": [lo, hi], "rows": int(irr.data_s.size), "scale": scale}
        key_for_limit = f"{where}.scale" if scale != 1.0 else f"{where}.file"
    peak, where_s, column = irr.max_abs(*span)
    if peak > ETA_LIMIT:
        check.fail(key_for_limit, raw.get("spectrum", raw.get("file")),
                   f"the irregularity reaches {peak * 1e3:.1f} mm ({column} at s = {where_s:.1f} m), beyond the "
                   f"wagon's input limit ±{ETA_LIMIT * 1e3:g} mm: use a better track class, a narrower "
                   "band (wavelengths), a smaller scale or another seed")
    info["max_abs_mm"] = round(peak * 1e3, 3)
    info["run_in_m"] = run_in
    return irr, info


def wheelset_offsets(params: Parameters) -> np.ndarray:
    """Wheelset positions relative to the wagon centre (m), front first: ±ℓ ± ℓ₁."""
    l, l1 = params["wagon.half_base"], params["bogie.half_wheelbase"]
    return np.array([l + l1, l - l1, -l + l1, -l - l1])


def parse_scenario(data: dict, source: str = "<scenario>", base_dir: Path | str = ".",
                   path: Path | None = None) -> Scenario:
    """Validate a scenario given as the dict a TOML file parses into."""
    check = _Checker(source)
    check.keys(data, TOP_KEYS, "")
    for key in ("name", "description"):
        if key in data and not isinstance(data[key], str):
            check.fail(key, data[key], "must be a string")
    run = data.get("run", {})
    check.keys(run, RUN_KEYS, "run")
    overrides = _parameters(data.get("parameters", {}), check)
    speed_kmh = check.number(run, "speed_kmh", "run", lo=0.0, hi=216.0, lo_open=True, what="km/h")
    if speed_kmh is not None:
        if "speed" in overrides:
            check.fail("run.speed_kmh", speed_kmh, "the speed is also given as parameters.speed (m/s): give it once")
        overrides = {"speed": speed_kmh / 3.6, **overrides}
    try:
        params = Parameters(overrides)
    except ParameterError as exc:
        name = str(exc).split(" ", 1)[0]
        key = "run.speed_kmh" if name == "speed" and speed_kmh is not None else f"parameters.{name}"
        raise ScenarioParameterError(f"scenario {source}: {key}: {exc}", key, overrides.get(name)) from None
    speed = params["speed"]

    cs = check.number(run, "communication_step", "run", default=DEFAULTS["communication_step"], lo=0.0,
                      hi=0.1, lo_open=True, what="s")
    oi = check.number(run, "output_interval", "run", default=DEFAULTS["output_interval"], lo=0.0, hi=10.0,
                      lo_open=True, what="s")
    ratio = oi / cs
    if ratio < 1 - 1e-9 or abs(ratio - round(ratio)) > 1e-6 * ratio:
        check.fail("run.output_interval", oi, f"must be a whole multiple (>= 1) of run.communication_step = {cs:g} s")
    start = check.number(run, "start", "run", default=DEFAULTS["start"], lo=-1e5, hi=1e5, what="m")

    track = data.get("track")
    if track is None:
        check.fail("track", _MISSING, "missing: a [track] with [[track.segments]] is needed")
    check.keys(track, TRACK_KEYS, "track")
    layout_start = check.number(track, "start", "track", default=-50.0, lo=-1e5, hi=0.0, what="m, <= 0")
    if "segments" not in track:
        check.fail("track.segments", _MISSING, "missing: at least one [[track.segments]] table")
    layout = _layout(_segments(track["segments"], check), layout_start, check)

    if "distance" in run and "duration" in run:
        check.fail("run.duration", run["duration"], "give run.distance (m) or run.duration (s), not both")
    distance = check.number(run, "distance", "run", lo=0.0, hi=1e6, lo_open=True, what="m travelled")
    duration = check.number(run, "duration", "run", lo=0.0, hi=1e5, lo_open=True, what="s")
    if duration is None:
        if distance is None:
            distance = layout.length - start
            if not distance > 0:
                check.fail("run.start", start, f"the wagon starts at or beyond the end of the layout "
                                               f"({layout.length:g} m): give run.distance or run.duration")
        duration = distance / speed
    if duration / cs > MAX_STEPS:
        check.fail("run.duration", duration, f"{duration / cs:.3g} communication steps; at most {MAX_STEPS:g}")

    x_w = wheelset_offsets(params)
    span = (start + x_w.min() - 1.0, start + speed * duration + x_w.max() + 1.0)
    irr, irr_info = None, None
    if "irregularities" in track:
        irr, irr_info = _irregularities(track["irregularities"], check, Path(base_dir), span[1] + 10.0, span)
        lam_min = irr_info.get("wavelengths_m", [None])[0]
        if lam_min is not None and speed * cs > lam_min / 10:
            check.fail("run.communication_step", cs,
                       f"the inputs are held over {speed * cs:.3g} m per step, more than 1/10 of the shortest "
                       f"irregularity wavelength {lam_min:g} m: use a step <= {lam_min / 10 / speed:.2g} s")
    track_info = {"start_m": layout.start, "length_m": layout.length, "segments": layout.segments,
                  "irregularities": irr_info}
    assessment = data.get("assessment", {})
    check.keys(assessment, ASSESSMENT_KEYS, "assessment")
    allowable = check.number(assessment, "securing_allowable", "assessment", lo=0.0, hi=1e7, lo_open=True,
                             what="N, allowable force of one cargo securing element")
    settings = {} if allowable is None else {"securing_allowable": allowable}
    if "limits" in assessment:
        try:
            settings["limits"] = check_limits(assessment["limits"], "assessment.limits")
        except LimitsError as e:
            raise ScenarioError(f"scenario {source}: {e}", "assessment.limits", assessment["limits"]) from None
    return Scenario(name=str(data.get("name", Path(source).stem)), description=str(data.get("description", "")),
                    parameters=params, overrides=overrides, speed=speed, duration=float(duration), start=start,
                    communication_step=cs, output_interval=oi, layout=layout, irregularities=irr,
                    track=Track(layout, irr, run_in=run_in_window(irr_info, start, x_w)), wheelset_x=x_w,
                    path=path, track_info=track_info,
                    assessment=settings)


def run_in_window(irr_info: dict | None, start: float, wheelset_x, run_in: float | None = None):
    """(s0, length) of the irregularities' run-in (flatwagon.track.Track): it begins at the
    leading wheelset's position at t = 0; `run_in` (m) instead of the scenario's value."""
    length = (irr_info or {}).get("run_in_m", 0.0) if run_in is None else run_in
    return (start + float(np.max(wheelset_x)), length) if length > 0 else None


def steady_window(scenario, settle: float = 20.0, window=None):
    """Track positions [s0, s1] of the wagon centre over which every wheelset is on the last
    circular curve of the layout (after `settle` m), clipped to the run; None without a curve."""
    if window is not None:
        return float(window[0]), float(window[1])
    curve = None
    for seg in scenario.layout.segments:
        if seg["type"] == "curve":
            curve = (seg["s_start"], seg["s_end"])
    if curve is None:
        return None
    x = scenario.wheelset_x
    s0 = curve[0] - x.min() + settle
    s1 = min(curve[1] - x.max(), scenario.start + scenario.distance)
    return (s0, s1) if s1 > s0 else None


def read_toml(path: Path, what: str, error=None) -> dict:
    """The tables of a TOML file; `error` (default ScenarioError) names the file and the problem."""
    error = error or ScenarioError
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise error(f"{what} {path}: cannot read it ({exc.strerror or exc})") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise error(f"{what} {path}: not valid TOML: {exc}") from None


def load_scenario(path) -> Scenario:
    """Read and validate a scenario file (TOML); ScenarioError on any mistake."""
    path = Path(path)
    data = read_toml(path, "scenario")
    return parse_scenario(data, source=str(path), base_dir=path.parent, path=path.resolve())
