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

    def test_the_exported_contacts_give_the_recorded_stress(self):
        # jamstore_test.sh exported dense/0/dense: its contacts' sum of f r^T over the volume is
        # the Love stress. The last row observed the start of the job's last step, the specimen
        # is the state after it: an equilibrium one step apart, equal to well within 1e-4 of p'.
        rows = self.store.rows("dense", 0)
        specimen = self.store.specimen("dense/0/dense")
        path = os.path.join(ANALYSIS, "specimens", "dense.0.dense.contacts.dump")
        with open(path) as f:
            header = [next(f) for _ in range(9)]
        self.assertEqual(header[8].split()[:6], ["ITEM:", "ENTRIES", "index", "id1", "id2", "fx"])
        entries = np.loadtxt(path, skiprows=9, ndmin=2)
        self.assertEqual(len(entries), int(header[3]))
        force, branch = entries[:, 3:6], entries[:, 12:15]
        stress = (force[:, :, None] * branch[:, None, :]).sum(axis=0) / np.prod(specimen.box)
        with h5py.File(STORE, "r") as f:
            young = f["sets/dense/00000/specimens/dense/material/young_modulus"][()]
        last = rows.iloc[-1]
        recorded = np.array([[last.stress_xx, last.stress_xy, last.stress_xz],
                             [last.stress_xy, last.stress_yy, last.stress_yz],
                             [last.stress_xz, last.stress_yz, last.stress_zz]])
        self.assertLess(np.abs(0.5 * (stress + stress.T) / young - recorded).max(), 1e-4 * last.p)

    def test_the_fabric_column_and_a_store_made_before_it(self):
        rows = self.store.rows("dense", 0)
        self.assertIn("fabric_anisotropy", rows.columns)
        fabric, z4 = rows["fabric_anisotropy"], rows["z4"]
        self.assertTrue(((fabric > 0) == (z4 > 0)).all())  # a load-bearing network has a fabric
        self.assertTrue((fabric <= 7.5).all())
        # A store of row format 1: no column, no format attribute; it reads as NaN.
        old = os.path.join(os.path.dirname(os.path.abspath(STORE)), "format-1.h5")
        with open(STORE, "rb") as source, open(old, "wb") as copy:
            copy.write(source.read())
        with h5py.File(old, "r+") as f:
            group = f["sets/dense/00000/rows"]
            del group["fabric_anisotropy"]
            del group.attrs["format"]
        before = jamstore.open(old).rows("dense", 0)
        os.remove(old)
        self.assertTrue(before["fabric_anisotropy"].isna().all())
        self.assertTrue((before["p"] == rows["p"]).all())
        self.assertEqual(list(before.columns), list(rows.columns))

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
