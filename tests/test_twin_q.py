"""The fused twin critics against separate networks, old checkpoints, bf16, torch.compile and the device setting."""

from __future__ import annotations

import copy
import io
import zipfile
from pathlib import Path

import numpy as np
import pytest
import torch

from iddqn_sumo.agents import IDDQNAgent, IDDQNConfig
from iddqn_sumo.device import resolve_device
from iddqn_sumo.errors import ConfigError
from iddqn_sumo.losses import clipped_double_q_target, iddqn_loss
from iddqn_sumo.networks import DuelingQNetwork, NetworkConfig, TwinDuelingQ
from iddqn_sumo.replay import Batch
from iddqn_sumo.rundir import load_checkpoint

SHAPE = (12, 16, 32)
SMALL = NetworkConfig(channels=(4, 8, 8), dense=32, stream=16)


def _batch(n: int = 8, seed: int = 0) -> Batch:
    rng = np.random.default_rng(seed)
    return Batch(
        **{
            "index": np.arange(n),
            "weight": rng.uniform(0.5, 1.0, n).astype(np.float32),
            "image": rng.integers(0, 256, (n, *SHAPE), dtype=np.uint8),
            "next_image": rng.integers(0, 256, (n, *SHAPE), dtype=np.uint8),
            "sensors": rng.normal(size=(n, 6)).astype(np.float32),
            "next_sensors": rng.normal(size=(n, 6)).astype(np.float32),
            "a_agent": rng.integers(0, 5, n),
            "a_human": np.where(np.arange(n) % 2 == 0, rng.integers(0, 5, n), -1),
            "intervened": np.arange(n) % 2 == 0,
            "reward": rng.random(n).astype(np.float32),
            "terminated": np.arange(n) == n - 1,
            "truncated": np.zeros(n, bool),
        }
    )


def _tensors(b: Batch) -> dict[str, torch.Tensor]:
    return {k: torch.as_tensor(v) for k, v in b.arrays().items() if k != "index"}


def _separate(seed: int = 0) -> tuple[DuelingQNetwork, DuelingQNetwork]:
    torch.manual_seed(seed)
    return DuelingQNetwork(SHAPE, 6, 5, SMALL), DuelingQNetwork(SHAPE, 6, 5, SMALL)


def test_a_fresh_twin_is_two_fresh_networks_and_gives_their_q_values() -> None:
    q1, q2 = _separate()
    torch.manual_seed(0)
    twin = TwinDuelingQ(SHAPE, 6, 5, SMALL)
    b = _batch()
    img, sen = torch.as_tensor(b.image), torch.as_tensor(b.sensors)
    q = twin(img, sen)
    assert q.shape == (2, 8, 5)
    torch.testing.assert_close(q[0], q1(img, sen), rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(q[1], q2(img, sen), rtol=1e-5, atol=1e-6)
    for m, net in enumerate((q1, q2)):  # same initialisation, and the checkpoint format round-trips exactly
        sd = twin.member_state_dict(m)
        assert sd.keys() == net.state_dict().keys()
        assert all(torch.equal(sd[k], v) for k, v in net.state_dict().items())


def test_member_subsets_and_joined_weights_evaluate_those_members() -> None:
    torch.manual_seed(1)
    online, target = TwinDuelingQ(SHAPE, 6, 5, SMALL), TwinDuelingQ(SHAPE, 6, 5, SMALL)
    b = _batch()
    img, sen = torch.as_tensor(b.image), torch.as_tensor(b.sensors)
    q3 = online.apply_weights(TwinDuelingQ.join(online.params(0, 1), target.params()), img, sen)
    torch.testing.assert_close(q3[0], online(img, sen)[0], rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(q3[1:], target(img, sen), rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(online.apply_weights(online.params(1, 2), img, sen)[0], online(img, sen)[1])


def test_gradients_of_the_fused_pair_equal_those_of_separate_networks() -> None:
    q1, q2 = _separate(2)
    twin = TwinDuelingQ(SHAPE, 6, 5, SMALL)
    for m, net in enumerate((q1, q2)):
        twin.load_member_state_dict(m, net.state_dict())
    b = _batch()
    img, sen = torch.as_tensor(b.image), torch.as_tensor(b.sensors)
    pick = torch.as_tensor(b.a_agent)
    q = twin(img, sen)
    (q[0].gather(1, pick[:, None]).pow(2).sum() + 0.5 * q[1].sum()).backward()
    (q1(img, sen).gather(1, pick[:, None]).pow(2).sum() + 0.5 * q2(img, sen).sum()).backward()
    for m, net in enumerate((q1, q2)):
        grads = {k: p.grad for k, p in net.named_parameters()}
        grads["sensor_scale"] = net.sensor_scale
        ref = TwinDuelingQ(SHAPE, 6, 5, SMALL, members=1)
        ref.load_member_state_dict(0, grads)  # the separate network's gradients in the twin's layout
        for name, p in twin.weights.items():
            got = twin.params(m, m + 1)[name] if p.grad is None else _member(twin, p.grad, name, m)
            torch.testing.assert_close(got, ref.weights[name].detach(), rtol=1e-4, atol=1e-6)


def _member(twin: TwinDuelingQ, grad: torch.Tensor, name: str, m: int) -> torch.Tensor:
    if name.startswith("conv"):
        c = grad.shape[0] // twin.members
        return grad[m * c : (m + 1) * c]
    return grad[m : m + 1]


def _reference_update(q1: DuelingQNetwork, q2: DuelingQNetwork, t1: DuelingQNetwork, t2: DuelingQNetwork,
                      b: Batch, lam: float) -> tuple[torch.Tensor, torch.Tensor]:  # fmt: skip
    """v0.1's update with four separate networks (loss and |TD|, gradients left in the networks)."""
    t = _tensors(b)
    a1, a2 = q1(t["image"], t["sensors"]), q2(t["image"], t["sensors"])
    with torch.no_grad():
        nxt = (t["next_image"], t["next_sensors"])
        target = clipped_double_q_target(t["reward"], t["terminated"].float(), q1(*nxt), t1(*nxt), t2(*nxt), 0.99)
    loss, td = iddqn_loss(a1, a2, target, t["a_agent"], t["a_human"], t["intervened"], lam, t["weight"])
    loss.backward()
    return loss.detach(), td


def test_the_agents_update_equals_the_separate_network_update() -> None:
    torch.manual_seed(3)
    agent = IDDQNAgent(SHAPE, 6, 5, IDDQNConfig(network=SMALL, channels_last=False, grad_clip=0.0))
    nets = [DuelingQNetwork(SHAPE, 6, 5, SMALL) for _ in range(4)]
    for net, (twin, m) in zip(nets, ((agent.online, 0), (agent.online, 1), (agent.target, 0), (agent.target, 1)),
                              strict=True):  # fmt: skip
        net.load_state_dict(twin.member_state_dict(m))
    b = _batch(seed=4)
    ref_loss, ref_td = _reference_update(*nets, b, 0.4)
    loss, td, _ = agent._loss_fn(_tensors(b), torch.tensor(0.4))
    loss.backward()
    torch.testing.assert_close(loss.detach(), ref_loss, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(td, ref_td, rtol=1e-5, atol=1e-6)
    grad_q1 = {k: p.grad for k, p in nets[0].named_parameters()}
    fused = agent.online.weights["dense_b"].grad
    torch.testing.assert_close(fused[0], grad_q1["dense.0.bias"], rtol=1e-4, atol=1e-7)
    torch.testing.assert_close(fused[1], nets[1].dense[0].bias.grad, rtol=1e-4, atol=1e-7)


def _v01_checkpoint(seed: int = 5) -> dict[str, object]:
    """A checkpoint as v0.1 wrote it: four separate networks, Adam over [*q1.parameters(), *q2.parameters()]."""
    q1, q2 = _separate(seed)
    opt = torch.optim.Adam([*q1.parameters(), *q2.parameters()], lr=2.5e-4)
    b = _batch(seed=seed)
    img, sen = torch.as_tensor(b.image), torch.as_tensor(b.sensors)
    (q1(img, sen).pow(2).mean() + q2(img, sen).pow(2).mean()).backward()
    opt.step()
    state = {"q1": q1.state_dict(), "q2": q2.state_dict(), "q1_target": copy.deepcopy(q1).state_dict(),
             "q2_target": copy.deepcopy(q2).state_dict(), "optimizer": opt.state_dict(), "updates": 1}  # fmt: skip
    buf = io.BytesIO()
    torch.save(state, buf)
    buf.seek(0)
    return torch.load(buf, weights_only=True)


def test_a_v01_checkpoint_loads_weights_and_adam_moments() -> None:
    state = _v01_checkpoint()
    agent = IDDQNAgent(SHAPE, 6, 5, IDDQNConfig(network=SMALL))
    agent.load_state_dict(state)
    for m, name in enumerate(("q1", "q2")):
        sd = agent.online.member_state_dict(m)
        assert all(torch.equal(sd[k], v) for k, v in state[name].items())  # type: ignore[union-attr]
    # Adam's moments of q2's dense weight (tensor 16 + 6 of the old layout) sit in member 1 of dense_img
    old = state["optimizer"]["state"]  # type: ignore[index]
    j = list(agent.online.weights).index("dense_img")
    moment = agent.optimizer.state_dict()["state"][j]["exp_avg"]
    n_flat = agent.online.n_flat
    torch.testing.assert_close(moment[1], old[16 + 6]["exp_avg"].t()[:n_flat])  # 16 tensors per network
    agent.update(_batch(), 0.5)  # and learning goes on from it
    assert agent.updates == 2


def test_a_checkpoint_of_another_network_size_is_one_telling_line() -> None:
    state = _v01_checkpoint()
    agent = IDDQNAgent(SHAPE, 6, 5, IDDQNConfig(network=NetworkConfig(channels=(4, 8, 16), dense=32, stream=16)))
    with pytest.raises(RuntimeError, match=r"^size mismatch for conv2_[wb]: checkpoint \(8"):
        agent.load_state_dict(state)


def test_bf16_loss_is_within_two_percent_of_float32() -> None:
    b = _batch(n=16, seed=6)
    losses = []
    for bf16 in (False, True):
        torch.manual_seed(7)
        agent = IDDQNAgent(SHAPE, 6, 5, IDDQNConfig(network=SMALL, bf16=bf16))
        loss, _, _ = agent._loss_fn(_tensors(b), torch.tensor(0.5))
        losses.append(float(loss.detach()))
    assert losses[1] == pytest.approx(losses[0], rel=0.02)


def test_compiled_update_agrees_with_eager_and_compiles_once_over_hundreds_of_updates() -> None:
    from torch._dynamo.utils import counters

    torch._dynamo.reset()
    counters.clear()
    agents = []
    for compiled in (False, True):
        torch.manual_seed(8)
        agents.append(IDDQNAgent(SHAPE, 6, 5, IDDQNConfig(network=SMALL, compile=compiled)))
    b = _tensors(_batch(seed=9))
    (eager_loss, eager_td, _), (loss, td, _) = (a._loss_fn(b, torch.tensor(0.3)) for a in agents)
    torch.testing.assert_close(loss, eager_loss, rtol=1e-4, atol=1e-6)
    torch.testing.assert_close(td, eager_td, rtol=1e-4, atol=1e-6)
    agent = agents[1]
    obs = {"image": np.zeros(SHAPE, np.uint8), "sensors": np.zeros(6, np.float32)}
    agent.update(_batch(seed=0), 1.0)
    graphs = counters["stats"]["unique_graphs"]
    with torch._dynamo.config.patch(error_on_recompile=True):  # any recompilation raises
        for i in range(300):
            agent.update(_batch(seed=i % 7), lambda_h=1.0 - i / 300)  # lambda_h changes every update
            if i % 50 == 0:
                agent.greedy(obs)
    assert counters["stats"]["unique_graphs"] == graphs >= 1


def test_device_setting() -> None:
    assert resolve_device("cpu") == torch.device("cpu")
    assert resolve_device("auto").type == ("cuda" if torch.cuda.is_available() else "cpu")
    with pytest.raises(ConfigError, match="give auto, cpu, cuda or cuda:N"):
        resolve_device("gpu")
    if not torch.cuda.is_available():
        with pytest.raises(ConfigError, match="no CUDA device here"):
            resolve_device("cuda")


def _as_if_saved_on_cuda(path: Path) -> None:
    """Rewrite a ``torch.save`` file so that every storage says it was saved on cuda:0, as a GPU run's checkpoint."""
    with zipfile.ZipFile(path) as z:
        items = [(info, z.read(info)) for info in z.infolist()]
    with zipfile.ZipFile(path, "w") as z:
        for info, data in items:
            if info.filename.endswith("data.pkl"):
                assert b"X\x03\x00\x00\x00cpu" in data  # torch.save's pickle protocol 2: BINUNICODE, length, text
                data = data.replace(b"X\x03\x00\x00\x00cpu", b"X\x06\x00\x00\x00cuda:0")
            z.writestr(info, data)


def test_a_checkpoint_saved_on_cuda_loads_on_this_cpu(tmp_path: Path) -> None:
    agent = IDDQNAgent(SHAPE, 6, 5, IDDQNConfig(network=SMALL))
    agent.update(_batch(), 0.5)
    path = tmp_path / "step_00000001.pt"
    torch.save(agent.state_dict(), path)
    _as_if_saved_on_cuda(path)
    if not torch.cuda.is_available():  # the file really says CUDA: a plain load fails here
        with pytest.raises(RuntimeError, match="CUDA"):
            torch.load(path, weights_only=True)
    other = IDDQNAgent(SHAPE, 6, 5, IDDQNConfig(network=SMALL), device="cpu")
    other.load_state_dict(load_checkpoint(path))
    b = _tensors(_batch(seed=3))
    with torch.no_grad():
        torch.testing.assert_close(other.online(b["image"], b["sensors"]), agent.online(b["image"], b["sensors"]))
