#!/usr/bin/env bash
# The browser benchmark: the app's frame rate (presentation playback and a drag) and first frame
# against a bare eframe app, in headless Chromium on WebGL2 (tests/e2e_yardstick.rs). Builds both
# sites first. Figures in target/e2e/yardstick_figures.json and first_frame_figures.json.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh

ensure_apt_packages mesa-vulkan-drivers libvulkan1 chromium chromium-driver
./web/build.sh
./scripts/build-minimal.sh
step "the app against a bare eframe app"
cargo test --locked --test e2e_yardstick -- --ignored --nocapture
