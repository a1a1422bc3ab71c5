"""``exactgrasp sweep`` on a real Dask cluster (exactgrasp/sweep, docs/sweep.md).

A scheduler and two workers are started on loopback (127.0.0.1) by the
``dask scheduler`` / ``dask worker`` command lines, as subprocesses in their
own sessions, and killed (the whole process groups) at the end.  Checked:

* every row's ``result`` is byte-for-byte what ``exactgrasp TASK ... --json``
  prints for the same part (the CLI run in process), for each task, at mu = 0
  (zero friction) and mu > 0 (deterministic, reading "path");
* a bad part file in the catalogue is an ``error`` row carrying the loader's
  one-line message, and the good parts are all ``ok``;
* a sweep process SIGKILLed mid-way keeps the batches it wrote; the rerun
  skips exactly those rows (nothing recomputed: its summary counts them as
  skipped and the first run's files are untouched) and ends with one row per
  (part, mu, task), no duplicate;
* a task over ``--timeout`` is killed and gives a ``timeout`` row quickly;
* the local cluster (``--workers 1``) and ``--plot``;
* generator specs are deterministic, refuse bad keys in one line, and their
  parts load; run_forked reports timeouts and dead children.
"""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections import Counter
from fractions import Fraction

import pytest

pytest.importorskip("distributed")
pytest.importorskip("pyarrow")

from exactgrasp.parts.loader import part_from_dict  # noqa: E402
from exactgrasp.sweep.catalogue import resolve_catalogue  # noqa: E402
from exactgrasp.sweep.families import FAMILIES, family_part, parse_generator_spec, part_bytes  # noqa: E402
from exactgrasp.sweep.store import read_rows  # noqa: E402
from exactgrasp.sweep.tasks import Status, run_forked, task_argv  # noqa: E402

from support import PNG_MAGIC, run  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = ROOT + os.pathsep + env.get("PYTHONPATH", "")
    env["EXACTGRASP_PROGRESS"] = "off"
    return env


def _start(argv, log):
    return subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, env=_env(), start_new_session=True)


def _kill_group(p):
    try:
        os.killpg(p.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    p.wait(timeout=10)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """A Dask scheduler and two single-threaded workers on 127.0.0.1."""
    d = tmp_path_factory.mktemp("dask")
    sched_file = d / "scheduler.json"
    log = open(d / "log.txt", "wb")
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    procs = [_start(dask + ["--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                            "--scheduler-file", str(sched_file)], log)]
    try:
        t0 = time.monotonic()
        while not sched_file.exists() or not sched_file.read_text().strip():
            assert time.monotonic() - t0 < 30, "the scheduler did not start"
            assert procs[0].poll() is None, (d / "log.txt").read_text()
            time.sleep(0.1)
        address = json.loads(sched_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        for _ in range(2):
            procs.append(_start([sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1",
                                 "--nworkers", "1", "--host", "127.0.0.1", "--no-dashboard",
                                 "--local-directory", str(d)], log))
        from distributed import Client

        with Client(address, timeout="20s") as c:
            c.wait_for_workers(2, timeout=30)
        yield address
    finally:
        for p in procs:
            _kill_group(p)
        log.close()


def _sweep(args, **kw):
    return subprocess.run([sys.executable, "-m", "exactgrasp", "sweep", *args], capture_output=True, text=True,
                          env=_env(), **kw)


@pytest.fixture
def catalogue(tmp_path):
    """A folder of two good part files and one bad one."""
    d = tmp_path / "parts"
    d.mkdir()
    (d / "tri.json").write_text(json.dumps({"name": "tri", "polygon": [[0, 0], [5, 0], [1, 3]]}))
    (d / "quad.json").write_text(json.dumps(family_part("polygon", 0, seed=3, name="quad")))
    (d / "bad.json").write_text('{"name": "bad", "polygon": [[0, 0], [1, 1]]}')
    (d / "notes.txt").write_text("not a part")
    return d


def test_rows_equal_the_cli_and_bad_part_is_an_error_row(cluster, catalogue, tmp_path, capsys):
    out = tmp_path / "out.parquet"
    r = _sweep([str(catalogue), "--mu", "0,1/4", "--tasks", "grasp,frictional,bounds,plan,dual",
                "-o", str(out), "--scheduler", cluster, "--timeout", "60", "--json"], timeout=120)
    assert r.returncode == 0, r.stderr
    rep = json.loads(r.stdout)
    assert rep["parts"] == 3 and rep["rows"] == 30 and rep["status"] == {"ok": 20, "error": 10, "timeout": 0}
    rows = read_rows(out)
    assert len(rows) == 30 and len({x["key"] for x in rows}) == 30
    assert Counter((x["part"].endswith("bad.json"), x["status"]) for x in rows) == {(False, "ok"): 20,
                                                                                     (True, "error"): 10}
    for x in rows:
        # the same document (or one-line error) as the CLI prints, run in the catalogue folder on the same file
        name = os.path.basename(x["part"])
        cwd = os.getcwd()
        os.chdir(catalogue)
        try:
            code, cli_out, err = run(capsys, *task_argv(x["task"], name, Fraction(x["mu"])))
        finally:
            os.chdir(cwd)
        if x["status"] == "error":
            assert code == 2 and err.startswith("exactgrasp: error: bad.json: field 'polygon'"), err
            assert x["error"] == err.strip()[len("exactgrasp: error: "):], (x, err)
            assert x["result"] == ""
            continue
        assert x["error"] == "" and x["seconds"] > 0
        assert code == 0, err
        got, want = json.loads(x["result"]), json.loads(cli_out)
        if x["task"] == "dual":  # wall-clock timings differ between runs, nothing else
            got.pop("timings_s"), want.pop("timings_s")
            assert got == want
        else:
            assert x["result"] == cli_out
        if x["task"] in ("grasp", "plan"):
            assert got["model"] == ("zero" if x["mu"] == "0" else "deterministic")
            if x["mu"] != "0":
                assert got["reading"] == "path" and got["mu"] == "1/4"
    # the plan lengths of the triangle: zero friction, read from the rows
    tri = {x["mu"]: json.loads(x["result"]) for x in rows if x["task"] == "plan" and x["part"].endswith("tri.json")}
    assert tri["0"]["feasible"] and tri["0"]["verified"]


def test_killed_sweep_resumes_without_duplicates(cluster, tmp_path):
    out = tmp_path / "out.parquet"
    args = ["random:polygon:n=7:count=40:seed=5", "--mu", "0,1/5", "--tasks", "grasp,plan", "-o", str(out),
            "--scheduler", cluster, "--timeout", "60"]
    p = subprocess.Popen([sys.executable, "-m", "exactgrasp", "sweep", *args], stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, env=_env(), start_new_session=True)
    try:
        t0 = time.monotonic()
        while not (out.is_dir() and any(f.endswith(".parquet") and not f.startswith(".") for f in os.listdir(out))):
            assert p.poll() is None, p.stderr.read()
            assert time.monotonic() - t0 < 60, "no batch written"
            time.sleep(0.05)
        time.sleep(0.3)
    finally:
        _kill_group(p)  # SIGKILL: no clean-up code of the sweep runs
    p.stderr.close()
    first = {f: os.path.getmtime(out / f) for f in os.listdir(out) if not f.startswith(".")}
    kept = read_rows(out)
    assert 0 < len(kept) < 160, len(kept)
    assert len({x["key"] for x in kept}) == len(kept)
    r = _sweep(args + ["--json"], timeout=120)
    assert r.returncode == 0, r.stderr
    rep = json.loads(r.stdout)
    assert rep["skipped"] == len(kept) and rep["ran"] == 160 - len(kept)
    rows = read_rows(out)
    assert len(rows) == 160 and len({x["key"] for x in rows}) == 160
    assert Counter(x["status"] for x in rows) == {"ok": 160}
    assert {(x["part"], x["mu"], x["task"]) for x in rows} == {
        (f"polygon-n7-s5-{i:05d}", mu, t) for i in range(40) for mu in ("0", "1/5") for t in ("grasp", "plan")}
    for f, m in first.items():  # the first run's files are untouched
        assert os.path.getmtime(out / f) == m
    r = _sweep(args, timeout=120)
    assert r.returncode == 0 and "nothing to run" in r.stdout
    assert len(read_rows(out)) == 160


def test_timeout_row(cluster, tmp_path):
    out = tmp_path / "out.parquet"
    t0 = time.monotonic()
    r = _sweep(["random:circle:n=400:count=1", "--mu", "1/4", "--tasks", "dual", "-o", str(out), "--scheduler",
                cluster, "--timeout", "0.05", "--json"], timeout=120)
    assert r.returncode == 0, r.stderr
    (row,) = read_rows(out)
    assert row["status"] == "timeout" and row["result"] == ""
    assert "time limit of 0.05 s" in row["error"]
    assert 0.05 <= row["seconds"] < 5
    assert time.monotonic() - t0 < 60


def test_local_cluster_and_plot(tmp_path):
    out, png = tmp_path / "out.parquet", tmp_path / "sweep.png"
    r = _sweep(["triangle", "square", "--mu", "0,1/3", "--tasks", "plan,bounds", "-o", str(out), "--workers", "1",
                "--plot", str(png)], timeout=120)
    assert r.returncode == 0, r.stderr
    assert "ran 8 rows" in r.stdout and f"rows written to {out}" in r.stdout and f"plot written to {png}" in r.stdout
    assert png.read_bytes().startswith(PNG_MAGIC)
    rows = read_rows(out)
    # bounds is computed once per part: both mu rows carry one document
    b = [x for x in rows if x["task"] == "bounds" and x["part"] == "triangle"]
    assert len(b) == 2 and b[0]["result"] == b[1]["result"]
    assert json.loads(b[0]["result"])["mu1"] == "7/16"


def test_usage_errors(tmp_path, capsys):
    for argv, needle in [
        (["square", "--mu", "-1", "-o", str(tmp_path / "o")], "--mu -1: mu must be >= 0"),
        (["square", "--tasks", "grasp,fly", "-o", str(tmp_path / "o")], "unknown task 'fly'"),
        (["square", "--mu", "0,,1", "-o", str(tmp_path / "o")], "without empty items"),
        (["random:blob", "-o", str(tmp_path / "o")], "unknown family 'blob'"),
        (["random:polygon:n=x", "-o", str(tmp_path / "o")], "n=x must be an integer"),
        (["random:polygon:colour=3", "-o", str(tmp_path / "o")], "unknown key 'colour'"),
        (["nowhere/*.json", "-o", str(tmp_path / "o")], "matches no file"),
        (["square", "-o", str(tmp_path / "no" / "o")], "does not exist"),
        (["square", "--timeout", "0", "-o", str(tmp_path / "o")], "--timeout 0"),
    ]:
        code, out, err = run(capsys, "sweep", *argv)
        assert code == 2, (argv, err)
        assert needle in err, (argv, err)
        assert "Traceback" not in err
    (tmp_path / "file.parquet").write_text("x")
    code, out, err = run(capsys, "sweep", "square", "-o", str(tmp_path / "file.parquet"))
    assert code == 2 and "not a sweep's dataset directory" in err


def test_generator_specs_are_seeded_and_load():
    s = parse_generator_spec("random:polygon:n=6:count=100:seed=1")
    assert s.count == 100 and s.seed == 1 and s.params == {"n": 6}
    assert part_bytes(s.part(7)) == part_bytes(parse_generator_spec("random:polygon:n=6:count=3:seed=1").part(7))
    assert part_bytes(s.part(7)) != part_bytes(parse_generator_spec("random:polygon:n=6:seed=2").part(7))
    for fam in FAMILIES:
        for i in range(5):
            doc = family_part(fam, i, seed=4)
            part_from_dict(doc)  # every generated part is a valid part file
    big = parse_generator_spec("random:circle:n=5:scale=1e400:count=2")
    spec = part_from_dict(big.part(0))
    assert max(abs(x) for p in spec.points for x in p) > 10 ** 390
    entries = resolve_catalogue(["random:curved:count=5", "random:curved:count=5", "square"])
    assert len(entries) == 6 and entries[-1].label == "square"


def test_run_forked_timeout_and_dead_child():
    got = run_forked(lambda: time.sleep(30) or {}, timeout=0.2)
    assert got["status"] == Status.TIMEOUT.value and got["seconds"] < 5
    got = run_forked(lambda: os._exit(3), timeout=5)
    assert got["status"] == Status.ERROR.value and "exit status 3" in got["error"]
    got = run_forked(lambda: {"status": "ok", "result": "x" * 300000, "error": ""}, timeout=5)
    assert got["status"] == "ok" and len(got["result"]) == 300000
    got = run_forked(lambda: 1 / 0, timeout=5)
    assert got["status"] == "error" and "ZeroDivisionError" in got["error"]


def test_proofs_script_runs_its_family_on_the_cluster():
    """proofs/check_theorem3.py --workers: the same lines as the serial run."""
    script = os.path.join(ROOT, "proofs", "check_theorem3.py")
    serial = subprocess.run([sys.executable, script, "--count", "2"], capture_output=True, text=True, env=_env(),
                            timeout=120)
    dask = subprocess.run([sys.executable, script, "--count", "2", "--workers", "1"], capture_output=True, text=True,
                          env=_env(), timeout=120)
    assert serial.returncode == 0 and dask.returncode == 0, dask.stderr

    def strip(text):  # the timing at the end of the summary lines differs
        return [line.split(" [seed")[0] for line in text.splitlines()]
    assert strip(serial.stdout) == strip(dask.stdout)
    assert len(strip(dask.stdout)) == 6


def test_friction_proofs_run_their_seeds_on_the_cluster():
    """proofs/check_friction.py --workers: the seeds run on the cluster and
    the report is the serial one, line for line (timings aside)."""
    import re
    script = os.path.join(ROOT, "proofs", "check_friction.py")
    argv = [sys.executable, script, "0", "1", "--polygons", "2", "--curved", "1", "--mus", "1"]
    serial = subprocess.run(argv, capture_output=True, text=True, env=_env(), timeout=180)
    dask = subprocess.run(argv + ["--workers", "2"], capture_output=True, text=True, env=_env(), timeout=180)
    assert serial.returncode == 0 and dask.returncode == 0, dask.stderr

    def strip(text):
        return [re.sub(r" \[seed \d+, [0-9.]+ s\]", "", line) for line in text.splitlines()]
    assert strip(serial.stdout) == strip(dask.stdout)
    assert sum(line.startswith("Lemma 1:") for line in strip(dask.stdout)) == 2   # one per seed, in order
    assert "all checks passed" in dask.stdout


def test_timeout_kills_what_the_task_started(tmp_path):
    """A task over its limit is killed with its whole process group (a
    subprocess it started too)."""
    pidfile = tmp_path / "grandchild.pid"

    def task():
        p = subprocess.Popen(["sleep", "60"])
        pidfile.write_text(str(p.pid))
        time.sleep(60)
        return {}
    got = run_forked(task, timeout=1.0)
    assert got["status"] == "timeout"
    pid = int(pidfile.read_text())
    t0 = time.monotonic()
    while time.monotonic() - t0 < 5:
        try:
            with open(f"/proc/{pid}/stat") as f:
                state = f.read().rsplit(")", 1)[1].split()[0]
        except FileNotFoundError:
            break
        if state in ("Z", "X"):
            break
        time.sleep(0.05)
    else:
        os.kill(pid, signal.SIGKILL)
        pytest.fail("the task's subprocess outlived the timeout")


def test_sweep_statistics_from_rows(capsys):
    """The numbers the summary plot draws, from rows made by the CLI itself:
    the triangle's plan at mu = 0 and the Theorem 3 bounds of two parts (the
    rectangle's mu2 is "none": alpha2 >= 90 degrees)."""
    from exactgrasp.sweep.plot import sweep_statistics

    def row(part, task, mu, argv):
        code, out, err = run(capsys, *argv)
        assert code == 0, err
        return {"part": part, "task": task, "mu": mu, "status": "ok", "result": out}
    rows = [row("triangle", "plan", "0", ["plan", "triangle", "--json"]),
            row("pie", "plan", "0", ["plan", "pie-40", "--json"]),
            row("triangle", "bounds", "0", ["bounds", "triangle", "--json"]),
            row("triangle", "bounds", "1/4", ["bounds", "triangle", "--json"]),
            row("rect", "bounds", "0", ["bounds", "rectangle-2x1", "--json"]),
            {"part": "bad", "task": "plan", "mu": "0", "status": "error", "result": ""}]
    st = sweep_statistics(rows)
    # pie-40: 3 squeezes (Figure 9); the triangle's shortest plan has 3 too
    assert st["lengths"] == {"0": Counter({3: 2})}
    assert st["pairs"] == [(7 / 16, 16 / 7)]          # the triangle, once although it has two bounds rows
    assert st["no_mu2"] == [0.5]                      # the 2 x 1 rectangle: mu1 = 1/2, mu2 none
    assert st["no_pair"] == 0 and st["infeasible"] == {}
