#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Trains the RLCA baseline (Long et al., ICRA 2018) with PPO in our simulator.

    python3 python/train/rlca.py --steps N --seed S --out DIR [--resume] [--wall SECONDS]

Observation: the last 3 scans (512 beams, r/5 − 0.5), the goal (min(d, 10)/10, cos and sin of
its bearing) and the robot-frame velocity / 1 m/s, encoded by the C++ encoder the controller
uses (dgap._dgap.encode_rlca). Network: the published conv stack scaled to 512 beams (conv1d
3→32 k5 s2, conv1d 32→32 k3 s2, both circular, FC 256, concat goal and velocity, FC 128), a
Gaussian over the holonomic command (v_x, v_y) with tanh means and a separate value head on
the same trunk (the paper's critic is a second copy of the trunk; shared here to halve the CPU
cost). Reward (paper's shape): +15 arrival, −15 collision, 2.5 × progress, and a rotation term
−0.01 · min(w, 1) when the commanded direction of travel turns faster than w = 0.7 rad/s (the
robot keeps its yaw, so the paper's |ω| term is applied to the direction of the command; at the
paper's weight 0.1 the exploration noise alone triggered it every step, and without a timeout
penalty ending the episode in a −15 collision paid better than 600 steps of it: the first run
learned to crash).
Writes DIR/checkpoint.pt, DIR/best.pt, DIR/curve.png, DIR/curve.csv; export with
python/train/export.py.
"""

import os
import sys

import torch
from torch import nn

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ppo  # noqa: E402

BEAMS, FRAMES, EXTRA = 512, 3, 5
RANGE_MAX, MAX_SPEED, DT = 5.0, 1.0, 0.1


class Trunk(nn.Module):
    def __init__(self):
        super().__init__()
        self.conv1 = nn.Conv1d(FRAMES, 32, 5, stride=2, padding=2, padding_mode="circular")
        self.conv2 = nn.Conv1d(32, 32, 3, stride=2, padding=1, padding_mode="circular")
        self.fc1 = nn.Linear(32 * 128, 256)
        self.fc2 = nn.Linear(256 + EXTRA, 128)

    def forward(self, x):
        scans = x[:, :FRAMES * BEAMS].reshape(-1, FRAMES, BEAMS)
        h = torch.relu(self.conv1(scans))
        h = torch.relu(self.conv2(h))
        h = torch.relu(self.fc1(h.flatten(1)))
        return torch.relu(self.fc2(torch.cat([h, x[:, FRAMES * BEAMS:]], 1)))


class RlcaNet(nn.Module):
    """forward(x) -> (mean, std, value); the deterministic command is mean (in [−1, 1])."""

    def __init__(self):
        super().__init__()
        self.trunk = Trunk()
        self.mu = nn.Linear(128, 2)
        self.v = nn.Linear(128, 1)
        self.log_std = nn.Parameter(torch.full((2,), -0.5))

    def policy(self, x):
        return torch.tanh(self.mu(self.trunk(x)))

    def forward(self, x):
        h = self.trunk(x)
        mean = torch.tanh(self.mu(h))
        return mean, self.log_std.exp().expand_as(mean), self.v(h).squeeze(-1)


class RlcaTask(ppo.Task):
    env_kwargs = {"scan_stack": FRAMES}
    features = "rlca"
    timeout_is_terminal = False

    def __init__(self, dgap):
        self.encoder = dgap._dgap.encode_rlca

    def encode(self, obs):
        return self.encoder(obs["scans"], RANGE_MAX, obs["goal"], obs["velocity"], MAX_SPEED)

    def start(self, vec):
        self.turn = ppo.TurnPenalty(vec.n, 0.7, 0.01, DT)

    def rewards(self, vec, action):
        r = 2.5 * vec.progress + 15.0 * (vec.status == ppo.STATUS_SUCCESS)
        r -= 15.0 * vec.new_collisions
        return r + self.turn(action)

    def restart(self, vec, slots):
        self.turn.restart(slots)


def main():
    ppo.setup(__doc__.split("\n")[0], RlcaTask, RlcaNet, "RLCA")


if __name__ == "__main__":
    main()
