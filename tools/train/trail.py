#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Trains the DRL-VO-style baseline "trail" (Xie & Dames, T-RO 2023) with PPO in our simulator.

    python3 tools/train/trail.py --steps N --seed S --out DIR [--resume] [--wall SECONDS]

Observation (dgap._dgap.encode_trail, the controller's C++ encoder): a 3 × 32 × 32 map, i.e.
the lidar min/mean map of the last 8 scans over 32 sectors (tiled 2×) and the ground-truth
pedestrian kinematic map (v_x/2, v_y/2 in 0.25 m cells over 8 m × 8 m centred on the robot),
plus the sub-goal 2 m along the global path / 2. Network, reduced from DRL-VO's ResNet: stem
conv3×3 s2 3→16, then one bottleneck per stage instead of two plus an extra (16→8→32 at 16²,
32→16→64 s2 at 8², 64→32→128 s2 at 4², each with a 1×1 projection skip), no batch norm,
global average pooling, concat sub-goal, FC 256; SB3-style heads (policy 256 tanh, value 128
tanh) over the shared features; a Gaussian over (v_x, v_y) with tanh means.
Reward (DRL-VO's terms at 10 Hz): +20 at the goal, −20 at the timeout, 3.2·(d_{t−5} − d_t)
progress, −20 collision, −0.2·(0.675 − d_min) when the nearest return is within 0.675 m,
a rotation term −0.1 · min(w, 1) when the commanded direction turns faster than 1 rad/s, and
the velocity-obstacle heading term 0.6·(π/6 − |θ_d − θ_v|): θ_v the direction of the command,
θ_d the one of 60 evenly spaced headings closest to the sub-goal bearing whose velocity (at
1 m/s) lies outside every collision cone (radius 0.675 m) of the pedestrians within 7 m.
"""

import collections
import math
import os
import sys

import numpy as np
import torch
from torch import nn

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ppo  # noqa: E402
from rlca import turn_penalty, wrap  # noqa: E402

GRID, FRAMES = 32, 8
MAP = 3 * GRID * GRID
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
        self.fc = nn.Linear(128 + 2, 256)
        self.pi1 = nn.Linear(256, 256)
        self.pi2 = nn.Linear(256, 2)
        self.vf1 = nn.Linear(256, 128)
        self.vf2 = nn.Linear(128, 1)
        self.log_std = nn.Parameter(torch.full((2,), -0.5))

    def features(self, x):
        m = x[:, :MAP].reshape(-1, 3, GRID, GRID)
        h = torch.relu(self.stem(m))
        h = self.l3(self.l2(self.l1(h)))
        h = h.mean(dim=(2, 3))
        return torch.relu(self.fc(torch.cat([h, x[:, MAP:]], 1)))

    def policy(self, x):
        return torch.tanh(self.pi2(torch.tanh(self.pi1(self.features(x)))))

    def forward(self, x):
        f = self.features(x)
        mean = torch.tanh(self.pi2(torch.tanh(self.pi1(f))))
        value = self.vf2(torch.tanh(self.vf1(f))).squeeze(-1)
        return mean, self.log_std.exp().expand_as(mean), value


def vo_heading_term(obs, action):
    """DRL-VO's velocity-obstacle heading reward, holonomic: see the module docstring."""
    speed = math.hypot(action[0], action[1])
    if speed < 0.05:
        return 0.0
    goal_bearing = math.atan2(obs["subgoal"][1], obs["subgoal"][0])
    cand = np.stack([np.cos(HEADINGS), np.sin(HEADINGS)], 1) * MAX_SPEED
    free = np.ones(len(HEADINGS), dtype=bool)
    peds = obs["pedestrians"]
    if len(peds):
        p = peds[:, :2]
        dist = np.linalg.norm(p, axis=1)
        near = dist < 7.0
        p, v, dist = p[near], peds[near, 2:], dist[near]
        radius = 0.675
        for k in range(len(p)):
            if dist[k] <= radius:
                half = math.pi / 2
            else:
                half = math.asin(radius / dist[k])
            rel = cand - v[k]
            ang = np.abs(np.angle((rel[:, 0] + 1j * rel[:, 1]) / (p[k, 0] + 1j * p[k, 1])))
            free &= ang >= half
    if not free.any():
        return 0.0
    diff = np.abs(np.angle(np.exp(1j * (HEADINGS[free] - goal_bearing))))
    theta_d = HEADINGS[free][np.argmin(diff)]
    theta_v = math.atan2(action[1], action[0])
    return 0.6 * (math.pi / 6 - abs(wrap(theta_d - theta_v)))


class TrailTask(ppo.Task):
    env_kwargs = {"scan_stack": FRAMES, "pedestrians": True}
    timeout_is_terminal = True

    def __init__(self, dgap):
        self.encoder = dgap._dgap.encode_trail

    def encode(self, obs):
        return self.encoder(obs["scans"], RANGE_MAX, obs["pedestrians"], obs["subgoal"])

    def new_state(self, obs):
        return {"d": collections.deque([obs["goal"][0]] * 5, maxlen=5)}

    def reward(self, obs, prev_obs, action, info, state):
        d = obs["goal"][0]
        r = 3.2 * (state["d"][0] - d)
        state["d"].append(d)
        if info["outcome"] == "success":
            r += 20.0
        elif info["outcome"] == "timeout":
            r -= 20.0
        r -= 20.0 * info["new_collisions"]
        d_min = float(np.min(obs["scan"]))
        if d_min < 0.675:
            r -= 0.2 * (0.675 - d_min)
        r += turn_penalty(action, state, 1.0)
        return r + vo_heading_term(obs, action)

    @staticmethod
    def stage_weights(frac, stages):
        if frac < 0.15:
            return {stages[0]: 1.0}
        if frac < 0.35:
            return {stages[0]: 0.3, stages[1]: 0.7}
        return {stages[0]: 0.15, stages[1]: 0.25, stages[-1]: 0.6}


def main():
    args = ppo.parser(__doc__.split("\n")[0]).parse_args()
    dgap = ppo.import_dgap()
    ppo.train(args, TrailTask(dgap), TrailNet(), f"trail (seed {args.seed})")


if __name__ == "__main__":
    main()
