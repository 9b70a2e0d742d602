#!/usr/bin/env bash
# Installs what is missing, builds into build/ and opens isr-viewer on the built-in demo scene
# (generated on first use into ~/.cache/isr-viewer/demo). Arguments go to isr-viewer, e.g.
# ./run.sh my/scene.isr --variant clipped --ssao
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/scripts/setup.sh"

isr_install_packages
isr_build

if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec "$ISR_BUILD/bin/isr-viewer" "$@"
fi
# No display to open a window on: render the same view offscreen (under Xvfb) into a PNG.
shot="$ISR_BUILD/isr-viewer-demo.png"
echo "==> no display: rendering the view into $shot instead of opening a window"
isr_with_display "$ISR_BUILD/bin/isr-viewer" "$@" --variant clipped --step -1 --ssao --screenshot "$shot"
echo "==> wrote $shot (run ./run.sh from a desktop session to open the window)"
