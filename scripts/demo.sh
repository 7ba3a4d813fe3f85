#!/usr/bin/env bash
# Quick start, command 1: set up, build, and run the default scenario.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/setup.sh"
"$BUILD_DIR/shipmotion" demo "$@"
