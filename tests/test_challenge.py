"""The class challenge (tsc_kit.challenge): a round with three fake students, the leaderboard's refusals,
and every bad input's message before SUMO starts. Short episodes (300 s) on two secret demands."""

from __future__ import annotations

import importlib.util
import json
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import tsc_kit
from tsc_kit import challenge as ch
from tsc_kit.__main__ import main
from tsc_kit.classroom.challenge_cli import load_submission

ROOT = Path(__file__).resolve().parent.parent
PHRASE = "blue tram at noon"
SHORT = {"seeds": 2, "episode_s": 300}  # a test's round: the class's is 5 demands of 1000 s
TINY_STEPS = 600  # the tiny DQN's budget: 10 training episodes of 300 s


def constant(snapshot):
    return 0


def queue_reward(now, before):
    return -float(now.halting)


@pytest.fixture(scope="module")
def round_folder(tmp_path_factory):
    """Three students' submission files: a constant policy, Max Pressure, a tiny DQN on a reward."""
    folder = tmp_path_factory.mktemp("class")
    results = {
        "carla": ch.score(constant, "intersection", PHRASE, name="carla", out=folder / "carla.json", **SHORT),
        "max": ch.score("max-pressure", "intersection", PHRASE, name="max", out=folder / "max.json", **SHORT),
        "dana": ch.score(queue_reward, "intersection", PHRASE, name="dana", train_steps=TINY_STEPS,
                         out=folder / "dana.json", **SHORT),
    }
    return folder, results


# ----------------------------------------------------------------------------- seeds and digests
def test_secret_seeds_are_the_phrases_and_apart_from_every_other_seed():
    seeds = ch.secret_seeds(PHRASE, "intersection", 20)
    assert seeds == ch.secret_seeds(PHRASE, "intersection", 20) and len(set(seeds)) == 20
    assert seeds[:5] == ch.secret_seeds(PHRASE, "intersection")
    assert not set(seeds) & {*tsc_kit.EVAL_SEEDS, *tsc_kit.VALIDATION_SEEDS}
    assert min(seeds) >= ch.SECRET_SEEDS_FROM > max(tsc_kit.VALIDATION_SEEDS) and max(seeds) < 2**31
    assert ch.secret_seeds("another phrase", "intersection", 5) != seeds[:5]
    assert ch.secret_seeds(PHRASE, "intersection-x1.3", 5) != seeds[:5]


def test_a_submission_file_carries_digests_never_the_phrase_nor_the_seeds(round_folder):
    folder, results = round_folder
    text = (folder / "carla.json").read_text()
    payload = json.loads(text)
    assert PHRASE not in text and all(str(s) not in text for s in ch.secret_seeds(PHRASE, "intersection", 2))
    assert payload["phrase_digest"] == ch.phrase_digest(PHRASE)
    assert payload["seeds_digest"] == ch.seeds_digest(ch.secret_seeds(PHRASE, "intersection", 2))
    assert payload["content_digest"] == ch.content_digest(payload)
    assert payload["scenario"] == "intersection" and payload["settings"]["episode_s"] == 300
    assert {r["name"] for r in payload["rows"]} >= {"carla", "Max Pressure", "Fixed time (Webster)"}
    assert any(r["name"].startswith("best shipped agent") for r in payload["rows"])
    assert json.loads((folder / "dana.json").read_text())["settings"]["train_steps"] == TINY_STEPS


# ----------------------------------------------------------------------------- a round
def test_the_round_ranks_the_constant_policy_last(round_folder):
    folder, results = round_folder
    board = ch.leaderboard(folder, PHRASE)
    table = board.table.set_index("name")
    assert list(board.table["name"])[-1] == "carla" and table.loc["carla", "rank"] == 3
    assert table.loc["carla", "bars beaten"] == 0
    # Max Pressure submitted is the Max Pressure bar, on the same demands: the same delay, not beating it
    bars = results["max"].table
    assert table.loc["max", "delay_s"] == pytest.approx(bars.loc["Max Pressure", "delay_s"])
    assert table.loc["max", "delay_s"] < table.loc["carla", "delay_s"]
    assert table.loc["dana", "delay_s"] < table.loc["carla", "delay_s"]
    assert results["carla"].delay_s == pytest.approx(table.loc["carla", "delay_s"])
    assert "carla on intersection: delay" in results["carla"].summary()
    assert board.figure is not None and results["max"].figure.axes[0].get_ylabel() == "delay per vehicle (s)"


def test_a_saved_model_scores_as_the_reward_it_was_trained_on(round_folder, tmp_path):
    folder, results = round_folder
    # the DQN the reward trained, saved and submitted as a model: the same greedy policy on the same demands
    results["dana"].model.save(tmp_path / "dana.zip")
    model = ch.score(str(tmp_path / "dana.zip"), "intersection", PHRASE, name="dana", out=False, plot=False, **SHORT)
    assert model.payload["kind"] == "model" and model.delay_s == pytest.approx(results["dana"].delay_s)


def test_the_leaderboard_takes_the_phrases_digest(round_folder):
    folder, _ = round_folder
    board = ch.leaderboard(folder, digest=ch.phrase_digest(PHRASE), plot=False)
    assert list(board.table["name"])[-1] == "carla"


# ----------------------------------------------------------------------------- refusals
def test_the_leaderboard_refuses_an_edited_submission(round_folder, tmp_path):
    folder, _ = round_folder
    for path in folder.glob("*.json"):
        shutil.copy(path, tmp_path)
    payload = json.loads((tmp_path / "carla.json").read_text())
    for row in payload["rows"]:
        if row["name"] == "carla":
            row["delay_s"] = 1.0  # a better score, typed in
    (tmp_path / "carla.json").write_text(json.dumps(payload))
    with pytest.raises(ValueError, match=r"carla\.json: refused, the file was edited"):
        ch.leaderboard(tmp_path, PHRASE)


def test_the_leaderboard_refuses_another_phrase_and_other_seeds(round_folder, tmp_path):
    folder, _ = round_folder
    shutil.copy(folder / "max.json", tmp_path)
    ch.score(constant, "intersection", "a phrase of my own", name="eve", out=tmp_path / "eve.json", plot=False,
             **SHORT)
    with pytest.raises(ValueError, match=r"eve\.json: refused, scored with another phrase"):
        ch.leaderboard(tmp_path, PHRASE)
    # the right phrase's digest, other demands (and its content digest recomputed): refused too
    payload = json.loads((folder / "carla.json").read_text())
    payload["seeds_digest"] = ch.seeds_digest([3_000_001, 3_000_002])
    payload["content_digest"] = ch.content_digest(payload)
    (tmp_path / "eve.json").write_text(json.dumps(payload))
    with pytest.raises(ValueError, match=r"eve\.json: refused, scored on other demands"):
        ch.leaderboard(tmp_path, PHRASE)
    with pytest.raises(ValueError, match="needs the teacher's phrase"):
        ch.leaderboard(tmp_path)


# ----------------------------------------------------------------------------- bad input, before SUMO
def test_bad_input_is_named_before_sumo_starts(tmp_path):
    with pytest.raises(ValueError, match=r"unknown challenge scenario 'crossing'; choose one of \['intersection'"):
        ch.score(constant, "crossing", PHRASE)
    for missing in (None, "", "   "):
        with pytest.raises(ValueError, match="needs the teacher's secret phrase"):
            ch.score(constant, "intersection", missing)
    with pytest.raises(ValueError, match=r"policy seven returned 7 on a test snapshot .*in 0\.\.1"):
        ch.score(seven, "intersection", PHRASE)
    with pytest.raises(ValueError, match=r"returned 1\.5 .*a whole number in 0\.\.1"):
        ch.score(lambda s: 1.5, "intersection", PHRASE)
    with pytest.raises(ValueError, match=r"policy first_queue raised IndexError"):
        ch.score(first_queue, "intersection", PHRASE)
    with pytest.raises(ValueError, match=r"reward per_vehicle raised ZeroDivisionError: .* empty intersection"):
        ch.score(per_vehicle, "intersection", PHRASE)
    with pytest.raises(ValueError, match=r"reward nan_reward returned nan"):
        ch.score(nan_reward, "intersection", PHRASE)
    with pytest.raises(ValueError, match="unknown reward 'momentun'; did you mean 'momentum'"):
        ch.score("momentun", "intersection", PHRASE)
    with pytest.raises(FileNotFoundError, match="no saved model at"):
        ch.score(str(tmp_path / "nothing.zip"), "intersection", PHRASE)
    with pytest.raises(ValueError, match="kind='agent'"):
        ch.score(constant, "intersection", PHRASE, kind="agent")
    with pytest.raises(ValueError, match="is the name of a bar to beat"):
        ch.score(constant, "intersection", PHRASE, name="Max Pressure")
    with pytest.raises(ValueError, match="ending in .json"):
        ch.score(constant, "intersection", PHRASE, out=tmp_path / "me.txt")


def seven(snapshot):
    return 7


def first_queue(snapshot):
    return int(np.argmax(snapshot.lane_halting[:1]) + snapshot.veh_lane[0])  # fails on an empty intersection


def per_vehicle(now, before):
    return -now.total_waiting / len(now.speed)


def nan_reward(now, before):
    return float("nan")


@pytest.mark.skipif(importlib.util.find_spec("sumo_rl") is not None, reason="RESCO's maps are installed")
def test_cologne1_without_the_resco_extra_names_the_install():
    with pytest.raises(ModuleNotFoundError, match=r"pip install 'tsc_kit\[resco\]'"):
        ch.score(constant, "cologne1", PHRASE)


@pytest.mark.skipif(importlib.util.find_spec("sumo_rl") is None, reason="RESCO's maps come with the resco extra")
def test_cologne1_has_the_recipes_agent_as_its_bar():
    agent = ch.best_agent("cologne1")
    # the recipe's agents (RESCO's observation) lead the kit's Table I ones on cologne1, whichever seed is best
    assert agent["study"] == "results/resco_recipe" and agent["options"] == {"observation": "resco"}
    # its first 5 minutes: the map's route file, the recipe's agent on RESCO's observation, a model on the kit's
    result = ch.score("max-pressure", "cologne1", PHRASE, name="max", seeds=1, episode_s=300, out=False, plot=False)
    assert result.payload["settings"]["episode_s"] == 300 and len(result.table) == 4
    model = ch._results_of("resco") / "checkpoints" / "cologne1" / "dqn-waiting_seed0.zip"
    assert ch.model_observation(str(model), ch.SCENARIOS["cologne1"].env_keywords(300)) == "kit"


def test_the_shipped_agents_are_the_best_of_their_studies():
    assert ch.best_agent("intersection")["study"] == "results/regimes"
    agent = ch.best_agent("intersection-x1.3")
    assert agent["method"] == "dqn-momentum" and "heterogeneous_x1.3" in agent["path"]


# ----------------------------------------------------------------------------- the command line
def test_the_command_line_names_a_missing_phrase_and_a_bad_submission(tmp_path, monkeypatch, capsys):
    monkeypatch.delenv("TSC_KIT_PHRASE", raising=False)
    with pytest.raises(SystemExit) as exit:
        main(["challenge", "intersection", "max-pressure", "--name", "ada"])
    assert exit.value.code == 2 and "secret phrase is missing: pass --phrase" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["challenge", "crossing", "max-pressure", "--name", "ada", "--phrase", PHRASE])
    assert "unknown challenge scenario 'crossing'" in capsys.readouterr().err
    with pytest.raises(FileNotFoundError, match="no file mine.py"):
        load_submission("mine.py:policy")
    (tmp_path / "mine.py").write_text("def policy(snapshot):\n    return 0\n")
    assert load_submission(f"{tmp_path / 'mine.py'}:policy")(None) == 0
    with pytest.raises(ValueError, match=r"has no function 'controller'; it has \['policy'\]"):
        load_submission(f"{tmp_path / 'mine.py'}:controller")
    assert load_submission("max-pressure") == "max-pressure"


def test_the_command_line_leaderboard(round_folder, monkeypatch, capsys, tmp_path):
    folder, _ = round_folder
    monkeypatch.setenv("TSC_KIT_PHRASE", PHRASE)
    assert main(["leaderboard", str(folder), "--figure", str(tmp_path / "board.png")]) == 0
    out = capsys.readouterr().out
    assert "carla" in out and "bars beaten" in out and (tmp_path / "board.png").is_file()


def test_the_challenge_guide_quotes_the_real_messages(monkeypatch, capsys):
    """notebooks/CHALLENGE_GUIDE.md quotes each error a class meets: the beginning of each is what the kit raises."""
    guide = (ROOT / "notebooks" / "CHALLENGE_GUIDE.md").read_text()

    def third_green(snapshot):
        return 2

    def waiting_per_vehicle(now, before):
        return -now.total_waiting / len(now.speed)

    messages = []
    for submission, scenario, phrase in ((constant, "crossing", PHRASE), (constant, "intersection", ""),
                                         (third_green, "intersection", PHRASE),
                                         (waiting_per_vehicle, "intersection", PHRASE),
                                         (rewards_queue, "intersection", PHRASE)):
        with pytest.raises(ValueError) as error:
            ch.score(submission, scenario, phrase, kind="controller" if submission is rewards_queue else None)
        messages.append(str(error.value))
    monkeypatch.delenv("TSC_KIT_PHRASE", raising=False)
    with pytest.raises(SystemExit):
        main(["challenge", "intersection", "max-pressure", "--name", "ada"])
    messages.append(capsys.readouterr().err.split("error: ", 1)[1].strip())
    reward_as_controller = messages.pop(4)
    for message in messages:
        assert message[:60] in guide, message
    assert messages[2] in guide  # quoted whole
    suffix = "If it is a reward, say so: kind='reward' (--kind reward)."
    assert reward_as_controller.endswith(suffix) and suffix in guide


def rewards_queue(now, before=None):  # a reward whose before is optional, as the kit's own
    return -float(now.halting)


def test_the_command_line_scores_a_controller_from_a_file(round_folder, monkeypatch, capsys, tmp_path):
    import functools

    monkeypatch.setattr(ch, "score", functools.partial(ch.score, **SHORT))  # the test's short round
    (tmp_path / "mine.py").write_text("def policy(snapshot):\n    return 0\n")
    argv = ["challenge", "intersection", f"{tmp_path / 'mine.py'}:policy", "--name", "ada", "--phrase", PHRASE,
            "--out", str(tmp_path / "round" / "ada.json")]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "ada on intersection: delay" in out and (tmp_path / "round" / "ada.png").is_file()
    carla = json.loads((round_folder[0] / "carla.json").read_text())
    ada = json.loads((tmp_path / "round" / "ada.json").read_text())
    assert [r["delay_s"] for r in ada["rows"]] == [r["delay_s"] for r in carla["rows"]]  # the same constant policy


def test_tsc_kit_challenge_is_the_module():
    import tsc_kit.challenge

    assert tsc_kit.challenge is ch is tsc_kit.classroom.challenge


def test_without_a_shipped_agent_the_summary_says_so():
    rows = pd.DataFrame([{"name": n, "method": m, "kind": k, "delay_s": d, "backlog": 0.0, "throughput": 100,
                          "episode": 0} for n, m, k, d in (("ada", "submission", "controller", 12.0),
                                                           ("Max Pressure", "max-pressure", "bar", 13.0),
                                                           ("Fixed time (Webster)", "fixed-time", "bar", 15.0))])
    result = ch.ChallengeResult("ada", "intersection", rows, ch.summarize(rows))
    assert "It beats 2 of 2 bars" in result.summary() and "no shipped agent for this scenario here" in result.summary()


def test_the_figures_are_not_pyplots_so_a_lesson_shows_each_once():
    """score() and leaderboard() draw their figures as matplotlib Figures, not pyplot's: with %matplotlib inline a
    pyplot figure is shown at the end of the cell and again by the lesson's `result.figure` (lesson 10 showed every
    figure twice). No SUMO: a result built by hand."""
    import matplotlib.pyplot as plt

    rows = pd.DataFrame([{"name": "ada", "method": "submission", "kind": "controller", "delay_s": 14.0,
                          "backlog": 0.0, "throughput": 160, "episode": k} for k in range(2)]
                        + [{"name": "Fixed time (Webster)", "method": "fixed-time", "kind": "bar", "delay_s": 17.0 + k,
                            "backlog": 0.0, "throughput": 160, "episode": k} for k in range(2)])
    result = ch.ChallengeResult("ada", "intersection", rows, ch.summarize(rows), payload={})
    before = plt.get_fignums()
    fig = ch.plot_result(result)
    table = pd.DataFrame({"scenario": ["intersection"], "rank": [1], "name": ["ada"], "kind": ["controller"],
                          "delay_s": [14.0], "delay_std": [0.5], "backlog": [0.0], "throughput": [160],
                          "bars beaten": [1], "bars": [1], "file": ["ada.json"]})
    bars = pd.DataFrame({"scenario": ["intersection"], "name": ["Fixed time (Webster)"], "method": ["fixed-time"],
                         "delay_s": [17.5]})
    board = ch.plot_leaderboard(table, bars)
    assert plt.get_fignums() == before  # nothing registered with pyplot: shown only where a cell displays it
    assert fig.axes[0].get_ylabel() == "delay per vehicle (s)" and board.axes[0].get_legend() is not None
