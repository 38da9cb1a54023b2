#!/usr/bin/env bash
# docs_screenshot.sh RRD PNG [WIDTHxHEIGHT]: a screenshot of the real Rerun viewer showing RRD, for the docs.
#
# Needs Debian's xvfb, xauth, xdotool and mesa-vulkan-drivers (the viewer renders on the CPU there).
# The virtual screen is larger than the window (the viewer draws at twice its size in points), and
# the pointer is parked outside it so that no hover tooltip lands in the picture. The shot is then
# halved to 1200 px wide and reduced to 256 colours to keep the file small:
#
#   twin run --out /tmp/r && scripts/docs_screenshot.sh /tmp/r/run.rrd docs/images/recording.png
#   twin run singulate --plant kinematic --out /tmp/f && scripts/docs_screenshot.sh /tmp/f/run.rrd docs/images/recording-flow.png
set -euo pipefail
rrd=$1 png=$2 size=${3:-1400x880}
raw=$(mktemp --suffix=.png)
Xvfb :77 -screen 0 3000x1900x24 > /dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2> /dev/null || true; rm -f "$raw"' EXIT
sleep 1
DISPLAY=:77 xdotool mousemove 2990 1890
DISPLAY=:77 rerun "$rrd" --screenshot-to "$raw" --window-size "$size" > /dev/null 2>&1
python - "$raw" "$png" <<'PY'
import sys
from PIL import Image

im = Image.open(sys.argv[1]).convert("RGB")
im = im.resize((1200, round(im.height * 1200 / im.width)), Image.LANCZOS)
im.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(sys.argv[2], optimize=True)
PY
echo "wrote $png"
