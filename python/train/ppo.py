# SPDX-License-Identifier: MIT
"""The PPO trainer shared by python/train/rlca.py and python/train/trail.py.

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


# ---------------------------------------------------------------- tasks

STATUS_SUCCESS, STATUS_COLLISION, STATUS_TIMEOUT = 1, 2, 3


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


class TurnPenalty:
    """−weight · min(w, 1) per slot when the direction of the command turns faster than
    `threshold` (w its turn rate over one control period; commands under 0.2 m/s have none)."""

    def __init__(self, n, threshold, weight, dt=0.1):
        self.heading = np.full(n, np.nan)
        self.threshold, self.weight, self.dt = threshold, weight, dt

    def __call__(self, action):
        speed = np.hypot(action[:, 0], action[:, 1])
        heading = np.arctan2(action[:, 1], action[:, 0])
        moving = speed > 0.2
        w = np.abs(wrap(heading - self.heading)) / self.dt
        hit = moving & ~np.isnan(self.heading) & (w > self.threshold)
        self.heading = np.where(moving, heading, np.nan)
        return np.where(hit, -self.weight * np.minimum(np.nan_to_num(w), 1.0), 0.0)

    def restart(self, slots):
        self.heading[slots] = np.nan


class Task:
    """What a policy script provides: the VecEnv options (`features`, `scan_stack`,
    `pedestrians`), the single-observation encoder (tests, export) and the vectorised reward."""
    env_kwargs = {}
    features = None
    timeout_is_terminal = False

    def encode(self, obs):
        raise NotImplementedError

    def start(self, vec):
        """Called once with the VecEnv before the first step."""

    def before(self, vec):
        """Called just before each vec.step (to keep what the reward needs of the
        observation the action was chosen on)."""

    def rewards(self, vec, action):
        """The rewards (n,) float64 of the step just taken with `action` (n, 2) [m/s], read
        from vec's buffers right after vec.step."""
        raise NotImplementedError

    def restart(self, vec, slots):
        """Slots whose episode ended and restarted in the last step."""

    @staticmethod
    def stage_weights(frac, stages):
        """Curriculum: the weight of each pedestrian stage at fraction `frac` of training."""
        if frac < 0.15:
            return {stages[0]: 1.0}
        if frac < 0.35:
            return {stages[0]: 0.3, stages[1]: 0.7}
        return {stages[0]: 0.15, stages[1]: 0.25, stages[-1]: 0.6}


def pool_weights(files, stage_weights, world_weights):
    """The sampling weight of each pool file (a list of (stage, world, path)): its stage's and
    its world's weight, shared evenly by that stage-world's files."""
    count = collections.Counter((k, w) for k, w, _ in files)
    return [stage_weights.get(k, 0.0) * world_weights.get(w, 0.0) / count[(k, w)]
            for k, w, _ in files]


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


def git_revision():
    head = subprocess.run(["git", "-C", ROOT, "rev-parse", "HEAD"], capture_output=True,
                          text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--",
                            "python", "planner/src/baselines"], capture_output=True,
                           text=True).stdout.strip()
    return head + ("+dirty" if dirty else "")


def setup(description, task_cls, net_cls, name):
    """The command line of a trainer script: parse, build the task and network, train."""
    args = parser(description).parse_args()
    dgap = import_dgap()
    train(args, task_cls(dgap), net_cls(), f"{name} (seed {args.seed})")


def train(args, task, model, title):
    """Runs PPO for args.steps environment steps (or until args.wall seconds pass)."""
    torch.set_num_threads(1)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    dgap = import_dgap()
    os.makedirs(args.out, exist_ok=True)
    stages = sorted(args.stages)
    by_stage = make_scenarios(os.path.join(args.out, "scenarios"), args.scenario_seed,
                              args.scenarios, stages)
    files = [(k, os.path.basename(os.path.dirname(f)), f) for k in stages for f in by_stage[k]
             if os.path.basename(os.path.dirname(f)) in args.worlds]
    world_of = np.array([w for _, w, _ in files])
    world_weights = dict(zip(args.worlds, args.world_weights or [1.0] * len(args.worlds)))
    ckpt = os.path.join(args.out, "checkpoint.pt")
    opt = torch.optim.Adam(model.parameters(), lr=args.lr)
    steps, rows, history = 0, [], []
    best, wall_before, vec_seed = -1.0, 0.0, args.seed
    revisions = [git_revision()]
    if args.resume and os.path.exists(ckpt):
        state = torch.load(ckpt)
        model.load_state_dict(state["model"])
        opt.load_state_dict(state["opt"])
        steps, rows, history, best = state["steps"], state["rows"], state["history"], state["best"]
        rng = np.random.default_rng(state["seed_next"])
        vec_seed = int(rng.integers(1 << 62))
        revisions = state.get("revisions", []) + revisions
        wall_before = rows[-1]["wall"] if rows else 0.0
        print(f"resumed at {steps} steps", file=sys.stderr)
    for g in opt.param_groups:
        g["lr"] = args.lr
    vec = dgap.VecEnv([f for _, _, f in files], args.envs, seed=vec_seed, features=task.features,
                      max_speed=1.0, **task.env_kwargs)
    task.start(vec)
    started = time.time()
    horizon, n, size = args.horizon, args.envs, vec.feature_size
    b_obs = torch.zeros(horizon, n, size)
    b_act = torch.zeros(horizon, n, 2)
    b_logp = torch.zeros(horizon, n)
    b_val = torch.zeros(horizon + 1, n)
    b_rew = torch.zeros(horizon, n)
    b_done = torch.zeros(horizon, n)
    ep_return = np.zeros(n)
    ep_len = np.zeros(n, dtype=np.int64)
    features = torch.from_numpy(vec.features)
    final = torch.from_numpy(vec.final_features)
    while steps < args.steps and time.time() - started + wall_before < args.wall:
        # Curriculum: weight of each stage from the fraction of training done
        # (by steps or by wall time, whichever is further along).
        frac = max(steps / args.steps, (time.time() - started + wall_before) / args.wall)
        vec.set_weights(pool_weights(files, task.stage_weights(frac, stages), world_weights))
        with torch.no_grad():
            for t in range(horizon):
                b_obs[t].copy_(features)
                mean, std, value = model(b_obs[t])
                act = mean + std * torch.randn_like(mean)
                b_act[t] = act
                b_logp[t] = torch.distributions.Normal(mean, std).log_prob(act).sum(-1)
                b_val[t] = value
                a = act.numpy().astype(np.float64)
                task.before(vec)
                vec.step(a)
                rew = task.rewards(vec, np.clip(a, -1.0, 1.0))
                status = vec.status
                ended = np.flatnonzero(status != 0)
                done = np.zeros(n, dtype=np.float32)
                if ended.size:
                    timeout = status[ended] == STATUS_TIMEOUT
                    done[ended] = 1.0
                    cut = ended[timeout] if not task.timeout_is_terminal else ended[:0]
                    if cut.size:
                        # A timeout is a truncation: bootstrap from the terminal observation.
                        boot = model(final[torch.from_numpy(cut)])[2].numpy()
                        rew[cut] += args.gamma * boot
                    task.restart(vec, ended)
                ep_return += rew
                ep_len += 1
                for i in ended:
                    outcome = ("running", "success", "collision", "timeout")[status[i]]
                    history.append((str(world_of[vec.ended_scenario[i]]), float(ep_return[i]),
                                    int(ep_len[i]), outcome))
                ep_return[ended] = 0.0
                ep_len[ended] = 0
                b_rew[t] = torch.from_numpy(rew.astype(np.float32))
                b_done[t] = torch.from_numpy(done)
            b_val[horizon] = model(features)[2]
        steps += horizon * n
        # GAE
        adv = torch.zeros(horizon, n)
        gae = torch.zeros(n)
        for t in reversed(range(horizon)):
            nonterm = 1.0 - b_done[t]
            delta = b_rew[t] + args.gamma * b_val[t + 1] * nonterm - b_val[t]
            gae = delta + args.gamma * args.lam * nonterm * gae
            adv[t] = gae
        ret = (adv + b_val[:horizon]).reshape(-1)
        obs_flat = b_obs.reshape(-1, size)
        act_flat = b_act.reshape(-1, 2)
        logp_flat = b_logp.reshape(-1)
        adv_flat = adv.reshape(-1)
        adv_flat = (adv_flat - adv_flat.mean()) / (adv_flat.std() + 1e-8)
        total = obs_flat.shape[0]
        for _ in range(args.epochs):
            perm = torch.randperm(total)
            for s in range(0, total, args.minibatch):
                idx = perm[s:s + args.minibatch]
                mean, std, value = model(obs_flat[idx])
                dist = torch.distributions.Normal(mean, std)
                logp = dist.log_prob(act_flat[idx]).sum(-1)
                ratio = torch.exp(logp - logp_flat[idx])
                a = adv_flat[idx]
                pg = -torch.min(ratio * a, torch.clamp(ratio, 1 - args.clip, 1 + args.clip) * a).mean()
                vl = 0.5 * (value - ret[idx]).pow(2).mean()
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
            w = [h for h in history[-2000:] if h[0] == world][-50:]
            row[f"success_{world}"] = (sum(h[3] == "success" for h in w) / len(w)) if w else float("nan")
        rows.append(row)
        score = float(np.nanmean([row[f"success_{w}"] * world_weights.get(w, 0.0) for w in WORLDS])
                      / np.mean([world_weights.get(w, 0.0) for w in WORLDS]))
        state = {"model": model.state_dict(), "opt": opt.state_dict(), "steps": steps,
                 "rows": rows, "history": history, "best": best, "revisions": revisions,
                 "seed_next": int(rng.integers(1 << 62)), "args": vars(args)}
        # Only once the full crowd is in the mix does a success rate say something.
        if len(history) >= 50 and frac >= 0.35 and score > best:
            best = score
            state["best"] = best
            torch.save(state, os.path.join(args.out, "best.pt"))
        if args.keep_every and steps // args.keep_every > (steps - horizon * n) // args.keep_every:
            torch.save(state, os.path.join(args.out, f"step{steps:07d}.pt"))
        torch.save(state, ckpt + ".tmp")
        os.replace(ckpt + ".tmp", ckpt)
        if len(rows) % 5 == 0 or steps >= args.steps:
            write_curve(rows, args.out, title)
        progress_bar(steps, args.steps, started,
                     f"return {row['mean_return']:7.2f} success e/f/h "
                     f"{row['success_empty']:.2f}/{row['success_factory']:.2f}/{row['success_hospital']:.2f}"
                     f" std {row['std']:.2f}")
    write_curve(rows, args.out, title)
    print(f"\nstopped at {steps} steps after {(time.time() - started) / 60:.1f} min", file=sys.stderr)


def write_curve(rows, out, title):
    plot_curve(rows, os.path.join(out, "curve.png"), title)
    if rows:
        with open(os.path.join(out, "curve.csv"), "w", newline="") as f:
            wr = csv.DictWriter(f, fieldnames=list(rows[-1].keys()))
            wr.writeheader()
            wr.writerows(rows)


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
    p.add_argument("--keep-every", type=int, default=0,
                   help="also keep a copy OUT/stepNNNNNNN.pt each time this many steps pass (0: none)")
    p.add_argument("--ent", type=float, default=0.0, help="entropy bonus weight")
    p.add_argument("--scenarios", type=int, default=30, help="generated scenarios per world")
    p.add_argument("--scenario-seed", type=int, default=180_001,
                   help="root seed of the generated training scenarios (+0/1/2 per world)")
    p.add_argument("--worlds", nargs="+", default=list(WORLDS), choices=WORLDS,
                   help="worlds to train in (a resumed run may narrow them)")
    p.add_argument("--stages", type=int, nargs="+", default=[0, 5, 15],
                   help="curriculum: pedestrians per stage")
    p.add_argument("--world-weights", type=float, nargs="+", default=None,
                   help="sampling weight of each of --worlds (default: equal)")
    return p
