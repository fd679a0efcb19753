#!/usr/bin/env python3
"""Which mechanics predict holding: the agreement between "Q ≥ 1 for the task" (from
`tendongrasp score` under each passive setting) and "held in MuJoCo"
(`tools/mujoco_hold_test.py --json`).

    python3 tools/hold_agreement.py --bin target/release/tendongrasp \
        --hold HOLD1.json [HOLD2.json ...] [--task axes] [--json] [--threads 2]

Each HOLD file is the `--json` output of the hold test; every grasp in it is found again in
its input (the `source` label `FILE#rank` names the synthesis or fitted-grasp output, looked
for beside the HOLD file and in `--inputs-dir`), written out as a single grasp file (paths made
absolute, fields that are not grasp-file fields dropped) and scored with

    tendongrasp score --grasp G.json --task TASK --json [flags]

for the settings (a) the file's actuators alone, (b) + `--joint-limits`, (c) + the J1 ≤ J2 stops
of the four coupled fingers (a pose with J1 > J2 is then an error, counted as Q = 0 and
reported), (d) `--rigid` J1 of the four fingers. The table gives, per setting, true and false
positives and negatives of Q ≥ 1 against held, and accuracy; `--threshold-weight` adds the
same with the threshold Q ≥ m·g / (task force), the object's weight in units of the task's
1 N.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import tempfile

FINGERS = ["FF", "MF", "RF", "LF"]
SETTINGS = [
    ("(a) actuators only", []),
    ("(b) + joint limits", ["--joint-limits"]),
    ("(c) + J1 <= J2 stops", sum((["--inequality", f"rh_{f}J1 <= rh_{f}J2"] for f in FINGERS), [])),
    ("(d) rigid J1", ["--rigid", ",".join(f"rh_{f}J1" for f in FINGERS)]),
]
GRASP_FIELDS = {"hand", "object", "object_scale", "object_pose", "base_pose", "joints",
                "contacts", "metric", "task", "scores", "rank", "grasp_type"}


def find_input(label, dirs):
    name = label.split("#")[0]
    for d in dirs:
        p = os.path.join(d, name)
        if os.path.isfile(p):
            return p
    raise FileNotFoundError(f"{name} (from {label}) not found in {dirs}")


def grasp_of(path, rank, cache):
    if path not in cache:
        with open(path) as f:
            cache[path] = json.load(f)
    doc = cache[path]
    grasps = doc.get("grasps", [doc])
    for k, g in enumerate(grasps):
        if str(g.get("rank", k + 1)) == str(rank):
            return g
    raise KeyError(f"no grasp of rank {rank} in {path}")


def write_single(g, folder, out):
    g = {k: v for k, v in g.items() if k in GRASP_FIELDS}
    for key in ("hand", "object"):
        if not os.path.isabs(g[key]):
            g[key] = os.path.normpath(os.path.join(folder, g[key]))
    t = g.get("task")
    if t and not os.path.isabs(t) and os.path.isfile(os.path.join(folder, t)):
        g["task"] = os.path.normpath(os.path.join(folder, t))
    with open(out, "w") as f:
        json.dump(g, f)


def score(binary, grasp_path, task, flags):
    p = subprocess.run([binary, "score", "--grasp", grasp_path, "--task", task, "--json"] + flags,
                       capture_output=True, text=True)
    if p.returncode != 0:
        return None, p.stderr.strip().splitlines()[-1] if p.stderr.strip() else f"exit {p.returncode}"
    q = json.loads(p.stdout).get("quality")
    return (q if q is not None else 0.0), None


def table(rows, threshold_of, title):
    lines = [title,
             f"{'setting':<24} {'TP':>4} {'FP':>4} {'TN':>4} {'FN':>4} {'accuracy':>9} {'errors (Q=0)':>13}"]
    for k, (name, _) in enumerate(SETTINGS):
        tp = fp = tn = fn = err = 0
        for r in rows:
            q = r["q"][k]
            err += r["err"][k] is not None
            pred = q is not None and q >= threshold_of(r)
            if pred and r["held"]:
                tp += 1
            elif pred:
                fp += 1
            elif r["held"]:
                fn += 1
            else:
                tn += 1
        n = tp + fp + tn + fn
        lines.append(f"{name:<24} {tp:>4} {fp:>4} {tn:>4} {fn:>4} "
                     f"{(100.0 * (tp + tn) / n if n else 0):>8.1f}% {err:>13}")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", required=True, help="the tendongrasp binary")
    ap.add_argument("--hold", nargs="+", required=True, help="hold-test --json outputs")
    ap.add_argument("--inputs-dir", action="append", default=[],
                    help="where the grasps' outputs are (default: beside each HOLD file)")
    ap.add_argument("--task", default="axes")
    ap.add_argument("--task-force", type=float, default=1.0, help="the task's force (N)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--scores-cache", default=None,
                    help="a JSON file of Q by grasp and setting, read and extended (the scores do "
                         "not depend on the hold test's settings)")
    ap.add_argument("--label", action="append", default=[],
                    help="GROUP=HOLD.json: table rows grouped by the HOLD file (repeatable)")
    args = ap.parse_args()
    groups = {}
    for item in args.label:
        name, path = item.split("=", 1)
        groups[os.path.abspath(path)] = name
    tmp = tempfile.mkdtemp(prefix="hold_agreement_")
    cache, jobs, rows = {}, [], []
    for hold in args.hold:
        with open(hold) as f:
            results = json.load(f)["results"]
        dirs = args.inputs_dir + [os.path.dirname(os.path.abspath(hold))]
        for r in results:
            label = r["source"]
            src = find_input(label, dirs)
            rank = label.split("#")[1] if "#" in label else None
            g = grasp_of(src, rank, cache)
            single = os.path.join(tmp, label.replace("#", "_").replace("/", "_"))
            write_single(g, os.path.dirname(os.path.abspath(src)), single)
            rows.append({"source": label, "group": groups.get(os.path.abspath(hold), "all"),
                         "held": bool(r["held"]), "mass": r.get("mass"),
                         "file_q": r.get("quality"), "path": single,
                         "q": [None] * len(SETTINGS), "err": [None] * len(SETTINGS)})
    cache = {}
    if args.scores_cache and os.path.isfile(args.scores_cache):
        with open(args.scores_cache) as f:
            cache = json.load(f)
    with concurrent.futures.ThreadPoolExecutor(args.threads) as pool:
        futures = {}
        for i, row in enumerate(rows):
            for k, (name, flags) in enumerate(SETTINGS):
                key = f"{row['source']}|{name}"
                if key in cache:
                    row["q"][k], row["err"][k] = cache[key]
                    continue
                futures[pool.submit(score, args.bin, row["path"], args.task, flags)] = (i, k, key)
        for fut in concurrent.futures.as_completed(futures):
            i, k, key = futures[fut]
            q, err = fut.result()
            rows[i]["q"][k] = 0.0 if q is None else q
            rows[i]["err"][k] = err
            cache[key] = [rows[i]["q"][k], err]
    if args.scores_cache:
        with open(args.scores_cache, "w") as f:
            json.dump(cache, f)
    if args.json:
        print(json.dumps(rows, indent=1))
        return
    names = sorted({r["group"] for r in rows})
    for name in names + (["all"] if len(names) > 1 else []):
        sel = [r for r in rows if name == "all" or r["group"] == name]
        held = sum(r["held"] for r in sel)
        print(f"\n{name}: {len(sel)} grasps, {held} held")
        print(table(sel, lambda r: 1.0, "threshold Q >= 1"))
        print(table(sel, lambda r: (r["mass"] or 0) * 9.81 / args.task_force,
                    "threshold Q >= m g / task force (the weight)"))
    errors = {}
    for r in rows:
        for k, e in enumerate(r["err"]):
            if e:
                errors.setdefault(SETTINGS[k][0], []).append(e)
    for name, es in errors.items():
        print(f"{name}: {len(es)} errors, e.g. {es[0]}")


if __name__ == "__main__":
    main()
