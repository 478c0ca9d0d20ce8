#!/usr/bin/env python3
"""Checks that a work-weighted MPI partition balances a step's work better than boxes of equal
particle counts: each process's work estimated as a third its share of the owned particles
(the particle pass) and two thirds its share of the listed pairs (the pair passes), from the
summaries' owned_particles_per_process and listed_pairs_per_process.

  partition_balance.py WEIGHTED_RUN_DIR BY_COUNT_RUN_DIR

Prints the balances (most / mean) and exits 1 unless the weighted run's work is the better
balanced of the two and within 3 % of even."""
import json
import os
import sys


def balance(values):
    return max(values) * len(values) / sum(values)


def work_balance(summary):
    owned, pairs = summary["owned_particles_per_process"], summary["listed_pairs_per_process"]
    work = [o / sum(owned) + 2.0 * p / sum(pairs) for o, p in zip(owned, pairs)]
    return balance(work)


runs = {}
for label, folder in zip(("weighted", "by count"), sys.argv[1:3]):
    with open(os.path.join(folder, "summary.json")) as f:
        runs[label] = json.load(f)
    s = runs[label]
    print(f"{label}: processes {s['processes']}, work_weighted_partition {s['work_weighted_partition']}, "
          f"owned {balance(s['owned_particles_per_process']):.4f}, pairs {balance(s['listed_pairs_per_process']):.4f}, "
          f"work {work_balance(s):.4f} (most / mean)")
weighted, by_count = runs["weighted"], runs["by count"]
failures = []
if not weighted["work_weighted_partition"] or by_count["work_weighted_partition"]:
    failures.append("the runs' work_weighted_partition is not true and false")
if not work_balance(weighted) < work_balance(by_count):
    failures.append("the weighted partition balances the work no better than equal counts")
if work_balance(weighted) > 1.03:
    failures.append(f"the weighted partition's work balance {work_balance(weighted):.4f} is above 1.03")
if failures:
    sys.exit("partition_balance: " + "; ".join(failures))
print("partition_balance: the weighted partition balances the work better")
