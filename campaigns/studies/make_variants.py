#!/usr/bin/env python3
"""Writes one-knob variants of a campaign file for the accuracy-cost study.

  campaigns/studies/make_variants.py BASE.json KNOB LEVEL [LEVEL ...] [--out DIR] [--sets A,B]

KNOB is one of:
  time_step         defaults.time_step.safety_factor (fraction of the stable limit)
  compression_rate  |strain_rate| of every isotropic stage [1/s] (an expansion keeps its sign)
  shear_rate        axial_rate of every shear stage [1/s]
  side              insert.side of every insertion [m] (N grows as side^3)
  relax_cap         max_steps of every relaxation, also those after an isotropic stage
  force_ratio       force_ratio of every relaxation (the equilibrium criterion)
  strain_interval   recording.strain_interval of the defaults and of every set
  check_interval    check_interval of every relaxation and shear stage [steps] (the equilibrium
                    and stationarity checks; the isotropic stages' target checks keep theirs)

Each variant keeps the base campaign's seed, so every job draws the same specimen as in the base
(a paired comparison: the difference of an answer is the knob's effect, not seed scatter). It is
named BASE-KNOB-LEVEL and written to DIR (default: beside BASE).

--sets A,B keeps only those sets (and the sets their shear tests start from), for a study of the
answers they give at a fraction of the cost: a job's seed depends on the campaign's seed, its
set's name and its index only, so the kept jobs are the same jobs as in BASE. The variant is then
named BASE-SETS-KNOB-LEVEL, SETS being the --sets label (--label, default the first set's name)."""
import argparse
import copy
import json
import pathlib
import sys

KNOBS = ("time_step", "compression_rate", "shear_rate", "side", "relax_cap", "force_ratio",
         "strain_interval", "check_interval")


def relaxations(stage):
    """The relax objects of a stage: a relax stage, or an isotropic stage's relax_after."""
    if "relax" in stage:
        yield stage["relax"]
    if "isotropic" in stage and "relax_after" in stage["isotropic"]:
        yield stage["isotropic"]["relax_after"]


def apply(campaign, knob, level):
    """Sets the knob to level in every place of the campaign that it governs."""
    if knob == "time_step":
        campaign.setdefault("defaults", {}).setdefault("time_step", {})["safety_factor"] = level
        return
    if knob == "strain_interval":
        campaign.setdefault("defaults", {}).setdefault("recording", {})["strain_interval"] = level
        for s in campaign["sets"]:
            if "recording" in s:
                s["recording"]["strain_interval"] = level
        return
    for s in campaign["sets"]:
        for stage in s["stages"]:
            if knob == "compression_rate" and "isotropic" in stage:
                rate = stage["isotropic"]["strain_rate"]
                stage["isotropic"]["strain_rate"] = level if rate > 0 else -level
            elif knob == "shear_rate" and "shear" in stage:
                stage["shear"]["axial_rate"] = level
            elif knob == "side" and "insert" in stage:
                stage["insert"]["side"] = level
            elif knob == "check_interval":
                for checked in [*relaxations(stage), stage.get("shear")]:
                    if checked is not None:
                        checked["check_interval"] = int(level)
            elif knob in ("relax_cap", "force_ratio"):
                key = "max_steps" if knob == "relax_cap" else "force_ratio"
                for relax in relaxations(stage):
                    relax[key] = int(level) if knob == "relax_cap" else level


def keep_sets(campaign, names, path):
    """Keeps the named sets and every set a kept set's "from" names; exits on an unknown name."""
    known = {s["name"] for s in campaign["sets"]}
    unknown = [n for n in names if n not in known]
    if unknown:
        sys.exit(f"{path}: --sets names {', '.join(unknown)}, not a set of this campaign "
                 f"(sets: {', '.join(sorted(known))})")
    wanted = set(names)
    for s in campaign["sets"]:
        if s["name"] in wanted and "from" in s:
            wanted.add(s["from"]["set"])
    campaign["sets"] = [s for s in campaign["sets"] if s["name"] in wanted]


INTEGER_KNOBS = ("relax_cap", "check_interval")  # counts of steps


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("base", type=pathlib.Path)
    parser.add_argument("knob", choices=KNOBS)
    parser.add_argument("levels", type=float, nargs="+")
    parser.add_argument("--out", type=pathlib.Path)
    parser.add_argument("--sets", help="comma-separated set names to keep")
    parser.add_argument("--label", help="the name of the kept sets in the variant's name")
    args = parser.parse_args()
    if args.knob in INTEGER_KNOBS:
        bad = [level for level in args.levels if not (level.is_integer() and level >= 1)]
        if bad:
            sys.exit(f"{args.knob}: expected a whole number of steps >= 1, got {bad[0]:g}")
    base = json.loads(args.base.read_text())
    prefix = base["name"]
    if args.sets:
        names = args.sets.split(",")
        keep_sets(base, names, args.base)
        prefix = f"{base['name']}-{args.label or names[0]}"
    out = args.out or args.base.parent
    out.mkdir(parents=True, exist_ok=True)
    for level in args.levels:
        variant = copy.deepcopy(base)
        apply(variant, args.knob, level)
        label = f"{level:g}".replace("e+0", "e").replace("e+", "e")  # a valid campaign name
        variant["name"] = f"{prefix}-{args.knob}-{label}"
        kept = f" (only the sets {', '.join(x['name'] for x in base['sets'])})" if args.sets else ""
        variant["description"] = (f"{base['name']}{kept} with {args.knob} = {label} "
                                  f"(accuracy-cost study, docs/studies/accuracy-cost.md); "
                                  f"otherwise as {args.base.name}: " + base.get("description", ""))
        path = out / f"{variant['name']}.json"
        path.write_text(json.dumps(variant, indent=1) + "\n")
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
