"""Benchmark the controllers and the contact twin (same as `twin bench`).

python scripts/bench.py [--out bench.json]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from twin.bench import main

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=Path("bench.json"))
    main(parser.parse_args().out)
