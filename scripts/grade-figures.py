#!/usr/bin/env python3
"""Figures and numbers of an ANSUR II grading run (scripts/grade-ansur.sh).

usage: grade-figures.py OPEN/grade.csv CLOSED/grade.csv OUT_DIR

Writes OUT_DIR/grading-gaps.png (histogram of the worst gap per row, in and
out of the population's range, open and closed loop),
OUT_DIR/grading-requested-achieved.png (requested vs achieved per size, open
loop) and OUT_DIR/grading-flips.png (folded triangles per body), and prints
the numbers docs/grading.md quotes, as Markdown.
"""
import csv
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def requested_sizes(rows):
    sizes = [c[: -len("_requested")] for c in rows[0] if c.endswith("_requested")]
    return [s for s in sizes if any(r[s + "_requested"] for r in rows)]


def graded(rows):
    return [r for r in rows if r["max_gap"] != ""]


def split(rows):
    inside = [r for r in graded(rows) if r["in_range"] == "1"]
    outside = [r for r in graded(rows) if r["in_range"] == "0"]
    return inside, outside


def quantile(values, q):
    if not values:
        return float("nan")
    values = sorted(values)
    at = q * (len(values) - 1)
    low = int(at)
    high = min(low + 1, len(values) - 1)
    return values[low] + (values[high] - values[low]) * (at - low)


def gap_line(label, rows):
    gaps = [float(r["max_gap"]) for r in rows]
    if not gaps:
        return f"| {label} | 0 | | | | | |"
    within2 = sum(g <= 2.0 for g in gaps)
    within05 = sum(g <= 0.5 for g in gaps)
    return (f"| {label} | {len(gaps)} | {statistics.median(gaps):.2f} | {quantile(gaps, 0.95):.2f} | "
            f"{max(gaps):.2f} | {within2} | {within05} |")


def per_size_line(label, rows, sizes):
    cells = []
    for s in sizes:
        gaps = [abs(float(r[s + "_gap"])) for r in rows if r[s + "_gap"] != ""]
        cells.append(f"{statistics.mean(gaps):.2f} / {max(gaps):.2f}" if gaps else "")
    return f"| {label} | " + " | ".join(cells) + " |"


def gap_histogram(open_rows, closed_rows, path):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, rows, title in ((axes[0], open_rows, "open loop"), (axes[1], closed_rows, "closed loop")):
        inside, outside = split(rows)
        top = max([float(r["max_gap"]) for r in graded(rows)] + [0.1])
        bins = [top * i / 40 for i in range(41)]
        ax.hist([float(r["max_gap"]) for r in inside], bins=bins, alpha=0.7,
                label=f"in range ({len(inside)})")
        ax.hist([float(r["max_gap"]) for r in outside], bins=bins, alpha=0.7,
                label=f"out of range ({len(outside)})")
        ax.set_xlabel("worst |achieved - requested| per woman, mm")
        ax.set_ylabel("women")
        ax.set_title(f"ANSUR II, {title}")
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def requested_achieved(rows, sizes, path):
    """Top row: achieved against requested; bottom row: the same points as
    achieved - requested, where millimetres can be seen."""
    fig, axes = plt.subplots(2, len(sizes), figsize=(4 * len(sizes), 7.5), squeeze=False)
    inside, outside = split(rows)
    for column, s in enumerate(sizes):
        top, bottom = axes[0][column], axes[1][column]
        for group, label in ((inside, "in range"), (outside, "out of range")):
            pts = [(float(r[s + "_requested"]), float(r[s + "_achieved"])) for r in group
                   if r[s + "_requested"] and r[s + "_achieved"]]
            top.scatter([p[0] for p in pts], [p[1] for p in pts], s=3, alpha=0.5, label=label)
            bottom.scatter([p[0] for p in pts], [p[1] - p[0] for p in pts], s=3, alpha=0.5, label=label)
        lo = min(float(r[s + "_requested"]) for r in graded(rows))
        hi = max(float(r[s + "_requested"]) for r in graded(rows))
        top.plot([lo, hi], [lo, hi], "k-", lw=0.8)
        bottom.axhline(0, color="k", lw=0.8)
        top.set_ylabel(f"{s} achieved, mm")
        top.set_title(s)
        top.legend(markerscale=4)
        bottom.set_xlabel(f"{s} requested, mm")
        bottom.set_ylabel("achieved - requested, mm")
    fig.suptitle("ANSUR II women: requested vs achieved per size (open loop)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def flips_histogram(rows, path):
    inside, outside = split(rows)
    fig, ax = plt.subplots(figsize=(6, 4))
    top = max([int(r["flipped_triangles"]) for r in graded(rows)] + [1])
    bins = list(range(0, top + 2, max(1, (top + 1) // 40)))
    ax.hist([[int(r["flipped_triangles"]) for r in inside], [int(r["flipped_triangles"]) for r in outside]],
            bins=bins, label=["in range", "out of range"], stacked=True)
    ax.set_yscale("log")
    ax.set_xlabel("triangles folded (normal turned > 120 degrees from the reference's)")
    ax.set_ylabel("women")
    ax.set_title("Plausibility of the graded bodies (open loop)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    open_rows, closed_rows = read_rows(sys.argv[1]), read_rows(sys.argv[2])
    out = sys.argv[3]
    sizes = requested_sizes(open_rows)
    gap_histogram(open_rows, closed_rows, f"{out}/grading-gaps.png")
    requested_achieved(open_rows, sizes, f"{out}/grading-requested-achieved.png")
    flips_histogram(open_rows, f"{out}/grading-flips.png")

    print(f"rows {len(open_rows)}, graded {len(graded(open_rows))}, requested sizes {', '.join(sizes)}\n")
    print("| rows | women | median max gap mm | p95 | max | within 2 mm | within 0.5 mm |")
    print("|---|---|---|---|---|---|---|")
    for rows, mode in ((open_rows, "open loop"), (closed_rows, "closed loop")):
        inside, outside = split(rows)
        print(gap_line(f"{mode}, in range", inside))
        print(gap_line(f"{mode}, out of range", outside))
    print("\nmean / max |gap| per size, mm\n")
    print("| rows | " + " | ".join(sizes) + " |")
    print("|---|" + "---|" * len(sizes))
    for rows, mode in ((open_rows, "open loop"), (closed_rows, "closed loop")):
        inside, outside = split(rows)
        print(per_size_line(f"{mode}, in range", inside, sizes))
        print(per_size_line(f"{mode}, out of range", outside, sizes))
    print("\nplausibility (open loop)\n")
    print("| rows | women | flagged | median folded | p90 | max | median volume l |")
    print("|---|---|---|---|---|---|---|")
    for label, group in zip(("in range", "out of range"), split(open_rows)):
        flips = [int(r["flipped_triangles"]) for r in group]
        volume = [float(r["volume_l"]) for r in group]
        if flips:
            print(f"| {label} | {len(group)} | {sum(f > 0 for f in flips)} | {statistics.median(flips):.0f} | "
                  f"{quantile(flips, 0.9):.0f} | {max(flips)} | {statistics.median(volume):.1f} |")


if __name__ == "__main__":
    main()
