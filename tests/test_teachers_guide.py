"""The teacher's guide (notebooks/README.md) quotes the kit's error messages under *Common errors*:
every quote must be what the kit really raises, and every message triggered here must be quoted.

A quote is `` `SomeError: text` `` on one line; ``...`` in it stands for any text (a path, an elided
tail). A quote matches if the real message starts with it."""

import re
from pathlib import Path
from unittest import mock

import nbformat
import pytest

import tsc_kit
from tsc_kit.network import NETWORKS
from tsc_kit.sim.paths import SHIPPED_REGIMES, SHIPPED_RESULTS
from tsc_kit.sim.scenario import PROTECTED_LEFT
from tsc_kit.studies import experiments, regimes, shipped

ROOT = Path(__file__).resolve().parent.parent
GUIDE = ROOT / "notebooks" / "README.md"
OPENING = re.compile(r"`([A-Z]\w*(?:Error|Exception|TakenOver|Gone)): ")


def quotes(text: str) -> list[str]:
    """Every quoted message: from `` `Name: `` to its closing backtick, on a bullet and its indented
    continuation lines; a `command` nested in a quote (a backtick after a space opens it) is kept."""
    text = re.sub(r"\n +", " ", text)  # a bullet's continuation lines
    found = []
    for opening in OPENING.finditer(text):
        start, depth = opening.start() + 1, 0
        for tick in re.finditer("`", text[start:]):
            k = start + tick.start()
            if text[k - 1] == " " and k + 1 < len(text) and not text[k + 1].isspace():
                depth += 1  # a nested `command`
            elif depth:
                depth -= 1
            else:
                found.append(text[start:k])
                break
    return found


def pattern(quote: str) -> re.Pattern:
    return re.compile(re.escape(quote).replace(re.escape("..."), ".*?"), re.DOTALL)


def raised(fn) -> str:
    try:
        fn()
    except Exception as error:  # the message as a student sees it in the traceback's last line
        return f"{type(error).__name__}: {error}"
    raise AssertionError(f"{fn} raised nothing")


def lesson00_python_check() -> str:
    code = "\n".join(c.source for c in nbformat.read(ROOT / "notebooks" / "00_welcome.ipynb", as_version=4).cells
                     if c.cell_type == "code")
    message = re.search(r"assert sys\.version_info >= \(3, 11\), \"([^\"]+)\"", code)
    assert message, "lesson 00's setup cell no longer checks the Python version"
    return f"AssertionError: {message.group(1)}"


def interrupted():
    env = tsc_kit.make_env(episode_s=50)
    env.reset(seed=0)
    env._run._end(kill=True)  # what an interrupt during a step does to the env's SUMO process
    env.step(0)


def step(env_options, action=0):
    env = tsc_kit.make_env(episode_s=50, **env_options)
    env.reset(seed=0)
    env.step(action)


def network_step_without_a3():
    env = tsc_kit.make_network_env("arterial3", episode_s=50)
    env.reset(seed=0)
    env.step({"A1": 0, "A2": 0})


def network_step_after_the_end():
    env = tsc_kit.make_network_env("arterial3", episode_s=10)
    env.reset(seed=0)
    while env.agents:
        env.step({a: 0 for a in env.agents})
    env.step({a: 0 for a in env.possible_agents})


def shared_policy_without_shared_spaces():
    tsc_kit.train_network(net=None, env_options=tsc_kit.resco_scenario("cologne3"), total_timesteps=10,
                          curve_seeds=(), validation_seeds=(), progress_bar=False)


def resco_without_sumo_rl():
    with mock.patch("importlib.util.find_spec", return_value=None):  # as if the resco extra were not installed
        tsc_kit.resco_scenario("cologne1")


@pytest.fixture(scope="module")
def messages(tmp_path_factory):
    """What the kit raises for every common error of the guide, lesson by lesson."""
    nowhere = tmp_path_factory.mktemp("nowhere")
    net, routes = PROTECTED_LEFT / "protected_left.net.xml", PROTECTED_LEFT / "protected_left.rou.xml"
    triggers = {
        "00 python": lambda: lesson00_python_check(),
        "00 interrupted": lambda: raised(interrupted),
        "00 out of order": lambda: raised(lambda: exec("frames", {})),
        "01 step before reset": lambda: raised(lambda: tsc_kit.make_env().step(0)),
        "01 action": lambda: raised(lambda: step({}, action=2)),
        "01 timing keyword": lambda: raised(lambda: tsc_kit.make_env(delta_time=5)),
        "02 reward name": lambda: raised(lambda: tsc_kit.make_env(reward="momentun")),
        "02 array reward": lambda: raised(lambda: step({"reward": lambda now, before: now.speed})),
        "02 third argument": lambda: raised(lambda: step({"reward": lambda now, before, c: 0.0})),
        "03 training keyword": lambda: raised(lambda: tsc_kit.train_dqn("momentum", delta_time=5)),
        "03 seed": lambda: raised(lambda: tsc_kit.evaluate("max-pressure", seed=1)),
        "03 controller": lambda: raised(lambda: tsc_kit.evaluate("maxpressure")),
        "04 shares": lambda: raised(lambda: tsc_kit.make_env(traffic={"car": (0.8, 1500)})),
        "04 type": lambda: raised(lambda: tsc_kit.make_env(traffic={"tram": (1.0, 30000)})),
        "04 mix": lambda: raised(lambda: tsc_kit.make_env(traffic="heterogenous")),
        "05 shipped": lambda: raised(lambda: experiments.reproduce("smoke", out=SHIPPED_RESULTS)),
        "05 no results": lambda: raised(lambda: shipped.results_dir(nowhere / "results" / "class")),
        "06 begin": lambda: raised(lambda: tsc_kit.make_env(net_file=net, route_file=routes)),
        "06 not a net": lambda: raised(lambda: tsc_kit.make_env(net_file=routes)),
        "06 traffic": lambda: raised(lambda: tsc_kit.make_env(sumocfg=PROTECTED_LEFT / "protected_left.sumocfg",
                                                              traffic="heterogeneous")),
        "07 demand": lambda: raised(lambda: tsc_kit.make_env(demand_scale=0)),
        "07 no sweep": lambda: raised(lambda: regimes.load_regimes("/tmp/nowhere")),
        "07 shipped": lambda: raised(lambda: regimes.sweep("smoke", SHIPPED_REGIMES)),
        "08 several signals": lambda: raised(lambda: tsc_kit.make_env(net_file=NETWORKS["arterial3"])),
        "08 missing action": lambda: raised(network_step_without_a3),
        "08 after the end": lambda: raised(network_step_after_the_end),
        "08 network name": lambda: raised(lambda: tsc_kit.make_network_env("arterial")),
        "09 map name": lambda: raised(lambda: tsc_kit.resco_scenario("Cologne1")),
        "09 several signals": lambda: raised(lambda: tsc_kit.make_env(**tsc_kit.resco_scenario("cologne3"))),
        "09 mixed greens": lambda: raised(shared_policy_without_shared_spaces),
        "09 no extra": lambda: raised(resco_without_sumo_rl),
    }
    return {name: trigger() for name, trigger in triggers.items()}


def test_the_guide_quotes_messages():
    found = quotes(GUIDE.read_text())
    assert len(found) >= 20, found
    assert any("unknown reward 'momentun'" in q for q in found)


def test_every_quoted_message_is_what_the_kit_raises(messages):
    wrong = [q for q in quotes(GUIDE.read_text())
             if not any(pattern(q).match(m) for m in messages.values())]
    assert not wrong, "quoted in notebooks/README.md but not raised (the real messages: " \
                      + "\n".join(messages.values()) + "):\n" + "\n".join(wrong)


def test_every_common_error_is_quoted(messages):
    found = [pattern(q) for q in quotes(GUIDE.read_text())]
    unquoted = {name: m for name, m in messages.items() if not any(p.match(m) for p in found)}
    assert not unquoted, f"quote these in notebooks/README.md: {unquoted}"


def test_the_lists_in_the_guide_are_complete(messages):
    """The lists of valid names in the quotes are the kit's (lesson 02's rewards, lesson 03's controllers)."""
    assert "'co2'" in messages["02 reward name"] and "'green-wave'" in messages["03 controller"]


def test_lesson_09s_entry_quotes_the_shipped_resco_delays():
    """The guide's lesson-09 entry quotes shipped delays; a regenerated summary that changes them fails here."""
    import pandas as pd

    from tsc_kit.sim.paths import SHIPPED_RESCO

    guide = (Path(__file__).parent.parent / "notebooks" / "README.md").read_text()
    summary = pd.read_csv(SHIPPED_RESCO / "summary.csv").set_index(["map", "method"])["delay_s"]
    quoted = [("cologne1", "dqn-waiting"), ("cologne3", "idqn-waiting"), ("cologne3", "dqn-waiting"),
              ("grid4x4", "idqn-waiting"), ("grid4x4", "dqn-waiting"), ("grid4x4", "max-pressure")]
    for key in quoted:
        assert f"{summary[key]:.1f} s" in guide, key
