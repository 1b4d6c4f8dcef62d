#!/usr/bin/env python3
"""Figures of the corrected-world runs (docs/results/corrected-world.md), read from the run
folders that `sgim run` wrote: python3 analyse.py RUNS_DIR. Standard library only.

Per run: final errors (eval.csv), Fig. 7 shares (policy_sizes.csv), the share of
interest-driven draws per space and strategy (summary.json), how often each procedural
teacher's episodes reach its own space, Omega1/Omega2 places left within R of their
object's start, and the mean policy size per 5,000 episodes (episodes.csv)."""
import csv, json, math, os, sys

R = 0.04
STARTS = {"omega1": (-0.12, 0.0), "omega2": (0.12, 0.0)}
OWN = {"ProceduralTeacher1": "omega1", "ProceduralTeacher2": "omega2",
       "ProceduralTeacher3": "omega3", "ProceduralTeacher4": "omega4",
       "PolicyTeacher0": "omega0", "PolicyTeacher1": "omega1",
       "PolicyTeacher2": "omega2", "PolicyTeacher34": "omega3"}

def run_figures(folder):
    out = {}
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    out["summary"] = summary
    with open(os.path.join(folder, "eval.csv")) as f:
        rows = list(csv.DictReader(f))
    out["final"] = rows[-1]
    out["eval"] = rows
    sizes = {}
    with open(os.path.join(folder, "policy_sizes.csv")) as f:
        for row in csv.DictReader(f):
            sizes.setdefault(row["space"], {})[int(row["size"])] = float(row["share"])
    out["sizes"] = sizes
    path = os.path.join(folder, "episodes.csv")
    if not os.path.exists(path):
        return out
    teacher = {}
    places = {"omega1": [0, 0], "omega2": [0, 0]}
    segment_sizes = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            strategy = row["strategy"]
            name = strategy.split(":")[-1]
            if name in OWN:
                reached = row[OWN[name]] != ""
                t = teacher.setdefault(strategy, [0, 0])
                t[0] += reached
                t[1] += 1
            for space, (sx, sy) in STARTS.items():
                if row[space]:
                    x, y = map(float, row[space].split())
                    places[space][1] += 1
                    places[space][0] += math.hypot(x - sx, y - sy) <= R
            seg = int(row["episode"]) // 5000
            s = segment_sizes.setdefault(seg, [0, 0])
            s[0] += int(row["policy_size"])
            s[1] += 1
    out["teachers"] = teacher
    out["places"] = places
    out["segment_sizes"] = [segment_sizes[k][0] / segment_sizes[k][1] for k in sorted(segment_sizes)]
    return out

AUTONOMOUS = ("policy", "procedure")

def choices(folder):
    """Episodes per goal space, and per space the shares of autonomous strategies, of
    procedure and policy exploration (strategy_choices.csv: uniform + interest draws)."""
    path = os.path.join(folder, "strategy_choices.csv")
    if not os.path.exists(path):
        return None
    per = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            n = int(row["uniform"]) + int(row["interest"])
            per.setdefault(row["space"], {})[row["strategy"]] = n
    total = sum(sum(v.values()) for v in per.values())
    out = {}
    for space, counts in per.items():
        n = sum(counts.values())
        out[space] = {
            "share_of_goals": n / max(total, 1),
            "autonomous": sum(counts.get(a, 0) for a in AUTONOMOUS) / max(n, 1),
            "procedure": counts.get("procedure", 0) / max(n, 1),
            "policy": counts.get("policy", 0) / max(n, 1),
        }
    return out

def summary_table(root):
    """Final errors, mean and sample standard deviation over seeds, per algorithm and mode."""
    groups = {}
    for name in sorted(os.listdir(root)):
        folder = os.path.join(root, name)
        if not os.path.exists(os.path.join(folder, "eval.csv")):
            continue
        algorithm, seed, mode = name.rsplit("-", 2)
        with open(os.path.join(folder, "eval.csv")) as f:
            final = list(csv.DictReader(f))[-1]
        groups.setdefault((algorithm, mode), []).append(final)
    cols = ["global", "omega0", "omega1", "omega2", "omega3", "omega4"]
    print("| algorithm | mode | seeds | " + " | ".join(cols) + " |")
    print("|---|---|---|" + "---|" * len(cols))
    for (algorithm, mode), finals in sorted(groups.items()):
        cells = []
        for c in cols:
            values = [float(f[c]) for f in finals]
            mean = sum(values) / len(values)
            if len(values) > 1:
                std = math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))
                cells.append(f"{mean:.4f} +- {std:.4f}")
            else:
                cells.append(f"{mean:.4f}")
        print(f"| {algorithm} | {mode} | {len(finals)} | " + " | ".join(cells) + " |")
    print()

def main():
    root = sys.argv[1]
    summary_table(root)
    for name in sorted(os.listdir(root)):
        folder = os.path.join(root, name)
        if not os.path.exists(os.path.join(folder, "policy_sizes.csv")):
            continue
        fig = run_figures(folder)
        final = fig["final"]
        print(f"## {name}")
        print("final (nn or exec as run):", {k: round(float(v), 4) for k, v in final.items()
                                             if k in ("episode", "global", "omega0", "omega1", "omega2", "omega3", "omega4")})
        print("seconds:", round(fig["summary"].get("seconds", 0), 1))
        for space in ("omega0", "omega1", "omega4"):
            shares = fig["sizes"].get(space, {})
            if shares:
                mode = max(shares, key=shares.get)
                small = sum(v for k, v in shares.items() if k <= 2)
                print(f"fig7 {space}: mode {mode} ({shares[mode]:.2f}), sizes 1-2 {small:.2f}")
        shares = fig["summary"].get("interest_shares", {})
        for space, per in shares.items():
            top = sorted(per.items(), key=lambda kv: -kv[1])[:4]
            print(f"interest {space}: " + ", ".join(f"{k} {v:.2f}" for k, v in top))
        for strategy, (hit, total) in sorted(fig.get("teachers", {}).items()):
            print(f"own space {strategy}: {hit}/{total} = {hit / max(total, 1):.3f}")
        for space, (near, total) in fig.get("places", {}).items():
            print(f"{space} outcomes within R of the start: {near}/{total} = {near / max(total, 1):.3f}")
        mix = choices(folder)
        if mix:
            for space, m in sorted(mix.items()):
                print(f"goals {space}: {m['share_of_goals']:.3f} of episodes; autonomous {m['autonomous']:.2f}, procedure {m['procedure']:.2f}, policy {m['policy']:.2f}")
        if "segment_sizes" in fig:
            print("mean policy size per 5k:", [round(v, 1) for v in fig["segment_sizes"]])
        print()

if __name__ == "__main__":
    main()
