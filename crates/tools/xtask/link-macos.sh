#!/usr/bin/env bash
# The linker of the macOS FMU binaries: rust-lld in its ld64 flavour (rustc passes ld64
# arguments, -Clinker-flavor=ld64.lld), so that the export list is honoured (zig's Mach-O
# linker ignores it). As link-win64.sh does for the DLLs, only the FMI functions stay
# exported; only libSystem is linked (libc and libm are part of it; libiconv, which the libc
# crate asks for and no FMU code calls, a Mac need not have); the install name is @rpath/<file>; local symbols are stripped here,
# before lld writes the arm64 slice's ad-hoc code signature (stripping after would break it).
# Environment: RUST_LLD (rust-lld), MACOS_TBD_DIR (a directory holding libSystem.tbd).
set -euo pipefail
args=()
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    -exported_symbols_list)
      grep -E '^_fmi[23]' "$2" > "$2.fmi" || true
      args+=("$1" "$2.fmi"); shift 2 ;;
    # libc, libm (and libiconv, which nothing calls) are libSystem on macOS.
    -liconv|-lc|-lm) shift ;;
    -flavor) shift 2 ;;
    -o) out="$2"; args+=("$1" "$2"); shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
exec "$RUST_LLD" -flavor darwin "${args[@]}" -L "$MACOS_TBD_DIR" -dead_strip_dylibs -x -S \
  -install_name "@rpath/$(name="$(basename "$out" .dylib)"; echo "${name#lib}").dylib"
