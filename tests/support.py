"""Helpers shared by the tests (not a test module)."""
from exactgrasp.cli import main

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
PIECE_FIELDS = {"kind", "start_deg", "end_deg", "fixed_deg", "start", "end", "fixed"}


def run(capsys, *argv):
    """Run the CLI in process: (exit code, stdout, stderr)."""
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def assert_one_line_error(err, *needles):
    """A user error is one line, prefixed, without a traceback, naming the needles."""
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("exactgrasp: error: "), err
    assert "Traceback" not in err
    for n in needles:
        assert n in lines[0], (n, err)


def assert_finishes(script: str, seconds: float, what: str):
    """Run a Python script in a subprocess (a slow call inside flint cannot be
    interrupted in process) and fail if it does not finish in time.  The script
    prints "ready" once its set-up is done; a set-up slower than the budget
    skips the test rather than blaming ``what``."""
    import subprocess
    import sys

    import pytest
    try:
        r = subprocess.run([sys.executable, "-c", script], timeout=seconds, capture_output=True)
    except subprocess.TimeoutExpired as e:
        assert b"ready" not in (e.stdout or b""), f"the set-up took < {seconds} s, but {what} did not finish"
        pytest.skip(f"the set-up itself took over {seconds} s on this machine")
    assert r.returncode == 0, r.stderr
