#!/usr/bin/env bash
# Installs what is missing, builds into build/ and opens the demo scene.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/scripts/setup.sh"

isr_install_packages
isr_build

# Until the isr-viewer app exists: generate the demo scene once and describe it.
demo="${XDG_CACHE_HOME:-$HOME/.cache}/isr-viewer/demo"
if [ ! -f "$demo/scene.isr" ]; then
  "$ISR_BUILD/bin/isr" demo "$demo" --size small
fi
"$ISR_BUILD/bin/isr" info "$demo/scene.isr"
