"""Reading the text files a scenario names (scenarios, sweeps, CSV references), with one-line errors."""

from __future__ import annotations

from pathlib import Path

from twin.errors import ScenarioError

MAX_TEXT_BYTES = 512 * 2**20  # a file larger than this is refused before it is read


def read_text(path: Path, label: str) -> str:
    """The UTF-8 text of `path` (an Excel byte-order mark is dropped); `label` starts every message."""
    try:
        if path.exists() and not path.is_file() and not path.is_dir():
            raise ScenarioError(f"{label}: not a regular file")  # a FIFO would block the run for ever
        size = path.stat().st_size
        if size > MAX_TEXT_BYTES:
            raise ScenarioError(f"{label}: {size / 2**20:.0f} MiB; allowed: at most {MAX_TEXT_BYTES // 2**20} MiB")
        return path.read_bytes().decode("utf-8-sig")
    except FileNotFoundError:
        raise ScenarioError(f"{label}: file not found") from None
    except IsADirectoryError:
        raise ScenarioError(f"{label}: is a folder, not a file") from None
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{label}: not UTF-8 text (byte {exc.start})") from None
    except OSError as exc:
        raise ScenarioError(f"{label}: cannot be read ({exc.strerror})") from None
