"""The command line speaks for itself: errors name its own options, names are checked before any
work starts, every --help shows defaults and choices, a missing extra is one line, and `lab` starts
JupyterLab on the lessons for a normal user and for root."""

import sys
from pathlib import Path

import pytest

from tsc_kit import __main__ as cli
from tsc_kit.__main__ import main
from tsc_kit.sim.scenario import NET_FILE, PROTECTED_LEFT

CFG = PROTECTED_LEFT / "protected_left.sumocfg"


def fails(capsys, argv) -> str:
    """Run `argv`, expect exit status 2; the error text (stderr)."""
    with pytest.raises(SystemExit) as stop:
        main(argv)
    assert stop.value.code == 2
    return capsys.readouterr().err


@pytest.fixture
def no_work(monkeypatch):
    """The command line's evaluate replaced by a recorder: a test sees what would have run, and runs nothing."""
    calls = []

    def recorder(policy, **kwargs):
        calls.append((policy, kwargs))
        raise AssertionError("no simulation should start")
    monkeypatch.setattr(cli, "evaluate", recorder)
    return calls


def test_a_missing_net_file_names_the_option_not_the_python_keyword(capsys, no_work):
    err = fails(capsys, ["evaluate", "max-pressure", "--net", "/missing.net.xml"])
    assert "--net /missing.net.xml: no such file" in err and "net_file=" not in err and "sumocfg=" not in err
    assert not no_work


def test_an_unknown_network_lists_the_choices(capsys, no_work):
    err = fails(capsys, ["evaluate", "max-pressure", "--net", "arterial"])
    assert "did you mean 'arterial3'?" in err and "grid2x2" in err and ".sumocfg" in err and ".net.xml" in err
    assert not no_work


def test_net_takes_a_name_a_net_file_or_a_sumocfg():
    assert cli.scenario_options("arterial3") == {"net": "arterial3"}
    assert cli.scenario_options(str(NET_FILE), "heterogeneous") == {"net_file": str(NET_FILE.resolve()),
                                                                     "traffic": "heterogeneous"}
    assert cli.scenario_options(str(CFG)) == {"sumocfg": str(CFG.resolve())}
    assert cli.scenario_options(None) == {}


def test_traffic_with_a_sumocfg_names_the_option(capsys, no_work):
    err = fails(capsys, ["evaluate", "max-pressure", "--net", str(CFG), "--traffic", "heterogeneous"])
    assert "Leave --traffic out" in err and "traffic=" not in err


def test_evaluate_runs_a_sumocfg_from_the_command_line(capsys):
    assert main(["evaluate", "max-pressure", "--net", str(CFG), "--seeds", "0", "1", "--episode-s", "60"]) == 0
    out = capsys.readouterr().out
    assert "2 seed(s), 60 s episodes" in out
    summary = out.split("60 s episodes", 1)[1]
    assert "Backlog" in summary and "mean ± std over the seeds' episodes" in summary  # the table says what ± is


@pytest.mark.parametrize("argv, said", [
    (["evaluate", "max-pressure", "--seeds", "-1"], "argument --seeds: -1 is not a seed"),
    (["evaluate", "max-pressure", "--seeds", "5", "-1"], "argument --seeds: -1 is not a seed"),  # seed 5 must not run
    (["evaluate", "max-pressure", "--seeds", "one"], "argument --seeds: 'one' is not a seed"),
    (["network", "--out", "x", "--train-seeds", "-2"], "argument --train-seeds: -2 is not a seed"),
    (["network", "--out", "x", "--seeds", "5"], "network takes --train-seeds"),  # --seeds lists demands elsewhere
    (["network", "--out", "x", "--steps", "0"], "argument --steps: 0: give the number of training decisions"),
])
def test_seeds_and_counts_are_refused_in_the_command_lines_terms(capsys, no_work, argv, said):
    err = fails(capsys, argv)
    assert said in err and "Traceback" not in err and "train_seeds" not in err
    assert not no_work


@pytest.mark.parametrize("command", [["evaluate", "max-pressure"], ["reproduce"], ["sweep"], ["network", "--out", "x"],
                                     ["resco"]])
def test_every_jobs_option_takes_minus_one_and_refuses_the_rest_alike(capsys, command):
    assert "give a number of processes >= 1, or -1 for every core" in fails(capsys, [*command, "--jobs", "-3"])
    args = cli.build_parser().parse_args([*command, "--jobs", "-1"])
    assert args.jobs == -1


@pytest.mark.parametrize("command", ["evaluate", "reproduce", "sweep", "network", "resco", "lab", "challenge",
                                     "leaderboard"])
def test_no_help_shows_a_default_of_none(capsys, command):
    with pytest.raises(SystemExit):
        main([command, "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "(default: None)" not in text
    if command == "network":
        assert "--out DIR" in text and "(required)" in text


def test_a_green_wave_on_a_net_of_unlike_signals_is_refused_in_the_command_lines_terms(capsys, no_work):
    err = fails(capsys, ["evaluate", "green-wave", "--net", "cologne3"])
    assert "green-wave --net cologne3" in err and "Choose another controller" in err and "slots_s" not in err
    assert not no_work


@pytest.mark.parametrize("argv, named", [
    (["evaluate", "max-pressure", "webster"], "webster"),  # the second name is bad: the first must not run
    (["evaluate", "max-pressure", "--seeds", "1", "1"], "--seeds 1 1 repeats a seed"),
    (["evaluate", "max-pressure", "--jobs", "0"], "argument --jobs: 0"),
    (["evaluate", "max-pressure", "--episode-s", "0"], "--episode-s 0"),
    (["evaluate", "max-pressure", "--csv", "/no/such/folder/rows.csv"], "--csv /no/such/folder/rows.csv"),
])
def test_names_are_checked_before_any_work(capsys, no_work, argv, named):
    assert named in fails(capsys, argv)
    assert not no_work  # nothing was evaluated


@pytest.mark.parametrize("command, shown", [
    ("evaluate", ["(default: 1;", "(default: 1000", "arterial3", "grid2x2", "max-pressure", "{heterogeneous,"]),
    ("reproduce", ["(default: smoke)", "(default: 1"]),
    ("sweep", ["(default: smoke)"]),
    ("network", ["(default: arterial3)", "{arterial3,grid2x2}", "(default: 1;", "(default: 0 1 2 3 4)"]),
    ("lab", ["--allow-root", "--dry-run", "notebooks"]),
])
def test_every_command_help_shows_defaults_and_choices(capsys, command, shown):
    with pytest.raises(SystemExit) as stop:
        main([command, "--help"])
    assert stop.value.code == 0
    text = " ".join(capsys.readouterr().out.split())  # argparse wraps lines
    missing = [s for s in shown if s not in text]
    assert not missing, f"{command} --help lacks {missing}:\n{text}"


def test_the_top_level_help_lists_every_command(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    text = capsys.readouterr().out
    assert all(c in text for c in ("lab", "evaluate", "reproduce", "sweep", "network"))


@pytest.mark.parametrize("argv", [["reproduce", "--preset", "smoke"], ["sweep", "--preset", "smoke"],
                                  ["network", "--net", "arterial3"]])
def test_a_missing_cluster_extra_is_one_line_and_writes_nothing(capsys, monkeypatch, tmp_path, argv):
    monkeypatch.setitem(sys.modules, "dask", None)  # as on a plain install: import dask fails
    monkeypatch.setitem(sys.modules, "distributed", None)
    out = tmp_path / "out"
    err = fails(capsys, [*argv, "--out", str(out), "--scheduler", "tcp://127.0.0.1:1"])
    assert err.count("\n") == 1 and "pip install 'tsc_kit[cluster]'" in err and "--scheduler" in err
    assert not out.exists()


def test_lab_adds_allow_root_for_root_only(tmp_path):
    (tmp_path / "00_welcome.ipynb").write_text("{}")
    as_root = cli.lab_command(tmp_path, root=True)
    as_user = cli.lab_command(tmp_path, root=False)
    assert as_root[:3] == [sys.executable, "-m", "jupyterlab"] and "--allow-root" in as_root
    assert "--allow-root" not in as_user
    assert f"--ServerApp.root_dir={tmp_path.resolve()}" in as_user
    assert "--LabApp.default_url=/lab/tree/00_welcome.ipynb" in as_user
    assert cli.lab_command(tmp_path, ["--allow-root"], root=True).count("--allow-root") == 1


def test_lab_asks_the_system_whether_it_runs_as_root(monkeypatch):
    monkeypatch.setattr(cli.os, "geteuid", lambda: 0)
    assert "--allow-root" in cli.lab_command()
    monkeypatch.setattr(cli.os, "geteuid", lambda: 1000)
    assert "--allow-root" not in cli.lab_command()
    assert f"--ServerApp.root_dir={cli.LESSONS.resolve()}" in cli.lab_command()  # the clone's lessons


def test_lab_passes_jupyterlab_options_on_and_starts_nothing_on_a_dry_run(capsys, monkeypatch):
    monkeypatch.setattr(cli, "start_lab", lambda command: pytest.fail(f"started {command}"))
    assert main(["lab", "--dry-run", "--no-browser", "--ip=0.0.0.0", "--port=8888"]) == 0
    printed = capsys.readouterr().out
    assert "jupyterlab" in printed and printed.strip().endswith("--no-browser --ip=0.0.0.0 --port=8888")


def test_lab_runs_the_command_it_builds(monkeypatch):
    started = []
    monkeypatch.setattr(cli, "start_lab", lambda command: started.append(command) or 0)
    assert main(["lab", "--no-browser"]) == 0
    assert started == [cli.lab_command(None, ["--no-browser"])]


FAKE_JUPYTERLAB = """import os, pathlib, sys, time
pathlib.Path(sys.argv[-1]).write_text(str(os.getpid()))
time.sleep(120)
"""


@pytest.mark.skipif(sys.platform == "win32", reason="POSIX signals")
def test_killing_lab_leaves_no_jupyterlab_running(tmp_path):
    """`python -m tsc_kit lab` becomes JupyterLab (a stand-in here): a kill of its process id stops it."""
    import os
    import signal
    import subprocess
    import time

    (tmp_path / "jupyterlab").mkdir()
    (tmp_path / "jupyterlab" / "__init__.py").write_text("")
    (tmp_path / "jupyterlab" / "__main__.py").write_text(FAKE_JUPYTERLAB)
    lessons = tmp_path / "lessons"
    lessons.mkdir()
    started = tmp_path / "pid"
    root = Path(cli.__file__).resolve().parent.parent
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp_path), str(root)])}
    lab = subprocess.Popen([sys.executable, "-m", "tsc_kit", "lab", "--dir", str(lessons), str(started)], env=env)
    try:
        for _ in range(300):
            if started.is_file() and started.read_text():
                break
            time.sleep(0.1)
        assert started.is_file(), "the stand-in JupyterLab never started"
        assert int(started.read_text()) == lab.pid  # JupyterLab is the command's own process
        os.kill(lab.pid, signal.SIGTERM)
        lab.wait(timeout=10)
        with pytest.raises(ProcessLookupError):
            os.kill(int(started.read_text()), 0)
    finally:
        if lab.poll() is None:
            lab.kill()


def test_lab_without_a_lessons_folder_says_where_they_are(capsys, tmp_path):
    err = fails(capsys, ["lab", "--dir", str(tmp_path / "nowhere"), "--dry-run"])
    assert "no lessons folder" in err and "--dir" in err


def test_other_commands_refuse_unknown_options(capsys):
    assert "unrecognized arguments: --no-browser" in fails(capsys, ["evaluate", "max-pressure", "--no-browser"])
