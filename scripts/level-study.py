#!/usr/bin/env python3
"""Evaluates hip / bust level rules on the profiles study_levels writes
(docs/measurements.md "Levels on flat profiles").

  build/release/bin/study_levels /tmp/levels-study
  scripts/level-study.py /tmp/levels-study hip|bust [rule ...]

Prints the mean / max |girth error| against the truth per group of bodies
(30 public scans, each degraded variant of six of them, the stance scans,
the phantom over 0.3-2 mm noise) for a grid of rules, best first (ranked by
the worst group mean over 4 mm, then the worst max), then the pipeline's own
figures ("today": the M line study_levels wrote), and per body the level and
girth errors of the rules named on the command line.

A study file: "T hipZ hip bustZ bust" (truth, body frame), "M ..." (the
pipeline's levels and girths, noise), "H z backY meshGirth pointsGirth"
(hip range) and "B z frontY pointsGirth meshGirth" (breast area) every 0.25 mm.
"""
import glob, math, os, sys

EDGE_MM = 5.0          # MeasureOptions::bustEdgeMargin
RING_DEFICIT_MM = 5.5  # measure step's bust_ring_deficit


def load(path):
    rec = {"name": os.path.basename(path)[:-4], "H": [], "B": []}
    for line in open(path):
        f = line.split()
        if f[0] == "T":
            rec["true"] = dict(hipZ=float(f[1]), hip=float(f[2]), bustZ=float(f[3]), bust=float(f[4]))
        elif f[0] == "M":
            rec["ours"] = dict(hipZ=float(f[1]), hip=float(f[2]), bustZ=float(f[3]), bust=float(f[4]))
            rec["noise"] = float(f[5])
        else:
            rec[f[0]].append(tuple(float(v) for v in f[1:]))
    return rec


def group(name):
    """clean-fNNN -> "clean", n1.6-f001 -> "n1.6", stance-s002 -> "stance"."""
    kind = name.split("-")[0]
    return "stance" if kind == "stance" else "phantom" if kind == "phantom" else kind


def interp(samples, z, col):
    zs = [s[0] for s in samples]
    if z <= zs[0]: return samples[0][col]
    if z >= zs[-1]: return samples[-1][col]
    step = zs[1] - zs[0]
    i = min(int((z - zs[0]) / step), len(zs) - 2)
    t = (z - zs[i]) / step
    return samples[i][col] * (1 - t) + samples[i + 1][col] * t


def smooth(values, half):
    if half <= 0: return list(values)
    out = []
    for i in range(len(values)):
        lo, hi = max(0, i - half), min(len(values), i + half + 1)
        out.append(sum(values[lo:hi]) / (hi - lo))
    return out


def prepared(samples, kind, smooth_mm):
    """Heights, the profile oriented so that its extreme is a maximum (hip:
    most posterior y, bust: most anterior), smoothed, and the first sample the
    search may use (bust: past a most anterior sample on the area's low edge,
    a clipped slope, as BodyMeasurer::bustLevel does)."""
    zs = [s[0] for s in samples]
    step = zs[1] - zs[0]
    ys = smooth([(1 if kind == "hip" else -1) * s[1] for s in samples], int(round(smooth_mm / step)))
    start = 0
    if kind == "bust":
        margin = int(math.ceil(EDGE_MM / step))
        while True:
            peak = max(range(start, len(ys)), key=lambda i: ys[i])
            if not (peak < start + margin and start + margin < len(ys)): break
            start = peak + margin
    return zs, ys, start


def run_around(values, peak, floor, start=0):
    first = last = peak
    while first > start and values[first - 1] >= floor: first -= 1
    while last + 1 < len(values) and values[last + 1] >= floor: last += 1
    return first, last


def plateau_rule(kind, tol, share=0.5, smooth_mm=0.0):
    """Level at `share` of the way up the run of heights whose extreme y is
    within tol of the extreme (tol 0: the single extreme)."""
    def rule(samples):
        zs, ys, start = prepared(samples, kind, smooth_mm)
        peak = max(range(start, len(ys)), key=lambda i: ys[i])
        first, last = run_around(ys, peak, ys[peak] - tol, start)
        return zs[first] + share * (zs[last] - zs[first])
    return rule


def centroid_rule(kind, tol, smooth_mm=0.0, power=1.0):
    """Centroid of the profile's excess over (extreme - tol)."""
    def rule(samples):
        zs, ys, start = prepared(samples, kind, smooth_mm)
        floor = max(ys[start:]) - tol
        w = [max(0.0, y - floor) ** power if i >= start else 0.0 for i, y in enumerate(ys)]
        return sum(wi * z for wi, z in zip(w, zs)) / sum(w)
    return rule


def upper_edge_extrapolated(kind, tols, smooth_mm=0.0):
    """The run's upper end for several tolerances t, fitted as z0 + c sqrt(t)
    (a parabolic flank above the apex) and taken at t = 0."""
    def rule(samples):
        zs, ys, start = prepared(samples, kind, smooth_mm)
        peak = max(range(start, len(ys)), key=lambda i: ys[i])
        xs = [math.sqrt(t) for t in tols]
        us = [zs[run_around(ys, peak, ys[peak] - t, start)[1]] for t in tols]
        mx, mu = sum(xs) / len(xs), sum(us) / len(us)
        c = sum((x - mx) * (u - mu) for x, u in zip(xs, us)) / sum((x - mx) ** 2 for x in xs)
        return mu - c * mx
    return rule


def girth_at(kind, estimator):
    """hip: the body mesh's girth; bust: the points' hull ("points") or the
    mesh's girth plus the ring deficit ("mesh")."""
    if kind == "hip": return lambda samples, z: interp(samples, z, 2)
    if estimator == "points": return lambda samples, z: interp(samples, z, 2)
    return lambda samples, z: interp(samples, z, 3) + RING_DEFICIT_MM


def rules_for(kind):
    rules = {}
    estimators = ("mesh", "points") if kind == "bust" else ("mesh",)
    tols = (0.2, 0.3, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0)
    for est in estimators:
        rules[f"{est} extreme"] = (plateau_rule(kind, 0.0), est)
        for tol in tols:
            for share in (0.5, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 1.0):
                for sm in (0.0, 2.0, 4.0):
                    rules[f"{est} plateau t{tol} f{share} s{sm}"] = (plateau_rule(kind, tol, share, sm), est)
        for tol in (0.5, 1.0, 2.0, 3.0):
            for p in (1.0, 2.0):
                rules[f"{est} centroid t{tol} p{p}"] = (centroid_rule(kind, tol, 0.0, p), est)
        for ts in ((0.25, 0.5, 1.0), (0.5, 1.0, 2.0), (1.0, 2.0, 3.0)):
            rules[f"{est} upper-extrap {ts}"] = (upper_edge_extrapolated(kind, ts), est)
    return rules


def evaluate(recs, kind, rule, est):
    girth = girth_at(kind, est)
    out = []
    for r in recs:
        samples = r["H" if kind == "hip" else "B"]
        z = rule(samples)
        out.append((r["name"], z - r["true"][kind + "Z"], girth(samples, z) - r["true"][kind]))
    return out


def summary(results):
    groups = {}
    for name, dz, dg in results:
        groups.setdefault(group(name), []).append(abs(dg))
    return {g: (sum(v) / len(v), max(v)) for g, v in groups.items()}


def main():
    if len(sys.argv) < 3 or sys.argv[2] not in ("hip", "bust"):
        sys.exit(__doc__)
    recs = [load(p) for p in sorted(glob.glob(os.path.join(sys.argv[1], "*.txt")))]
    kind, named = sys.argv[2], sys.argv[3:]
    rules = rules_for(kind)
    today = [(r["name"], r["ours"][kind + "Z"] - r["true"][kind + "Z"], r["ours"][kind] - r["true"][kind])
             for r in recs]
    rows = [(name, summary(evaluate(recs, kind, rule, est))) for name, (rule, est) in rules.items()]
    order = [g for g in ("clean", "floor", "all", "n1.2", "n1.6", "n2.0", "stance", "phantom")
             if any(group(r["name"]) == g for r in recs)]
    def rank(s): return (max(s[g][0] for g in order) > 4.0, max(s[g][1] for g in order))
    print("%-36s" % "rule (mean / max |girth error|, mm)" + "".join("%13s" % g for g in order))
    for name, s in sorted(rows, key=lambda r: rank(r[1]))[:30] + [("today", summary(today))]:
        print("%-36s" % name + "".join(" %5.2f/%5.2f" % s[g] for g in order))
    for name in named:
        print("==", name)
        res = today if name == "today" else evaluate(recs, kind, *rules[name])
        for n, dz, dg in res:
            print("  %-16s level %+6.1f girth %+6.1f" % (n, dz, dg))


if __name__ == "__main__":
    main()
