import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")
os.environ.setdefault("TSC_KIT_FAST", "1")
ROOT = Path(__file__).resolve().parent.parent
SITE_COMMAND = re.compile(r"^python -m sphinx .* docs build/site$", re.MULTILINE)  # the site's one command


@pytest.fixture(scope="module")
def rollouts():
    """Two short heterogeneous rollouts on the same demand, recorded once for the module."""
    import tsc_kit

    env = tsc_kit.make_env(seed=5, traffic="heterogeneous", episode_s=200)
    recorded = {}
    for name, policy in {"flicker": lambda s: 1 - s.green, "hold": lambda s: s.green}.items():
        tsc_kit.run_episode(env, policy)
        recorded[name] = env.snapshots
    env.close()
    return recorded


@pytest.fixture(scope="session")
def site(tmp_path_factory) -> Path:
    """The site, built with the documented command into a temporary folder (warnings are errors)."""
    command = SITE_COMMAND.search((ROOT / "docs" / "install.md").read_text()).group(0)
    out = tmp_path_factory.mktemp("site")
    committed = {path: path.read_bytes() for path in (ROOT / "notebooks").rglob("*.ipynb")}
    argv = [sys.executable if a == "python" else a for a in shlex.split(command)]
    argv[-1] = str(out)
    done = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, f"the site's build failed:\n{done.stderr[-6000:]}"
    changed = [p.name for p, data in committed.items() if p.read_bytes() != data]
    assert not changed, f"the build wrote into the committed notebooks: {changed}"
    return out
