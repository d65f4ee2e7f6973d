"""The README says what the tool does: its examples load and its commands exist."""

from __future__ import annotations

import re
from pathlib import Path

from evo.cli import build_parser
from nets import loads_net

README = (Path(__file__).parents[1] / "README.md").read_text()


def test_quick_start_has_the_main_job_then_the_tests():
    section = re.search(r"^## Quick start\s*$(.*?)(?=^## )", README, re.M | re.S).group(1)
    blocks = re.findall(r"```bash\n(.*?)```", section, re.S)
    assert len(blocks) == 2
    assert "ens3 evolve configs/quickstart.yaml" in blocks[0]
    assert "pytest" in blocks[1]


def test_the_net_file_example_loads():
    example = re.findall(r"```yaml\n(.*?)```", README, re.S)[0]
    net = loads_net(example, "README example")
    assert net.synapse(8, 8).weight == 1.4


def test_every_documented_command_exists():
    parser = build_parser()
    commands = parser._subparsers._group_actions[0].choices  # noqa: SLF001 - argparse internals
    documented = set(re.findall(r"^### `ens3 ([a-z]+)", README, re.M))
    assert documented, "no command sections found"
    assert documented <= set(commands), documented - set(commands)
    net_commands = commands["net"]._subparsers._group_actions[0].choices  # noqa: SLF001
    for sub in re.findall(r"^### `ens3 net ([a-z]+)", README, re.M):
        assert sub in net_commands
