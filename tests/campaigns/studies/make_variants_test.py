#!/usr/bin/env python3
"""campaigns/studies/make_variants.py: each knob changes exactly the places it governs and nothing
else, and --sets keeps the named sets with the sets their shear tests start from.

  make_variants_test.py PROJECT_SOURCE_DIR"""
import json
import pathlib
import subprocess
import sys
import tempfile
import unittest

ROOT = pathlib.Path(sys.argv.pop(1)) if len(sys.argv) > 1 else pathlib.Path(".")
SCRIPT = ROOT / "campaigns/studies/make_variants.py"
BASE = ROOT / "campaigns/laptop.json"


def leaves(tree, path=()):
    """Every scalar of a JSON tree by its path of keys and indices."""
    if isinstance(tree, dict):
        for key, value in tree.items():
            yield from leaves(value, path + (key,))
    elif isinstance(tree, list):
        for index, value in enumerate(tree):
            yield from leaves(value, path + (index,))
    else:
        yield path, tree


def changed(base, variant):
    """Paths whose value differs, is added or is removed, besides the name and description."""
    a, b = dict(leaves(base)), dict(leaves(variant))
    return {p for p in a.keys() | b.keys()
            if a.get(p) != b.get(p) and p not in (("name",), ("description",))}


def make(knob, level, *extra):
    with tempfile.TemporaryDirectory() as out:
        printed = subprocess.run([sys.executable, str(SCRIPT), str(BASE), knob, level, "--out", out,
                                  *extra], check=True, capture_output=True, text=True).stdout
        path = pathlib.Path(printed.strip())
        return path.name, json.loads(path.read_text())


class MakeVariants(unittest.TestCase):
    base = json.loads(BASE.read_text())

    def stage_paths(self, kind, key, inner=None):
        """(sets, i, stages, j, kind[, inner], key) of every stage of that kind."""
        for i, s in enumerate(self.base["sets"]):
            for j, stage in enumerate(s["stages"]):
                if kind in stage and (inner is None or inner in stage[kind]):
                    yield ("sets", i, "stages", j, kind) + ((inner,) if inner else ()) + (key,)

    def check(self, knob, level, expected, value):
        name, variant = make(knob, level)
        self.assertEqual(name, f"laptop-{knob}-{level}.json")
        self.assertEqual(variant["name"], f"laptop-{knob}-{level}")
        self.assertEqual(changed(self.base, variant), set(expected))
        got = dict(leaves(variant))
        for path in expected:
            self.assertEqual(got[path], value(path), path)
            if knob in ("check_interval", "relax_cap"):
                self.assertIsInstance(got[path], int, path)  # the campaign reader wants integers

    def test_check_interval_sets_every_relaxation_and_shear(self):
        expected = [*self.stage_paths("relax", "check_interval"),
                    *self.stage_paths("isotropic", "check_interval", "relax_after"),
                    *self.stage_paths("shear", "check_interval")]
        self.assertGreater(len(expected), 10)
        self.check("check_interval", "250", expected, lambda path: 250)

    def test_force_ratio_sets_every_relaxation(self):
        expected = [*self.stage_paths("relax", "force_ratio"),
                    *self.stage_paths("isotropic", "force_ratio", "relax_after")]
        self.check("force_ratio", "0.001", expected, lambda path: 0.001)

    def test_relax_cap_sets_every_max_steps(self):
        expected = [*self.stage_paths("relax", "max_steps"),
                    *self.stage_paths("isotropic", "max_steps", "relax_after")]
        self.check("relax_cap", "250000", expected, lambda path: 250000)

    def test_compression_rate_keeps_an_expansion_negative(self):
        expected = list(self.stage_paths("isotropic", "strain_rate"))
        base = dict(leaves(self.base))
        self.check("compression_rate", "3", expected, lambda path: 3.0 if base[path] > 0 else -3.0)

    def test_shear_rate_and_side(self):
        self.check("shear_rate", "3", list(self.stage_paths("shear", "axial_rate")), lambda p: 3.0)
        self.check("side", "0.002", list(self.stage_paths("insert", "side")), lambda p: 0.002)

    def test_strain_interval_sets_every_recording(self):
        expected = [("defaults", "recording", "strain_interval")] + [
            ("sets", i, "recording", "strain_interval")
            for i, s in enumerate(self.base["sets"]) if "recording" in s]
        self.check("strain_interval", "0.001", expected, lambda path: 0.001)

    def test_time_step_sets_the_safety_factor(self):
        self.check("time_step", "0.4", [("defaults", "time_step", "safety_factor")], lambda p: 0.4)

    def test_sets_keeps_the_sets_shear_tests_start_from(self):
        name, variant = make("shear_rate", "3", "--sets", "shear_dense,shear_loose",
                             "--label", "shear")
        self.assertEqual(name, "laptop-shear-shear_rate-3.json")
        self.assertEqual([s["name"] for s in variant["sets"]],
                         ["dense", "loose", "shear_dense", "shear_loose"])
        kept = {s["name"]: s for s in variant["sets"]}
        for s in self.base["sets"]:
            if s["name"] in ("dense", "loose"):
                self.assertEqual(kept[s["name"]], s)  # the specimens are the base's jobs
        self.assertEqual(variant["seed"], self.base["seed"])

    def refused(self, *arguments):
        """The message of a refused call, which writes nothing."""
        with tempfile.TemporaryDirectory() as out:
            result = subprocess.run([sys.executable, str(SCRIPT), str(BASE), *arguments, "--out",
                                     out], capture_output=True, text=True)
            self.assertNotEqual(result.returncode, 0)
            self.assertEqual(list(pathlib.Path(out).iterdir()), [])
            return result.stderr

    def test_an_unknown_set_is_refused(self):
        self.assertIn("nonesuch", self.refused("side", "0.002", "--sets", "nonesuch"))

    def test_a_count_of_steps_must_be_whole(self):
        self.assertIn("check_interval", self.refused("check_interval", "1000", "2.5"))
        self.assertIn("relax_cap", self.refused("relax_cap", "0"))


if __name__ == "__main__":
    unittest.main()
