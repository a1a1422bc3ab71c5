"""The plotting package: one home, one style, no global matplotlib state.

Checks that every figure module draws through the object-oriented API (no
pyplot import, no back-end switch), that the documented entry points stay
importable from ``exactgrasp.plotting``, that every figure writes a real
image, and that the dual figure's title names the part, not the
path it was read from.
"""
from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path

from support import run

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "exactgrasp" / "data"


def test_documented_entry_points_are_importable():
    from exactgrasp.plotting import (animate_gif, plot_dual, plot_friction_cones, plot_friction_map, plot_grasp,
                                     plot_part, plot_plan, plot_symmetral)

    for f in (plot_grasp, plot_part, plot_friction_map, plot_friction_cones, plot_dual, plot_symmetral, plot_plan,
              animate_gif):
        assert callable(f) and f.__module__.startswith("exactgrasp.plotting.")


def test_every_figure_leaves_matplotlib_state_alone():
    # in a fresh interpreter: draw every figure, then pyplot must never have
    # been imported and the back end must be the one matplotlib chose itself
    code = r"""
import io, sys, matplotlib
before = matplotlib.get_backend()
from exactgrasp.parts.builtin import load_builtin
from exactgrasp.parts.hull import convex_hull
from exactgrasp.mechanics import grasp_function, frictional_orientations
from exactgrasp.duality import dual, gamma_d_of
from exactgrasp import plotting
hull = convex_hull(load_builtin("rectangle-2x1"))
gamma = grasp_function(hull)
F = frictional_orientations(hull, "1/4")
outs = []
for draw in (lambda b: plotting.plot_grasp(hull, gamma, b, format="png"),
             lambda b: plotting.plot_part(hull, b, format="png"),
             lambda b: plotting.plot_friction_map(hull, gamma, F, {"G_d": gamma_d_of(hull, "1/4", "path")}, b,
                                                  format="png"),
             lambda b: plotting.plot_dual(dual(gamma_d_of(hull, "1/4", "path"), name="r"), b, part_hull=hull),
             lambda b: plotting.plot_symmetral(hull, hull, gamma, b)):
    buf = io.BytesIO()
    draw(buf)
    outs.append(buf.getvalue()[:4])
assert all(o == b"\x89PNG" for o in outs), outs
assert "matplotlib.pyplot" not in sys.modules, "a figure imported pyplot"
assert matplotlib.get_backend() == before, (before, matplotlib.get_backend())
print("ok")
"""
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=600,
                       env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin", "MPLBACKEND": "svg"})
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr


def test_dual_plot_title_names_the_part_not_the_path(tmp_path, capsys, monkeypatch):
    import exactgrasp.plotting.duality as pd

    seen = {}
    real = pd.plot_dual

    def spy(result, out, **kw):
        seen.update(kw)
        return real(result, out, **kw)

    monkeypatch.setattr(pd, "plot_dual", spy)
    part = tmp_path / "some-folder" / "my-part.json"
    part.parent.mkdir()
    part.write_text((DATA / "rectangle-2x1.json").read_text())
    name = json.loads(part.read_text()).get("name", "rectangle-2x1")
    png = tmp_path / "d.png"
    code, out, err = run(capsys, "dual", str(part), "--mu", "1/4", "--plot", str(png))
    assert code == 0, err
    assert png.read_bytes()[:4] == b"\x89PNG"
    title = seen["title"]
    assert title.startswith(f"{name}: dual") and "1/4" in title
    assert str(tmp_path) not in title and "/" not in title.replace("1/4", "")


def test_dual_plot_default_title_from_the_part_name():
    # without a title the figure names the part (text kept as text in SVG)
    import matplotlib

    from exactgrasp.duality import dual, gamma_d_of
    from exactgrasp.parts.builtin import load_builtin
    from exactgrasp.parts.hull import convex_hull
    from exactgrasp.plotting import plot_dual

    hull = convex_hull(load_builtin("rectangle-2x1"))
    res = dual(gamma_d_of(hull, "1/4", "path"), name="x")
    buf = io.BytesIO()
    with matplotlib.rc_context({"svg.fonttype": "none"}):
        plot_dual(res, buf, format="svg", part_hull=hull)
    svg = buf.getvalue().decode()
    assert "rectangle-2x1: dual GP part (paper)" in svg
