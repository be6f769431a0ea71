# Shared helpers for scripts/run.sh and scripts/test.sh: each installs only what is missing.

step() { printf '\n==> %s\n' "$*"; }

ensure_rust_components() {
  local missing=()
  cargo fmt --version >/dev/null 2>&1 || missing+=(rustfmt)
  cargo clippy --version >/dev/null 2>&1 || missing+=(clippy)
  if [ ${#missing[@]} -gt 0 ]; then
    step "rustup component add ${missing[*]}"
    rustup component add "${missing[@]}"
  fi
}
