#!/usr/bin/env python3
"""The critical states of one analysis against the loosest jammed line of another.

Usage: bench/studies/csl_across_stores.py JAMMING_ANALYSIS SHEAR_ANALYSIS

Both are jamanalyze --out folders, for example of a compression-set variant and a shear-set
variant of the same campaign at the same N (campaigns/studies/make_variants.py --sets): the
line is the loosest test's jammed branch as jamanalyze builds it (JAMMING_ANALYSIS/figures/data/
loosest.dat, the rows with p' >= 1e-5 made monotone in p'; continued by loosest_line.dat where
jamanalyze drew that, which it does only for a store with critical states), the states the
steady ones of SHEAR_ANALYSIS/tables/critical_states.csv. Prints, as jamanalyze's csl_vs_loosest_jammed does for one store, each
state's dphi = phi_state - phi_line(p') (linear in p' between the samples that bracket it;
states outside the line's p' range are skipped) and the mean and largest |dphi|.
"""
import bisect
import csv
import sys


JAMMED_PRESSURE = 1e-5  # analysis/report/campaign_analysis.hpp: jamming_threshold_pressure


def rows(path):
    """(phi, p') of each line of a figure data file."""
    try:
        with open(path) as f:
            return [(float(t.split()[0]), float(t.split()[1])) for t in f
                    if t.strip() and not t.startswith("#")]
    except FileNotFoundError:
        return []


def line(folder):
    """(p', phi) samples of the loosest jammed line, in increasing p'."""
    samples = []
    for phi, p in rows(folder + "/figures/data/loosest.dat"):
        if p >= JAMMED_PRESSURE and (not samples or p > samples[-1][0]):
            samples.append((p, phi))
    for phi, p in rows(folder + "/figures/data/loosest_line.dat"):
        if not samples or p > samples[-1][0]:
            samples.append((p, phi))
    return samples


def phi_on(samples, p):
    """phi of the line at p', or None outside its range."""
    ps = [s[0] for s in samples]
    if not samples or p < ps[0] or p > ps[-1]:
        return None
    k = min(max(bisect.bisect_left(ps, p), 1), len(ps) - 1)
    (p0, f0), (p1, f1) = samples[k - 1], samples[k]
    return f0 if p1 == p0 else f0 + (f1 - f0) * (p - p0) / (p1 - p0)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    samples = line(sys.argv[1])
    dphi, skipped = [], 0
    with open(sys.argv[2] + "/tables/critical_states.csv") as f:
        for s in csv.DictReader(f):
            if s["status"] != "steady":
                continue
            on = phi_on(samples, float(s["p"]))
            if on is None:
                skipped += 1
                continue
            dphi.append(float(s["phi"]) - on)
            print(f"{s['set']} {s['set_index']}: phi {float(s['phi']):.4f} p' {float(s['p']):.3g} "
                  f"dphi {dphi[-1]:+.4f}")
    if not dphi:
        sys.exit("no steady state within the line's p' range")
    mean = sum(abs(d) for d in dphi) / len(dphi)
    print(f"compared {len(dphi)}, skipped {skipped}: mean |dphi| {mean:.4f}, "
          f"max |dphi| {max(abs(d) for d in dphi):.4f}, mean dphi {sum(dphi) / len(dphi):+.4f}")


main()
