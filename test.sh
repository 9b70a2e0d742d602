#!/usr/bin/env bash
# Installs what is missing, builds into build/ (Release) and runs every test.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/scripts/setup.sh"

isr_install_packages
isr_build
cd "$ISR_BUILD"
isr_with_display ctest --output-on-failure -j2 "$@"
