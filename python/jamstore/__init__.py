"""jamstore: a jamcampaign store (HDF5) as pandas DataFrames and numpy arrays.

    import jamstore
    s = jamstore.open("out/quick.h5")
    s.jobs                      # one row per job: job, set, index, status, grains, steps, ...
    s.rows("compression", 0)    # the recorded rows of one job; units in .attrs["units"]
    s.specimens                 # the saved specimens, "set/index/name"
    s.specimen("dense/2/dense") # position, radius, velocity, spin [SI] and the box sides [m]
    s.report()                  # report.json of the store's analysis, when there is one

Read-only: the store is opened for reading and closed after each call, so a running campaign
can be read while the master writes it only through `jamcampaign --status` (HDF5 does not allow
reading a file another process is writing); a finished or interrupted store reads at any time.
The layout it reads is docs/store.md's.
"""

from .store import Specimen, Store, StoreError, open  # noqa: F401

__all__ = ["open", "Store", "Specimen", "StoreError"]
