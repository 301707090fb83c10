"""One job of bench/studies/varying-friction.sh as a JSON line.

Usage: python3 varying-friction-summary.py FOLDER NAME
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from job_output import load, relax_outcomes  # noqa: E402

name, summary, rows = load()


def last(stage):
    r = [x for x in rows if x["stage"] == stage]
    return r[-1] if r else None


a, b = last("1"), last("3")
print(json.dumps({"job": name, "status": summary["status"],
                  "after_mu0": {"p": float(a["p"]), "z": float(a["z"])} if a else None,
                  "after_mu05": {"p": float(b["p"]), "z": float(b["z"]), "z4": float(b["z4"])} if b else None,
                  "relax_outcomes": relax_outcomes(summary),
                  "wall_seconds": round(summary["wall_seconds"], 1)}))
