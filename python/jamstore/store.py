"""The store reader behind jamstore.open (docs/store.md has the layout)."""
import builtins
import dataclasses
import json
import os

import h5py
import numpy as np
import pandas as pd

STATUS = {0: "pending", 1: "done", 2: "failed"}
# The recorded columns in the engine's order (core/protocol/row.hpp, docs/store.md).
COLUMN_ORDER = ["step", "stage", "time", "strain_1", "strain_2", "strain_3", "solid_fraction",
                "stress_xx", "stress_yy", "stress_zz", "stress_xy", "stress_xz", "stress_yz", "p",
                "q", "z", "z4", "rattler_fraction", "fabric_anisotropy", "kinetic_energy",
                "unbalanced_force_ratio", "friction"]
# Columns added after row format 1, with the format that added them: rows of an earlier format
# (the rows group's attribute "format", 1 when absent) read them as NaN, as the engine does.
COLUMN_SINCE = {"fabric_anisotropy": 2}


class StoreError(Exception):
    """The file is not a jamcampaign store, or lacks what was asked for."""


def _text(value):
    """An HDF5 string attribute or scalar as str."""
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray) and value.shape == ():
        return _text(value[()])
    return str(value)


def _long_text(group, name):
    """A text stored as an attribute, or as a scalar dataset when longer than 8 KiB."""
    if name in group.attrs:
        return _text(group.attrs[name])
    if name in group:
        return _text(group[name][()])
    return None


@dataclasses.dataclass
class Specimen:
    """A saved specimen, in SI units: every grain's centre (wrapped into the cell), radius,
    fluctuating velocity (the affine part is not included), spin, mass and id, and the cell's
    sides (a periodic cuboid)."""

    name: str
    position: np.ndarray  # (N, 3) m
    radius: np.ndarray  # (N,) m
    velocity: np.ndarray  # (N, 3) m/s
    spin: np.ndarray  # (N, 3) rad/s
    mass: np.ndarray  # (N,) kg
    id: np.ndarray  # (N,)
    box: np.ndarray  # (3,) m, the sides along x, y, z
    time: float  # s, the specimen's simulated time

    @property
    def solid_fraction(self):
        """The volume of the grains over the cell's."""
        return float(np.sum(4.0 / 3.0 * np.pi * self.radius ** 3) / np.prod(self.box))


class Store:
    """A jamcampaign store opened for reading."""

    def __init__(self, path):
        self.path = os.fspath(path)
        if not os.path.isfile(self.path):
            raise StoreError(f"{self.path}: no such file")
        try:
            with h5py.File(self.path, "r") as f:
                if _text(f.attrs.get("format", b"")) != "jamcampaign-store":
                    raise StoreError(f"{self.path}: not a jamcampaign store (no format attribute "
                                     "'jamcampaign-store')")
                self.attrs = {k: (_text(v) if isinstance(v, bytes) else v)
                              for k, v in f.attrs.items()}
                self.campaign = json.loads(_text(f["campaign"][()]))
                self._jobs = self._read_jobs(f)
        except OSError as e:
            raise StoreError(f"{self.path}: cannot be read as HDF5 ({e})") from None

    @property
    def name(self):
        """The campaign's name."""
        return self.attrs.get("campaign_name", "")

    @staticmethod
    def _read_jobs(f):
        table = f["jobs/table"][...]
        parameters = [json.loads(_text(p)) for p in f["jobs/parameters"][...]]
        roles = {name: _text(g.attrs["role"]) for name, g in f["sets"].items()
                 if "role" in g.attrs} if "sets" in f else {}
        rows = []
        for record, values in zip(table, parameters):
            grains, steps = int(record["grains"]), int(record["steps"])
            row = {"job": int(record["index"]), "set": _text(record["set"]),
                   "index": int(record["set_index"]), "status": STATUS.get(int(record["status"]),
                                                                           "unknown"),
                   "grains": grains, "steps": steps, "particle_steps": grains * steps,
                   "wall_seconds": float(record["wall_seconds"]),
                   "source_job": int(record["source_index"]),
                   "failure": _text(record["failure"]), "hash": _text(record["hash"])}
            row["role"] = roles.get(row["set"], "")
            row.update(values)
            rows.append(row)
        return pd.DataFrame(rows)

    @property
    def jobs(self):
        """One row per job in campaign order: job, set, index, status (pending, done or failed),
        grains, steps, particle_steps, wall_seconds, source_job (-1: inserted), failure, hash,
        role, and the job's parameters as further columns."""
        return self._jobs.copy()

    def _job_group(self, f, set_name, index):
        path = f"sets/{set_name}/{int(index):05d}"
        if path not in f:
            known = sorted(f["sets"].keys()) if "sets" in f else []
            if set_name not in known:
                raise StoreError(f"{self.path}: no set {set_name!r} (sets: {', '.join(known)})")
            raise StoreError(f"{self.path}: job {set_name} {index} has not been written (pending)")
        return f[path]

    def rows(self, set_name, index):
        """The rows job (set_name, index) recorded, one column per quantity (step, stage, time,
        strain_1..3, solid_fraction, stress_xx..stress_yz, p, q, z, z4, ...; stresses over E,
        compression positive). attrs["units"] and attrs["meaning"] map each column to its unit
        and meaning; attrs["outcomes"] lists each stage's outcome."""
        with h5py.File(self.path, "r") as f:
            group = self._job_group(f, set_name, index)
            if "rows" not in group:
                status = _long_text(group, "status") or "unknown"
                raise StoreError(f"{self.path}: job {set_name} {index} has no rows (status "
                                 f"{status}: {_long_text(group, 'failure') or 'no failure text'})")
            data, units, meaning = {}, {}, {}
            for name, dataset in group["rows"].items():
                data[name] = dataset[...]
                units[name] = _text(dataset.attrs.get("unit", b""))
                meaning[name] = _text(dataset.attrs.get("meaning", b""))
            row_format = int(group["rows"].attrs.get("format", 1))
            count = int(group["rows"].attrs.get("count", 0))
            for name, since in COLUMN_SINCE.items():
                if name not in data and row_format < since:
                    data[name] = np.full(count, np.nan)
                    units[name] = "1"
                    meaning[name] = f"not recorded (added in row format {since})"
            outcomes = json.loads(_long_text(group, "outcomes") or "[]")
        order = [c for c in COLUMN_ORDER if c in data] + sorted(c for c in data
                                                               if c not in COLUMN_ORDER)
        frame = pd.DataFrame({c: data[c] for c in order})
        frame.attrs["units"] = units
        frame.attrs["meaning"] = meaning
        frame.attrs["outcomes"] = outcomes
        return frame

    @property
    def specimens(self):
        """The saved specimens as "set/index/name", in campaign order."""
        names = []
        with h5py.File(self.path, "r") as f:
            for set_name in f.get("sets", {}):
                for index, group in f["sets"][set_name].items():
                    for specimen in group.get("specimens", {}):
                        names.append((int(group.attrs.get("index", 0)),
                                      f"{set_name}/{int(index)}/{specimen}"))
        return [name for _, name in sorted(names)]

    def specimen(self, name):
        """The saved specimen "set/index/name" (see .specimens), exact, in SI units."""
        parts = name.split("/")
        if len(parts) != 3 or not parts[1].isdigit():
            raise StoreError(f"{name!r}: expected 'set/index/name', e.g. 'dense/0/dense'")
        set_name, index, specimen = parts[0], int(parts[1]), parts[2]
        with h5py.File(self.path, "r") as f:
            group = self._job_group(f, set_name, index)
            if specimen not in group.get("specimens", {}):
                saved = ", ".join(group.get("specimens", {}).keys()) or "none"
                raise StoreError(f"{self.path}: job {set_name} {index} saved no specimen "
                                 f"{specimen!r} (saved: {saved})")
            s = group["specimens"][specimen]
            p = s["particles"]
            cell = s["cell"]
            box = cell["reference_lengths"][...] * np.exp(-cell["strain"][...])
            return Specimen(name=name, position=p["position"][...], radius=p["radius"][...],
                            velocity=p["velocity"][...], spin=p["spin"][...],
                            mass=p["mass"][...], id=p["id"][...], box=box,
                            time=float(s["clock/time"][()]))

    def report(self, folder=None):
        """report.json of an analysis of this store, as a dict: the one in folder, or by default
        in STORE-analysis/ beside the store (jamanalyze STORE.h5 --out STORE-analysis, as
        scripts/demo writes it)."""
        if folder is None:
            stem = os.path.splitext(self.path)[0]
            folder = stem + "-analysis"
        path = os.path.join(folder, "report.json")
        if not os.path.isfile(path):
            raise StoreError(f"{path}: no analysis there (jamanalyze {self.path} --out {folder})")
        with builtins.open(path) as f:
            return json.load(f)

    def __repr__(self):
        done = int((self._jobs["status"] == "done").sum()) if len(self._jobs) else 0
        return f"<jamstore.Store {self.name!r}: {done} of {len(self._jobs)} jobs done, {self.path}>"


def open(path):  # noqa: A001 (the package's entry point, as h5py.File or pandas.read_csv)
    """Opens a jamcampaign store for reading (jamstore.Store)."""
    return Store(path)
