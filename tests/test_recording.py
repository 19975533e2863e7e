"""Human recordings: round trip, clear errors on corrupted or truncated files, and the recorded human's replay."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from human_oracle.recorded import FEATURE_NAMES, RecordedHuman, info_features
from human_oracle.recording import FIELDS, RecordingWriter, read_recording, truncate_recording
from iddqn_sumo.errors import IddqnSumoError, RecordingError

META = {"scenario": "residential", "seed": 7, "human": "keyboard", "device": "keyboard", "mode": "free",
        "control_hz": 10.0}  # fmt: skip


def make_info(rng: np.random.Generator) -> dict:
    route = np.column_stack([np.arange(1, 21) * 2.0, rng.normal(0, 1) * (np.arange(1, 21) * 2.0) ** 2 / 100])
    ob = np.zeros((16, 8), np.float32)
    if rng.random() < 0.5:
        ob[0] = [rng.uniform(3, 50), rng.uniform(-3, 3), 0, 0, 0, 4.5, 1.8, 2]
    return {"lateral_error_m": rng.normal(0, 0.5), "heading_error_rad": rng.normal(0, 0.1),
            "speed_kmh": rng.uniform(32, 40), "steer_deg": rng.uniform(-20, 20),
            "route_ahead": route.astype(np.float32), "obstacles": ob}  # fmt: skip


def write(tmp: Path, n: int = 60, chunk: int = 25, seed: int = 0) -> tuple[list[dict], np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    w = RecordingWriter(tmp, META, chunk_size=chunk)
    infos, actions, flags = [], rng.integers(0, 33, n), rng.random(n) < 0.7
    for i in range(n):
        inf = make_info(rng)
        infos.append(inf)
        w.add(episode=i // 20, step=i % 20, env_step=i, action=int(actions[i]), intervened=bool(flags[i]), info=inf)
    w.close()
    return infos, actions, flags


def test_round_trip(tmp_path: Path) -> None:
    infos, actions, flags = write(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["chunk_000000.npz", "chunk_000001.npz", "chunk_000002.npz",
                                                           "meta.json"]  # fmt: skip
    meta, data = read_recording(tmp_path)
    assert meta["seed"] == 7 and meta["format"] == "iddqn-sumo-human-recording" and "created" in meta
    assert set(data) == set(FIELDS)
    assert data["action"].tolist() == actions.tolist() and data["intervened"].tolist() == flags.tolist()
    assert data["env_step"].tolist() == list(range(60))
    for i in (0, 33, 59):
        assert data["lateral_error_m"][i] == pytest.approx(infos[i]["lateral_error_m"], rel=1e-6)
        np.testing.assert_array_equal(data["obstacles"][i], infos[i]["obstacles"])
        np.testing.assert_array_equal(data["route_ahead"][i], infos[i]["route_ahead"])
    # a resumed run drops rows decided at or after its checkpoint's env step
    assert truncate_recording(tmp_path, 30) == 30
    assert read_recording(tmp_path)[1]["env_step"].tolist() == list(range(30))


def test_corrupted_and_truncated_recordings_give_one_line_errors(tmp_path: Path) -> None:
    write(tmp_path)
    chunk = tmp_path / "chunk_000001.npz"
    raw = chunk.read_bytes()
    chunk.write_bytes(raw[: len(raw) // 2])  # truncated
    with pytest.raises(RecordingError, match="chunk_000001.npz is corrupted or truncated") as e:
        read_recording(tmp_path)
    assert "\n" not in str(e.value) and isinstance(e.value, IddqnSumoError)
    chunk.write_bytes(b"garbage" * 100)  # corrupted
    with pytest.raises(RecordingError, match="corrupted"):
        read_recording(tmp_path)
    np.savez(chunk, env_step=np.arange(3))  # foreign archive
    with pytest.raises(RecordingError, match="lacks"):
        read_recording(tmp_path)
    chunk.unlink()
    (tmp_path / "meta.json").write_text('{"format": "iddqn-sumo-human-rec')  # truncated metadata
    with pytest.raises(RecordingError, match="metadata .* is corrupted"):
        read_recording(tmp_path)
    (tmp_path / "meta.json").write_text(json.dumps({"format": "something-else"}))
    with pytest.raises(RecordingError, match="not an iddqn-sumo human recording"):
        read_recording(tmp_path)
    (tmp_path / "meta.json").unlink()
    with pytest.raises(RecordingError, match="no meta.json"):
        read_recording(tmp_path)


def test_empty_recording_and_shape_mismatch(tmp_path: Path) -> None:
    RecordingWriter(tmp_path, META)  # meta only
    with pytest.raises(RecordingError, match="has no steps"):
        read_recording(tmp_path)
    arrays = {k: np.zeros((2, *shape), t) for k, (t, shape) in FIELDS.items()}
    arrays["route_ahead"] = np.zeros((2, 5, 2), np.float32)
    np.savez(tmp_path / "chunk_000000.npz", **arrays)
    with pytest.raises(RecordingError, match="route_ahead has shape"):
        read_recording(tmp_path)


def test_recorded_human_reproduces_the_recorded_actions_on_the_recorded_states(tmp_path: Path) -> None:
    infos, actions, flags = write(tmp_path, n=200, chunk=64)
    human = RecordedHuman(tmp_path)
    assert [human.act({}, inf) for inf in infos] == actions.tolist()
    assert human.last_distance < 1e-5  # float32 storage of the float64 infos
    # the takeover flag too (the recording has steps where the person did not drive)
    assert [human.wants_control(inf) for inf in infos] == flags.tolist()


def test_recorded_human_on_new_states_uses_the_nearest_standardized_neighbour(tmp_path: Path) -> None:
    infos, actions, _ = write(tmp_path, n=100)
    human = RecordedHuman(tmp_path)
    z = (np.vstack([info_features(i) for i in infos]) - human.mean) / human.scale
    rng = np.random.default_rng(5)
    for _ in range(20):
        new = make_info(rng)  # a state that is not in the recording
        d = np.linalg.norm(z - (info_features(new) - human.mean) / human.scale, axis=1)  # brute force
        assert human.act({}, new) == actions[int(np.argmin(d))]
        assert human.last_distance == pytest.approx(float(d.min()))


def test_features_by_hand() -> None:
    inf = {"lateral_error_m": 0.5, "heading_error_rad": 0.1, "speed_kmh": 36.0, "steer_deg": -4.0,
           "route_ahead": np.column_stack([np.arange(1, 21) * 2.0, np.arange(1, 21) * 0.1]).astype(np.float32),
           "obstacles": np.zeros((16, 8), np.float32)}  # fmt: skip
    inf["obstacles"][0] = [-5, 0, 0, 0, 0, 4.5, 1.8, 1]  # behind: ignored
    inf["obstacles"][1] = [30, 6, 0, 0, 0, 4.5, 1.8, 2]  # outside the corridor: ignored
    inf["obstacles"][2] = [12, -1.5, 0, 0, 0, 4.5, 1.8, 2]  # the one
    f = info_features(inf)[0]
    assert len(f) == len(FEATURE_NAMES)
    np.testing.assert_allclose(f, [0.5, 0.1, 36.0, -4.0, 0.3, 0.6, 1.0, 2.0, 12.0, -1.5], rtol=1e-6)
    inf["obstacles"][:] = 0
    assert info_features(inf)[0][-2:].tolist() == [40.0, 0.0]
    assert np.isfinite(info_features(inf)).all()


def test_a_scripted_recording_does_not_decide_takeovers(tmp_path: Path) -> None:
    rng = np.random.default_rng(1)
    w = RecordingWriter(tmp_path, META)
    for i in range(10):
        w.add(episode=0, step=i, env_step=i, action=16, intervened=True, info=make_info(rng))
    w.close()
    assert RecordedHuman(tmp_path).wants_control(make_info(rng)) is None
