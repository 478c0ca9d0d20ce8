#!/usr/bin/python3
"""Side-by-side report of sphfrac-bench JSON files: perf/RESULTS.md and PNG plots.

Usage: /usr/bin/python3 perf/plot_bench.py --markdown perf/RESULTS.md --plots perf/plots \
           [--note TEXT ...] results/backends/serial-round1.json results/backends/openmp-1-round1.json ...

Each JSON file is the array `sphfrac-bench --json` writes. A run is labelled by its backend
and, for OpenMP, its thread count (openmp-1, openmp-2, ...). Several files of one run are
rounds: each benchmark keeps its fastest round. Sizes are matched by rank: the k-th
particle count of a benchmark in one run sits next to the k-th in the others.
"""
import argparse
import json
import os
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

STAGES = ["gather_only", "neighbor_build", "pair_pass_1", "particle_pass_elastic",
          "particle_pass_dp", "particle_pass_dp_gk", "pair_pass_2", "full_step_block_dp_gk",
          "full_step_specimen"]
FULL_STEP = "full_step_block_dp_gk"


def label_of(record):
    if record["backend"] == "openmp":
        return "openmp-%d" % record["threads"]
    return record["backend"]


def benchmark_of(record):
    """The benchmark's name, with "_3d" for a 3-D particle set (older files: 2-D)."""
    return record["benchmark"] + ("_3d" if record.get("dimension") == 3 else "")


def label_order(label):
    backend, _, threads = label.partition("-")
    rank = {"serial": 0, "openmp": 1, "cuda": 2}.get(backend, 3)
    return (rank, int(threads) if threads else 0)


def load(paths):
    """({(benchmark, label): [records sorted by particles]}, [slowest / fastest seconds]).
    A benchmark measured in several rounds (the same run and N in more than one file) keeps
    its fastest round: on a shared machine the slow rounds are other work, not the code."""
    rounds = defaultdict(list)
    for path in paths:
        with open(path) as f:
            for record in json.load(f):
                rounds[(benchmark_of(record), label_of(record), record["particles"])].append(record)
    runs = defaultdict(list)
    spreads = []
    for (benchmark, label, _), records in rounds.items():
        seconds = [r["seconds"] for r in records]
        runs[(benchmark, label)].append(min(records, key=lambda r: r["seconds"]))
        if len(records) > 1:
            spreads.append(max(seconds) / min(seconds))
    for records in runs.values():
        records.sort(key=lambda r: r["particles"])
    return runs, spreads


def rounds_note(spreads):
    if not spreads:
        return None
    spreads = sorted(spreads)
    return ("Each value is the fastest of the rounds of its run and N; the slowest round took "
            "%.0f %% longer in the median case and at most %.0f %% (%d benchmarks)"
            % (100 * (spreads[len(spreads) // 2] - 1), 100 * (spreads[-1] - 1), len(spreads)))


def ratio_columns(labels):
    """Pairs (numerator, denominator) worth a ratio column: more threads over fewer,
    OpenMP-1 over Serial, CUDA over the widest OpenMP."""
    openmp = [l for l in labels if l.startswith("openmp-")]
    pairs = []
    if len(openmp) > 1:
        pairs.append((openmp[-1], openmp[0]))
    if "serial" in labels and openmp:
        pairs.append((openmp[0], "serial"))
    if "cuda" in labels and (openmp or "serial" in labels):
        pairs.append(("cuda", openmp[-1] if openmp else "serial"))
    return pairs


def fmt(value, pattern="%.3g"):
    return "-" if value is None else pattern % value


def write_markdown(path, runs, labels, notes):
    pairs = ratio_columns(labels)
    widest = [l for l in labels if l.startswith("openmp-")][-1:] or labels[-1:]
    lines = ["# sphfrac-bench results", "",
             "Written by `perf/plot_bench.py`, for RESULTS.md from `perf/compare-backends.sh` (perf/README.md explains every number). "
             "Throughput is in million particle-steps per second (particles / median seconds of "
             "one call); ratios divide two columns of the same row, measured in the same session.",
             ""]
    lines += ["- " + n for n in notes]
    lines += ["", "## STREAM triad (GB/s)", "", "| | " + " | ".join(labels) + " |",
              "|---|" + "---|" * len(labels),
              "| stream_triad | " + " | ".join(
                  fmt(runs[("stream_triad", l)][0]["gb_per_s"], "%.1f") if runs.get(("stream_triad", l))
                  else "-" for l in labels) + " |", ""]
    for suffix, heading in (("", "N = %s (block; the specimen has about as many)"),
                            ("_3d", "3-D, N = %s (cubic block; the prism has about as many)")):
        lines += size_tables(runs, labels, pairs, widest, suffix, heading)
    lines += ["## Plots", "", "![throughput](plots/throughput_vs_n.png)", "",
              "![bandwidth](plots/bandwidth_vs_n.png)", ""]
    with open(path, "w") as f:
        f.write("\n".join(lines))


def size_tables(runs, labels, pairs, widest, suffix, heading):
    """One table per size of the benchmarks named stage + suffix (3-D: "_3d")."""
    lines = []
    stages = [s + suffix for s in STAGES]
    full_step = FULL_STEP + suffix
    sizes = max(len(runs.get((s, l), [])) for s in stages for l in labels)
    for k in range(sizes):
        block = [runs[(full_step, l)][k] for l in labels if len(runs.get((full_step, l), [])) > k]
        n = block[0]["particles"] if block else "?"
        lines += ["## " + heading % n, ""]
        header = ["benchmark"] + labels + ["%s / %s" % p for p in pairs] + \
                 ["share of step (%s)" % widest[0], "pairs/s vs gather-only (%s)" % widest[0]]
        lines += ["| " + " | ".join(header) + " |", "|---|" + "---|" * (len(header) - 1)]
        for stage in stages:
            row = {l: runs[(stage, l)][k] for l in labels if len(runs.get((stage, l), [])) > k}
            if not row:
                continue
            cells = [stage] + [fmt(row[l]["particle_steps_per_s"] * 1e-6) if l in row else "-"
                               for l in labels]
            for num, den in pairs:
                ok = num in row and den in row
                cells.append(fmt(row[num]["particle_steps_per_s"] / row[den]["particle_steps_per_s"],
                                 "%.2f") if ok else "-")
            w = row.get(widest[0])
            step = runs.get((full_step, widest[0]), [])
            share = w["seconds"] / step[k]["seconds"] if w and len(step) > k and stage != "full_step_specimen" + suffix \
                else None
            cells.append(fmt(share, "%.3f"))
            cells.append(fmt(w["ratio_to_gather_only"], "%.3f") if w else "-")
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    return lines


def plot(plot_dir, runs, labels):
    os.makedirs(plot_dir, exist_ok=True)
    fig, axes = plt.subplots(3, 3, figsize=(12, 9), sharex=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, stage in zip(axes.flat, STAGES):
        for colour, label in zip(colours, labels):
            for suffix, style, name in (("", "o-", label), ("_3d", "s--", label + " 3-D")):
                records = runs.get((stage + suffix, label), [])
                if records:
                    ax.loglog([r["particles"] for r in records],
                              [r["particle_steps_per_s"] for r in records], style, color=colour, label=name)
        ax.set_title(stage, fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    for ax in axes[:, 0]:
        ax.set_ylabel("particle-steps / s")
    for ax in axes[-1, :]:
        ax.set_xlabel("particles N")
    axes.flat[0].legend(fontsize=8)
    fig.suptitle("sphfrac-bench: throughput vs N per backend, 2-D solid and 3-D dashed (higher is better)")
    fig.tight_layout()
    fig.savefig(os.path.join(plot_dir, "throughput_vs_n.png"), dpi=70)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 5))
    for colour, label in zip(colours, labels):
        for stage, style in [("gather_only", "o-"), ("pair_pass_1", "s--"), ("full_step_block_dp_gk", "^:")]:
            records = runs.get((stage, label), [])
            if records:
                ax.semilogx([r["particles"] for r in records], [r["gb_per_s"] for r in records],
                            style, color=colour, label="%s %s" % (label, stage))
        stream = runs.get(("stream_triad", label))
        if stream:
            ax.axhline(stream[0]["gb_per_s"], color=colour, alpha=0.5, label="%s STREAM triad" % label)
    ax.set_xlabel("particles N")
    ax.set_ylabel("estimated GB/s (perf/README.md byte model)")
    ax.set_title("Estimated memory traffic vs the STREAM triad")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(plot_dir, "bandwidth_vs_n.png"), dpi=70)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json", nargs="+", help="sphfrac-bench --json files")
    parser.add_argument("--markdown", required=True, help="RESULTS.md to write")
    parser.add_argument("--plots", required=True, help="folder for the PNG files")
    parser.add_argument("--note", action="append", default=[], help="a line for the header")
    args = parser.parse_args()
    runs, spreads = load(args.json)
    labels = sorted({label for _, label in runs}, key=label_order)
    notes = args.note + [n for n in [rounds_note(spreads)] if n]
    write_markdown(args.markdown, runs, labels, notes)
    plot(args.plots, runs, labels)


if __name__ == "__main__":
    main()
