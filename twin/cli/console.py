"""What the command line prints: escaped messages (never read as rich markup), tables, progress."""

from __future__ import annotations

import math
import os
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Protocol

from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn
from rich.text import Text

console = Console()
if not console.is_terminal and "COLUMNS" not in os.environ:  # piped to a file: wide tables stay readable
    console = Console(width=140)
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


def live_figures(rms_pos: float, rtf: float, failures: int) -> str:
    """The running figures of a run, as the progress shows them."""
    return f"RMS {1e3 * rms_pos:.1f} mm · RTF {rtf:.1f} · {failures} failed solve{'s' if failures != 1 else ''}"


class _Plain:
    """Progress without a terminal (CI logs, `| tee`): a line per stage and per tenth of the work."""

    def __init__(self, label: str) -> None:
        self.label, self.next, self.start, self.figures = label, 0.0, time.perf_counter(), ""

    def stage(self, what: str) -> None:
        print(f"{self.label}: {what}", file=sys.stderr)

    def note(self, text: str) -> None:
        """Figures shown with the next progress line."""
        self.figures = f", {text}"

    def live(self, *, rms_pos: float, rtf: float, failures: int) -> None:
        self.note(live_figures(rms_pos, rtf, failures))

    def __call__(self, done: int, total: int) -> None:
        elapsed = time.perf_counter() - self.start
        if total and elapsed >= PLAIN_AFTER and (done / total >= self.next or done == total):
            self.next = (math.floor(done / total / PLAIN_EVERY) + 1) * PLAIN_EVERY
            line = f"{self.label}: {done}/{total} ({100 * done / total:.0f} %, {elapsed:.1f} s{self.figures})"
            print(line, file=sys.stderr)


class _Bar:
    """Progress on a terminal: the stage in the label while starting, then a bar of steps and running figures."""

    def __init__(self, bar: Progress, label: str) -> None:
        self.bar, self.label, self.figures = bar, label, ""
        self.task = bar.add_task(escape(label), total=None)

    def stage(self, what: str) -> None:
        self.bar.update(self.task, description=escape(f"{self.label}: {what}"))

    def note(self, text: str) -> None:
        """Figures shown beside the label."""
        self.figures = f" · {text}"

    def live(self, *, rms_pos: float, rtf: float, failures: int) -> None:
        self.note(live_figures(rms_pos, rtf, failures))

    def __call__(self, done: int, total: int) -> None:
        self.bar.update(self.task, completed=done, total=total, description=escape(self.label + self.figures))


class ProgressLine(Protocol):
    """What `progress_bar` yields: a (done, total) callback that also shows the stage and running figures."""

    def __call__(self, done: int, total: int) -> None: ...

    def stage(self, what: str) -> None: ...

    def note(self, text: str) -> None: ...

    def live(self, *, rms_pos: float, rtf: float, failures: int) -> None: ...


class _Quiet:
    def stage(self, what: str) -> None:
        pass

    def note(self, text: str) -> None:
        pass

    def live(self, *, rms_pos: float, rtf: float, failures: int) -> None:
        pass

    def __call__(self, done: int, total: int) -> None:
        pass


@contextmanager
def progress_bar(label: str, *, quiet: bool = False) -> Iterator[ProgressLine]:
    """A progress callback (done, total) with `.stage(label)`: a bar on a terminal, plain lines elsewhere.

    Without a terminal, step lines are printed only for work that takes over a second.
    """
    if quiet:
        yield _Quiet()
        return
    if not err_console.is_terminal:
        yield _Plain(label)
        return
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn())
    with Progress(*columns, console=err_console, transient=True) as bar:
        yield _Bar(bar, label)
