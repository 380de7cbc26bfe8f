#!/usr/bin/env bash
# The main job: installs what is missing, builds, and renders the built-in
# demo scene to phongrast-demo.png (arguments are passed to `phongrast`).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh" --target phongrast_cli
"$root/build/phongrast" "$@"
