#!/usr/bin/env python3
"""A size chart made from the ANSUR II female table the way sizing surveys make
them: the women are put in bust classes 40 mm wide (the EN 13402 steps of the
European sizes 34..44: bust 800, 840, ... 1000 mm), and each size gets the
class's bust and the median waist (at the navel), hip and stature of the women
in it. Usage: size-chart-from-ansur.py ANSUR_II_FEMALE.csv OUT.csv"""
import csv
import statistics
import sys


def main(table, out):
    with open(table, newline="", encoding="utf-8-sig") as f:
        rows = list(csv.DictReader(f, delimiter=";"))
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["size", "bust", "waist_navel", "hip", "stature", "women"])
        for eu, bust in zip(range(34, 46, 2), range(800, 1040, 40)):
            members = [r for r in rows if abs(float(r["chestcircumference"]) - bust) <= 20]
            if not members:
                continue
            median = lambda column: statistics.median(float(r[column]) for r in members)
            w.writerow([f"EU{eu}", bust, round(median("waistcircumference")), round(median("buttockcircumference")),
                        round(median("stature")), len(members)])


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
