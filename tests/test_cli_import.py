"""``exactgrasp import`` and drawings wherever a part file is taken: the
written part file loads to the same exact part; bad drawings give one line,
exit 2 and no output file."""
import json

import pytest

pytest.importorskip("svgelements")
ezdxf = pytest.importorskip("ezdxf")

from support import assert_one_line_error, run  # noqa: E402

from exactgrasp.cad import load_drawing  # noqa: E402
from exactgrasp.mechanics.grasp import grasp_function  # noqa: E402
from exactgrasp.parts.loader import load_part  # noqa: E402

SLOT = ('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">'
        '<path id="slot" d="M0 0 L4 0 A 1 1 0 0 0 4 -2 L0 -2 A 1 1 0 0 0 0 0 Z" transform="rotate(30)"/></svg>')


@pytest.fixture
def slot(tmp_path):
    p = tmp_path / "slot.svg"
    p.write_text(SLOT, encoding="utf-8")
    return p


def test_import_writes_a_part_file_with_the_same_exact_part(capsys, tmp_path, slot):
    out = tmp_path / "slot.json"
    code, text, err = run(capsys, "import", str(slot), "-o", str(out))
    assert code == 0, err
    assert str(out) in text and "slot" in text
    spec = load_part(out)
    direct = load_drawing(slot)
    assert set(spec.points) == set(direct.points) and set(spec.arcs) == set(direct.arcs)
    assert grasp_function(spec) == grasp_function(direct)
    d = json.loads(out.read_text())
    assert d["name"] == "slot" and any("sqrt(3)" in str(v) for v in d["arcs"])


def test_every_command_takes_a_drawing(capsys, tmp_path, slot):
    out = tmp_path / "slot.json"
    assert run(capsys, "import", str(slot), "-o", str(out))[0] == 0
    for argv in (["grasp", "--json"], ["show", "--json"], ["frictional", "--mu", "1/4", "--json"]):
        c1, j1, e1 = run(capsys, argv[0], str(slot), *argv[1:])
        c2, j2, e2 = run(capsys, argv[0], str(out), *argv[1:])
        assert c1 == c2 == 0, (e1, e2)
        a, b = json.loads(j1), json.loads(j2)
        a.pop("part", None), b.pop("part", None)
        assert a == b, argv


def test_dxf_from_ezdxf_through_the_cli(capsys, tmp_path):
    doc = ezdxf.new()
    m = doc.modelspace()
    m.add_line((0, 0), (4, 0))
    m.add_arc((4, 1), 1, 270, 90)
    m.add_line((4, 2), (0, 2))
    m.add_arc((0, 1), 1, 90, 270)
    p = tmp_path / "slot.dxf"
    doc.saveas(p)
    hand = tmp_path / "stadium.json"
    hand.write_text(json.dumps({"stadium": {"r": 1, "l": 4}}), encoding="utf-8")
    code, text, err = run(capsys, "grasp", str(p), "--json")
    assert code == 0, err
    code, want, err = run(capsys, "grasp", str(hand), "--json")
    assert code == 0, err
    assert json.loads(text)["pieces"] == json.loads(want)["pieces"]


def test_outline_option(capsys, tmp_path):
    p = tmp_path / "two.svg"
    p.write_text('<svg xmlns="http://www.w3.org/2000/svg"><polygon points="0,0 4,0 4,3"/>'
                 '<rect x="10" y="0" width="8" height="6"/></svg>', encoding="utf-8")
    out = tmp_path / "o.json"
    code, _, err = run(capsys, "import", str(p), "-o", str(out))
    assert code == 2 and not out.exists()
    assert_one_line_error(err, str(p), "2 outlines", "--outline")
    assert run(capsys, "import", str(p), "-o", str(out), "--outline", "largest")[0] == 0
    assert json.loads(out.read_text())["polygon"] == [[10, 0], [18, 0], [18, -6], [10, -6]]
    assert run(capsys, "import", str(p), "-o", str(out), "--outline", "1")[0] == 0
    assert json.loads(out.read_text())["polygon"] == [[0, 0], [4, 0], [4, -3]]
    code, _, err = run(capsys, "import", str(p), "-o", str(out), "--outline", "zero")
    assert code == 2
    assert_one_line_error(err, "--outline zero")


@pytest.mark.parametrize("suffix, body, needles", [
    (".svg", '<svg xmlns="http://www.w3.org/2000/svg"><path id="p" d="M0 0 L1 0 L1 1"/></svg>',
     ['<path id="p">', "open path"]),
    (".svg", '<svg xmlns="http://www.w3.org/2000/svg"><polygon id="b" points="0,0 2,2 2,0 0,2"/></svg>',
     ['<polygon id="b">', "self-intersecting"]),
    (".svg", '<svg xmlns="http://www.w3.org/2000/svg"><text>x</text></svg>', ["<text>", "unsupported element"]),
    (".svg", '<svg xmlns="http://www.w3.org/2000/svg"></svg>', ["empty drawing"]),
    (".svg", '<svg xmlns="http://www.w3.org/2000/svg"><polygon points="0,0 1,0 0,1" transform="rotate(10)"/></svg>',
     ["rotate(10)"]),
    (".dxf", None, ["TEXT #2", "unsupported entity"]),
])
def test_bad_drawings_one_line_exit_2_no_file(capsys, tmp_path, suffix, body, needles):
    p = tmp_path / ("bad" + suffix)
    if body is None:
        doc = ezdxf.new()
        doc.modelspace().add_circle((0, 0), 1)
        doc.modelspace().add_text("label")
        doc.saveas(p)
    else:
        p.write_text(body, encoding="utf-8")
    out = tmp_path / "out.json"
    out_before = tmp_path / "kept.json"
    out_before.write_text("old", encoding="utf-8")
    code, text, err = run(capsys, "import", str(p), "-o", str(out))
    assert code == 2 and text == ""
    assert_one_line_error(err, str(p), *needles)
    assert not out.exists()
    code, _, err = run(capsys, "import", str(p), "-o", str(out_before))
    assert code == 2 and out_before.read_text() == "old"
    assert list(tmp_path.glob(".*.tmp")) == []
    code, _, err = run(capsys, "grasp", str(p))
    assert code == 2
    assert_one_line_error(err, str(p), *needles)


def test_import_refuses_a_json_file(capsys, tmp_path):
    p = tmp_path / "x.json"
    p.write_text("{}", encoding="utf-8")
    code, _, err = run(capsys, "import", str(p), "-o", str(tmp_path / "o.json"))
    assert code == 2
    assert_one_line_error(err, "not a drawing")
