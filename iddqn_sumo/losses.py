"""Loss pieces of iDDQN as pure functions on tensors (no networks, no state), unit-tested against hand-made numbers.

Notation (batch of B transitions, A actions): ``q1``, ``q2`` are the two online networks' Q-values at s (B, A);
``q1_next`` the online Q1 at s'; ``q1_next_target``, ``q2_next_target`` the two target networks at s'.

Two places where the paper (eq. 4, "Q_{i,human} = 0 if a_human = -1") is open, both implemented:

1. ``no_intervention`` - what Q_human is on a transition without intervention:
   ``"agent"`` (default): the agent term alone, Q_combined = min(Q1, Q2)(s, a_agent), i.e. plain clipped double
   Q-learning there; ``"zero"``: the literal reading, Q_combined = (1 - lambda_h) * min(Q1, Q2)(s, a_agent), which
   shrinks the estimate toward 0 and gives no gradient at all when lambda_h = 1.
2. ``regress`` - what is regressed to the shared target:
   ``"per_network"`` (default): each network regresses its own blend
   lambda_h Q_i(s, a_h) + (1 - lambda_h) Q_i(s, a_agent), so both networks learn (as in clipped double Q-learning,
   where both critics are trained); ``"min"``: only Q_combined of eq. 4 (the min over networks) is regressed, so
   each sample trains whichever network is lower at that action.

``docs/paper-fidelity.md`` gives the reasons for the defaults.
"""

from __future__ import annotations

from typing import Literal

import torch
from torch import Tensor

NoIntervention = Literal["agent", "zero"]
Regress = Literal["per_network", "min"]


def clipped_double_q_target(
    reward: Tensor,
    terminated: Tensor,
    q1_next: Tensor,
    q1_next_target: Tensor,
    q2_next_target: Tensor,
    gamma: float,
) -> Tensor:
    """r + gamma * min_i Q_i^-(s', argmax_a' Q1(s', a')) * (1 - terminated), shape (B,).

    The argmax is taken with the **online Q1** - the paper's "primary" network (its appendix computes the TD error
    with Q1) - and evaluated by both target networks, the smaller value being kept (Fujimoto et al. 2018).
    Selecting with an online network and evaluating with target networks is Double DQN's decoupling; using one
    fixed network for the selection keeps the target a function of the batch alone. Truncated transitions bootstrap
    (only ``terminated`` cuts the return).
    """
    a_star = q1_next.argmax(dim=1, keepdim=True)
    q_next = torch.minimum(q1_next_target.gather(1, a_star), q2_next_target.gather(1, a_star)).squeeze(1)
    return reward + gamma * q_next * (1.0 - terminated.to(q_next.dtype))


def _at(q: Tensor, action: Tensor) -> Tensor:
    """q[b, action[b]], with action -1 (no human) mapped to 0 (the caller masks those rows)."""
    return q.gather(1, action.clamp(min=0).long().unsqueeze(1)).squeeze(1)


def _blend(
    human: Tensor, agent: Tensor, intervened: Tensor, lambda_h: float | Tensor, no_intervention: NoIntervention
) -> Tensor:
    """lambda_h * human + (1 - lambda_h) * agent where intervened; elsewhere per ``no_intervention``."""
    lam = torch.as_tensor(lambda_h, dtype=agent.dtype, device=agent.device)
    without = agent if no_intervention == "agent" else (1.0 - lam) * agent
    return torch.where(intervened.to(torch.bool), lam * human + (1.0 - lam) * agent, without)


def combined_q(
    q1: Tensor,
    q2: Tensor,
    a_agent: Tensor,
    a_human: Tensor,
    intervened: Tensor,
    lambda_h: float | Tensor,
    no_intervention: NoIntervention = "agent",
) -> Tensor:
    """Eq. 4: lambda_h min(Q1, Q2)(s, a_h) + (1 - lambda_h) min(Q1, Q2)(s, a_agent), shape (B,).

    On rows without intervention (``intervened`` false, ``a_human`` = -1) the human term follows
    ``no_intervention`` (see the module docstring).
    """
    agent = torch.minimum(_at(q1, a_agent), _at(q2, a_agent))
    human = torch.minimum(_at(q1, a_human), _at(q2, a_human))
    return _blend(human, agent, intervened, lambda_h, no_intervention)


def per_network_q(
    q: Tensor,
    a_agent: Tensor,
    a_human: Tensor,
    intervened: Tensor,
    lambda_h: float | Tensor,
    no_intervention: NoIntervention = "agent",
) -> Tensor:
    """One network's own blend lambda_h Q_i(s, a_h) + (1 - lambda_h) Q_i(s, a_agent), shape (B,)."""
    return _blend(_at(q, a_human), _at(q, a_agent), intervened, lambda_h, no_intervention)


def td_loss(prediction: Tensor, target: Tensor, weights: Tensor, huber_delta: float | None = None) -> Tensor:
    """PER-weighted mean of the squared TD error (paper), or of the Huber loss when ``huber_delta`` is given."""
    td = target.detach() - prediction
    if huber_delta is None:
        per = td.pow(2)
    else:
        per = torch.nn.functional.huber_loss(prediction, target.detach(), reduction="none", delta=huber_delta)
    return (weights * per).mean()


def iddqn_loss(
    q1: Tensor,
    q2: Tensor,
    target: Tensor,
    a_agent: Tensor,
    a_human: Tensor,
    intervened: Tensor,
    lambda_h: float | Tensor,
    weights: Tensor,
    no_intervention: NoIntervention = "agent",
    regress: Regress = "per_network",
    huber_delta: float | None = None,
) -> tuple[Tensor, Tensor]:
    """The iDDQN loss and the new priorities |target - Q_combined| (detached), both from pure tensors."""
    q_comb = combined_q(q1, q2, a_agent, a_human, intervened, lambda_h, no_intervention)
    if regress == "min":
        loss = td_loss(q_comb, target, weights, huber_delta)
    else:
        loss = sum(
            td_loss(per_network_q(q, a_agent, a_human, intervened, lambda_h, no_intervention), target, weights,
                    huber_delta)
            for q in (q1, q2)
        )  # fmt: skip
    return loss, (target - q_comb).detach().abs()  # type: ignore[return-value]
