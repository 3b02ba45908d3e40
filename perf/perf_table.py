#!/usr/bin/env python3
"""Turns the JSON of build/bin/opencv_poly4_perf into one Markdown table, and optionally a PNG chart.

usage: perf/perf_table.py results.json [--png chart.png]

Every figure is the median of the repetitions of one benchmark. Batch rows give ns per 4-tuple;
solvePnP rows give microseconds per call and each method's time relative to POLY4 on the same data.
"""
import argparse
import json
import re
import sys


def medians(path):
    with open(path) as f:
        data = json.load(f)
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name = b["run_name"]
        out[name] = b
    return data.get("context", {}), out


def batch_table(rows):
    paths, sizes, cell = [], [], {}
    for name, b in rows.items():
        m = re.match(r"P4PBatch/solveP4PBatch/path:(\w+)/N:(\d+)", name)
        if not m:
            continue
        path, n = m.group(1), int(m.group(2))
        if path not in paths:
            paths.append(path)
        if n not in sizes:
            sizes.append(n)
        cell[(path, n)] = b["ns_per_tuple"]
    sizes.sort()
    lines = ["| path | " + " | ".join(f"N = {n}" for n in sizes) + " |", "|---" * (len(sizes) + 1) + "|"]
    for p in paths:
        lines.append(f"| {p} | " + " | ".join(f"{cell[(p, n)]:.0f}" if (p, n) in cell else "-" for n in sizes) + " |")
    return lines, paths, sizes, cell


def per_call_us(rows, pattern):
    """{key: {algo: microseconds per call}} for the benchmarks whose name matches `pattern`, whose
    groups are the key's parts and then the method."""
    groups = {}
    for name, b in rows.items():
        m = re.match(pattern, name)
        if not m:
            continue
        *key, algo = m.groups()
        unit = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]]
        groups.setdefault(tuple(key), {})[algo] = b["real_time"] * unit
    return groups


def pnp_table(rows):
    groups = {(scene, int(n)): v for (scene, n), v in
              per_call_us(rows, r"PointsNum_Algo/solvePnP/(\w+)/n:(\d+)/algo:(\w+)").items()}
    lines = ["| scene | n | method | us per call | time / POLY4 |", "|---|---|---|---|---|"]
    for (scene, n), methods in sorted(groups.items(), key=lambda kv: (["nonplanar", "planar", "tag"].index(kv[0][0]), kv[0][1])):
        base = methods.get("POLY4")
        for algo, t in sorted(methods.items(), key=lambda kv: kv[1]):
            ratio = f"{t / base:.2f}" if base else "-"
            lines.append(f"| {scene} | {n} | {algo} | {t:.2f} | {ratio} |")
    return lines, groups


def cases_table(rows):
    """The solvePnP_cases family: mean per call over 64 random problems, by scene, n and noise."""
    groups = {(scene, int(n), noise): v for (scene, n, noise), v in
              per_call_us(rows, r"PointsNum_Algo/solvePnP_cases/(\w+)/n:(\d+)/noise:([\d.]+)/algo:(\w+)").items()}
    if not groups:
        return []
    algos = [a for a in ["POLY4", "AP3P", "EPNP", "SQPNP", "IPPE"] if any(a in g for g in groups.values())]
    lines = ["| scene | n | noise px | " + " | ".join(algos) + " |", "|---" * (3 + len(algos)) + "|"]
    for key in sorted(groups, key=lambda k: (["nonplanar", "planar"].index(k[0]), k[1], float(k[2]))):
        g = groups[key]
        base = g.get("POLY4")
        cells = []
        for a in algos:
            if a not in g:
                cells.append("-")
            elif a == "POLY4" or not base:
                cells.append(f"{g[a]:.2f}")
            else:
                cells.append(f"{g[a]:.2f} ({g[a] / base:.2f}x)")
        lines.append(f"| {key[0]} | {key[1]} | {key[2]} | " + " | ".join(cells) + " |")
    return lines


def ransac_table(rows):
    """The PnPRansac family: ms per call by N and outlier rate, the success rate in brackets, and
    POLY4's speed-up over the fastest OpenCV method that succeeds as often."""
    groups = {}
    for name, b in rows.items():
        m = re.match(r"PnPRansac/solvePnPRansac/n:(\d+)/outliers:(\d+)/algo:(\w+)", name)
        if m:
            unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0}[b["time_unit"]]
            groups.setdefault((int(m.group(1)), int(m.group(2))), {})[m.group(3)] = (b["real_time"] * unit,
                                                                                    b.get("success", float("nan")))
    if not groups:
        return []
    algos = ["POLY4", "RANSAC", "RANSAC_AP3P", "USAC_DEFAULT", "USAC_MAGSAC", "USAC_ACCURATE"]
    lines = ["| N | outliers % | " + " | ".join(algos) + " | fastest OpenCV / POLY4 |", "|---" * (3 + len(algos)) + "|"]
    for key in sorted(groups):
        g = groups[key]
        cells = [f"{g[a][0]:.3g} ({g[a][1] * 100:.0f}%)" if a in g else "-" for a in algos]
        ratio = "-"
        if "POLY4" in g:
            peers = [g[a][0] for a in algos[1:] if a in g and g[a][1] >= g["POLY4"][1]]
            ratio = f"{min(peers) / g['POLY4'][0]:.1f}x" if peers else "-"
        lines.append(f"| {key[0]} | {key[1]} | " + " | ".join(cells) + f" | {ratio} |")
    return lines


def print_tables(rows):
    """every table, in order; returns what the chart needs"""
    lines, paths, sizes, cell = batch_table(rows)
    print("## solveP4PBatch, ns per 4-tuple (one 4-tuple, one choice of L_3, 4 polish steps)\n")
    print("\n".join(lines))
    polish = sorted((int(re.search(r"polish:(\d+)", n).group(1)), b["ns_per_tuple"]) for n, b in rows.items()
                    if "solveP4PBatch_polish" in n)
    if polish:
        print("\ndispatched path, N = 1024, with fewer polish steps: " +
              ", ".join(f"{k} steps {v:.0f} ns" for k, v in polish))
    horn = [(re.search(r"path:(\w+)", n).group(1), b["ns_per_tuple"]) for n, b in rows.items() if "p4pBatchPoses" in n]
    if horn:
        print("\np4pBatchPoses (Horn), ns per pose, N = 1024: " + ", ".join(f"{p} {v:.0f}" for p, v in horn))
    plines, groups = pnp_table(rows)
    print("\n## solvePnP per call (0.5 px noise, no distortion)\n")
    print("\n".join(plines))
    clines = cases_table(rows)
    if clines:
        print("\n## solvePnP, mean per call over 64 random problems (us; in brackets: time / POLY4)\n")
        print("\n".join(clines))
    rlines = ransac_table(rows)
    if rlines:
        print("\n## solvePnPRansac, ms per call (success rate: rotation < 1 deg, translation < 1 %), "
              "1 px, threshold 3 px, confidence 0.999\n")
        print("\n".join(rlines))
    return paths, sizes, cell, groups


def grouped_bars(ax, labels, series, values):
    """one bar per (label, series), grouped by label"""
    width = 0.8 / max(1, len(series))
    for k, name in enumerate(series):
        ax.bar([i + k * width for i in range(len(labels))], [values(label, name) for label in labels], width, label=name)
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(labels))])


def draw_chart(png, paths, sizes, cell, groups):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"\n(matplotlib missing: no chart; apt-get install python3-matplotlib)", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, 2, figsize=(14, 5))
    ax = axes[0]
    grouped_bars(ax, sizes, paths, lambda n, p: cell.get((p, n), 0))
    ax.set_xticklabels([f"N={n}" for n in sizes])
    ax.set_ylabel("ns per 4-tuple")
    ax.set_yscale("log")
    ax.set_title("solveP4PBatch")
    ax.legend()
    ax = axes[1]
    keys = [k for k in sorted(groups) if k[1] == 4]
    algos = sorted({a for k in keys for a in groups[k]})
    grouped_bars(ax, keys, algos, lambda k, a: groups[k].get(a, 0))
    ax.set_xticklabels([f"{k[0]} n={k[1]}" for k in keys])
    ax.set_ylabel("us per solvePnP call")
    ax.set_title("solvePnP, 4 points")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    print(f"\nchart: {png}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("--png")
    args = ap.parse_args()
    context, rows = medians(args.results)
    print(f"# opencv_poly4 benchmarks ({context.get('num_cpus', '?')} CPUs at {context.get('mhz_per_cpu', '?')} MHz; "
          "median of the repetitions)\n")
    paths, sizes, cell, groups = print_tables(rows)
    if args.png:
        draw_chart(args.png, paths, sizes, cell, groups)


if __name__ == "__main__":
    main()
