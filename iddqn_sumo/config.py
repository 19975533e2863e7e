"""Typed, frozen configuration of the driving environment, with presets and TOML I/O.

Every component has its own frozen dataclass; each field carries a one-line docstring with its unit. Defaults are
the paper's values where the paper gives one (speed 32-40 km/h, 33 steering actions over +-32 deg mapped to
[-0.8, 0.8], reward delta = beta = 0.2, xi = 0.5, success at a return above 1000, 12-channel 100 x 256 raster).
Where the paper is silent we chose, and ``docs/paper-fidelity.md`` says what and why.

Presets:

* ``paper()`` - the paper's raster (4 stacked frames of 3 channels at 100 x 256 pixels);
* ``fast()``  - the CPU default: a 64 x 128 raster at 0.75 m/px, which sees the same 40 m ahead as ``paper()``
  with a quarter of the pixels (a Q-network update is ~2.5x cheaper on this machine, see the learner notes);
* ``tiny()``  - for tests: a 32 x 64 raster and fewer background vehicles.

``save_toml`` / ``load_toml`` round-trip any of these dataclasses. Loading rejects unknown keys, wrong types and
out-of-range values with a one-line :class:`~iddqn_sumo.errors.ConfigError`.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import tomli_w

from .errors import ConfigError
from .runfiles import atomic_write_bytes as atomic_write_bytes  # re-exported; their home is iddqn_sumo.runfiles
from .runfiles import atomic_write_text as atomic_write_text

T = TypeVar("T")


def check(cond: bool, msg: str) -> None:
    """Raise a one-line :class:`~iddqn_sumo.errors.ConfigError` with ``msg`` unless ``cond`` holds (validation of
    every config dataclass's ``__post_init__``)."""
    if not cond:
        raise ConfigError(msg)


_check = check
"""The old name, kept only so that branches written before the rename still import; use :func:`check`."""


@dataclass(frozen=True)
class EgoConfig:
    """The ego car: geometry, speed band and steering."""

    length_m: float = 4.5
    """Body length (m)."""
    width_m: float = 1.8
    """Body width (m)."""
    wheelbase_m: float = 2.7
    """Distance between front and rear axle (m)."""
    rear_axle_to_cg_m: float = 1.35
    """Distance from the rear axle to the centre of gravity, l_r of the kinematic bicycle model (m)."""
    speed_min_kmh: float = 32.0
    """Lowest speed the ego ever drives; there is no brake (km/h)."""
    speed_max_kmh: float = 40.0
    """Highest speed the ego ever drives (km/h)."""
    speed_time_constant_s: float = 1.5
    """Time constant of the cruise controller that moves the speed toward its steering-dependent target (s)."""
    n_actions: int = 33
    """Number of discrete steering actions, evenly spaced over [-max_steer_deg, +max_steer_deg]."""
    max_steer_deg: float = 32.0
    """Largest road-wheel steering angle of an action (deg)."""
    sim_steer_max: float = 0.8
    """Simulator steering value that the largest angle maps to; actions span [-sim_steer_max, sim_steer_max]."""
    steer_rate_deg_s: float = 160.0
    """Largest rate of change of the road-wheel angle; 0 means the wheel jumps to the commanded angle (deg/s)."""

    def __post_init__(self) -> None:
        check(self.length_m > 0 and self.width_m > 0, "ego.length_m and ego.width_m must be > 0")
        check(
            0 < self.rear_axle_to_cg_m < self.wheelbase_m,
            "ego.rear_axle_to_cg_m must lie strictly between 0 and ego.wheelbase_m",
        )
        check(
            0 < self.speed_min_kmh <= self.speed_max_kmh,
            f"speed range is inverted or empty: speed_min_kmh={self.speed_min_kmh} > "
            f"speed_max_kmh={self.speed_max_kmh}; set 0 < speed_min_kmh <= speed_max_kmh",
        )
        check(self.speed_time_constant_s > 0, "ego.speed_time_constant_s must be > 0")
        check(
            self.n_actions >= 3 and self.n_actions % 2 == 1,
            f"ego.n_actions={self.n_actions}: need an odd number >= 3 so that one action steers straight",
        )
        check(0 < self.max_steer_deg < 60, "ego.max_steer_deg must lie in (0, 60)")
        step = 2 * self.max_steer_deg / (self.n_actions - 1)
        check(
            step >= 0.25,
            f"ego.n_actions={self.n_actions} over +-{self.max_steer_deg} deg gives a {step:.3f} deg step; "
            "the paper uses 33 actions 2 deg apart",
        )
        check(self.sim_steer_max > 0, "ego.sim_steer_max must be > 0")
        check(self.steer_rate_deg_s >= 0, "ego.steer_rate_deg_s must be >= 0 (0 = instantaneous)")

    @property
    def steer_step_deg(self) -> float:
        """Angle between neighbouring actions (deg)."""
        return 2 * self.max_steer_deg / (self.n_actions - 1)


@dataclass(frozen=True)
class SimConfig:
    """The SUMO simulation."""

    step_length_s: float = 0.1
    """SUMO step and control period: one env step is one SUMO step (s)."""
    gui: bool = False
    """Run sumo-gui through traci instead of headless libsumo (needs a display)."""
    extra_args: tuple[str, ...] = ()
    """Extra SUMO command-line options, appended after the toolkit's own."""

    def __post_init__(self) -> None:
        check(0.01 <= self.step_length_s <= 1.0, "sim.step_length_s must lie in [0.01, 1.0] s")


@dataclass(frozen=True)
class TrafficConfig:
    """Background SUMO traffic."""

    n_vehicles: int = 20
    """Number of background vehicles kept in the network (topped up as vehicles arrive)."""
    min_spawn_distance_m: float = 40.0
    """No background vehicle is inserted closer than this to the ego (m)."""
    route_length_m: float = 1500.0
    """Length of each background vehicle's random route (m)."""
    parked_cars: bool = True
    """Place parked cars on parking lanes (lanes allowing only vClass custom1)."""
    parked_car_density_per_100m: float = 3.0
    """Parked cars per 100 m of parking lane, drawn per episode (1/100 m)."""

    def __post_init__(self) -> None:
        check(0 <= self.n_vehicles <= 500, "traffic.n_vehicles must lie in [0, 500]")
        check(self.min_spawn_distance_m >= 0, "traffic.min_spawn_distance_m must be >= 0")
        check(self.route_length_m > 0, "traffic.route_length_m must be > 0")
        check(
            0 <= self.parked_car_density_per_100m <= 15,
            "traffic.parked_car_density_per_100m must lie in [0, 15]",
        )


@dataclass(frozen=True)
class AnimalConfig:
    """Animals crossing the road ahead of the ego (Python-side obstacles, see the SUMO findings note)."""

    rate_scale: float = 1.0
    """Multiplier on the scenario's animal crossing rate; 0 switches animals off (1)."""
    ahead_min_m: float = 40.0
    """Nearest distance ahead of the ego, along its route, at which a crossing starts (m)."""
    ahead_max_m: float = 100.0
    """Farthest distance ahead of the ego, along its route, at which a crossing starts (m)."""
    speed_min_mps: float = 1.0
    """Slowest crossing speed (m/s)."""
    speed_max_mps: float = 2.5
    """Fastest crossing speed (m/s)."""
    max_active: int = 1
    """Most animals crossing at the same time; a new crossing starts only below this (1)."""
    length_m: float = 1.0
    """Body length of an animal, along its walking direction (m)."""
    width_m: float = 0.5
    """Body width of an animal (m)."""

    def __post_init__(self) -> None:
        check(self.rate_scale >= 0, "animals.rate_scale must be >= 0")
        check(self.max_active >= 1, "animals.max_active must be >= 1")
        check(0 <= self.ahead_min_m <= self.ahead_max_m, "animals: need 0 <= ahead_min_m <= ahead_max_m")
        check(0 < self.speed_min_mps <= self.speed_max_mps, "animals: need 0 < speed_min_mps <= speed_max_mps")
        check(self.length_m > 0 and self.width_m > 0, "animals.length_m and animals.width_m must be > 0")


@dataclass(frozen=True)
class LightConfig:
    """Light conditions, drawn per episode from the scenario's probabilities."""

    enabled: bool = True
    """Vary the light per episode; when false every episode is 'day'."""
    intensity: tuple[float, float, float] = (1.0, 0.7, 0.45)
    """Raster intensity scale for day, dusk and night (1)."""
    noise_std: tuple[float, float, float] = (0.0, 6.0, 14.0)
    """Standard deviation of the Gaussian sensor noise on the raster for day, dusk and night (grey levels)."""

    def __post_init__(self) -> None:
        check(len(self.intensity) == 3 and len(self.noise_std) == 3, "light: need 3 values (day, dusk, night)")
        check(all(0 < v <= 1 for v in self.intensity), "light.intensity values must lie in (0, 1]")
        check(all(v >= 0 for v in self.noise_std), "light.noise_std values must be >= 0")


@dataclass(frozen=True)
class ObsConfig:
    """The heading-up bird's-eye raster."""

    height_px: int = 100
    """Raster rows; the ego drives 'up' the image (px)."""
    width_px: int = 256
    """Raster columns (px)."""
    m_per_px: float = 0.5
    """Ground size of one pixel (m/px)."""
    ego_row: int = 85
    """Row of the ego's centre; the look-ahead is ego_row * m_per_px (px)."""
    frames: int = 4
    """Number of stacked frames, oldest first (1)."""
    render_px: int = 384
    """Side of the square colour view returned by render() (px)."""
    render_m_per_px: float = 0.25
    """Ground size of one pixel of the colour view (m/px)."""

    channels_per_frame: typing.ClassVar[int] = 3

    def __post_init__(self) -> None:
        check(8 <= self.height_px <= 1024 and 8 <= self.width_px <= 1024, "obs size must lie in [8, 1024] px")
        check(0 < self.m_per_px <= 5, "obs.m_per_px must lie in (0, 5]")
        check(0 <= self.ego_row < self.height_px, "obs.ego_row must lie in [0, height_px)")
        check(1 <= self.frames <= 16, "obs.frames must lie in [1, 16]")
        check(32 <= self.render_px <= 2048 and self.render_m_per_px > 0, "bad render size")

    @property
    def shape(self) -> tuple[int, int, int]:
        """(C, H, W) of the stacked observation image."""
        return (self.channels_per_frame * self.frames, self.height_px, self.width_px)

    @property
    def lookahead_m(self) -> float:
        """How far ahead of the ego centre the raster sees (m)."""
        return self.ego_row * self.m_per_px


@dataclass(frozen=True)
class RewardConfig:
    """The paper's reward: r_pos + r_sm, or r_cr on a crash."""

    delta: float = 0.2
    """Decay of the positional reward r_pos = min(exp(-delta (d^2 - beta)), 1) (1/m^2)."""
    beta: float = 0.2
    """Squared-distance threshold below which r_pos is 1 (m^2)."""
    xi: float = 0.5
    """Weight of the smoothness penalty r_sm = -xi * std(last steering values) (1)."""
    smooth_window: int = 4
    """Number of last executed steering values in the smoothness buffer (1)."""
    crash: float = -1.0
    """Reward of a crashing step (1)."""
    success_return: float = 1000.0
    """An episode succeeds (and terminates) once its return exceeds this (1)."""

    def __post_init__(self) -> None:
        check(self.delta > 0, "reward.delta must be > 0")
        check(self.beta >= 0, "reward.beta must be >= 0")
        check(self.xi >= 0, "reward.xi must be >= 0")
        check(self.smooth_window >= 1, "reward.smooth_window must be >= 1")
        check(self.success_return > 0, "reward.success_return must be > 0")


@dataclass(frozen=True)
class CrashConfig:
    """Crash detection (our own: SUMO's misses off-road and junction overlaps of moveToXY vehicles)."""

    offroad_tolerance_m: float = 0.0
    """How far a car corner may stand outside the drivable area before it counts as off-road (m)."""
    mask_m_per_px: float = 0.25
    """Resolution of the drivable-area mask used for the off-road test (m/px)."""

    def __post_init__(self) -> None:
        check(0 <= self.offroad_tolerance_m <= 2, "crash.offroad_tolerance_m must lie in [0, 2] m")
        check(0.05 <= self.mask_m_per_px <= 1, "crash.mask_m_per_px must lie in [0.05, 1] m/px")


@dataclass(frozen=True)
class EnvConfig:
    """Everything that defines one driving environment, apart from the scenario (road network) itself."""

    ego: EgoConfig = field(default_factory=EgoConfig)
    """The ego car."""
    sim: SimConfig = field(default_factory=SimConfig)
    """The SUMO simulation."""
    traffic: TrafficConfig = field(default_factory=TrafficConfig)
    """Background traffic and parked cars."""
    animals: AnimalConfig = field(default_factory=AnimalConfig)
    """Animals crossing."""
    light: LightConfig = field(default_factory=LightConfig)
    """Light conditions."""
    obs: ObsConfig = field(default_factory=ObsConfig)
    """Observation raster."""
    reward: RewardConfig = field(default_factory=RewardConfig)
    """Reward terms."""
    crash: CrashConfig = field(default_factory=CrashConfig)
    """Crash detection."""
    max_episode_steps: int = 2000
    """Steps after which an episode is truncated (1)."""
    route_length_m: float = 2500.0
    """Length of the ego's route drawn at each reset; long enough to reach the success return (m)."""

    def __post_init__(self) -> None:
        check(self.max_episode_steps >= 1, "max_episode_steps must be >= 1")
        check(self.route_length_m >= 50, "route_length_m must be >= 50 m")

    @classmethod
    def paper(cls) -> EnvConfig:
        """The paper's raster: 4 frames x 3 channels at 100 x 256 px."""
        return cls()

    @classmethod
    def fast(cls) -> EnvConfig:
        """CPU default: 64 x 128 px at 0.75 m/px (the same 40 m look-ahead with a quarter of the pixels)."""
        return cls(obs=ObsConfig(height_px=64, width_px=128, m_per_px=0.75, ego_row=54))

    @classmethod
    def tiny(cls) -> EnvConfig:
        """For tests: 32 x 64 px at 1.5 m/px and 5 background vehicles."""
        return cls(
            obs=ObsConfig(height_px=32, width_px=64, m_per_px=1.5, ego_row=27, render_px=128),
            traffic=TrafficConfig(n_vehicles=5),
        )

    @classmethod
    def preset(cls, name: str) -> EnvConfig:
        """The preset called ``name`` (paper, fast or tiny)."""
        presets = {"paper": cls.paper, "fast": cls.fast, "tiny": cls.tiny}
        if name not in presets:
            raise ConfigError(f"unknown preset {name!r}; choose one of {', '.join(presets)}")
        return presets[name]()


# --------------------------------------------------------------------------------------------------------------
# Generic dict / TOML conversion with validation


def to_dict(cfg: Any, omit_unused: bool = False) -> dict[str, Any]:
    """A plain, TOML-ready dict of a config dataclass (tuples become lists).

    With ``omit_unused`` (what :func:`save_toml` writes), a field whose metadata names ``methods`` (a section only
    some methods read) is left out unless the config's ``method`` is one of them, and a field marked
    ``omit_default`` (an option that is off by default, e.g. an imperfect human's) is left out at its default;
    loading a file without them keeps the defaults.
    """
    out: dict[str, Any] = {}
    for f in dataclasses.fields(cfg):
        v = getattr(cfg, f.name)
        if omit_unused and "methods" in f.metadata and getattr(cfg, "method", None) not in f.metadata["methods"]:
            continue
        if omit_unused and f.metadata.get("omit_default") and v == f.default:
            continue
        if dataclasses.is_dataclass(v):
            out[f.name] = to_dict(v, omit_unused)
        elif isinstance(v, tuple):
            out[f.name] = list(v)
        else:
            out[f.name] = v
    return out


def _coerce(value: Any, tp: Any, where: str) -> Any:
    origin = typing.get_origin(tp)
    if tp is bool:
        check(isinstance(value, bool), f"{where}: expected true/false, got {value!r}")
        return value
    if tp is int:
        check(
            isinstance(value, int) and not isinstance(value, bool),
            f"{where}: expected an integer, got {value!r}",
        )
        return value
    if tp is float:
        ok = isinstance(value, int | float) and not isinstance(value, bool)
        check(ok, f"{where}: expected a number, got {value!r}")
        check(math.isfinite(float(value)), f"{where}: expected a finite number, got {value!r}")
        return float(value)
    if tp is str:
        check(isinstance(value, str), f"{where}: expected a string, got {value!r}")
        return value
    if origin is tuple:
        args = typing.get_args(tp)
        check(isinstance(value, list | tuple), f"{where}: expected a list, got {value!r}")
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_coerce(v, args[0], f"{where}[{i}]") for i, v in enumerate(value))
        check(len(value) == len(args), f"{where}: expected {len(args)} values, got {len(value)}")
        return tuple(_coerce(v, a, f"{where}[{i}]") for i, (v, a) in enumerate(zip(value, args, strict=True)))
    if origin in (typing.Union, types.UnionType):
        errors = []
        for a in typing.get_args(tp):
            try:
                return _coerce(value, a, where)
            except ConfigError as e:
                errors.append(str(e))
        raise ConfigError(f"{where}: {value!r} matches none of {tp}")
    if dataclasses.is_dataclass(tp):
        check(isinstance(value, dict), f"{where}: expected a table, got {value!r}")
        return from_dict(tp, value, where)  # type: ignore[arg-type]
    raise ConfigError(f"{where}: unsupported field type {tp}")  # pragma: no cover - programming error


def from_dict(cls: type[T], data: dict[str, Any], where: str = "") -> T:
    """Build ``cls`` from a (possibly partial) dict; missing keys keep their defaults.

    Raises ConfigError naming the offending key for unknown keys, wrong types and out-of-range values.
    """
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    unknown = sorted(set(data) - set(fields))
    if unknown:
        prefix = f"{where}." if where else ""
        raise ConfigError(f"unknown config key '{prefix}{unknown[0]}'; known keys here: {', '.join(sorted(fields))}")
    kwargs = {}
    for name, value in data.items():
        key = f"{where}.{name}" if where else name
        kwargs[name] = _coerce(value, hints[name], key)
    try:
        return cls(**kwargs)
    except ConfigError as e:
        named = not where or str(e).startswith(where.rsplit(".", 1)[-1])  # the message names its section already
        raise ConfigError(f"{'' if named else where + ': '}{e}") from None


def deep_update(a: dict[str, Any], b: dict[str, Any]) -> dict[str, Any]:
    """A copy of nested dict ``a`` with ``b`` applied: tables merge key by key, other values replace."""
    out = dict(a)
    for k, v in b.items():
        out[k] = deep_update(a[k], v) if isinstance(v, dict) and isinstance(a.get(k), dict) else v
    return out


def merge(cfg: T, overrides: dict[str, Any], where: str = "") -> T:
    """``cfg`` with nested ``overrides`` applied (same validation as :func:`from_dict`; ``where`` names the
    overrides in errors)."""
    return from_dict(type(cfg), deep_update(to_dict(cfg), overrides), where)


def save_toml(cfg: Any, path: str | Path) -> None:
    """Save a config dataclass as TOML (atomically)."""
    atomic_write_text(Path(path), tomli_w.dumps(to_dict(cfg, omit_unused=True)))


def read_toml(path: str | Path, what: str = "config file") -> dict[str, Any]:
    """The tables of a TOML file; a missing or malformed file is a one-line ConfigError naming ``what`` it is."""
    path = Path(path)
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ConfigError(f"{what} {path} does not exist; check the path") from None
    except IsADirectoryError:
        raise ConfigError(f"{what} {path} is a folder; give the path of a TOML file") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        raise ConfigError(f"{what} {path} is not valid TOML ({e}); fix the syntax") from None


def with_saved_defaults(cls: type[Any], data: dict[str, Any]) -> dict[str, Any]:
    """``data`` (a saved config's tables) with every absent field marked ``saved_default`` set to that value.

    Such a field changed its default after files were written that left it out at the old one (``omit_default``),
    so its absence in a saved file means the old default, never the new one. Nested sections recurse."""
    out = dict(data)
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        tp = hints[f.name]
        if dataclasses.is_dataclass(tp) and isinstance(out.get(f.name, {}), dict):
            sub = with_saved_defaults(tp, out.get(f.name, {}))  # type: ignore[arg-type]
            if sub or f.name in out:
                out[f.name] = sub
        elif "saved_default" in f.metadata and f.name not in out:
            out[f.name] = f.metadata["saved_default"]
    return out


def load_saved(cls: type[T], path: str | Path, what: str = "saved config") -> T:
    """Load a config a run wrote (its ``config.toml``): as :func:`load_toml`, except that fields whose default has
    changed since (``saved_default`` metadata) keep the default they had when such a file left them out."""
    path = Path(path)
    data = with_saved_defaults(cls, read_toml(path, what))
    try:
        return from_dict(cls, data)
    except ConfigError as e:
        raise ConfigError(f"{what} {path}: {e}") from None


def load_toml(cls: type[T], path: str | Path) -> T:
    """Load a config dataclass from TOML; keys that are absent keep their defaults."""
    path = Path(path)
    data = read_toml(path)
    try:
        return from_dict(cls, data)
    except ConfigError as e:
        raise ConfigError(f"config file {path}: {e}") from None
