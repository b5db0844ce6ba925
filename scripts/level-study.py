#!/usr/bin/env python3
"""Evaluates hip / bust level rules on the profiles study_levels writes.

  build/release/bin/study_levels /tmp/levels-study
  scripts/level-study.py /tmp/levels-study [hip|bust] [rule ...]

Prints, per group of bodies (clean public scans, degraded ones, stance scans,
phantoms), the mean and max |girth error| against the truth for each rule,
and per body the level and girth errors of the rules named on the line.
"""
import glob, math, os, sys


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
    kind = name.split("-")[0]
    return {"clean": "clean", "stance": "stance", "phantom": "phantom"}.get(kind, "degraded")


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


def run_around(values, peak, floor):
    first = last = peak
    while first > 0 and values[first - 1] >= floor: first -= 1
    while last + 1 < len(values) and values[last + 1] >= floor: last += 1
    return first, last


def plateau_rule(tol, frac=0.5, smooth_mm=0.0, noise_k=0.0, contiguous=True, direction=+1):
    """Level at `frac` of the way up the run of heights whose extreme y is within
    tol (+ noise_k * noise) of the extreme, on a profile smoothed over smooth_mm."""
    def rule(samples, noise):
        zs = [s[0] for s in samples]
        ys = [direction * s[1] for s in samples]
        step = zs[1] - zs[0]
        ys = smooth(ys, int(round(smooth_mm / step)))
        peak = max(range(len(ys)), key=lambda i: ys[i])
        floor = ys[peak] - (tol + noise_k * noise)
        if contiguous:
            first, last = run_around(ys, peak, floor)
        else:
            idx = [i for i in range(len(ys)) if ys[i] >= floor]
            first, last = idx[0], idx[-1]
        return zs[first] + frac * (zs[last] - zs[first])
    return rule


def centroid_rule(tol, smooth_mm=0.0, noise_k=0.0, direction=+1, power=1.0):
    """Centroid of the profile's excess over (extreme - tol): every height the
    back reaches within tol of its extreme votes by how close it comes."""
    def rule(samples, noise):
        zs = [s[0] for s in samples]
        ys = [direction * s[1] for s in samples]
        step = zs[1] - zs[0]
        ys = smooth(ys, int(round(smooth_mm / step)))
        top = max(ys)
        floor = top - (tol + noise_k * noise)
        w = [max(0.0, y - floor) ** power for y in ys]
        return sum(wi * z for wi, z in zip(w, zs)) / sum(w)
    return rule


def upper_edge_extrapolated(tols, smooth_mm=0.0, direction=+1):
    """The upper end of the run for several tolerances t, fitted as z0 + c sqrt(t)
    (a parabolic flank above the apex) and taken at t = 0."""
    def rule(samples, noise):
        zs = [s[0] for s in samples]
        ys = [direction * s[1] for s in samples]
        step = zs[1] - zs[0]
        ys = smooth(ys, int(round(smooth_mm / step)))
        peak = max(range(len(ys)), key=lambda i: ys[i])
        xs, us = [], []
        for t in tols:
            first, last = run_around(ys, peak, ys[peak] - t)
            xs.append(math.sqrt(t)); us.append(zs[last])
        n = len(xs); mx = sum(xs) / n; mu = sum(us) / n
        sxx = sum((x - mx) ** 2 for x in xs)
        c = sum((x - mx) * (u - mu) for x, u in zip(xs, us)) / sxx
        return mu - c * mx
    return rule


def evaluate(recs, kind, rule):
    col = 2 if kind == "hip" else 2  # hip: mesh girth (col 2); bust: points' girth (col 2)
    key, zkey = (kind, kind + "Z")
    out = []
    for r in recs:
        samples = r["H" if kind == "hip" else "B"]
        z = rule(samples, r["noise"])
        g = interp(samples, z, col)
        out.append((r["name"], z - r["true"][zkey], g - r["true"][key]))
    return out


def summary(results):
    groups = {}
    for name, dz, dg in results:
        groups.setdefault(group(name), []).append(abs(dg))
    return {g: (sum(v) / len(v), max(v)) for g, v in groups.items()}


def rules_for(kind):
    d = +1 if kind == "hip" else -1
    rules = {"max": plateau_rule(0.0, 0.5, direction=d)}
    for tol in (0.2, 0.3, 0.5, 0.75, 1.0, 1.5):
        for frac in (0.5, 0.6, 0.7, 0.8, 1.0):
            for sm in (0.0, 2.0, 4.0):
                rules[f"plateau t{tol} f{frac} s{sm}"] = plateau_rule(tol, frac, sm, direction=d)
    for tol in (0.3, 0.5, 1.0, 1.5, 2.0, 3.0):
        for sm in (0.0, 2.0, 4.0):
            for p in (1.0, 2.0):
                rules[f"centroid t{tol} s{sm} p{p}"] = centroid_rule(tol, sm, direction=d, power=p)
    for tols in ((0.25, 0.5, 1.0), (0.5, 1.0, 2.0), (0.5, 1.0, 1.5, 2.0, 3.0), (1.0, 2.0, 3.0)):
        for sm in (0.0, 2.0):
            rules[f"upper-extrap {tols} s{sm}"] = upper_edge_extrapolated(tols, sm, direction=d)
    return rules


def main():
    recs = [load(p) for p in sorted(glob.glob(os.path.join(sys.argv[1], "*.txt")))]
    kind = sys.argv[2] if len(sys.argv) > 2 else "hip"
    named = sys.argv[3:]
    rules = rules_for(kind)
    ours = [(r["name"], r["ours"][kind + "Z"] - r["true"][kind + "Z"], r["ours"][kind] - r["true"][kind]) for r in recs]
    rows = [("pipeline today", summary(ours))]
    for name, rule in rules.items():
        rows.append((name, summary(evaluate(recs, kind, rule))))
    order = ("clean", "degraded", "stance", "phantom")
    def worst(s): return max(s[g][1] for g in order if g in s)
    print("%-40s " % "rule" + " ".join("%14s" % g for g in order))
    for name, s in sorted(rows, key=lambda r: worst(r[1]))[:40] + [rows[0]]:
        print("%-40s " % name + " ".join("%6.2f / %5.2f" % s[g] if g in s else "%14s" % "-" for g in order))
    for name in named:
        print("==", name)
        res = evaluate(recs, kind, rules[name]) if name != "today" else ours
        for n, dz, dg in res:
            print("  %-16s level %+6.1f girth %+6.1f" % (n, dz, dg))


if __name__ == "__main__":
    main()
