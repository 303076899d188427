#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Exports a trained policy for the C++ forward pass (planner/weights/README.md).

    python3 python/train/export.py rlca  /tmp/train-rlca  [--checkpoint best|last]
    python3 python/train/export.py trail /tmp/train-trail [--checkpoint best|last]

Writes planner/weights/NAME.bin (the actor's float32 tensors, little-endian, in header order),
planner/weights/NAME.json (shapes, offsets, provenance: seed, steps, git revision, final
returns and success rates), copies the learning curve to planner/weights/NAME_curve.png and
records test vectors (features of real observations along an episode of a committed scenario,
and the torch output for each) in tests/planner/data/NAME_vectors.txt for the C++ test.
"""

import argparse
import hashlib
import json
import os
import shutil
import subprocess
import sys

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ppo  # noqa: E402

ACTOR_PREFIXES = {
    "rlca": ("trunk.", "mu."),
    "trail": ("stem.", "l1.", "l2.", "l3.", "head.", "fc.", "pi1.", "pi2."),
}
VECTOR_SCENARIOS = ("scenarios/empty/empty_00.yaml", "scenarios/hospital/hospital_00.yaml")


def load(name, out, which):
    if name == "rlca":
        import rlca as mod
        model, task_cls = mod.RlcaNet(), mod.RlcaTask
    else:
        import trail as mod
        model, task_cls = mod.TrailNet(), mod.TrailTask
    path = {"best": os.path.join(out, "best.pt"), "last": os.path.join(out, "checkpoint.pt")}.get(
        which, os.path.join(out, which))
    if not os.path.isfile(path):
        print(f"export.py: --checkpoint {which}: no such checkpoint {path}", file=sys.stderr)
        sys.exit(2)
    state = torch.load(path)
    model.load_state_dict(state["model"])
    model.eval()
    return model, task_cls, state, path


def record_vectors(model, task, dgap, per_scenario=4, every=25):
    """Features of `per_scenario` observations, `every` steps apart, along an episode of each
    VECTOR_SCENARIOS file driven by the policy's mean; the torch outputs for them."""
    xs = []
    for rel in VECTOR_SCENARIOS:
        env = dgap.Env(os.path.join(ppo.ROOT, rel), reward=lambda o, a, i: 0.0, **task.env_kwargs)
        obs, info = env.reset()
        taken, step = 0, 0
        while info.get("outcome") is None and taken < per_scenario:
            x = task.encode(obs)
            if step % every == 0:
                xs.append(x)
                taken += 1
            with torch.no_grad():
                a = model.policy(torch.as_tensor(x[None]))[0].numpy()
            obs, _, _, _, info = env.step(np.array([a[0], a[1], 0.0]))
            step += 1
    xs = np.stack(xs)
    with torch.no_grad():
        ys = model.policy(torch.as_tensor(xs)).numpy()
    return xs, ys


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("name", choices=sorted(ACTOR_PREFIXES))
    p.add_argument("out", help="the training folder (--out of the trainer)")
    p.add_argument("--checkpoint", default="best",
                   help="best, last, or a file in OUT (a kept copy, e.g. step0450000.pt)")
    p.add_argument("--weights-dir", default=None,
                   help="write NAME.json/.bin here instead of planner/weights, and no curve or "
                        "test vectors (to benchmark a candidate with DGAP_DATA_DIR)")
    p.add_argument("--note", default="", help="free text stored as provenance.note")
    args = p.parse_args()
    torch.set_num_threads(1)
    dgap = ppo.import_dgap()
    model, task_cls, state, ckpt = load(args.name, args.out, args.checkpoint)
    task = task_cls(dgap)
    weights_dir = args.weights_dir or os.path.join(ppo.ROOT, "planner", "weights")
    os.makedirs(weights_dir, exist_ok=True)
    tensors, blobs, offset = [], [], 0
    for key, value in model.state_dict().items():
        if not key.startswith(ACTOR_PREFIXES[args.name]):
            continue
        a = value.detach().cpu().numpy().astype("<f4")
        tensors.append({"name": key, "shape": list(a.shape), "offset": offset})
        blobs.append(a.tobytes())
        offset += a.nbytes
    data = b"".join(blobs)
    with open(os.path.join(weights_dir, args.name + ".bin"), "wb") as f:
        f.write(data)
    rows = state["rows"]
    last = rows[-1] if rows else {}
    last_run = torch.load(os.path.join(args.out, "checkpoint.pt"))
    # The training code's revisions (one per run, a resumed run appends); older checkpoints
    # lack them, and then the export's own revision stands in, marked "(export time)".
    revision = last_run.get("revisions") or [
        subprocess.run(["git", "-C", ppo.ROOT, "rev-parse", "HEAD"], capture_output=True,
                       text=True).stdout.strip() + " (export time)"]
    header = {
        "format": "dgap-weights",
        "version": 1,
        "architecture": args.name,
        "dtype": "float32",
        "byte_order": "little",
        "data": args.name + ".bin",
        "bytes": len(data),
        "sha256": hashlib.sha256(data).hexdigest(),
        "tensors": tensors,
        "provenance": {
            "trainer": f"python/train/{args.name}.py",
            "note": args.note,
            "checkpoint": args.checkpoint,
            "seed": state["args"]["seed"],
            "steps": state["steps"],
            "training_steps_total": last_run["steps"],
            "training_wall_seconds": float(last_run["rows"][-1]["wall"]) if last_run["rows"] else 0.0,
            "git_revision": revision,
            "episodes": len(state["history"]),
            "final_mean_return": last.get("mean_return"),
            "final_success": {w: last.get(f"success_{w}") for w in ppo.WORLDS},
            "best_mean_success": state["best"],
            "log_std": model.log_std.detach().numpy().tolist(),
            "hyperparameters": {k: state["args"][k] for k in (
                "envs", "horizon", "epochs", "minibatch", "lr", "gamma", "lam", "clip", "vf",
                "ent", "scenarios", "scenario_seed", "stages", "worlds", "world_weights") if k in state["args"]},
        },
    }
    with open(os.path.join(weights_dir, args.name + ".json"), "w") as f:
        json.dump(header, f, indent=1)
        f.write("\n")
    if args.weights_dir:
        print(f"{args.name}: {len(data)} bytes from {ckpt} ({state['steps']} steps) in {weights_dir}")
        return
    curve = os.path.join(args.out, "curve.png")
    if os.path.exists(curve):
        shutil.copy(curve, os.path.join(weights_dir, args.name + "_curve.png"))
    csv_path = os.path.join(args.out, "curve.csv")
    if os.path.exists(csv_path):
        shutil.copy(csv_path, os.path.join(weights_dir, args.name + "_curve.csv"))
    xs, ys = record_vectors(model, task, dgap)
    vec_dir = os.path.join(ppo.ROOT, "tests", "planner", "data")
    os.makedirs(vec_dir, exist_ok=True)
    with open(os.path.join(vec_dir, args.name + "_vectors.txt"), "w") as f:
        f.write(f"# {args.name}: cases, input size, output size; then per case the inputs and the "
                f"torch outputs (python/train/export.py)\n")
        f.write(f"{len(xs)} {xs.shape[1]} {ys.shape[1]}\n")
        for x, y in zip(xs, ys):
            f.write(" ".join(f"{v:.9g}" for v in x) + "\n")
            f.write(" ".join(f"{v:.9g}" for v in y) + "\n")
    print(f"{args.name}: {len(tensors)} tensors, {len(data)} bytes from {ckpt} "
          f"({state['steps']} steps); {len(xs)} test vectors")


if __name__ == "__main__":
    main()
