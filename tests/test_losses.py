"""Losses against numbers worked out by hand (pure: no SUMO).

Batch of two transitions, three actions:
    Q1(s) = [[1, 2, 3], [4, 0, 1]]     Q2(s) = [[2, 1, 4], [3, 5, 0]]
    a_agent = [0, 0], a_human = [2, -1], intervened = [1, 0]
Row 0 (intervened): min(Q1, Q2)(s, a_agent=0) = min(1, 2) = 1, min(Q1, Q2)(s, a_h=2) = min(3, 4) = 3.
Row 1 (no intervention): min(Q1, Q2)(s, a_agent=0) = min(4, 3) = 3.
"""

from __future__ import annotations

import pytest
import torch

from iddqn_sumo.losses import clipped_double_q_target, combined_q, iddqn_loss, per_network_q, td_loss

Q1 = torch.tensor([[1.0, 2.0, 3.0], [4.0, 0.0, 1.0]])
Q2 = torch.tensor([[2.0, 1.0, 4.0], [3.0, 5.0, 0.0]])
A_AGENT = torch.tensor([0, 0])
A_HUMAN = torch.tensor([2, -1])
INTERVENED = torch.tensor([True, False])


def test_clipped_double_q_target_by_hand() -> None:
    r = torch.tensor([1.0, -1.0])
    terminated = torch.tensor([0.0, 1.0])
    q1_next = torch.tensor([[0.0, 5.0, 1.0], [2.0, 1.0, 0.0]])  # online Q1 picks a' = 1 and a' = 0
    q1_t = torch.tensor([[9.0, 2.0, 9.0], [7.0, 7.0, 7.0]])
    q2_t = torch.tensor([[9.0, 3.0, 9.0], [1.0, 1.0, 1.0]])
    # row 0: 1 + 0.9 * min(2, 3) = 2.8 ; row 1: terminal -> just r = -1
    y = clipped_double_q_target(r, terminated, q1_next, q1_t, q2_t, gamma=0.9)
    assert torch.allclose(y, torch.tensor([2.8, -1.0]))
    # a truncated (not terminated) transition bootstraps: 1 + 0.9 * min(7, 1) for row 1 with r = 1
    y = clipped_double_q_target(torch.tensor([1.0, 1.0]), torch.tensor([0.0, 0.0]), q1_next, q1_t, q2_t, 0.9)
    assert torch.allclose(y, torch.tensor([2.8, 1.9]))


@pytest.mark.parametrize(
    ("lam", "reading", "expected"),
    [
        (0.0, "agent", [1.0, 3.0]),  # pure RL: clipped double Q at a_agent
        (0.0, "zero", [1.0, 3.0]),
        (0.5, "agent", [0.5 * 3 + 0.5 * 1, 3.0]),
        (0.5, "zero", [2.0, 0.5 * 3]),  # literal reading shrinks the non-intervened estimate by (1 - lambda)
        (1.0, "agent", [3.0, 3.0]),
        (1.0, "zero", [3.0, 0.0]),
    ],
)
def test_combined_q_all_lambdas_both_readings(lam: float, reading: str, expected: list[float]) -> None:
    got = combined_q(Q1, Q2, A_AGENT, A_HUMAN, INTERVENED, lam, reading)  # type: ignore[arg-type]
    assert torch.allclose(got, torch.tensor(expected))


def test_per_network_blend_by_hand() -> None:
    # Q1 row 0: 0.5 * 3 + 0.5 * 1 = 2 ; Q2 row 0: 0.5 * 4 + 0.5 * 2 = 3 ; row 1: Q_i(s, a_agent)
    assert torch.allclose(per_network_q(Q1, A_AGENT, A_HUMAN, INTERVENED, 0.5), torch.tensor([2.0, 4.0]))
    assert torch.allclose(per_network_q(Q2, A_AGENT, A_HUMAN, INTERVENED, 0.5), torch.tensor([3.0, 3.0]))


def test_iddqn_loss_and_priorities_by_hand() -> None:
    target = torch.tensor([2.8, -1.0])
    w = torch.tensor([1.0, 0.5])
    loss, prio = iddqn_loss(Q1, Q2, target, A_AGENT, A_HUMAN, INTERVENED, 0.5, w)
    # per network: Q1 mean(1 * 0.8^2, 0.5 * 5^2) = 6.57 ; Q2 mean(1 * 0.2^2, 0.5 * 4^2) = 4.02
    assert loss.item() == pytest.approx(6.57 + 4.02)
    assert torch.allclose(prio, torch.tensor([0.8, 4.0]))
    loss, _ = iddqn_loss(Q1, Q2, target, A_AGENT, A_HUMAN, INTERVENED, 0.5, w, regress="min")
    # min reading: mean(1 * (2.8 - 2)^2, 0.5 * (-1 - 3)^2) = mean(0.64, 8) = 4.32
    assert loss.item() == pytest.approx(4.32)


def test_literal_reading_has_no_gradient_without_intervention_at_lambda_one() -> None:
    target = torch.tensor([2.8, -1.0])
    w = torch.ones(2)
    for reading, row1_has_grad in (("zero", False), ("agent", True)):
        q1 = Q1.clone().requires_grad_(True)
        q2 = Q2.clone().requires_grad_(True)
        loss, _ = iddqn_loss(q1, q2, target, A_AGENT, A_HUMAN, INTERVENED, 1.0, w, no_intervention=reading)
        loss.backward()
        assert (q1.grad[1].abs().sum() > 0) == row1_has_grad  # type: ignore[union-attr]
        assert q1.grad[0, 2] != 0 and q1.grad[0, 0] == 0  # type: ignore[index]  # only a_h counts at lambda = 1


def test_td_loss_squared_and_huber() -> None:
    pred, target, w = torch.tensor([0.0, 1.0]), torch.tensor([3.0, 1.5]), torch.tensor([1.0, 2.0])
    assert td_loss(pred, target, w).item() == pytest.approx((9.0 + 2 * 0.25) / 2)
    # Huber, delta 1: |3| -> 3 - 0.5 = 2.5 ; |0.5| -> 0.5 * 0.25 = 0.125
    assert td_loss(pred, target, w, huber_delta=1.0).item() == pytest.approx((2.5 + 2 * 0.125) / 2)
