"""The wheel works anywhere: it carries the SUMO assets and the shipped results, and declares ranges.

The slow tests build the wheel from the repository (no build isolation: no network for build
dependencies), unpack it and use it from an empty folder, so that nothing of the repository helps.
The fast test keeps pyproject.toml (ranges) and environment.txt (exact pins) from drifting apart.
"""

import os
import re
import subprocess
import sys
import textwrap
import tomllib
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

slow = pytest.mark.slow


def _name(requirement: str) -> str:
    """The normalised project name of a requirement: lower case, runs of -_. as one -."""
    name = re.match(r"\s*([A-Za-z0-9][A-Za-z0-9._-]*)", requirement).group(1)
    return re.sub(r"[-_.]+", "-", name).lower()


def _pins() -> dict[str, str]:
    pins = {}
    for line in (ROOT / "environment.txt").read_text().splitlines():
        line = line.split("#")[0].strip()
        if "==" in line:
            name, version = line.split("==", 1)
            pins[_name(name)] = version.strip()
    return pins


def test_every_runtime_dependency_is_pinned_in_environment_txt():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    dependencies = project["dependencies"]
    pins = _pins()
    assert dependencies
    missing = [d for d in dependencies if _name(d) not in pins]
    assert not missing, f"pin these in environment.txt too: {missing}"
    exact = [d for d in dependencies if "==" in d]
    assert not exact, f"pyproject.toml declares ranges, environment.txt the exact pins: {exact}"
    extras = project["optional-dependencies"]
    assert {"dask", "distributed"} <= {_name(d) for d in extras["cluster"]}


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """The wheel, built from the repository; setuptools' build/ and egg-info go to a temp folder."""
    tmp = tmp_path_factory.mktemp("wheel")
    extra = tmp / "setuptools.cfg"  # keeps build/ and tsc_kit.egg-info out of the repository
    extra.write_text(f"[build]\nbuild_base = {tmp / 'build'}\n[egg_info]\negg_base = {tmp}\n")
    env = {**os.environ, "DIST_EXTRA_CONFIG": str(extra), "PIP_DISABLE_PIP_VERSION_CHECK": "1"}
    out = tmp / "dist"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index",
                    "-q", "-w", str(out), str(ROOT)], check=True, env=env, timeout=300)
    (built,) = out.glob("tsc_kit-*.whl")
    return built


@pytest.fixture(scope="module")
def unpacked(wheel, tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("unpacked")
    with zipfile.ZipFile(wheel) as zf:
        zf.extractall(folder)
    return folder


@slow
def test_wheel_carries_assets_and_results_but_not_figures(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for needed in ("tsc_kit/__init__.py", "tsc_kit/sim/paths.py", "tsc_kit/sumo_assets/intersection.net.xml",
                   "tsc_kit/sumo_assets/vtypes.xml", "tsc_kit/sumo_assets/src/intersection.nod.xml",
                   "tsc_kit/results/paper/homogeneous.csv", "tsc_kit/results/paper/run.json",
                   "tsc_kit/results/paper/series_homogeneous.csv.gz", "tsc_kit/results/paper/tables.md",
                   "tsc_kit/results/paper/checkpoints/homogeneous/dqn-momentum_seed0.zip",
                   "tsc_kit/sumo_assets/arterial3/arterial3.net.xml", "tsc_kit/sumo_assets/grid2x2/src/grid2x2.tll.xml",
                   "tsc_kit/results/networks/arterial3/network.csv", "tsc_kit/results/networks/grid2x2/tables.md"):
        assert needed in names, needed
    shipped = {p.relative_to(ROOT).as_posix() for p in (ROOT / "results" / "paper" / "checkpoints").rglob("*.zip")}
    assert {"tsc_kit/" + p for p in shipped} <= names  # every shipped checkpoint
    assert not [n for n in names if "figures" in n or n.endswith(".png")]
    assert not [n for n in names if n.startswith(("sumo_assets/", "results/", "tests/", "notebooks/"))]


@slow
def test_wheel_requires_ranges(wheel):
    with zipfile.ZipFile(wheel) as zf:
        (metadata,) = [n for n in zf.namelist() if n.endswith(".dist-info/METADATA")]
        requires = [line.split(":", 1)[1].strip() for line in zf.read(metadata).decode().splitlines()
                    if line.startswith("Requires-Dist:")]
    runtime = {_name(r): r for r in requires if "extra ==" not in r}
    for name in ("gymnasium", "stable-baselines3", "libsumo", "eclipse-sumo", "sumolib", "torch", "numpy"):
        assert name in runtime, name
        assert re.search(r"[<>]=?", runtime[name]) and "==" not in runtime[name], runtime[name]
    assert all("<" in runtime[name] for name in ("gymnasium", "stable-baselines3", "libsumo"))
    assert "extra == \"cluster\"" in " ".join(r for r in requires if _name(r) == "dask")


@slow
def test_unpacked_wheel_runs_an_episode_and_reads_the_shipped_results(unpacked, tmp_path):
    script = textwrap.dedent(f"""
        from pathlib import Path

        import tsc_kit
        from tsc_kit.sim import paths
        from tsc_kit.studies import shipped

        inside = Path({str(unpacked)!r}).resolve()
        assert Path(tsc_kit.__file__).resolve().is_relative_to(inside), tsc_kit.__file__
        assert paths.ASSETS.is_relative_to(inside) and paths.SHIPPED_RESULTS.is_relative_to(inside)

        env = tsc_kit.make_env(episode_s=20)
        env.reset(seed=0)
        truncated, steps = False, 0
        while not truncated:
            _, _, _, truncated, info = env.step(0)
            steps += 1
            assert steps < 100
        env.close()
        assert "throughput" in info, sorted(info)
        network = tsc_kit.make_network_env("arterial3", episode_s=10)
        network.reset(seed=0)
        while network.agents:
            network.step(dict.fromkeys(network.agents, 0))
        network.close()
        assert paths.SHIPPED_NETWORKS.is_relative_to(inside)

        rows = shipped.load_rows("homogeneous")
        assert len(rows) > 0
        model = shipped.checkpoint("homogeneous", "momentum", 0)
        assert model.is_file() and model.resolve().is_relative_to(inside), model
        print("ok", steps, len(rows))
    """)
    env = {k: v for k, v in os.environ.items() if k not in ("TSC_KIT_RESULTS", "PYTHONPATH")}
    env["PYTHONPATH"] = str(unpacked)
    run = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    assert run.stdout.split()[0] == "ok"
