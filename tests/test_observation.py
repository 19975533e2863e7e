"""The heading-up raster: what is ahead appears ahead (sumolib only, no libsumo)."""

from __future__ import annotations

import math

import numpy as np

from iddqn_sumo.config import LightConfig, ObsConfig
from iddqn_sumo.observation import Rasterizer
from iddqn_sumo.scenario import load_scenario


def _ego_on_route(seed: int = 0) -> tuple[Rasterizer, np.ndarray, float, np.ndarray]:
    sc = load_scenario("residential")
    cfg = ObsConfig(height_px=100, width_px=128, m_per_px=0.5, ego_row=80)
    ras = Rasterizer(sc, cfg, LightConfig())
    route = sc.sample_route(np.random.default_rng(seed), 300)
    i = 40
    return ras, route.waypoints[i], route.heading(i), route.waypoints


def test_obstacle_placed_ahead_appears_ahead_in_the_image() -> None:
    ras, (x, y), yaw, wps = _ego_on_route()
    ahead = 15.0
    ox, oy = x + ahead * math.cos(yaw), y + ahead * math.sin(yaw)
    f = ras.frame(x, y, yaw, wps[:200], np.array([[ox, oy, yaw, 4.5, 1.8]]))
    rows, cols = np.nonzero(f[2])
    assert len(rows) > 0
    cfg = ras.cfg
    # 15 m ahead at 0.5 m/px is 30 rows above the ego, centred on the ego's column
    assert abs(rows.mean() - (cfg.ego_row - ahead / cfg.m_per_px)) < 1.5
    assert abs(cols.mean() - cfg.width_px / 2) < 1.5
    # a box to the left appears on the left of the image
    lx, ly = x - 5.0 * math.sin(yaw), y + 5.0 * math.cos(yaw)
    f = ras.frame(x, y, yaw, wps[:200], np.array([[lx, ly, yaw, 2.0, 1.0]]))
    rows, cols = np.nonzero(f[2])
    assert abs(cols.mean() - (cfg.width_px / 2 - 10)) < 1.5 and abs(rows.mean() - cfg.ego_row) < 1.5


def test_the_ego_stands_on_road_and_its_route_runs_up_the_image() -> None:
    ras, (x, y), yaw, wps = _ego_on_route(3)
    f = ras.frame(x, y, yaw, wps[:400], np.zeros((0, 5)))
    cfg = ras.cfg
    assert f[0, cfg.ego_row, cfg.width_px // 2] == 255  # drivable under the ego
    assert (f[1] == 255).sum() > 20  # the route is drawn
    route_rows = np.nonzero((f[1] == 255).any(axis=1))[0]
    assert route_rows.min() < cfg.ego_row - 20  # and it extends ahead
    assert (f[0] == 0).any()  # not all road


def test_light_scales_intensity_and_adds_noise() -> None:
    ras, (x, y), yaw, wps = _ego_on_route()
    rng = np.random.default_rng(0)
    ras.set_light(0, rng)
    day = ras.frame(x, y, yaw, wps[:200], np.zeros((0, 5)), rng)
    ras.set_light(2, rng)
    night = ras.frame(x, y, yaw, wps[:200], np.zeros((0, 5)), rng)
    assert night.dtype == np.uint8
    road = day[0] == 255
    assert road.sum() > 100
    assert 0.35 * 255 < night[0][road].mean() < 0.55 * 255  # intensity 0.45 at night
    assert len(np.unique(night[0][road])) > 10  # sensor noise


def test_a_clean_frame_and_its_noise_index_give_back_the_observed_frame() -> None:
    from iddqn_sumo.observation import apply_light

    ras, (x, y), yaw, wps = _ego_on_route()
    rng = np.random.default_rng(4)
    for light in (0, 1, 2):
        ras.set_light(light, rng)
        seen = ras.frame(x, y, yaw, wps[:200], np.zeros((0, 5)), rng)
        again = apply_light(ras.last_clean, light, ras.last_noise_index, ras.light_cfg)
        assert np.array_equal(seen, again)
        assert (ras.last_noise_index >= 0) == (light > 0)
