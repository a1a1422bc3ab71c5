"""QA: `show` on curved parts with algebraic contact-event ends.

Found by the QA pass: `show` computed the display measure of every contact
event as ``(end - start).degrees()``, an exact difference of algebraic
orientations (a resultant per event), which contradicts the speed rule
("never build sums/differences of algebraic numbers just to compare them")
and made `show` on a small curved part with a cusp at t = sqrt(2) run for
minutes while `grasp` on the same part takes a fraction of a second.
"""
import json

import pytest

from exactgrasp import convex_hull, grasp_function
from exactgrasp.mechanics import contact_events
from exactgrasp.numbers import Orientation
from exactgrasp.parts.loader import part_from_dict
from exactgrasp.cli.show import show_report

from support import run

# a cubic-like curve with a cusp at the irrational parameter t = sqrt(2)
CUSP = {"name": "cusp-sqrt2", "curves": [{"x": "(t**2-2)**2", "y": "(t**2-2)**3 + t/10", "t": [0, 2]}]}


@pytest.fixture(scope="module")
def cusp_part():
    hull = convex_hull(part_from_dict(CUSP))
    return hull, grasp_function(hull), contact_events(hull)


def test_show_report_builds_no_exact_orientation_difference(cusp_part, monkeypatch):
    hull, gamma, events = cusp_part
    assert any(not e.start.is_rational() for e in events)  # the case that matters

    def no_exact_difference(self, other):
        raise AssertionError("show built an exact difference of orientations for display")

    monkeypatch.setattr(Orientation, "__sub__", no_exact_difference)
    rep = show_report("cusp", hull, gamma, events)
    evs = rep["contact_events"]
    assert len(evs) == len(events)
    # piece-list rules: contiguous, end_deg = start_deg + measure, wrapping once
    for a, b in zip(evs, evs[1:]):
        assert a["start_deg"] < b["start_deg"]
        assert a["end_deg"] == pytest.approx(b["start_deg"], abs=1e-9)
    assert evs[-1]["end_deg"] == pytest.approx(evs[0]["start_deg"] + 360, abs=1e-9)


def test_show_json_measures_agree_with_float_angles(cusp_part):
    """The display measure is the ccw angle from start to end (checked against
    the float angles of the exact ends, independently of the library's
    rounding)."""
    hull, gamma, events = cusp_part
    rep = show_report("cusp", hull, gamma, events)
    for e, j in zip(events, rep["contact_events"]):
        want = (e.end.degrees() - e.start.degrees()) % 360 or 360.0
        assert j["end_deg"] - j["start_deg"] == pytest.approx(want, abs=1e-9)


def test_show_cli_on_cusp_part(capsys, tmp_path):
    f = tmp_path / "cusp.json"
    f.write_text(json.dumps(CUSP))
    code, out, err = run(capsys, "show", str(f), "--json")
    assert code == 0, err
    d = json.loads(out)
    assert d["part"] == "cusp-sqrt2" and d["contact_events"]
