#!/usr/bin/env bash
# The README's test command: installs what is missing, then runs every check
# (fmt, clippy, unit, property, CLI and snapshot tests).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh

ensure_rust_components
# Headless rendering without a GPU: Mesa's software Vulkan (lavapipe).
ensure_apt_packages mesa-vulkan-drivers libvulkan1

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy -D warnings"
cargo clippy --all-targets --locked -- -D warnings

step "cargo test"
cargo test --locked

step "all checks passed"
