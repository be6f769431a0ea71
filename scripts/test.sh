#!/usr/bin/env bash
# The README's test command: installs what is missing, then runs every check: fmt, clippy
# (native and wasm32), unit, property, CLI, snapshot (lavapipe), UI (egui_kittest) and
# end-to-end tests in headless Chromium on WebGPU and WebGL2 (and the offline file in Firefox ESR).
# The browser benchmark against a bare eframe app is scripts/yardstick.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh

ensure_rust_components
# Headless rendering without a GPU (Mesa's lavapipe), and the browsers for the end-to-end test:
# Firefox draws WebGL only with a display, hence Xvfb.
ensure_apt_packages mesa-vulkan-drivers libvulkan1 chromium chromium-driver firefox-esr xvfb
ensure_wasm_toolchain

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy -D warnings (native)"
cargo clippy --workspace --all-targets --locked -- -D warnings

step "cargo clippy -D warnings (wasm32)"
cargo clippy --workspace --locked --target wasm32-unknown-unknown --lib --bins -- -D warnings

# One build at a time: built beside clippy and the test build (the wasm profile has its own
# build directories, so neither cargo waits on the other), the site took two minutes longer
# here than in turn. Every step keeps both cores busy.
step "web/build.sh (the site the end-to-end test serves)"
./web/build.sh

step "cargo test"
cargo test --workspace --locked

step "all checks passed"
