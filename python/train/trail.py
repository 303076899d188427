#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Trains the DRL-VO-style baseline "trail" (Xie & Dames, T-RO 2023) with PPO in our simulator.

    python3 python/train/trail.py --steps N --seed S --out DIR [--resume] [--wall SECONDS]

Observation (dgap._dgap.encode_trail, the controller's C++ encoder): a 3 × 32 × 32 map, i.e.
the lidar min/mean map of the last 8 scans over 32 sectors (tiled 2×) and the ground-truth
pedestrian kinematic map (v_x/2, v_y/2 in 0.25 m cells over 8 m × 8 m centred on the robot),
plus the sub-goal 2 m along the global path / 2. Network, reduced from DRL-VO's ResNet: stem
conv3×3 s2 3→16, then one bottleneck per stage instead of two plus an extra (16→8→32 at 16²,
32→16→64 s2 at 8², 64→32→128 s2 at 4², each with a 1×1 projection skip), no batch norm,
then a 1×1 conv 128→32 whose 4×4 map is flattened (512 values, where DRL-VO average-pools:
the pooled 128 channels could say that a pedestrian is near but not where), concat sub-goal,
FC 256; SB3-style heads (policy 256 tanh, value 128 tanh) over the shared features; a Gaussian
over (v_x, v_y) with tanh means.
Reward: DRL-VO's terms (arrival, progress, collision, obstacle proximity, rotation, the
velocity-obstacle heading term) with their weights bounded so that crashing is strictly worse
than timing out. Per control step (10 Hz):
  +20 at the goal; −30 at a collision (was −20, see below); nothing at a timeout, which is a truncation (the value
  of the final observation is bootstrapped, as in rlca.py);
  progress 3.2 · (d_{t−1} − d_t), i.e. 3.2 per metre of goal distance gained;
  proximity −0.004 · (0.675 − d_min) / 0.675 when the nearest return is within 0.675 m;
  rotation −0.002 · min(w, 1) when the commanded direction turns faster than w = 1 rad/s;
  VO heading 0.02 · (π/6 − Δ) / (π/6) for Δ ≤ π/6, else −0.004 · (Δ − π/6) / (5π/6), where
  Δ = |θ_d − θ_v|, θ_v the direction of the command and θ_d the one of 60 evenly spaced
  headings closest to the sub-goal bearing whose velocity (at 1 m/s) lies outside every
  collision cone (radius 0.675 m) of the pedestrians within 7 m (0 when the command is under
  0.05 m/s or no heading is free).
Differences from DRL-VO (as this trainer first implemented it) and why: it paid −20 at a
timeout (here 0: with per-step penalties on top, a long timeout cost as much as an early
crash, and the first trail runs
learned to crash or drifted from 52 % to 4 % training success); its progress term compares
with d_{t−5} (3.2 · 5 = 16 per metre summed over an episode, so a collision cost only 1.25 m
of progress; here 6.25 m, close to rlca's 6 m); its proximity (−0.2 · (0.675 − d_min)),
rotation (−0.1 · w) and heading (0.6 · (π/6 − Δ), down to −1.57 a step) terms are scaled so
that the per-step penalties sum to at most 0.01, i.e. ≤ 9 over the longest training episode
(900 steps) and ≤ 1 discounted at γ = 0.99, far below the collision's 20; the heading term's
positive side is capped at 0.02 a step so that heading the right way without arriving cannot
pay more than arriving. The collision costs 30 (9.4 m of progress) since the run whose first
collisions in every failed empty episode were with pedestrians (−20, 6.25 m).
"""

import math
import os
import sys

import numpy as np
import torch
from torch import nn

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ppo  # noqa: E402
from ppo import wrap  # noqa: E402

GRID, FRAMES = 32, 8
MAP = 3 * GRID * GRID
HEAD = 32  # channels of the 1×1 conv whose 4×4 map is flattened into the FC
COLLISION = 30.0
RANGE_MAX, MAX_SPEED = 5.0, 1.0
HEADINGS = np.linspace(-math.pi, math.pi, 60, endpoint=False)


class Bottleneck(nn.Module):
    def __init__(self, cin, mid, cout, stride):
        super().__init__()
        self.a = nn.Conv2d(cin, mid, 1)
        self.b = nn.Conv2d(mid, mid, 3, stride=stride, padding=1)
        self.c = nn.Conv2d(mid, cout, 1)
        self.skip = nn.Conv2d(cin, cout, 1, stride=stride)

    def forward(self, x):
        h = torch.relu(self.a(x))
        h = torch.relu(self.b(h))
        return torch.relu(self.c(h) + self.skip(x))


class TrailNet(nn.Module):
    """forward(x) -> (mean, std, value); the deterministic command is mean (in [−1, 1])."""

    def __init__(self):
        super().__init__()
        self.stem = nn.Conv2d(3, 16, 3, stride=2, padding=1)
        self.l1 = Bottleneck(16, 8, 32, 1)
        self.l2 = Bottleneck(32, 16, 64, 2)
        self.l3 = Bottleneck(64, 32, 128, 2)
        self.head = nn.Conv2d(128, HEAD, 1)
        self.fc = nn.Linear(HEAD * 4 * 4 + 2, 256)
        self.pi1 = nn.Linear(256, 256)
        self.pi2 = nn.Linear(256, 2)
        self.vf1 = nn.Linear(256, 128)
        self.vf2 = nn.Linear(128, 1)
        self.log_std = nn.Parameter(torch.full((2,), -0.5))

    def features(self, x):
        m = x[:, :MAP].reshape(-1, 3, GRID, GRID)
        h = torch.relu(self.stem(m))
        h = self.l3(self.l2(self.l1(h)))
        h = torch.relu(self.head(h)).flatten(1)
        return torch.relu(self.fc(torch.cat([h, x[:, MAP:]], 1)))

    def policy(self, x):
        return torch.tanh(self.pi2(torch.tanh(self.pi1(self.features(x)))))

    def forward(self, x):
        f = self.features(x)
        mean = torch.tanh(self.pi2(torch.tanh(self.pi1(f))))
        value = self.vf2(torch.tanh(self.vf1(f))).squeeze(-1)
        return mean, self.log_std.exp().expand_as(mean), value


def vo_heading_term(subgoal, peds, count, action):
    """DRL-VO's velocity-obstacle heading reward, holonomic, for every slot at once: subgoal
    (n, 2), peds (n, P, 4) of which the first count (n,) are real, action (n, 2); see the
    module docstring."""
    n, p_max = peds.shape[0], peds.shape[1]
    cand = np.stack([np.cos(HEADINGS), np.sin(HEADINGS)], 1) * MAX_SPEED  # (H, 2)
    free = np.ones((n, len(HEADINGS)), dtype=bool)
    if p_max:
        p, v = peds[:, :, :2], peds[:, :, 2:]
        dist = np.hypot(p[..., 0], p[..., 1])
        valid = (np.arange(p_max)[None, :] < count[:, None]) & (dist < 7.0)
        radius = 0.675
        half = np.where(dist <= radius, np.pi / 2,
                        np.arcsin(np.minimum(1.0, radius / np.maximum(dist, 1e-9))))
        rel = cand[None, None, :, :] - v[:, :, None, :]  # (n, P, H, 2)
        bearing = np.arctan2(p[..., 1], p[..., 0])[:, :, None]
        ang = np.abs(wrap(np.arctan2(rel[..., 1], rel[..., 0]) - bearing))
        blocked = valid[:, :, None] & (ang < half[:, :, None])
        free = ~blocked.any(axis=1)
    goal_bearing = np.arctan2(subgoal[:, 1], subgoal[:, 0])
    diff = np.abs(wrap(HEADINGS[None, :] - goal_bearing[:, None]))
    diff = np.where(free, diff, np.inf)
    theta_d = HEADINGS[np.argmin(diff, axis=1)]
    theta_v = np.arctan2(action[:, 1], action[:, 0])
    delta = np.abs(wrap(theta_d - theta_v))
    term = np.where(delta <= math.pi / 6, 0.02 * (math.pi / 6 - delta) / (math.pi / 6),
                    -0.004 * (delta - math.pi / 6) / (5 * math.pi / 6))
    moving = np.hypot(action[:, 0], action[:, 1]) >= 0.05
    return np.where(moving & free.any(axis=1), term, 0.0)


class TrailTask(ppo.Task):
    env_kwargs = {"scan_stack": FRAMES, "pedestrians": True}
    features = "trail"
    timeout_is_terminal = False

    def __init__(self, dgap):
        self.encoder = dgap._dgap.encode_trail

    def encode(self, obs):
        return self.encoder(obs["scans"], RANGE_MAX, obs["pedestrians"], obs["subgoal"])

    def start(self, vec):
        self.turn = ppo.TurnPenalty(vec.n, 1.0, 0.002)

    def before(self, vec):
        self.subgoal = vec.subgoal.copy()
        self.peds = vec.pedestrians.copy()
        self.count = vec.pedestrian_count.copy()

    def rewards(self, vec, action):
        r = 3.2 * vec.progress + 20.0 * (vec.status == ppo.STATUS_SUCCESS)
        r -= COLLISION * vec.new_collisions
        r -= np.where(vec.scan_min < 0.675, 0.004 * (0.675 - vec.scan_min) / 0.675, 0.0)
        r += self.turn(action)
        return r + vo_heading_term(self.subgoal, self.peds, self.count, action)

    def restart(self, vec, slots):
        self.turn.restart(slots)


def main():
    ppo.setup(__doc__.split("\n")[0], TrailTask, TrailNet, "trail")


if __name__ == "__main__":
    main()
