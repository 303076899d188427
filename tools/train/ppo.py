# SPDX-License-Identifier: MIT
"""The PPO trainer shared by tools/train/rlca.py and tools/train/trail.py.

Several dgap.Env instances are stepped in one process (one batched forward pass per step);
advantages by GAE, the clipped surrogate objective, checkpoint + resume, a progress bar and a
learning-curve PNG. Training scenarios are generated with root seeds whose scenario seeds are
disjoint from every committed scenario (checked). Torch is needed here only: the benchmark runs
the exported weights in C++ (planner/weights/README.md).
"""

import argparse
import collections
import csv
import math
import os
import subprocess
import sys
import time

import numpy as np
import torch
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WORLDS = ("empty", "factory", "hospital")


def import_dgap():
    sys.path.insert(0, os.path.join(ROOT, "build", "python"))
    import dgap  # noqa: E402
    return dgap


# ---------------------------------------------------------------- training scenarios

def committed_seeds():
    seeds = set()
    for world in WORLDS:
        folder = os.path.join(ROOT, "scenarios", world)
        for name in os.listdir(folder):
            if name.endswith(".yaml"):
                with open(os.path.join(folder, name)) as f:
                    seeds.add(int(yaml.safe_load(f)["seed"]))
    return seeds


def make_scenarios(out, root_seed, count, stages):
    """Generates `count` scenarios per world with `dgap scenarios generate` (root seed
    `root_seed` + world index), then writes curriculum variants: for each stage's pedestrian
    count the first k agents, and the reversed start/goal. Returns {stage: [paths]}."""
    dgap_bin = os.path.join(ROOT, "build", "tools", "dgap")
    taken = committed_seeds()
    files = {k: [] for k in stages}
    for w, world in enumerate(WORLDS):
        raw = os.path.join(out, "raw", world)
        if not os.path.isdir(raw):
            subprocess.run([dgap_bin, "scenarios", "generate", "--world", world, "--count",
                            str(count), "--seed", str(root_seed + w), "--out", raw],
                           check=True, stdout=subprocess.DEVNULL)
        for name in sorted(os.listdir(raw)):
            if not name.endswith(".yaml"):
                continue
            with open(os.path.join(raw, name)) as f:
                sc = yaml.safe_load(f)
            if int(sc["seed"]) in taken:
                raise SystemExit(f"training scenario {name} reuses a committed seed {sc['seed']}")
            sc["world"] = os.path.join(ROOT, "worlds", world + ".yaml")
            distance = math.dist(sc["robot"]["start"], sc["robot"]["goal"])
            sc["timeout"] = float(min(90.0, 10.0 + 2.0 * distance))
            for k in stages:
                for rev in (False, True):
                    v = dict(sc)
                    v["agents"] = list(sc.get("agents", []))[:k]
                    if not v["agents"]:
                        v.pop("agents", None)
                    v["robot"] = dict(sc["robot"])
                    if rev:
                        v["robot"]["start"], v["robot"]["goal"] = sc["robot"]["goal"], sc["robot"]["start"]
                    v["name"] = f"{sc['name']}_p{k}{'_r' if rev else ''}"
                    path = os.path.join(out, f"stage{k}", world, v["name"] + ".yaml")
                    os.makedirs(os.path.dirname(path), exist_ok=True)
                    with open(path, "w") as f:
                        yaml.safe_dump(v, f, sort_keys=False)
                    files[k].append(path)
    return files


# ---------------------------------------------------------------- vectorised environments

class Task:
    """What a policy script provides: env options, the observation encoder and the reward."""
    env_kwargs = {}

    def encode(self, obs):
        raise NotImplementedError

    def reward(self, obs, prev_obs, action, info, state):
        raise NotImplementedError

    def new_state(self, obs):
        return {}


class VecEnv:
    """`n` environments over a pool of scenario files, each slot starting a new random scenario
    (with a fresh seed) when its episode ends. Actions in [−1, 1]² are scaled to max_speed."""

    def __init__(self, dgap, task, n, files_by_stage, rng, max_speed=1.0):
        self.dgap, self.task, self.n, self.rng = dgap, task, n, rng
        self.files_by_stage = files_by_stage
        self.stage_weights = None
        self.max_speed = max_speed
        self.cache = collections.OrderedDict()
        self.envs = [None] * n
        self.paths = [None] * n
        self.obs = [None] * n
        self.state = [None] * n
        self.ep_return = np.zeros(n)
        self.ep_len = np.zeros(n, dtype=np.int64)
        self.worlds = [None] * n
        for i in range(n):
            self._start(i)

    def set_stages(self, weights):
        self.stage_weights = weights

    def _pick(self):
        stages = sorted(self.files_by_stage)
        w = self.stage_weights or {s: 1.0 for s in stages}
        p = np.array([w.get(s, 0.0) for s in stages], dtype=float)
        stage = stages[self.rng.choice(len(stages), p=p / p.sum())]
        files = self.files_by_stage[stage]
        return files[self.rng.integers(len(files))]

    def _start(self, i):
        # An Env is used by one slot at a time; finished ones wait in a small pool for reuse.
        if self.envs[i] is not None:
            self.cache[self.paths[i]] = self.envs[i]
            while len(self.cache) > 32:
                self.cache.popitem(last=False)
        path = self._pick()
        env = self.cache.pop(path, None)
        if env is None:
            env = self.dgap.Env(path, reward=lambda o, a, inf: 0.0, **self.task.env_kwargs)
        self.paths[i] = path
        obs, _ = env.reset(seed=int(self.rng.integers(1 << 62)))
        self.envs[i], self.obs[i] = env, obs
        self.state[i] = self.task.new_state(obs)
        self.ep_return[i], self.ep_len[i] = 0.0, 0
        self.worlds[i] = os.path.basename(os.path.dirname(path))

    def features(self):
        return np.stack([self.task.encode(o) for o in self.obs])

    def step(self, actions):
        """Steps every slot; (rewards, dones, truncs, final_features or None per slot, finished
        episodes as (world, return, length, outcome))."""
        rewards = np.zeros(self.n, dtype=np.float32)
        dones = np.zeros(self.n, dtype=np.float32)
        truncs = np.zeros(self.n, dtype=np.float32)
        finals = [None] * self.n
        finished = []
        for i, env in enumerate(self.envs):
            a = np.clip(actions[i], -1.0, 1.0) * self.max_speed
            prev = self.obs[i]
            obs, _, terminated, truncated, info = env.step(np.array([a[0], a[1], 0.0]))
            r = self.task.reward(obs, prev, a, info, self.state[i])
            rewards[i] = r
            self.ep_return[i] += r
            self.ep_len[i] += 1
            self.obs[i] = obs
            if terminated or truncated:
                dones[i] = 1.0 if terminated or self.task.timeout_is_terminal else 0.0
                truncs[i] = 0.0 if dones[i] else 1.0
                finals[i] = self.task.encode(obs)
                finished.append((self.worlds[i], float(self.ep_return[i]), int(self.ep_len[i]),
                                 info["outcome"]))
                self._start(i)
        return rewards, dones, truncs, finals, finished


# ---------------------------------------------------------------- PPO

def progress_bar(done, total, started, extra):
    frac = min(1.0, done / max(1, total))
    elapsed = time.time() - started
    eta = elapsed / frac - elapsed if frac > 0 else float("nan")
    bar = "#" * int(30 * frac) + "-" * (30 - int(30 * frac))
    line = f"[{bar}] {100 * frac:5.1f}% {done}/{total} steps {elapsed / 60:6.1f} min, ETA {eta / 60:6.1f} min {extra}"
    if sys.stderr.isatty():
        sys.stderr.write("\r" + line)
    else:
        sys.stderr.write(line + "\n")
    sys.stderr.flush()


def plot_curve(rows, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if not rows:
        return
    steps = [r["steps"] for r in rows]
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    ax[0].plot(steps, [r["mean_return"] for r in rows])
    ax[0].set_xlabel("environment steps")
    ax[0].set_ylabel("mean episode return (last 100)")
    for world in WORLDS:
        ys = [r.get(f"success_{world}", float("nan")) for r in rows]
        ax[1].plot(steps, ys, label=world)
    ax[1].set_xlabel("environment steps")
    ax[1].set_ylabel("success rate (last 50 per world)")
    ax[1].set_ylim(-0.02, 1.02)
    ax[1].legend()
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def train(args, task, model, title):
    """Runs PPO for args.steps environment steps (or until args.wall seconds pass)."""
    torch.set_num_threads(1)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    dgap = import_dgap()
    os.makedirs(args.out, exist_ok=True)
    stages = sorted(args.stages)
    files = make_scenarios(os.path.join(args.out, "scenarios"), args.scenario_seed,
                           args.scenarios, stages)
    files = {k: [f for f in v if os.path.basename(os.path.dirname(f)) in args.worlds]
             for k, v in files.items()}
    vec = VecEnv(dgap, task, args.envs, files, rng)
    opt = torch.optim.Adam(model.parameters(), lr=args.lr)
    ckpt = os.path.join(args.out, "checkpoint.pt")
    steps, rows, history = 0, [], []
    best, wall_before = -1.0, 0.0
    if args.resume and os.path.exists(ckpt):
        state = torch.load(ckpt)
        model.load_state_dict(state["model"])
        opt.load_state_dict(state["opt"])
        steps, rows, history, best = state["steps"], state["rows"], state["history"], state["best"]
        rng = np.random.default_rng(state["seed_next"])
        vec.rng = rng
        wall_before = rows[-1]["wall"] if rows else 0.0
        print(f"resumed at {steps} steps", file=sys.stderr)
    started = time.time()
    horizon, n = args.horizon, args.envs
    feats = torch.as_tensor(vec.features())
    while steps < args.steps and time.time() - started + wall_before < args.wall:
        # Curriculum: weight of each stage from the fraction of training done.
        # (by steps or by wall time, whichever is further along).
        frac = max(steps / args.steps, (time.time() - started + wall_before) / args.wall)
        vec.set_stages(task.stage_weights(frac, stages))
        buf_obs, buf_act, buf_logp, buf_val, buf_rew, buf_done = [], [], [], [], [], []
        buf_boot = []
        with torch.no_grad():
            for _ in range(horizon):
                mean, std, value = model(feats)
                dist = torch.distributions.Normal(mean, std)
                act = dist.sample()
                logp = dist.log_prob(act).sum(-1)
                rew, done, trunc, finals, finished = vec.step(act.numpy())
                boot = np.zeros(n, dtype=np.float32)
                for i, f in enumerate(finals):
                    if f is not None and trunc[i]:
                        boot[i] = float(model(torch.as_tensor(f[None]))[2][0])
                buf_obs.append(feats)
                buf_act.append(act)
                buf_logp.append(logp)
                buf_val.append(value)
                buf_rew.append(torch.as_tensor(rew) + args.gamma * torch.as_tensor(boot))
                buf_done.append(torch.as_tensor(np.maximum(done, trunc)))
                history.extend(finished)
                feats = torch.as_tensor(vec.features())
            last_val = model(feats)[2]
        steps += horizon * n
        # GAE
        adv = torch.zeros(horizon, n)
        gae = torch.zeros(n)
        for t in reversed(range(horizon)):
            next_val = last_val if t == horizon - 1 else buf_val[t + 1]
            nonterm = 1.0 - buf_done[t]
            delta = buf_rew[t] + args.gamma * next_val * nonterm - buf_val[t]
            gae = delta + args.gamma * args.lam * nonterm * gae
            adv[t] = gae
        ret = adv + torch.stack(buf_val)
        b_obs = torch.cat(buf_obs)
        b_act = torch.cat(buf_act)
        b_logp = torch.cat(buf_logp)
        b_adv = adv.reshape(-1)
        b_ret = ret.reshape(-1)
        b_adv = (b_adv - b_adv.mean()) / (b_adv.std() + 1e-8)
        total = b_obs.shape[0]
        for _ in range(args.epochs):
            perm = torch.randperm(total)
            for s in range(0, total, args.minibatch):
                idx = perm[s:s + args.minibatch]
                mean, std, value = model(b_obs[idx])
                dist = torch.distributions.Normal(mean, std)
                logp = dist.log_prob(b_act[idx]).sum(-1)
                ratio = torch.exp(logp - b_logp[idx])
                a = b_adv[idx]
                pg = -torch.min(ratio * a, torch.clamp(ratio, 1 - args.clip, 1 + args.clip) * a).mean()
                vl = 0.5 * (value - b_ret[idx]).pow(2).mean()
                ent = dist.entropy().sum(-1).mean()
                loss = pg + args.vf * vl - args.ent * ent
                opt.zero_grad()
                loss.backward()
                torch.nn.utils.clip_grad_norm_(model.parameters(), 0.5)
                opt.step()
        # Statistics, curve, checkpoints.
        recent = history[-100:]
        row = {"steps": steps, "wall": time.time() - started + wall_before,
               "mean_return": float(np.mean([h[1] for h in recent])) if recent else float("nan"),
               "episodes": len(history), "std": float(std.mean())}
        for world in WORLDS:
            w = [h for h in history if h[0] == world][-50:]
            row[f"success_{world}"] = (sum(h[3] == "success" for h in w) / len(w)) if w else float("nan")
        rows.append(row)
        score = float(np.nanmean([row[f"success_{w}"] for w in WORLDS]))
        state = {"model": model.state_dict(), "opt": opt.state_dict(), "steps": steps,
                 "rows": rows, "history": history, "best": best,
                 "seed_next": int(rng.integers(1 << 62)), "args": vars(args)}
        if len(history) >= 50 and score > best:
            best = score
            state["best"] = best
            torch.save(state, os.path.join(args.out, "best.pt"))
        torch.save(state, ckpt + ".tmp")
        os.replace(ckpt + ".tmp", ckpt)
        if len(rows) % 5 == 0 or steps >= args.steps:
            plot_curve(rows, os.path.join(args.out, "curve.png"), title)
            with open(os.path.join(args.out, "curve.csv"), "w", newline="") as f:
                wr = csv.DictWriter(f, fieldnames=list(rows[-1].keys()))
                wr.writeheader()
                wr.writerows(rows)
        progress_bar(steps, args.steps, started,
                     f"return {row['mean_return']:7.2f} success e/f/h "
                     f"{row['success_empty']:.2f}/{row['success_factory']:.2f}/{row['success_hospital']:.2f}"
                     f" std {row['std']:.2f}")
    plot_curve(rows, os.path.join(args.out, "curve.png"), title)
    with open(os.path.join(args.out, "curve.csv"), "w", newline="") as f:
        if rows:
            wr = csv.DictWriter(f, fieldnames=list(rows[-1].keys()))
            wr.writeheader()
            wr.writerows(rows)
    print(f"\nstopped at {steps} steps after {(time.time() - started) / 60:.1f} min", file=sys.stderr)


def parser(description):
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--steps", type=int, default=1_000_000, help="environment steps in total")
    p.add_argument("--seed", type=int, default=1, help="seed of torch and the episode sampler")
    p.add_argument("--out", required=True, help="output folder (checkpoints, curve, scenarios)")
    p.add_argument("--resume", action="store_true", help="continue from OUT/checkpoint.pt")
    p.add_argument("--wall", type=float, default=7200.0, help="wall-clock budget [s]")
    p.add_argument("--envs", type=int, default=8, help="environments stepped together")
    p.add_argument("--horizon", type=int, default=128, help="steps per environment per update")
    p.add_argument("--epochs", type=int, default=3)
    p.add_argument("--minibatch", type=int, default=512)
    p.add_argument("--lr", type=float, default=3e-4)
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--lam", type=float, default=0.95)
    p.add_argument("--clip", type=float, default=0.2)
    p.add_argument("--vf", type=float, default=0.5, help="value-loss weight")
    p.add_argument("--ent", type=float, default=0.0, help="entropy bonus weight")
    p.add_argument("--scenarios", type=int, default=30, help="generated scenarios per world")
    p.add_argument("--scenario-seed", type=int, default=180_001,
                   help="root seed of the generated training scenarios (+0/1/2 per world)")
    p.add_argument("--worlds", nargs="+", default=list(WORLDS), choices=WORLDS,
                   help="worlds to train in (a resumed run may narrow them)")
    p.add_argument("--stages", type=int, nargs="+", default=[0, 5, 15],
                   help="curriculum: pedestrians per stage")
    return p
