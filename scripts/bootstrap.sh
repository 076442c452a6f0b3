# Sourced by the other scripts: make sure the tools exist, and the Python venv too.
# Installs what is missing (Debian packages need root; the venv comes from PyPI, pinned).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

die() { echo "error: $*" >&2; exit 1; }

command -v cargo >/dev/null || die "cargo is missing: install Rust (https://rustup.rs)"
command -v cc >/dev/null || command -v gcc >/dev/null || die "a C compiler (gcc) is missing"

# fmi-sys generates its bindings with bindgen, which needs libclang.
# (libclang-cpp, which some packages pull in, is not libclang: match libclang.so / libclang-N.so.)
if ! ls /usr/lib/llvm-*/lib/libclang.so* /usr/lib/llvm-*/lib/libclang-[0-9]*.so* \
        /usr/lib/x86_64-linux-gnu/libclang-[0-9]*.so* >/dev/null 2>&1; then
  echo "libclang not found: installing libclang-dev" >&2
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libclang-dev >/dev/null \
      || die "apt-get install libclang-dev failed"
  else
    die "libclang is missing: install libclang-dev (needs root)"
  fi
fi

# TORA_DEMO=1 (scripts/demo.sh): only what the demo needs; the test-only tools (valgrind,
# the win64 cross toolchain) are installed by the scripts that use them.
DEMO_ONLY="${TORA_DEMO:-0}"

# valgrind runs the leak check of the FMUs (tests/test_memory.py).
if [ "$DEMO_ONLY" != 1 ] && ! command -v valgrind >/dev/null; then
  echo "valgrind not found: installing it" >&2
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq valgrind >/dev/null \
      || die "apt-get install valgrind failed"
  else
    die "valgrind is missing: install it (needs root)"
  fi
fi

# apt_need <command> <package>...: install Debian packages when a command is missing.
apt_need() {
  local cmd="$1"; shift
  command -v "$cmd" >/dev/null && return 0
  echo "$cmd not found: installing $*" >&2
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@" >/dev/null; } \
      || die "apt-get install $* failed"
  else
    die "$cmd is missing: install the Debian packages $* (needs root)"
  fi
}

# rust_target <target>: add a Rust target the packager builds for.
rust_target() {
  rustup target list --installed 2>/dev/null | grep -qx "$1" && return 0
  command -v rustup >/dev/null || die "rustup is missing: the cross builds need 'rustup target add $1'"
  echo "adding the Rust target $1" >&2
  rustup target add "$1" >/dev/null || die "rustup target add $1 failed"
}

if [ "$DEMO_ONLY" != 1 ]; then
  # win64 binaries: the MinGW-w64 cross compiler and Rust's target for it.
  apt_need x86_64-w64-mingw32-gcc gcc-mingw-w64-x86-64-win32
  rust_target x86_64-pc-windows-gnu
  # aarch64-linux binaries (cargo-zigbuild links them); the tests run them under qemu-user
  # with a C importer cross-compiled against Debian's arm64 libc (tests/test_aarch64.py).
  rust_target aarch64-unknown-linux-gnu
  apt_need qemu-aarch64 qemu-user
  apt_need aarch64-linux-gnu-gcc gcc-aarch64-linux-gnu libc6-dev-arm64-cross
  # macOS binaries (rust-lld links them; tests/test_macos.py reads them with LLVM's tools,
  # llvm-lipo makes FMI 2.0's universal darwin64 file).
  rust_target x86_64-apple-darwin
  rust_target aarch64-apple-darwin
  apt_need llvm-nm llvm
  command -v llvm-lipo >/dev/null || ls /usr/bin/llvm-lipo-* >/dev/null 2>&1 || apt_need llvm-lipo-14 llvm-14
fi

PY="${PYTHON:-python3}"
command -v "$PY" >/dev/null || die "python3 is missing"
VENV="$ROOT/.venv"
# The demo installs only its own pins (python/requirements-demo.txt, a subset, without their
# build-time dependencies: --no-deps), unless the venv has everything already; the other
# scripts complete it from python/requirements.txt.
REQ=python/requirements.txt
PIP_FLAGS=()
if [ "$DEMO_ONLY" = 1 ] && ! cmp -s "$REQ" "$VENV/.requirements" 2>/dev/null; then
  REQ=python/requirements-demo.txt
  PIP_FLAGS=(--no-deps)
fi
if [ ! -x "$VENV/bin/python" ] || ! cmp -s "$REQ" "$VENV/.requirements"; then
  echo "setting up the Python venv in .venv (pinned: $REQ)" >&2
  "$PY" -m venv "$VENV" || die "cannot create a venv (Debian: apt-get install python3-venv)"
  "$VENV/bin/pip" install -q --disable-pip-version-check "${PIP_FLAGS[@]}" -r "$REQ" || die "pip install failed"
  cp "$REQ" "$VENV/.requirements"
fi
VPY="$VENV/bin/python"
# The package `tora` (python/pyproject.toml), editable: `.venv/bin/python -m tora.sweep` and
# the console scripts (.venv/bin/tora-loop, ...) import this checkout's python/ from anywhere,
# Dask workers started from this venv too. Its dependencies are the pins above.
if ! "$VPY" -c 'import importlib.metadata as m, sys; sys.exit(m.version("tora") != "0.1.0")' 2>/dev/null \
    || [ "$("$VPY" -c 'import tora, os; print(os.path.dirname(os.path.dirname(os.path.abspath(tora.__file__))))')" != "$ROOT/python" ]; then
  SITE="$("$VPY" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
  rm -f "$SITE/tora.pth"
  "$VENV/bin/pip" install -q --disable-pip-version-check --no-deps --no-build-isolation -e "$ROOT/python" \
    || die "pip install -e python failed"
fi
# cargo-zigbuild (the linux64 build for glibc 2.17) and its zig come from the venv.
export PATH="$VENV/bin:$PATH"
