"""The documentation stays true: its examples run, its generated references cover the code, the README is short.

Every ```bash and ```python block of docs/*.md runs here, in a temporary folder (a bash block
with `bash -e`, a python block by this interpreter). The fence's info string says how (see
docs/development.md, "Examples that run"):

    ```bash / ```python                 run as written
    ``` { .bash set="KEY=VALUE ..." }   run with --set KEY=VALUE added to every twin run|compare|model|evaluate
    ``` { .bash .slow }                 run only with `-m slow`
    ``` { .bash .no-test title="why" }  never run; the title, shown on the page, says why
"""

from __future__ import annotations

import os
import re
import runpy
import shlex
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

import twin

ROOT = Path(__file__).parent.parent
DOCS = ROOT / "docs"
RUN_LANGUAGES = {"bash", "python"}
CLASSES = {"slow", "no-test"}
ATTRIBUTES = {"set", "title"}
_FENCE = re.compile(r"^```[ \t]*(?P<info>[^\n`]*)\n(?P<body>.*?)^```[ \t]*$", re.M | re.S)
_TWIN_SUBCOMMANDS_SET = ("run", "compare", "model", "evaluate")  # the subcommands that take --set


@dataclass(frozen=True)
class Block:
    page: str
    line: int
    language: str
    classes: frozenset[str]
    attributes: dict[str, str]
    body: str

    @property
    def id(self) -> str:
        return f"{self.page}:{self.line}"


def _parse_info(info: str) -> tuple[str, frozenset[str], dict[str, str]]:
    """("bash", {"slow"}, {"set": "..."}) of `bash` or `{ .bash .slow set="..." }`."""
    info = info.strip()
    if not info.startswith("{"):
        return info.split()[0] if info else "", frozenset(), {}
    attributes = dict(re.findall(r'([\w-]+)="([^"]*)"', info))
    classes = re.findall(r"(?<![\w\"-])\.([\w-]+)", re.sub(r'"[^"]*"', '""', info))
    return (classes[0] if classes else ""), frozenset(classes[1:]), attributes


def doc_blocks() -> list[Block]:
    """Every fenced block of docs/*.md (at any depth), in page order."""
    blocks = []
    for path in sorted(DOCS.rglob("*.md")):
        text = path.read_text()
        for match in _FENCE.finditer(text):
            language, classes, attributes = _parse_info(match.group("info"))
            line = text.count("\n", 0, match.start()) + 1
            blocks.append(Block(str(path.relative_to(DOCS)), line, language, classes, attributes, match.group("body")))
    return blocks


BLOCKS = doc_blocks()
RUNNABLE = [b for b in BLOCKS if b.language in RUN_LANGUAGES]


def _param(block: Block):
    marks = []
    if "slow" in block.classes:
        marks.append(pytest.mark.slow)
    if "no-test" in block.classes:
        marks.append(pytest.mark.skip(reason=f"{block.id} not run: {block.attributes.get('title', '')}"))
    return pytest.param(block, id=block.id, marks=marks)


def test_the_docs_have_examples_and_every_fence_is_understood():
    assert len(RUNNABLE) >= 20, "the docs lost their examples"
    for block in BLOCKS:
        assert block.language, f"{block.id}: a fence without a language"
        assert block.classes <= CLASSES, f"{block.id}: unknown marker {sorted(block.classes - CLASSES)}"
        assert set(block.attributes) <= ATTRIBUTES, f"{block.id}: unknown attribute {sorted(block.attributes)}"
        if "no-test" in block.classes:
            assert "not run" in block.attributes.get("title", ""), f"{block.id}: .no-test needs a title saying why"
        if block.classes or block.attributes.keys() - {"title"}:
            assert block.language in RUN_LANGUAGES, f"{block.id}: markers on a block that is never run"


def _twin_shim(bin_dir: Path, overrides: list[str]) -> None:
    """A `twin` first on PATH: this interpreter's twin, with --set overrides for the subcommands that take them."""
    real = f"{shlex.quote(sys.executable)} -m twin"
    extra = " ".join(f"--set {shlex.quote(o)}" for o in overrides)
    cases = "|".join(_TWIN_SUBCOMMANDS_SET)
    script = (
        f'#!/bin/sh\ncase "$1" in\n  {cases}) sub=$1; shift; exec {real} "$sub" "$@" {extra} ;;\nesac\n'
        f'exec {real} "$@"\n'
    )
    bin_dir.mkdir()
    (bin_dir / "twin").write_text(script)
    (bin_dir / "twin").chmod(0o755)


@pytest.mark.parametrize("block", [_param(b) for b in RUNNABLE if b.language == "bash"])
def test_bash_example(block: Block, tmp_path):
    _twin_shim(tmp_path / ".bin", block.attributes.get("set", "").split())
    env = {**os.environ, "PATH": f"{tmp_path / '.bin'}{os.pathsep}{os.environ['PATH']}", "MPLBACKEND": "Agg"}
    work = tmp_path / "work"
    work.mkdir()
    done = subprocess.run(
        ["bash", "-e", "-o", "pipefail", "-c", block.body],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
        stdin=subprocess.DEVNULL,
    )
    output = f"{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    assert done.returncode == 0, f"{block.id} failed (exit {done.returncode}):\n{output}"


@pytest.mark.parametrize("block", [_param(b) for b in RUNNABLE if b.language == "python"])
def test_python_example(block: Block, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    exec(compile(block.body, f"docs/{block.id}", "exec"), {"__name__": "__docs__"})


# --- the generated reference pages cover the code ---

_PAGES = runpy.run_path(str(ROOT / "scripts" / "docs_pages.py"), run_name="docs_pages")


def _keys(data: dict, prefix: str = "") -> set[str]:
    """The dotted keys of a scenario's to_dict(), arrays of tables as `name[]`."""
    keys = set()
    for name, value in data.items():
        key = f"{prefix}{name}"
        if isinstance(value, dict):
            keys |= _keys(value, f"{key}.")
        elif isinstance(value, (list, tuple)) and value and all(isinstance(v, dict) for v in value):
            for item in value:
                keys |= _keys(item, f"{key}[].")
        else:
            keys.add(key)
    return keys


@pytest.mark.parametrize("source", ["conveyor", "two_parcels", "singulate", "sort", "conveyor_hex"])
def test_the_scenario_reference_holds_every_key(source):
    page = _PAGES["scenario_page"]()
    rows = {line.split("`")[1]: line for line in page.splitlines() if line.startswith("| `")}
    for key in _keys(twin.load_scenario(source).to_dict()):
        key = re.sub(r"^parcels?(\[\])?\.reference\.", "reference.", key)  # a parcel's path: the [reference] keys
        key = key if key in rows else f"{key}[]"  # an empty array of tables ([[sensors.photo_eyes]] unset)
        assert key in rows, f"{source}: {key} is not in the scenario reference"
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", rows[key])[1:-1]]
        assert len(cells) == 5 and cells[2], f"{key}: a row without its range: {rows[key]}"


def test_the_scenario_reference_gives_units_ranges_and_defaults():
    rows = {line.split("`")[1]: line for line in _PAGES["scenario_page"]().splitlines() if line.startswith("| `")}
    assert rows["conveyor.pitch"].startswith("| `conveyor.pitch` | m | number with 0 &lt; value ≤ 10 | `0.1` |")
    assert rows["flow.rate"].startswith("| `flow.rate` | parcels/hour | number with 0 &lt; value ≤ 100000 | `2400.0` |")
    assert "| m, rad |" in rows["controller.tolerance"]
    assert "| N m s/rad |" in rows["conveyor.spin_kv"]
    assert "| `controller.lmpc.q` | — |" in rows["controller.lmpc.q"]


def test_the_cli_reference_holds_every_subcommand_and_option():
    import argparse

    import twin.cli

    page = _PAGES["cli_page"]()
    top = twin.cli.parser()
    sub = next(a for a in top._actions if isinstance(a, argparse._SubParsersAction))
    assert set(sub.choices) == {
        "run",
        "compare",
        "model",
        "view",
        "inspect",
        "plot",
        "sweep",
        "evaluate",
        "serve",
        "bench",
    }
    for name, parser in sub.choices.items():
        section = page.split(f"## `twin {name}`\n", 1)[1].split("\n## ", 1)[0]
        for action in parser._actions:
            if isinstance(action, argparse._HelpAction):
                continue
            for option in action.option_strings or [action.metavar or action.dest]:
                assert f"`{option}`" in section, f"twin {name}: {option} is not in the CLI reference"
            if action.help:
                assert _PAGES["_cell"](action.help.split("%(")[0][:30]) in section, f"twin {name}: {action.help}"


# --- the README is the front door ---


def test_the_readme_is_short_and_keeps_the_quick_start():
    readme = (ROOT / "README.md").read_text()
    assert len(readme.splitlines()) <= 200
    assert 'pip install -e ".[dev]" && twin run' in readme
    assert "\npython -m pytest" in readme
    assert "mkdocs build --strict" in readme
    for target in re.findall(r"\]\((docs/[^)#]+)", readme):
        assert (ROOT / target).exists(), f"README links to {target}, which is missing"


def test_the_readme_python_example_runs(tmp_path, monkeypatch):
    readme = (ROOT / "README.md").read_text()
    monkeypatch.chdir(tmp_path)
    for body in re.findall(r"^```python\n(.*?)^```", readme, re.M | re.S):
        exec(compile(body, "README.md", "exec"), {"__name__": "__docs__"})


def test_every_file_the_docs_name_exists():
    named = set()
    for path in [ROOT / "README.md", *DOCS.rglob("*.md")]:
        named |= set(re.findall(r"`((?:twin|tests|scripts|examples)/[\w/]+(?:\.\w+)?)`", path.read_text()))
    missing = sorted(name for name in named if not (ROOT / name).exists())
    assert len(named) > 20 and not missing, f"the docs name files that are gone: {missing}"
