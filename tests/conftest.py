"""Test-wide settings."""
import pytest


@pytest.fixture(autouse=True)
def _no_progress_lines(monkeypatch):
    """Progress lines appear on stderr when a stage runs longer than a second,
    which on a loaded machine can happen anywhere; tests that check stderr
    for exactly one error line (or none) must not see them.  Tests about
    progress itself set EXACTGRASP_PROGRESS again."""
    monkeypatch.setenv("EXACTGRASP_PROGRESS", "off")
