#!/usr/bin/env bash
# The README's test command: installs what is missing, then runs every check
# (fmt, clippy, unit, property and CLI tests).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh

ensure_rust_components

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy -D warnings"
cargo clippy --all-targets --locked -- -D warnings

step "cargo test"
cargo test --locked

step "all checks passed"
