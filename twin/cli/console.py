"""What the command line prints: escaped messages (never read as rich markup), tables, progress."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn
from rich.text import Text

console = Console()
err_console = Console(stderr=True)
PLAIN_EVERY = 0.1  # without a terminal, one progress line per tenth of the work…
PLAIN_AFTER = 1.0  # …once it has taken this long [s] (a short task prints none)


def say(kind: str, message: str, *, style: str = "") -> None:
    """One line on stderr: `kind: message`, the message printed literally (brackets and all)."""
    line = Text(f"{kind}:", style=style)
    line.append(f" {message}")
    err_console.print(line, soft_wrap=True, highlight=False)


def error(message: str) -> None:
    say("error", message, style="red")


def warn(message: str) -> None:
    say("warning", message, style="yellow")


def info(message: str) -> None:
    """A plain line on stdout, printed literally."""
    console.print(Text(message), soft_wrap=True, highlight=False)


@contextmanager
def progress_bar(label: str, *, quiet: bool = False) -> Iterator[Callable[[int, int], None]]:
    """A callback (done, total) drawing a bar on a terminal, or a plain line every tenth of the run elsewhere."""
    if quiet:
        yield lambda done, total: None
        return
    if not err_console.is_terminal:
        state = {"next": 0.0, "start": time.perf_counter()}

        def plain(done: int, total: int) -> None:
            elapsed = time.perf_counter() - state["start"]
            if total and elapsed >= PLAIN_AFTER and (done / total >= state["next"] or done == total):
                state["next"] = done / total + PLAIN_EVERY
                print(f"{label}: {done}/{total} ({100 * done / total:.0f} %, {elapsed:.1f} s)", file=sys.stderr)

        yield plain
        return
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn())
    with Progress(*columns, console=err_console, transient=True) as bar:
        task = bar.add_task(escape(label), total=None)
        yield lambda done, total: bar.update(task, completed=done, total=total)
