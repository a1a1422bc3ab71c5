"""The examples in the package's docstrings run as tests (STYLE.md item 6)."""
import doctest
import importlib
import pkgutil

import pytest

import exactgrasp

MODULES = sorted(m.name for m in pkgutil.walk_packages(exactgrasp.__path__, "exactgrasp."))


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    mod = importlib.import_module(name)
    result = doctest.testmod(mod, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0, f"{result.failed} doctest example(s) failed in {name}"
