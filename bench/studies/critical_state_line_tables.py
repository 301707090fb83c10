#!/usr/bin/env python3
"""The per-test tables of the title-claim study from jamanalyze output folders.

Usage: bench/studies/critical_state_line_tables.py OUT_DIR ANALYSIS [ANALYSIS ...]

Each ANALYSIS is a folder written by `jamanalyze A.h5 [--with B.h5 ...] --out ANALYSIS`. Writes,
one row per compression test, per shear test and per analysis of all of them:
  OUT_DIR/compression-tests.csv  store, grains, compression_rate, set, set_index, phi_0, phi_j,
                                 on_plateau
  OUT_DIR/critical-states.csv    store, grains, shear_rate, set, set_index, b, status, phi, p, q,
                                 line_phi, line_phi_error, dphi, dphi_error
  OUT_DIR/summary.csv            store, grains_min, grains, compression_rate, shear_rate,
                                 phi_jm_mean, phi_jm_mean_error, phi_jm_minimal,
                                 phi_jm_minimal_error, friction_angle_deg,
                                 friction_angle_error_deg, csl_signed_mean, csl_signed_error,
                                 p_value, states_compared, states_steady, verdict
(store: the file name of the store; in summary.csv the analysed stores joined by '+'). phi_j is
the Eq. 4 fit with C = Z4; p' and q are over E.
"""
import csv
import json
import os
import sys


def rate_text(rates):
    """Distinct rates as text: "10" or "1+10"."""
    return "+".join(f"{r:g}" for r in sorted(set(rates)))


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, folders = sys.argv[1], sys.argv[2:]
    compression, states, summary = [], [], []
    for folder in folders:
        with open(os.path.join(folder, "report.json")) as f:
            report = json.load(f)
        with open(os.path.join(folder, "tables", "jamming.csv")) as f:
            tests = list(csv.DictReader(f))
        with open(os.path.join(folder, "tables", "critical_states.csv")) as f:
            shears = list(csv.DictReader(f))
        for t in tests:
            compression.append({"store": os.path.basename(t["store"]), "grains": t["grains"],
                                "compression_rate": t["strain_rate"], "set": t["set"],
                                "set_index": t["set_index"], "phi_0": t["phi_0"],
                                "phi_j": t["phi_j_z4"], "on_plateau": t["on_plateau"]})
        for s in shears:
            states.append({"store": os.path.basename(s["store"]), "grains": s["grains"],
                           "shear_rate": s["shear_rate"], "set": s["set"],
                           "set_index": s["set_index"], "b": s["b"], "status": s["status"],
                           "phi": s["phi"], "p": s["p"], "q": s["q"],
                           "line_phi": s["line_phi"], "line_phi_error": s["line_phi_error"],
                           "dphi": s["dphi"], "dphi_error": s["dphi_error"]})
        campaign = report["campaign"]
        line = report["csl_vs_loosest_jammed"]
        detail = report["phi_jm_detail"]
        stores = [campaign["store"], *campaign.get("merged_stores", [])]
        summary.append({
            "store": "+".join(os.path.basename(s) for s in stores),
            "grains_min": campaign["grains"][0], "grains": campaign["grains"][1],
            "compression_rate": rate_text(float(t["strain_rate"]) for t in tests),
            "shear_rate": rate_text(float(s["shear_rate"]) for s in shears),
            "phi_jm_mean": report["phi_jm"], "phi_jm_mean_error": detail["standard_error"],
            "phi_jm_minimal": detail["minimal"],
            "phi_jm_minimal_error": detail["minimal_standard_error"],
            "friction_angle_deg": report["friction_angle_deg"],
            "friction_angle_error_deg": report["friction_angle_error_deg"],
            "csl_signed_mean": line["signed_mean_dphi"],
            "csl_signed_error": line["signed_mean_dphi_error"], "p_value": line["p_value"],
            "states_compared": line["compared"], "states_steady": line["steady_states"],
            "verdict": line["verdict"]})
    os.makedirs(out, exist_ok=True)
    for name, rows in (("compression-tests.csv", compression), ("critical-states.csv", states),
                       ("summary.csv", summary)):
        if not rows:
            continue
        with open(os.path.join(out, name), "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
        print(f"{os.path.join(out, name)}: {len(rows)} rows")


main()
