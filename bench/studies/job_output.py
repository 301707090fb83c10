"""One jamjob output folder, named on the command line as FOLDER NAME: its summary and rows."""
import csv
import json
import sys


def load():
    """(name, summary.json as a dict, rows.csv as a list of dicts) of the folder in sys.argv."""
    folder, name = sys.argv[1], sys.argv[2]
    with open(folder + "/summary.json") as f:
        summary = json.load(f)
    with open(folder + "/rows.csv") as f:
        rows = list(csv.DictReader(f))
    return name, summary, rows


def relax_outcomes(summary):
    """Each relaxation's outcome and step count, as "outcome@steps"."""
    return [s["outcome"] + "@" + str(s["steps"]) for s in summary.get("stages", [])
            if s["stage"] == "relax"]
