#!/usr/bin/env bash
# The long kiosk soak: HOURS (a decimal number) of `?kiosk=1` in headless Chromium, checking
# that memory stays flat and nothing fails (tests/e2e_kiosk.rs; the README's test command runs
# a few minutes of it). Figures in target/e2e/soak_figures.json.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh

hours=${1:-}
seconds=$(awk -v h="$hours" 'BEGIN { if (h !~ /^[0-9]*\.?[0-9]+$/ || h + 0 <= 0) exit 1; printf "%d", h * 3600 }') || {
  echo "usage: scripts/soak.sh HOURS   (a positive number, e.g. 8 or 0.5)" >&2
  exit 2
}
ensure_apt_packages mesa-vulkan-drivers libvulkan1 chromium chromium-driver
./web/build.sh
step "kiosk soak for $hours h ($seconds s)"
SOAK_SECONDS=$seconds cargo test --locked --test e2e_kiosk -- --nocapture
