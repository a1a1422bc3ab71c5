"""exactgrasp.cpu_limit: a job in a forked child under RLIMIT_CPU."""
from __future__ import annotations

import time

import pytest

from exactgrasp.cpu_limit import ChildError, call_with_cpu_limit


def test_result_comes_back_as_plain_data():
    assert call_with_cpu_limit(lambda: {"a": [1, 2, "x"], "b": None}, 5) == {"a": [1, 2, "x"], "b": None}


def test_a_job_over_its_cpu_budget_is_reported_as_none():
    def spin():
        x = 0
        while True:
            x += 1
    t0 = time.perf_counter()
    assert call_with_cpu_limit(spin, 1) is None
    assert time.perf_counter() - t0 < 30      # killed by the limit, not waited for


def test_an_exception_in_the_child_is_raised_in_the_parent():
    def bad():
        raise ValueError("no such thing")
    with pytest.raises(ChildError, match="ValueError: no such thing"):
        call_with_cpu_limit(bad, 5)


def test_the_parent_is_untouched():
    import resource
    before = resource.getrlimit(resource.RLIMIT_CPU)
    call_with_cpu_limit(lambda: 1, 2)
    assert resource.getrlimit(resource.RLIMIT_CPU) == before
