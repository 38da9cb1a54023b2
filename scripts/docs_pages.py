"""The generated pages of the documentation site: the scenario keys and the command line.

`mkdocs build` runs this file through the mkdocs-gen-files plugin (see mkdocs.yml), so the pages
are written from the schema's `spec(...)` metadata and from the argparse parser at every build and
can never drift from the code; nothing it writes is committed. Run it by hand to print a page:

    python scripts/docs_pages.py scenario      # docs/reference/scenario.md as it would be built
    python scripts/docs_pages.py cli           # docs/reference/cli.md
"""

from __future__ import annotations

import argparse
import dataclasses
import inspect
import re
import sys
import typing

from twin.fields import describe
from twin.registry import CELLS, CONTROLLERS, PLANTS, REFERENCES
from twin.scenario import Scenario

# the words a unit in a key's doc is made of: "[m/s]", "[N m s/rad]", "[parcels/hour]", "[control steps]"
_UNIT_WORDS = {"m", "s", "ms", "mm", "kg", "rad", "deg", "N", "parcels", "hour", "steps", "control"}
_BRACKETS = re.compile(r"\[([^\[\]]+)\]")


def unit(doc: str) -> str:
    """The unit a key's doc names in brackets ("shape centre [m]" → "m"), or "" for none."""
    for match in _BRACKETS.finditer(doc):
        words = re.findall(r"[A-Za-z]+", match.group(1))
        if words and all(w in _UNIT_WORDS for w in words):
            return match.group(1)
        # "[position m, heading rad]": each part a name and then its unit
        parts = [part.split() for part in match.group(1).split(",")]
        if all(len(p) == 2 and p[1] in _UNIT_WORDS for p in parts):
            return ", ".join(p[1] for p in parts)
    return ""


def _cell(text: str) -> str:
    """Text safe inside a Markdown table cell."""
    text = text.replace("|", "\\|").replace("\n", " ").replace("<", "&lt;").replace(">", "&gt;")
    return text.replace("[", "\\[").replace("]", "\\]")  # "[lo, hi] [kg]" is no Markdown link


def _first_line(cls: type) -> str:
    return inspect.cleandoc(cls.__doc__ or "").split("\n\n")[0].replace("\n", " ")


def _rows(cls: type, prefix: str) -> list[str]:
    lines = ["| key | unit | allowed | default | meaning |", "|---|---|---|---|---|"]
    for name, default, allowed, doc in describe(cls, prefix):
        if ".reference." in name or name.endswith("].reference") or name.endswith(".reference"):
            continue  # a parcel's own path: the [reference] keys again
        shown = f"`{default}`" if default else "`[]`" if allowed.startswith("array") else ""
        lines.append(f"| `{name}` | {_cell(unit(doc)) or '—'} | {_cell(allowed)} | {shown} | {_cell(doc)} |")
    return lines


def _choices(title: str, registry) -> list[str]:
    lines = [f"| value of `{title}` | implemented by | what it is |", "|---|---|---|"]
    for entry in registry.values():
        lines.append(f"| `{entry.name}` | `{entry.target}` | {_cell(entry.doc)} |")
    return lines


def scenario_page() -> str:
    """docs/reference/scenario.md: every scenario key with its unit, range, default and meaning."""
    hints = typing.get_type_hints(Scenario)
    out = [
        "# Scenario keys",
        "",
        "<!-- generated at build time by scripts/docs_pages.py from the schema (twin/scenario/schema.py,",
        "     twin/control/tables.py, twin/flow/config.py); edit the `spec(...)` docs there, not this page -->",
        "",
        "Every key a scenario file may set, generated from the schema's own field metadata when the site is",
        "built. *Default* is the value an empty scenario file gets (the built-in scenarios set their own);",
        "*allowed* is the range the key is checked against when the scenario loads (a value outside it is",
        "refused with one line naming the key); *unit* is the unit the key is read in (— for a count, a",
        "name, a ratio or a dimensionless coefficient). Any key can be set from the command line with",
        "`--set section.key=value` (see [Scenarios](../scenarios.md)).",
        "",
        "## Top level",
        "",
        "| key | unit | allowed | default | meaning |",
        "|---|---|---|---|---|",
    ]
    sections = []
    for f in dataclasses.fields(Scenario):
        tp = hints[f.name]
        item = typing.get_args(tp)[0] if typing.get_origin(tp) is tuple else tp
        if dataclasses.is_dataclass(tp) or dataclasses.is_dataclass(item):
            sections.append((f.name, tp, item))
    out += [row for row in _rows(Scenario, "")[2:] if "." not in row.split("`")[1] and "[]" not in row]
    for name, tp, item in sections:
        if name == "controller":
            tables = typing.get_type_hints(tp)
            shared = [f for f in dataclasses.fields(tp) if not dataclasses.is_dataclass(tables[f.name])]
            out += ["", "## `[controller]`", "", _first_line(tp), ""]
            out += [
                "The keys of the selected kind's own table may also be given directly under `[controller]`",
                "(`controller.q` means `controller.<kind>.q`).",
                "",
            ]
            rows = _rows(tp, "controller.")
            keep = {f"controller.{f.name}" for f in shared}
            out += rows[:2] + [r for r in rows[2:] if r.split("`")[1] in keep]
            for entry in CONTROLLERS.values():
                if entry.table is None:
                    continue
                out += ["", f"### `[controller.{entry.name}]`", "", _first_line(entry.table), ""]
                out += _rows(entry.table, f"controller.{entry.name}.")
            out += ["", "Controller kinds (`controller.kind`):", "", *_choices("controller.kind", CONTROLLERS)]
            continue
        if item is not tp:  # an array of tables: [[parcels]]
            out += ["", f"## `[[{name}]]`", "", _first_line(item) + ".", ""]
            out += [
                "Several parcels, each a table with the keys below and its own `[parcels.reference]` (the keys",
                "of [`[reference]`](#reference)). A top-level `[parcel]` or `[reference]` beside them is refused.",
                "",
            ]
            out += _rows(item, f"{name}[].")
            continue
        out += ["", f"## `[{name}]`", "", _first_line(tp), ""]
        out += _rows(tp, f"{name}.")
        if name == "reference":
            out += ["", "Reference kinds (`reference.kind`):", "", *_choices("reference.kind", REFERENCES)]
        if name == "plant":
            out += ["", "Plants (`plant.kind`):", "", *_choices("plant.kind", PLANTS)]
        if name == "conveyor":
            out += ["", "Cell kinds (`conveyor.cell`):", "", *_choices("conveyor.cell", CELLS)]
    return "\n".join(out) + "\n"


def _subcommands(parser: argparse.ArgumentParser) -> list[tuple[str, str, argparse.ArgumentParser]]:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            helps = {a.dest: a.help or "" for a in action._choices_actions}
            return [(name, helps.get(name, ""), sub) for name, sub in action.choices.items()]
    return []


def _expand(parser: argparse.ArgumentParser, action: argparse.Action) -> str:
    if not action.help or action.help == argparse.SUPPRESS:
        return ""
    return parser._get_formatter()._expand_help(action)


def _option_rows(parser: argparse.ArgumentParser) -> list[str]:
    lines = ["| argument | value | default | what it does |", "|---|---|---|---|"]
    for action in parser._actions:
        if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
            continue
        names = ", ".join(f"`{s}`" for s in action.option_strings) or f"`{action.metavar or action.dest}`"
        if not action.option_strings:  # a positional argument
            value = {"?": "optional", "+": "one or more", "*": "any number"}.get(str(action.nargs), "required")
        elif action.choices:
            value = " \\| ".join(f"`{c}`" for c in action.choices)
        elif action.nargs == 0:
            value = "flag"
        else:
            metavar = action.metavar or (action.dest.upper() if action.option_strings else action.dest)
            value = f"`{metavar}`" + (" (optional)" if action.nargs == "?" and action.option_strings else "")
            if action.nargs in ("+", "*"):
                value += " …"
        help_text = _expand(parser, action)
        if action.default in (None, False, [], argparse.SUPPRESS) or action.nargs == 0 or "default" in help_text:
            default = ""  # none, or the help names it (`--workers`: "cores", not this machine's count)
        else:
            default = f"`{action.default}`"
        if action.required and action.option_strings:
            default = "required"
        if action.option_strings and "--set" in action.option_strings:
            help_text += " (see [Scenarios](../scenarios.md))"
        lines.append(f"| {names} | {value} | {default} | {_cell(help_text)} |")
    return lines


def cli_page() -> str:
    """docs/reference/cli.md: every subcommand and option of `twin`, with its help."""
    import twin.cli

    top = twin.cli.parser()
    out = [
        "# Command line",
        "",
        "<!-- generated at build time by scripts/docs_pages.py from the argparse parser (twin/cli/__init__.py) -->",
        "",
        "Every subcommand and option of `twin`, generated from its argparse parser when the site is built,",
        "so this page always says what `twin SUBCOMMAND --help` says. `python -m twin` takes the same",
        "command line. Exit codes and the handling of Ctrl-C are on",
        "[Getting started](../getting-started.md#exit-codes).",
        "",
        "```text",
        top.format_usage().strip(),
        "```",
        "",
        _cell(top.description or ""),
        "",
        "| subcommand | what it does |",
        "|---|---|",
    ]
    subs = _subcommands(top)
    out += [f"| [`twin {name}`](#twin-{name}) | {_cell(text)} |" for name, text, _ in subs]
    out += ["", "Options of `twin` itself:", "", *_option_rows(top)]
    for name, text, sub in subs:
        usage = " ".join(sub.format_usage().split())  # one line; argparse wraps long usages
        out += ["", f"## `twin {name}`", "", text[:1].upper() + text[1:] + ".", "", "```text", usage, "```", ""]
        out += _option_rows(sub)
    return "\n".join(out) + "\n"


PAGES = {"reference/scenario.md": scenario_page, "reference/cli.md": cli_page}


def write_pages() -> None:
    """Write every generated page into the site being built (mkdocs-gen-files)."""
    import mkdocs_gen_files

    for path, make in PAGES.items():
        with mkdocs_gen_files.open(path, "w") as fh:
            fh.write(make())
        mkdocs_gen_files.set_edit_path(path, "scripts/docs_pages.py")


if __name__ == "<run_path>":  # run by mkdocs-gen-files during a build
    write_pages()
elif __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] not in ("scenario", "cli"):
        sys.exit("usage: python scripts/docs_pages.py scenario|cli")
    print({"scenario": scenario_page, "cli": cli_page}[sys.argv[1]](), end="")
