"""The project's own promises: one install file, one test command, pinned packages."""

from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_ci_runs_exactly_the_readme_test_command():
    ci_lines = (ROOT / ".ci" / "run").read_text().splitlines()
    command = next(line for line in ci_lines if "pytest" in line)
    assert command.strip() in (ROOT / "README.md").read_text()
    assert any("pip install" in line and "environment.txt" in line for line in ci_lines)


def test_environment_pins_every_package_and_installs_the_kit():
    lines = [line.split("#")[0].strip() for line in (ROOT / "environment.txt").read_text().splitlines()]
    packages = [line for line in lines if line and not line.startswith("-e")]
    assert all("==" in line for line in packages), [p for p in packages if "==" not in p]
    assert "torch==2.13.0" in packages
    assert "-e ." in lines
    for needed in ("eclipse-sumo", "libsumo", "sumolib", "gymnasium", "stable-baselines3", "matplotlib",
                   "ipywidgets", "jupyter", "nbmake", "pytest"):
        assert any(p.startswith(needed + "==") for p in packages), needed
