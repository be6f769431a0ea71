# Shared helpers for scripts/run.sh and scripts/test.sh: each installs only what is missing.

# Each step with the clock, so a slow run's log says where the minutes went.
step() { printf '\n==> %s  [%s]\n' "$*" "$(date +%T)"; }

ensure_rust_components() {
  local missing=()
  cargo fmt --version >/dev/null 2>&1 || missing+=(rustfmt)
  cargo clippy --version >/dev/null 2>&1 || missing+=(clippy)
  if [ ${#missing[@]} -gt 0 ]; then
    step "rustup component add ${missing[*]}"
    rustup component add "${missing[@]}"
  fi
}

# Installs the Debian packages that are not installed yet (apt-get update only when needed).
ensure_apt_packages() {
  local missing=()
  local package
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  step "apt-get install ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# The version of a package as Cargo.lock pins it.
locked_version() {
  awk -v name="$1" '$0 == "name = \"" name "\"" { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock
}

# binaryen's wasm-opt from the npm registry (Debian's binaryen 108 corrupts wasm-bindgen's
# externref table), in target/tools; prints the path to the wasm-opt it installed.
BINARYEN_VERSION=132.0.0
ensure_wasm_opt() {
  local prefix=target/tools
  local wasm_opt="$prefix/node_modules/.bin/wasm-opt"
  if [ ! -x "$wasm_opt" ] || ! "$wasm_opt" --version 2>/dev/null | grep -q "version ${BINARYEN_VERSION%%.*}"; then
    command -v npm >/dev/null 2>&1 || ensure_apt_packages nodejs npm
    step "npm install binaryen@$BINARYEN_VERSION" >&2
    mkdir -p "$prefix"
    npm install --prefix "$prefix" --no-save --no-audit --no-fund "binaryen@$BINARYEN_VERSION" >&2
  fi
  echo "$wasm_opt"
}

# The wasm32 target, wasm-bindgen-cli at the version in Cargo.lock, and binaryen's wasm-opt.
ensure_wasm_toolchain() {
  if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    step "rustup target add wasm32-unknown-unknown"
    rustup target add wasm32-unknown-unknown
  fi
  local version
  version=$(locked_version wasm-bindgen)
  # One on the PATH at that version serves; else the project's own in target/tools.
  WASM_BINDGEN=wasm-bindgen
  if [ "$("$WASM_BINDGEN" --version 2>/dev/null)" != "wasm-bindgen $version" ]; then
    WASM_BINDGEN=target/tools/bin/wasm-bindgen
  fi
  if [ "$("$WASM_BINDGEN" --version 2>/dev/null)" != "wasm-bindgen $version" ]; then
    step "cargo install wasm-bindgen-cli --version $version --no-default-features --debug"
    # Without its default TLS feature: only its test runner downloads anything, and the TLS
    # stack (aws-lc-sys, a C build) was a minute of a cold run. Unoptimised and without debug
    # info: it builds in 1.5 min instead of 4 (measured side by side here), and then takes 4 s
    # on the app's wasm instead of 0.6 s, the same bytes. The registry mirror can lag the
    # lockfile of wasm-bindgen-cli itself: retry unlocked.
    local install=(cargo install wasm-bindgen-cli --version "$version" --no-default-features
      --debug --root target/tools)
    CARGO_PROFILE_DEV_DEBUG=0 "${install[@]}" --locked || CARGO_PROFILE_DEV_DEBUG=0 "${install[@]}"
  fi
  export WASM_BINDGEN
}

