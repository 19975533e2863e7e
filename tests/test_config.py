"""Configs: presets, TOML round trip, and one clear error per kind of bad value (pure, no SUMO)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from iddqn_sumo.config import EgoConfig, EnvConfig, load_toml, merge, save_toml
from iddqn_sumo.errors import ConfigError


@pytest.mark.parametrize("name", ["paper", "fast", "tiny"])
def test_presets_round_trip_through_toml(name: str, tmp_path: Path) -> None:
    cfg = EnvConfig.preset(name)
    save_toml(cfg, tmp_path / "env.toml")
    assert load_toml(EnvConfig, tmp_path / "env.toml") == cfg


def test_paper_preset_has_the_papers_values() -> None:
    cfg = EnvConfig.paper()
    assert cfg.obs.shape == (12, 100, 256)
    assert (cfg.ego.speed_min_kmh, cfg.ego.speed_max_kmh) == (32.0, 40.0)
    assert cfg.ego.n_actions == 33 and cfg.ego.steer_step_deg == 2.0 and cfg.ego.sim_steer_max == 0.8
    assert (cfg.reward.delta, cfg.reward.beta, cfg.reward.xi, cfg.reward.crash) == (0.2, 0.2, 0.5, -1.0)
    assert cfg.reward.success_return == 1000.0 and cfg.reward.smooth_window == 4


def test_fast_sees_as_far_ahead_as_paper_with_fewer_pixels() -> None:
    paper, fast = EnvConfig.paper().obs, EnvConfig.fast().obs
    assert fast.lookahead_m == pytest.approx(paper.lookahead_m, rel=0.05)
    assert fast.height_px * fast.width_px < paper.height_px * paper.width_px / 3


def test_partial_toml_keeps_defaults(tmp_path: Path) -> None:
    p = tmp_path / "c.toml"
    p.write_text("max_episode_steps = 50\n[reward]\nxi = 0.25\n")
    cfg = load_toml(EnvConfig, p)
    assert cfg.max_episode_steps == 50 and cfg.reward.xi == 0.25 and cfg.reward.delta == 0.2


def test_merge_applies_nested_overrides() -> None:
    cfg = merge(EnvConfig.tiny(), {"traffic": {"n_vehicles": 3}})
    assert cfg.traffic.n_vehicles == 3 and cfg.obs == EnvConfig.tiny().obs


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("[reward\nxi = 1", "not valid TOML"),
        ("[reward]\nzeta = 1.0\n", "unknown config key 'reward.zeta'"),
        ("colour = 'red'\n", "unknown config key 'colour'"),
        ("[ego]\nspeed_min_kmh = 40.0\nspeed_max_kmh = 32.0\n", "speed range is inverted"),
        ("[ego]\nn_actions = 32\n", "odd number"),
        ("[ego]\nn_actions = 'many'\n", "expected an integer"),
        ("[traffic]\nn_vehicles = -1\n", "n_vehicles"),
        ("[obs]\nego_row = 500\n", "ego_row"),
    ],
)
def test_bad_config_files_give_one_line_errors(tmp_path: Path, text: str, needle: str) -> None:
    p = tmp_path / "bad.toml"
    p.write_text(text)
    with pytest.raises(ConfigError) as e:
        load_toml(EnvConfig, p)
    msg = str(e.value)
    assert needle in msg and "\n" not in msg and str(p) in msg


def test_missing_config_file() -> None:
    with pytest.raises(ConfigError, match="does not exist"):
        load_toml(EnvConfig, "/nonexistent/env.toml")


def test_inverted_speed_range_in_code() -> None:
    with pytest.raises(ConfigError, match="inverted"):
        EgoConfig(speed_min_kmh=40, speed_max_kmh=32)


def test_wrong_number_of_steering_actions() -> None:
    with pytest.raises(ConfigError, match="odd number"):
        EgoConfig(n_actions=34)
    with pytest.raises(ConfigError, match="deg step"):
        EgoConfig(n_actions=1001)


def test_configs_are_frozen() -> None:
    cfg = EnvConfig.fast()
    with pytest.raises(AttributeError):
        cfg.max_episode_steps = 3  # type: ignore[misc]
    assert replace(cfg, max_episode_steps=3).max_episode_steps == 3


def test_every_field_is_documented() -> None:
    """Each dataclass field of every config carries a docstring (checked on the source)."""
    import dataclasses
    import inspect

    import human_oracle.scripted as scripted
    import iddqn_sumo.config as c

    for module in (c, scripted):
        classes = [v for v in vars(module).values() if dataclasses.is_dataclass(v) and v.__module__ == module.__name__]
        assert classes
        for cls in classes:
            body = inspect.getsource(cls)
            for f in dataclasses.fields(cls):
                after = body.split(f"    {f.name}:", 1)[1].splitlines()[1].strip()
                assert after.startswith('"""'), f"{cls.__name__}.{f.name} has no docstring"
