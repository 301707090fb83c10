"""One job of bench/studies/jamming-density.sh as a JSON line.

Usage: python3 jamming-density-summary.py FOLDER NAME
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from job_output import load, relax_outcomes  # noqa: E402

name, summary, rows = load()
compression = [r for r in rows if r["stage"] == "4"]
jammed = [r for r in compression if float(r["p"]) > 1e-5]
print(json.dumps({"job": name, "status": summary["status"],
                  "phi_j": float(jammed[0]["solid_fraction"]) if jammed else None,
                  "z_at_phi_j": float(jammed[0]["z"]) if jammed else None,
                  "relax_outcomes": relax_outcomes(summary),
                  "final_p": summary.get("final", {}).get("p"),
                  "steps": summary.get("steps"), "wall_seconds": round(summary["wall_seconds"], 1)}))
