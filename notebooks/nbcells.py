"""What the notebook generators (notebooks/make_*.py) share: the list of
cells they build and how a notebook is written from it.

A generator makes ``CELLS = Cells()``, adds cells with ``CELLS.md`` and
``CELLS.code`` and writes the notebook with ``CELLS.write(path)``;
tests/test_notebooks.py checks each generated notebook against the cells
its script builds, so the script is the source and the notebook its output.
"""
from __future__ import annotations

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

METADATA = {"kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
            "language_info": {"name": "python"}}


class Cells(list):
    """The cells of one notebook, in order."""

    def md(self, text):
        self.append(new_markdown_cell(text.strip("\n")))

    def code(self, text):
        self.append(new_code_cell(text.strip("\n")))

    def write(self, path):
        """Write the notebook (without outputs) to ``path``."""
        nbformat.write(new_notebook(cells=list(self), metadata=METADATA), path)
        print(f"wrote {path} ({len(self)} cells)")
