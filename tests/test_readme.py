"""The README says what the tool does: its examples load, its commands exist, and every
``ens3`` command line it (or a page in docs/) shows parses with today's options.

Nothing here runs a command: each line is handed to the ``ens3`` argument parser only, so
a flag that was renamed or removed, a missing required option or a wrong sub-command
fails here instead of in a reader's shell.
"""

from __future__ import annotations

import argparse
import re
import shlex
import textwrap
from pathlib import Path

import pytest

from evo.cli import build_parser
from nets import loads_net

ROOT = Path(__file__).parents[1]
README = (ROOT / "README.md").read_text()
DOCS = sorted((ROOT / "docs").glob("*.md"))

MAIN_JOB = (
    "python3.11 -m venv .venv && .venv/bin/pip install -q -e . && "
    ".venv/bin/ens3 evolve configs/quickstart.yaml --out runs/quickstart --overwrite\n"
)
TEST_JOB = (
    "python3.11 -m venv .venv && .venv/bin/pip install -q -e '.[test]' && "
    ".venv/bin/python -m pytest -q\n"
)
SHELL_LANGUAGES = {"", "bash", "sh", "shell", "console"}
NOT_A_COMMAND = ("[", "|", "...", "…")
"""Marks of a usage pattern (placeholders, alternatives), not a command to parse."""
PENDING = {"docs/thesis_method.md"}
"""Linked pages another engineer is still writing."""


# ---- finding commands in Markdown ------------------------------------------------------
FENCED_BLOCK = re.compile(r"^```([\w-]*)\n(.*?)^```", re.M | re.S)
INDENTED_BLOCK = re.compile(r"^\n((?:(?: {4}|\t).*\n)+)", re.M)


def code_blocks(text: str) -> list[tuple[str, str]]:
    """(language, body) of every fenced code block, and ("", body) of every indented one."""
    indented = INDENTED_BLOCK.findall(FENCED_BLOCK.sub("", text))
    return FENCED_BLOCK.findall(text) + [("", textwrap.dedent(body)) for body in indented]


def prose(text: str) -> str:
    """The text without its code blocks (inline code stays)."""
    return INDENTED_BLOCK.sub("\n", FENCED_BLOCK.sub("", text))


def heading_lines(text: str) -> list[str]:
    return [line for line in prose(text).splitlines() if line.startswith("#")]


def block_commands(text: str) -> list[str]:
    """Every ``ens3`` command in shell code blocks: continuation lines joined, comments
    dropped, one command per ``&&`` / ``;`` segment."""
    found = []
    for language, body in code_blocks(text):
        if language not in SHELL_LANGUAGES:
            continue
        for line in re.sub(r"[ \t]*\\\n\s*", " ", body).splitlines():
            line = line.strip().removeprefix("$ ")
            if not line or line.startswith("#"):
                continue
            for segment in re.split(r"&&|;", line):
                segment = segment.strip()
                if re.match(r"(\S*/)?ens3\s", segment):
                    found.append(segment)
    return found


CODE_SPAN = re.compile(r"(?<!`)(`+)(?!`)(.+?)(?<!`)\1(?!`)", re.S)
"""An inline code span: a run of backticks, then text up to a run of the same length."""


def code_spans(text: str) -> list[str]:
    """Inline code spans of the text outside headings, whitespace collapsed; a span never
    crosses a blank line (paragraphs are blocks of their own)."""
    body = "\n".join(line for line in prose(text).splitlines() if not line.startswith("#"))
    return [
        " ".join(match.group(2).split())
        for paragraph in re.split(r"\n\s*\n", body)
        for match in CODE_SPAN.finditer(paragraph)
    ]


def inline_commands(text: str) -> list[str]:
    """Every inline code span (outside headings) that starts with ``ens3 ``."""
    return [span for span in code_spans(text) if re.match(r"(\S*/)?ens3 ", span)]


def documented_commands(text: str) -> list[str]:
    return [c for c in block_commands(text) + inline_commands(text) if not is_pattern(c)]


def is_pattern(command: str) -> bool:
    return any(mark in command for mark in NOT_A_COMMAND)


def expand_braces(word: str) -> list[str]:
    """Bash brace expansion of one word (``nets/{fore,hind}.yaml``), nested or not."""
    match = re.search(r"\{([^{}]*,[^{}]*)\}", word)
    if not match:
        return [word]
    head, tail = word[: match.start()], word[match.end() :]
    return [w for part in match.group(1).split(",") for w in expand_braces(head + part + tail)]


def argv_of(command: str) -> list[str]:
    """The arguments after ``ens3`` (``.venv/bin/ens3`` and the like count as ``ens3``)."""
    words = [w for word in shlex.split(command, comments=True) for w in expand_braces(word)]
    assert words[0].rsplit("/", 1)[-1] == "ens3", command
    return words[1:]


# ---- the parser ------------------------------------------------------------------------
PARSER = build_parser()


def subcommands(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    for action in parser._actions:  # noqa: SLF001 - argparse keeps sub-parsers nowhere else
        if isinstance(action, argparse._SubParsersAction):  # noqa: SLF001
            return dict(action.choices)
    return {}


def command_path(words: list[str]) -> tuple[list[str], argparse.ArgumentParser]:
    """The longest run of sub-command names at the start of ``words``, and its parser."""
    path, parser = [], PARSER
    for word in words:
        sub = subcommands(parser).get(word)
        if sub is None:
            break
        path.append(word)
        parser = sub
    return path, parser


def leaf_commands(parser: argparse.ArgumentParser = PARSER, path: tuple = ()) -> set[str]:
    """Every command a user can run, e.g. ``replay``, ``net show``, ``scenarios``."""
    subs = subcommands(parser)
    found = {" ".join(path)} if path and not _requires_subcommand(parser) else set()
    for name, sub in subs.items():
        found |= leaf_commands(sub, (*path, name))
    return found


def _requires_subcommand(parser: argparse.ArgumentParser) -> bool:
    return any(
        isinstance(a, argparse._SubParsersAction) and a.required  # noqa: SLF001
        for a in parser._actions  # noqa: SLF001
    )


def check_parses(command: str, capsys: pytest.CaptureFixture[str]) -> None:
    """Parse like ``ens3`` would; a bare command name (``ens3 analyse mechanism``, a name
    in a sentence) only has to exist."""
    argv = argv_of(command)
    path, _ = command_path(argv)
    assert path, f"{command!r}: no such command"
    if len(path) == len(argv):
        return
    try:
        PARSER.parse_args(argv)
    except SystemExit as stop:
        error = capsys.readouterr().err.strip().splitlines()
        if stop.code != 0:
            pytest.fail(f"{command!r} does not parse: {error[-1] if error else stop.code}")


# ---- the README's fixed parts ----------------------------------------------------------
def test_quick_start_has_the_main_job_then_the_tests():
    section = re.search(r"^## Quick start\s*$(.*?)(?=^## )", README, re.M | re.S).group(1)
    blocks = re.findall(r"```bash\n(.*?)```", section, re.S)
    assert blocks == [MAIN_JOB, TEST_JOB], "CI runs the second block verbatim; keep both"


def test_the_net_file_example_loads():
    example = next(body for language, body in code_blocks(README) if language == "yaml")
    net = loads_net(example, "README example")
    assert net.synapse(8, 8).weight == 1.4


def test_every_documented_command_exists():
    commands = subcommands(PARSER)
    documented = set(re.findall(r"^### `ens3 ([a-z]+)", README, re.M))
    assert documented, "no command sections found"
    assert documented <= set(commands), documented - set(commands)
    for group in ("net", "analyse"):
        for sub in re.findall(rf"^### `ens3 {group} ([a-z]+)", README, re.M):
            assert sub in subcommands(commands[group]), f"ens3 {group} {sub}"


def test_every_command_has_a_section():
    """Each runnable command (``replay``, ``net show``, ``analyse mechanism``, ...) is named
    by a heading's inline code span."""
    headed = set()
    for line in heading_lines(README):
        for span in re.findall(r"`ens3 ([^`]+)`", line):
            path, _ = command_path(span.split())
            headed.add(" ".join(path))
    missing = leaf_commands() - headed
    assert not missing, f"commands without a README section: {sorted(missing)}"


def test_every_flag_in_a_section_heading_exists():
    """A heading's usage pattern names only options its command has."""
    for line in heading_lines(README):
        for span in re.findall(r"`ens3 ([^`]+)`", line):
            path, parser = command_path(span.split())
            known = {flag for action in parser._actions for flag in action.option_strings}  # noqa: SLF001
            for flag in re.findall(r"(?<![\w-])--[a-z][a-z-]*", span):
                assert flag in known, f"ens3 {' '.join(path)}: no option {flag}"


# ---- every command line shown parses --------------------------------------------------
README_COMMANDS = documented_commands(README)


def test_the_readme_shows_commands():
    assert len(README_COMMANDS) >= 15
    assert "ens3 evolve configs/quickstart.yaml --out runs/quickstart --overwrite" in [
        c.removeprefix(".venv/bin/") for c in README_COMMANDS
    ]


@pytest.mark.parametrize("command", README_COMMANDS)
def test_readme_command_parses(command, capsys):
    check_parses(command, capsys)


DOC_COMMANDS = [(p.name, c) for p in DOCS for c in documented_commands(p.read_text())]


@pytest.mark.parametrize(("page", "command"), DOC_COMMANDS)
def test_docs_command_parses(page, command, capsys):
    check_parses(command, capsys)


def test_the_checker_catches_a_stale_flag(capsys):
    with pytest.raises(pytest.fail.Exception, match="does not parse"):
        check_parses("ens3 replay seed:stick-insect --world rail:hind --cycles 300", capsys)
    with pytest.raises(pytest.fail.Exception, match="does not parse"):
        check_parses("ens3 cot --grounds hard --repeats 2", capsys)  # --out is required
    check_parses(
        "ens3 assemble nets/{fore,middle,hind}.yaml seed:coupling-none --out x.yaml", capsys
    )


def test_patterns_and_names_are_told_from_commands():
    text = (
        "### `ens3 replay NET [--steps N]`\n"
        "Run `ens3 status` or `ens3 plot RUN_DIR... --out f.png`, not `ens3 --steps`.\n"
        "```bash\nens3 analyse scan seed:oscillator --vary param:cross --from 0.2 \\\n"
        "    --to 1 --neuron osc-8  # a comment\n```\n"
    )
    assert documented_commands(text) == [
        "ens3 analyse scan seed:oscillator --vary param:cross --from 0.2 "
        "--to 1 --neuron osc-8  # a comment",
        "ens3 status",
        "ens3 --steps",
    ]


# ---- links --------------------------------------------------------------------------
@pytest.mark.parametrize("page", [ROOT / "README.md", *DOCS], ids=lambda p: p.name)
def test_local_links_resolve(page):
    text = prose(page.read_text())
    for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
        if re.match(r"[a-z]+:", target):
            continue
        path = (page.parent / target).resolve()
        if path.relative_to(ROOT).as_posix() in PENDING:
            continue
        assert path.exists(), f"{page.name}: link to missing {target}"
