"""The command line's shared code is public modules (exactgrasp/cli/options.py,
progress.py, analysis.py, output.py, interrupt.py): no module of
exactgrasp/cli imports a private name (a leading underscore) from another
module, by ``from X import _y`` or as ``X._y``, and the former shared
module cli/common.py is gone (nothing may bring it back as an import)."""
from __future__ import annotations

import ast
import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CLI = os.path.join(ROOT, "exactgrasp", "cli")
MODULES = sorted(f for f in os.listdir(CLI) if f.endswith(".py"))


def _tree(f):
    with open(os.path.join(CLI, f), encoding="utf-8") as fh:
        return ast.parse(fh.read())


@pytest.mark.parametrize("f", MODULES)
def test_no_private_names_across_modules(f):
    tree = _tree(f)
    siblings = set()
    bad = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module != "__future__":
            if node.level and (node.module or "").split(".")[0] == "common":
                bad.append(f"line {node.lineno}: imports cli/common.py")
            for a in node.names:
                if a.name.startswith("_") and not a.name.endswith("__"):
                    bad.append(f"line {node.lineno}: from {'.' * node.level}{node.module or ''} import {a.name}")
                if node.level == 1 and node.module is None:
                    siblings.add(a.asname or a.name)
                    if a.name == "common":
                        bad.append(f"line {node.lineno}: imports cli/common.py")
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in siblings
                and node.attr.startswith("_")):
            bad.append(f"line {node.lineno}: {node.value.id}.{node.attr}")
    assert not bad, f"{f}: " + "; ".join(bad)


def test_no_shared_common_module():
    assert not os.path.exists(os.path.join(CLI, "common.py"))
