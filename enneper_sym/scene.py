"""Scenes: one experiment as a TOML file, validated completely before anything runs.

A scene names the sheet, its initial state, the effects it calls for, the solver, the
duration and the observables. Numbers are SI; strings carry units ("5 cm", "4 Hz",
"90 deg") and are converted by pint. Every refusal is a :class:`SceneError` naming the
file, the key and the reason.
"""

from __future__ import annotations

import math
import os
import re
import sys
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from . import drive_table, integrators
from .sheet import ParameterError, Sheet


class SceneError(ValueError):
    """A scene that cannot run: which file, which key, and why."""

    def __init__(self, source: str, key: str, reason: str):
        super().__init__(f"{source}: {key}: {reason}")
        self.source, self.key, self.reason = source, key, reason


@dataclass(frozen=True)
class Field:
    """One scene key: its kind, SI unit (for quantities), range and default."""

    kind: str  # "quantity", "int", "bool", "choice", "quantity_list"
    unit: str = ""
    default: Any = None
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False
    choices: tuple = ()
    required: bool = False


Q = Field
RTOL_MIN = 100 * sys.float_info.epsilon
# The integrators' methods and aliases ("symplectic" is yoshida4), and "auto" (see engine).
METHODS = ("auto", *integrators.METHODS, *integrators.ALIASES)

# The whole schema. Sections marked optional are effects: present means "called for".
SCHEMA: dict[str, dict[str, Field]] = {
    # Units only: defaults and ranges are the Sheet's own (enneper_sym.sheet).
    "sheet": {
        "c": Q("quantity", ""),
        "R": Q("quantity", "m"),
        "r_edge": Q("quantity", "m"),
        "thickness": Q("quantity", "m"),
        "density": Q("quantity", "kg/m^3"),
        "young": Q("quantity", "Pa"),
        "poisson": Q("quantity", ""),
        "viscosity": Q("quantity", "Pa*s"),
        "aging": Q("quantity", ""),
        "preferred_angle": Q("quantity", "rad"),
        "order": Q("int", ""),
        "inertia_aging": Q("quantity", "kg*m^2"),
    },
    "state": {
        "theta": Q("quantity", "rad", math.pi / 2),
        "omega": Q("quantity", "rad/s", 0.0),
    },
    "damping": {},
    "magnet": {
        "m1": Q("quantity", "A*m^2", required=True, low=0),
        "m2": Q("quantity", "A*m^2", required=True, low=0),
        "d": Q("quantity", "m", required=True, low=0, low_open=True),
        "f": Q("quantity", "Hz", required=True, low=0, low_open=True),
        "r_m": Q("quantity", "m", None, 0, None, low_open=True),
        "phi_m": Q("quantity", "rad", 0.0),
        "plane": Q("choice", default="vertical", choices=("vertical", "axial", "horizontal")),
        # The sheet magnet's moment: along the local normal, or the material radial tangent.
        "moment": Q("choice", default="normal", choices=("normal", "tangent")),
        # The torque from the generated kernel, or from a per-scene Fourier table in theta
        # whose measured error relative to max |Q| is below drive_tolerance (drive_table).
        "drive_model": Q("choice", default="exact", choices=("exact", "tabulated")),
        "drive_tolerance": Q("quantity", "", 1e-9, *drive_table.TOLERANCE_RANGE),
        # The magnets' bodies (Methods: a disk 1.5 cm x 1 mm on the sheet, the rotor 4 cm x
        # 2.5 cm): the dipoles are points, but the bodies bound how close d can be.
        "magnet_diameter": Q("quantity", "m", 0.015, 0, None, low_open=True),
        "magnet_thickness": Q("quantity", "m", 0.001, 0, None, low_open=True),
        "rotor_diameter": Q("quantity", "m", 0.04, 0, None, low_open=True),
        "rotor_thickness": Q("quantity", "m", 0.025, 0, None, low_open=True),
    },
    "shaking": {
        "amplitude": Q("quantity", "m", required=True, low=0),
        "f": Q("quantity", "Hz", required=True, low=0, low_open=True),
        "direction": Q("choice", default="vertical", choices=("vertical", "horizontal")),
    },
    "gravity": {
        "g": Q("quantity", "m/s^2", 9.80665, 0, None),
    },
    "solver": {
        "method": Q("choice", default="auto", choices=METHODS),
        # From 100 eps, as SciPy's solve_ivp: below it a step's rounding floors the error
        # and a smaller rtol only costs steps (1e-20 with atol 1e-30: 7 million evaluations
        # for what 1e-9 does in 3827).
        "rtol": Q("quantity", "", 1e-9, RTOL_MIN, 1, high_open=True),
        "atol": Q("quantity", "", 1e-12, 0, None, low_open=True),
        "dt": Q("quantity", "s", None, 0, None, low_open=True),
        "max_steps": Q("int", "", 10_000_000, 1, None),
    },
    "time": {
        "duration": Q("quantity", "s", required=True, low=0, low_open=True),
        "output_step": Q("quantity", "s", 1e-3, 0, None, low_open=True),
        "transient": Q("quantity", "s", 0.0, 0, None),
    },
    "observables": {
        "orientation": Q("bool", default=False),
        "camera_height": Q("quantity", "m", None, 0, None, low_open=True),
        "edge_points": Q("quantity_list", "rad", ()),
        "snapshots": Q("quantity_list", "s", ()),
        "energies": Q("bool", default=False),
    },
    "sweep": {
        "over": Q("str_list", default=()),
        # Also the locking ratio (then every point runs its whole duration); without it a
        # point stops once its regime is decided (the second crossing over the top after
        # the transient).
        "locking": Q("bool", default=False),
        # A driven point whose stroboscopic samples (theta mod 2 pi, omega, at whole drive
        # periods) repeat to this many rad (omega: times 2 pi f) at a lag of at most
        # SETTLE_LAGS periods, twice running, is on a periodic orbit: its crossings to come
        # follow from its last cycle and the label is decided there (sweep_kernel). 0: off.
        # Not with the locking ratio (every point runs to its end).
        "settle": Q("quantity", "rad", 0.0, 0, None),
    },
    # Normal modes of the discrete shell of the scene's sheet (`enneper-sym modes`).
    "modes": {
        "mesh": Q("int", "", 40, 2, None),  # resolution: the disk's rings, spacing r_edge/mesh
        "count": Q("int", "", 8, 1, None),  # at most MODES_MAX_COUNT
        "clamp_radius": Q("quantity", "m", 3e-3, 0, None, low_open=True),
    },
    # The discrete shell in time (model = "shell", `enneper-sym run`).
    "mesh": {
        "rings": Q("int", "", 10, 2, None),
        "clamp_radius": Q("quantity", "m", 3e-3, 0, None, low_open=True),
        "dt": Q("quantity", "s", 2e-3, 0, None, low_open=True),
    },
}
MODELS = ("pendulum", "shell")
SHELL_EFFECTS = ("damping", "magnet")  # what the shell model has
EFFECTS = ("damping", "magnet", "shaking", "gravity")
MODES_MAX_COUNT = 200
ALWAYS = ("sheet", "state", "solver", "time", "observables", "sweep", "modes", "mesh")
SCENE_DIR = "scenes"
# A scene's name names its output folder out/NAME: one plain path component.
_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9._-]{0,99}")
DEFAULT_SCENE = "paper-free-aged"


@dataclass
class Scene:
    """A validated scene: plain SI floats, one dict per section; absent effects are None."""

    source: str
    name: str
    description: str
    sheet: Sheet
    state: dict
    solver: dict
    time: dict
    observables: dict
    effects: dict = field(default_factory=dict)  # effect name -> parameters (called for only)
    sweep: dict = field(default_factory=dict)
    modes: dict = field(default_factory=dict)
    mesh: dict = field(default_factory=dict)
    model: str = "pendulum"


_UREG = None


def _units():
    global _UREG
    if _UREG is None:
        import pint

        try:  # the parsed unit definitions cached on disk: 0.04 s instead of 0.23 s a process
            _UREG = pint.UnitRegistry(cache_folder=":auto:")
        except Exception:  # noqa: BLE001 (no writable user cache, or a cache file another
            # process is writing or left truncated: pint's unpickling errors vary)
            _UREG = pint.UnitRegistry()
    return _UREG


# Operators a unit expression cannot end (or begin, but for a sign) with.
_OPERATORS = "*/^+-"


def _angle_power(quantity) -> int:
    """The power of angle in a quantity's units (pint treats angles as dimensionless, but
    keeps radian in its root units: rpm -> radian/second, deg -> radian)."""
    return int(dict(quantity.to_root_units().unit_items()).get("radian", 0))


def _read_quantity(text: str, where: str, source: str):
    """``text`` as a pint Quantity, or a refusal saying what is wrong with it."""
    import pint

    stripped = text.strip()
    depth = 0
    for char in stripped:
        depth += {"(": 1, ")": -1}.get(char, 0)
        if depth < 0:
            break
    if depth != 0:
        raise SceneError(source, where, f"cannot read {text!r} as a quantity: unbalanced "
                         "parentheses")
    if not stripped or stripped[-1] in _OPERATORS or stripped[0] in "*/^":
        raise SceneError(source, where, f"cannot read {text!r} as a quantity: "
                         + ("empty" if not stripped else "it begins or ends with an operator"))
    try:
        quantity = _units().Quantity(stripped)
    except pint.errors.PintError as err:
        raise SceneError(source, where, f"cannot read {text!r} as a quantity ({err})")
    except Exception as err:  # pint's parser lets tokenizer and arithmetic errors through
        raise SceneError(source, where, f"cannot read {text!r} as a quantity "
                         f"({type(err).__name__}: {err})".replace(" ()", ""))
    if not isinstance(quantity, pint.Quantity):
        quantity = _units().Quantity(quantity)
    return quantity


_SI: dict = {}  # (string, unit) -> its SI value, for the strings read so far


def to_si(value, unit: str, where: str, source: str) -> float:
    """A number (already SI) or a string with units, as an SI float in ``unit``.

    Angles are kept apart from pure numbers (pint does not): a frequency in Hz may be given
    as an angular velocity ("240 rpm" = 4 Hz, "2 pi rad/s" = 1 Hz), an angular velocity in
    rad/s as a frequency ("1 Hz" = 2 pi rad/s), an angle in rad as a pure number (radians);
    an angle where none belongs ("57 deg" for the aging) is refused.
    """
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise SceneError(source, where, f"expected a number or a string with units, "
                         f"got {type(value).__name__}")
    if isinstance(value, str) and (value, unit) in _SI:
        value = _SI[value, unit]  # read before: what a string means does not change
    elif isinstance(value, str):
        text = value
        quantity = _read_quantity(value, where, source)
        ureg = _units()
        target = ureg.Quantity(1, unit or "dimensionless")
        if quantity.dimensionality != target.dimensionality:
            raise SceneError(source, where, f"{value!r} is not in units of {unit or 'a pure number'}")
        turn = 2 * math.pi
        per_time = target.dimensionality == ureg.Quantity(1, "Hz").dimensionality
        try:
            given, wanted = _angle_power(quantity), _angle_power(target)
            magnitude = float(quantity.to(target.units).magnitude)
        except OverflowError:
            raise SceneError(source, where, f"{value!r} is too large") from None
        if given == wanted or (given == 0 and wanted == 1 and not per_time):
            value = magnitude  # same kind, or a pure number for an angle: radians
        elif per_time and (given, wanted) == (1, 0):
            value = magnitude / turn  # an angular velocity for a frequency
        elif per_time and (given, wanted) == (0, 1):
            value = magnitude * turn  # a frequency for an angular velocity
        else:
            kind = "an angle" if given else "not an angle"
            raise SceneError(source, where, f"{value!r} is {kind}: {where} takes "
                             f"{unit or 'a pure number'}")
        if len(_SI) < 4096:
            _SI[text, unit] = value
    try:
        value = float(value)
    except OverflowError:
        raise SceneError(source, where, f"an integer of {len(str(abs(value)))} digits is too "
                         "large for a float") from None
    if not math.isfinite(value):
        raise SceneError(source, where, "must be finite")
    return value


def _check_range(f: Field, value: float, where: str, source: str):
    if f.low is not None and (value < f.low or (f.low_open and value == f.low)):
        raise SceneError(source, where, f"{value:g} is out of range: must be "
                         f"{'>' if f.low_open else '>='} {f.low:g}")
    if f.high is not None and (value > f.high or (f.high_open and value == f.high)):
        raise SceneError(source, where, f"{value:g} is out of range: must be "
                         f"{'<' if f.high_open else '<='} {f.high:g}")


def _value(f: Field, raw, where: str, source: str):
    if f.kind == "quantity":
        value = to_si(raw, f.unit, where, source)
        _check_range(f, value, where, source)
        return value
    if f.kind == "int":
        if isinstance(raw, bool) or not isinstance(raw, int):
            raise SceneError(source, where, f"expected an integer, got {raw!r}")
        if abs(raw) >= 2**63:
            raise SceneError(source, where, f"{raw} does not fit a 64-bit integer")
        if f.choices and raw not in f.choices:
            raise SceneError(source, where, f"{raw} is not one of {', '.join(map(str, f.choices))}")
        _check_range(f, raw, where, source)
        return raw
    if f.kind == "bool":
        if not isinstance(raw, bool):
            raise SceneError(source, where, f"expected true or false, got {raw!r}")
        return raw
    if f.kind == "choice":
        if raw not in f.choices:
            raise SceneError(source, where, f"{raw!r} is not one of {', '.join(f.choices)}")
        return raw
    if f.kind in ("quantity_list", "str_list"):
        if not isinstance(raw, list):
            raise SceneError(source, where, f"expected a list, got {raw!r}")
        if f.kind == "str_list":
            if not all(isinstance(v, str) for v in raw):
                raise SceneError(source, where, "expected a list of strings")
            return tuple(raw)
        return tuple(to_si(v, f.unit, f"{where}[{i}]", source) for i, v in enumerate(raw))
    raise AssertionError(f.kind)


def _section(name: str, raw, source: str, label: str | None = None) -> dict:
    schema, label = SCHEMA[name], label or name
    if not isinstance(raw, dict):
        raise SceneError(source, label, "expected a table")
    unknown = sorted(set(raw) - set(schema))
    if unknown:
        raise SceneError(source, f"{label}.{unknown[0]}",
                         f"unknown key (known: {', '.join(schema) or 'none'})")
    out = {}
    for key, f in schema.items():
        where = f"{label}.{key}"
        if key in raw:
            out[key] = _value(f, raw[key], where, source)
        elif f.required:
            raise SceneError(source, where, "required key is missing")
        else:
            out[key] = f.default
    return out


def parse_override(text: str, source: str = "--set") -> tuple[list[str], Any]:
    """``section.key=value`` with a TOML value; a bare word like 5 cm is taken as a string."""
    if "=" not in text:
        raise SceneError(source, text, "expected KEY=VALUE")
    key, raw = (s.strip() for s in text.split("=", 1))
    try:
        value = tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw
    path = key.split(".")
    if not all(path):
        raise SceneError(source, key, "expected section.key")
    return path, value


def apply_overrides(raw: dict, overrides, source="--set") -> dict:
    raw = _deep_copy(raw)
    if isinstance(overrides, str):  # one override, not its characters
        overrides = [overrides]
    for text in overrides:
        path, value = parse_override(text, source)
        node = raw
        for part in path[:-1]:
            if part in EFFECTS and part not in node:
                node[part] = {}
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                raise SceneError(source, ".".join(path), f"{part} is not a table")
        node[path[-1]] = value
    return raw


def _deep_copy(raw):
    return {k: _deep_copy(v) if isinstance(v, dict) else v for k, v in raw.items()}


def _looks_like_a_path(text: str) -> bool:
    return text.endswith(".toml") or any(sep in text for sep in ("/", os.sep)) \
        or text.startswith(("~", "."))


def _decode(data: bytes, source: str) -> str:
    """TOML is UTF-8 (tomllib reads bytes as such): anything else is refused with where."""
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        line = data[:err.start].count(b"\n") + 1
        raise SceneError(source, "(file)", f"not UTF-8 text, as TOML must be: byte "
                         f"{data[err.start]:#04x} on line {line} ({err.reason})") from None


def locate(name_or_path: str | None) -> tuple[str, str]:
    """(source label, TOML text) of a shipped scene name or a path.

    A path is what looks like one (ends in .toml, has a folder separator, starts with . or
    ~); anything else is a shipped scene's name, so a folder or file in the working
    directory named like a shipped scene does not shadow it (the label says so).
    """
    name_or_path = name_or_path or DEFAULT_SCENE
    if _looks_like_a_path(name_or_path):
        path = Path(name_or_path).expanduser()
        try:
            data = path.read_bytes()
        except OSError as err:
            raise SceneError(str(path), "(file)", f"cannot read: {err.strerror or err}")
        return str(path), _decode(data, str(path))
    shipped = resources.files("enneper_sym") / SCENE_DIR / f"{name_or_path}.toml"
    local = Path(name_or_path)
    if not shipped.is_file():
        hint = (f"; ./{name_or_path} exists: give a path (./{name_or_path}) to read it"
                if local.exists() else "")
        raise SceneError(name_or_path, "(scene)", "no such file and no shipped scene of that "
                         f"name (shipped: {', '.join(shipped_scenes())}){hint}")
    label = f"{name_or_path} (shipped)"
    if local.exists():
        label = f"{name_or_path} (shipped; not ./{name_or_path}: give a path to read that)"
    return label, _decode(shipped.read_bytes(), label)


def shipped_scenes() -> list[str]:
    folder = resources.files("enneper_sym") / SCENE_DIR
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))


def load(name_or_path: str | None = None, overrides=()) -> Scene:
    source, text = locate(name_or_path)
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise SceneError(source, "(syntax)", str(err))
    return validate(apply_overrides(raw, overrides), source)


def validate(raw: dict, source: str) -> Scene:
    known = {"name", "description", "model", "effects", *ALWAYS}
    unknown = sorted(set(raw) - known)
    if unknown:
        raise SceneError(source, unknown[0], f"unknown section (known: {', '.join(sorted(known))})")
    effects_raw = raw.get("effects", {})
    if not isinstance(effects_raw, dict):
        raise SceneError(source, "effects", "expected a table")
    unknown = sorted(set(effects_raw) - set(EFFECTS))
    if unknown:
        raise SceneError(source, f"effects.{unknown[0]}",
                         f"unknown effect (known: {', '.join(EFFECTS)})")
    sections = {name: _section(name, raw.get(name, {}), source) for name in ALWAYS}
    given = {k: v for k, v in sections["sheet"].items() if v is not None}
    try:
        sections["sheet"] = Sheet(**given)
    except ParameterError as err:
        raise SceneError(source, f"sheet.{err.parameter}", err.reason) from None
    effects = {}
    for name in EFFECTS:
        value = effects_raw.get(name, False)
        if value is False:
            continue  # not called for
        if not (value is True or isinstance(value, dict)):
            raise SceneError(source, f"effects.{name}", "expected true, false or a table")
        effects[name] = _section(name, {} if value is True else value, source,
                                 f"effects.{name}")
    for key in ("name", "description"):
        if key in raw and not isinstance(raw[key], str):
            raise SceneError(source, key, "expected a string")
    name = raw.get("name", Path(source.split(" (shipped")[0]).stem)
    if not _NAME.fullmatch(name):
        raise SceneError(source, "name", f"{name!r} is not a folder name for the output "
                         "(out/NAME): letters, digits, '.', '_', '-', not starting with '.' "
                         "or '-', at most 100 characters")
    model = raw.get("model", "pendulum")
    if model not in MODELS:
        raise SceneError(source, "model", f"{model!r} is not a model (known: "
                         f"{', '.join(MODELS)})")
    scene = Scene(source=source, name=name, description=raw.get("description", ""),
                  effects=effects, model=model, **sections)
    _consistency(scene)
    return scene


def _magnets_apart(magnet: dict, src: str):
    """The dipoles are points, the magnets are not: refuse a distance d (horizontal, from
    the sheet magnet's rest position to the rotor's centre) at which their bodies can touch.
    Each turning disk of diameter D and thickness h stays within its half-diagonal
    sqrt(D^2 + h^2)/2 of its centre, so the bodies cannot meet for d >= the sum of the two."""
    reach = [math.hypot(magnet[f"{body}_diameter"], magnet[f"{body}_thickness"]) / 2
             for body in ("rotor", "magnet")]
    d_min = sum(reach)
    if magnet["d"] < d_min:
        raise SceneError(src, "effects.magnet.d", f"{magnet['d']:g} m: the magnets' bodies "
                         f"can touch: the rotor ({100 * magnet['rotor_diameter']:g} cm x "
                         f"{100 * magnet['rotor_thickness']:g} cm) reaches "
                         f"{100 * reach[0]:.3g} cm from its centre as it turns, the sheet "
                         f"magnet ({100 * magnet['magnet_diameter']:g} cm x "
                         f"{100 * magnet['magnet_thickness']:g} cm) {100 * reach[1]:.3g} cm: "
                         f"d must be >= {100 * d_min:.3g} cm (sizes: effects.magnet."
                         "rotor_diameter, rotor_thickness, magnet_diameter, magnet_thickness)")


def _consistency(s: Scene):
    """Physically or numerically inconsistent combinations, refused with the reason."""
    sheet, src = s.sheet, s.source
    if sheet.order == 1 and sheet.r_edge >= math.sqrt(3) * sheet.R:
        raise SceneError(src, "sheet.r_edge", f"{sheet.r_edge:g} m reaches sqrt(3) R = "
                         f"{math.sqrt(3) * sheet.R:g} m, where Enneper's surface "
                         "intersects itself: no such plate")
    if sheet.thickness >= 0.1 * sheet.R:
        raise SceneError(src, "sheet.thickness", "the Kirchhoff–Love reduction needs a thin "
                         f"sheet: thickness must be < R/10 = {0.1 * sheet.R:g} m")
    magnet = s.effects.get("magnet")
    if magnet is not None:
        if magnet["r_m"] is None:
            magnet["r_m"] = sheet.r_edge
        if magnet["r_m"] > sheet.r_edge:
            raise SceneError(src, "effects.magnet.r_m", f"{magnet['r_m']:g} m lies beyond the "
                             f"plate's edge r_edge = {sheet.r_edge:g} m")
        _magnets_apart(magnet, src)
    method = s.solver["method"]
    name = method if method == "auto" else integrators.canonical(method)
    if name in integrators.SYMPLECTIC:
        driven = [e for e in ("damping", "magnet") if e in s.effects]
        if driven:
            raise SceneError(src, "solver.method", "the symplectic integrator needs a "
                             f"conservative scene, but it calls for {', '.join(driven)}")
    if name in integrators.FIXED and s.solver["dt"] is None:
        raise SceneError(src, "solver.dt", f"{method} is fixed-step: give a step dt")
    dt, duration = s.solver["dt"], s.time["duration"]
    if dt is not None:
        if dt < 1e-12 * duration:
            raise SceneError(src, "solver.dt", f"{dt:g} s is below the resolution of the "
                             f"time t <= {duration:g} s (t + dt rounds to t beyond 1e12 steps)")
        steps = math.ceil(duration / dt)
        if name in integrators.FIXED and steps > s.solver["max_steps"]:
            raise SceneError(src, "solver.dt", f"{dt:g} s cuts the {duration:g} s run into "
                             f"{steps:.3g} steps, more than solver.max_steps = "
                             f"{s.solver['max_steps']}")
    if s.time["output_step"] > s.time["duration"]:
        raise SceneError(src, "time.output_step", "longer than time.duration")
    if s.time["transient"] >= s.time["duration"]:
        raise SceneError(src, "time.transient", "must be shorter than time.duration")
    modes = s.modes
    if modes["clamp_radius"] >= sheet.r_edge / 2:
        raise SceneError(src, "modes.clamp_radius", f"{modes['clamp_radius']:g} m: the clamp "
                         f"must be smaller than half the plate, r_edge/2 = {sheet.r_edge / 2:g} m")
    if modes["count"] > MODES_MAX_COUNT:
        raise SceneError(src, "modes.count", f"{modes['count']} modes: shift-invert Lanczos "
                         f"keeps 2 count + 1 vectors of all the free dofs and its work grows as "
                         f"count^2; at most {MODES_MAX_COUNT} (the lowest modes are what it is "
                         "for)")
    if s.model == "shell":
        _shell_consistency(s)
    if s.observables["orientation"] and s.observables["camera_height"] is None:
        raise SceneError(src, "observables.camera_height", "the orientation angle needs the "
                         "camera's height: seen orthographically the silhouette's second "
                         "moments are isotropic (ledger observables.orthographic_isotropic)")


def _shell_consistency(s: Scene):
    """What the shell model cannot do yet, refused by name."""
    src = s.source
    for name in s.effects:
        if name not in SHELL_EFFECTS:
            raise SceneError(src, f"effects.{name}", "model = 'shell' has no such effect "
                             f"(it has {', '.join(SHELL_EFFECTS)})")
    magnet = s.effects.get("magnet")
    if magnet is not None and magnet["moment"] != "normal":
        raise SceneError(src, "effects.magnet.moment", "model = 'shell' carries the moment "
                         "along the local normal only")
    if s.mesh["clamp_radius"] >= s.sheet.r_edge / 2:
        raise SceneError(src, "mesh.clamp_radius", f"{s.mesh['clamp_radius']:g} m: the "
                         f"clamp must be smaller than half the plate, r_edge/2 = "
                         f"{s.sheet.r_edge / 2:g} m")
    if s.mesh["dt"] > s.time["duration"]:
        raise SceneError(src, "mesh.dt", "longer than time.duration")
