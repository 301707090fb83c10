"""jamstore against a store the test made (tests/python/jamstore_test.sh): every job, its rows
and units, a saved specimen against its last recorded row and the store's H5MD view, the
analysis's report, and the errors a user meets.

Usage: test_jamstore.py STORE ANALYSIS_FOLDER
"""
import os
import sys
import unittest

import h5py
import numpy as np

import jamstore

STORE, ANALYSIS = sys.argv[1], sys.argv[2]


class JamstoreTest(unittest.TestCase):
    def setUp(self):
        self.store = jamstore.open(STORE)

    def test_jobs_are_the_job_table_with_parameters(self):
        jobs = self.store.jobs
        with h5py.File(STORE, "r") as f:
            table = f["jobs/table"][...]
        self.assertEqual(len(jobs), len(table))
        self.assertEqual(list(jobs.columns[:5]), ["job", "set", "index", "status", "grains"])
        self.assertTrue((jobs["status"] == "done").all())
        self.assertTrue((jobs["particle_steps"] == jobs["grains"] * jobs["steps"]).all())
        compression = jobs[jobs["set"] == "compression"]
        self.assertIn("phi_0", jobs.columns)
        self.assertTrue(compression["phi_0"].notna().all())
        self.assertEqual(set(compression["role"]), {"compression_test"})

    def test_rows_have_their_units_and_the_recorded_order(self):
        rows = self.store.rows("compression", 0)
        self.assertEqual(list(rows.columns[:3]), ["step", "stage", "time"])
        self.assertEqual(rows.attrs["units"]["time"], "s")
        self.assertEqual(rows.attrs["units"]["p"], "1")
        self.assertGreater(len(rows), 10)
        self.assertTrue(np.all(np.diff(rows["step"]) >= 0))
        self.assertEqual(rows.attrs["outcomes"][0]["stage"], "insert")

    def test_a_specimen_is_the_state_its_job_saved(self):
        names = self.store.specimens
        self.assertTrue(names)
        name = names[0]
        set_name, index, _ = name.split("/")
        specimen = self.store.specimen(name)
        job = self.store.jobs.query(f"set == '{set_name}' and index == {index}").iloc[0]
        self.assertEqual(len(specimen.radius), job["grains"])
        self.assertEqual(specimen.position.shape, (job["grains"], 3))
        # Its solid fraction is the one recorded last before it was saved (uniform grains).
        rows = self.store.rows(set_name, int(index))
        self.assertAlmostEqual(specimen.solid_fraction, rows["solid_fraction"].iloc[-1], places=12)
        # The same centres as the store's H5MD view (in nm there).
        with h5py.File(STORE, "r") as f:
            h5md = f[f"particles/{set_name}.{int(index):05d}.{name.split('/')[2]}"]
            self.assertTrue(np.allclose(h5md["position/value"][0] * 1e-9, specimen.position,
                                        rtol=1e-12, atol=1e-18))
            self.assertTrue(np.allclose(np.diag(h5md["box/edges/value"][0]) * 1e-9, specimen.box,
                                        rtol=1e-12))

    def test_the_report_of_its_analysis(self):
        report = self.store.report(ANALYSIS)
        self.assertIn("csl_vs_loosest_jammed", report)
        self.assertEqual(report["campaign"]["name"], self.store.name)

    def test_errors_say_what_is_wrong(self):
        with self.assertRaisesRegex(jamstore.StoreError, "no set 'compresion'"):
            self.store.rows("compresion", 0)
        with self.assertRaisesRegex(jamstore.StoreError, "expected 'set/index/name'"):
            self.store.specimen("dense")
        with self.assertRaisesRegex(jamstore.StoreError, "no analysis there"):
            self.store.report(os.path.dirname(os.path.abspath(STORE)) + "/nowhere")
        not_a_store = os.path.join(ANALYSIS, "report.json")
        with self.assertRaisesRegex(jamstore.StoreError, "cannot be read as HDF5"):
            jamstore.open(not_a_store)
        with self.assertRaisesRegex(jamstore.StoreError, "no such file"):
            jamstore.open(STORE + ".missing")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
