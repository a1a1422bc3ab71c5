"""Sweeps over catalogues of parts on a Dask cluster (``exactgrasp sweep``, docs/sweep.md).

A researcher studies whole catalogues -- the statistics of plan lengths, where
the gap of Theorem 3 (Rao & Goldberg 1994, section 3.3) closes, counterexample
hunts over the random families of proofs/ -- so a sweep runs CLI tasks
(grasp, frictional, bounds, plan, dual) for every part and every mu on a Dask
cluster and writes one row per (part, mu, task) to a Parquet dataset as the
results finish.

Modules: :mod:`.families` (seeded random part families), :mod:`.catalogue`
(what CATALOGUE arguments name), :mod:`.tasks` (one task in a forked child
under a time limit), :mod:`.store` (the Parquet dataset), :mod:`.runner`
(the Dask client loop), :mod:`.plot` (summary plots).  Dask, distributed and
pyarrow are the ``sweep`` extra; nothing here imports them until a sweep runs.
"""
from .families import FAMILIES, family_part, parse_generator_spec
from .tasks import TASKS, Status

__all__ = ["FAMILIES", "TASKS", "Status", "family_part", "parse_generator_spec"]
