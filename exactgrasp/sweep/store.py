"""Where a sweep's rows go: a Parquet dataset written as results finish (docs/sweep.md).

``OUT.parquet`` is a directory of small Parquet files (a pyarrow dataset:
``pyarrow.parquet.read_table("OUT.parquet")`` or
``pandas.read_parquet("OUT.parquet")`` reads it whole).  Each batch of
finished rows is written to a hidden temporary file in that directory and
renamed into place, so a file is either complete or absent: a run killed at
any moment keeps every batch it wrote, and pyarrow ignores the hidden
temporary files (names starting with ``.``).  A rerun reads the ``key``
column of the files present and skips those rows, so nothing is computed or
written twice.
"""
from __future__ import annotations

import os
import time

from ..errors import ExactGraspError
from .tasks import ROW_FIELDS

__all__ = ["ResultStore", "SCHEMA", "read_rows"]


def _schema():
    import pyarrow as pa

    types = {"seconds": pa.float64()}
    return pa.schema([(f, types.get(f, pa.string())) for f in ROW_FIELDS])


SCHEMA = None


def schema():
    global SCHEMA
    if SCHEMA is None:
        SCHEMA = _schema()
    return SCHEMA


class ResultStore:
    """The dataset directory ``path``; ``keys()`` of the rows present,
    ``write(rows)`` adds one file atomically."""

    def __init__(self, path):
        self.path = os.fspath(path)
        if os.path.exists(self.path) and not os.path.isdir(self.path):
            raise ExactGraspError(f"{self.path}: exists and is not a sweep's dataset directory "
                                  f"(a sweep writes a directory of Parquet files; choose another name)")
        parent = os.path.dirname(os.path.abspath(self.path))
        if not os.path.isdir(parent):
            raise ExactGraspError(f"{self.path}: directory {parent} does not exist")
        self._n = 0

    def files(self) -> list:
        if not os.path.isdir(self.path):
            return []
        return sorted(os.path.join(self.path, f) for f in os.listdir(self.path)
                      if f.endswith(".parquet") and not f.startswith((".", "_")))

    def keys(self) -> set:
        """The keys of every row already written."""
        import pyarrow.parquet as pq

        out = set()
        for f in self.files():
            try:
                out.update(pq.read_table(f, columns=["key"]).column("key").to_pylist())
            except Exception as e:  # a foreign or damaged file: say which, never guess
                raise ExactGraspError(f"{f}: not a readable sweep result file ({type(e).__name__}: {e})") from None
        return out

    def write(self, rows) -> str | None:
        """Write ``rows`` (dicts with the schema's fields) as one new file."""
        if not rows:
            return None
        import pyarrow as pa
        import pyarrow.parquet as pq

        os.makedirs(self.path, exist_ok=True)
        self._n += 1
        name = f"part-{time.time_ns():020d}-{os.getpid()}-{self._n:05d}.parquet"
        final = os.path.join(self.path, name)
        tmp = os.path.join(self.path, "." + name + ".tmp")
        table = pa.Table.from_pylist([{f: r[f] for f in ROW_FIELDS} for r in rows], schema=schema())
        try:
            pq.write_table(table, tmp)
            os.replace(tmp, final)
        except BaseException:
            try:
                os.unlink(tmp)
            except OSError:
                pass
            raise
        return final


def read_rows(path) -> list:
    """Every row of a sweep's dataset, as dicts (for plots and tests)."""
    import pyarrow.parquet as pq

    store = ResultStore(path)
    rows = []
    for f in store.files():
        rows += pq.read_table(f).to_pylist()
    return rows
