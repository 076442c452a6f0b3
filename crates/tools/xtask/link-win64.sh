#!/usr/bin/env bash
# The linker `cargo xtask dist` uses for x86_64-pc-windows-gnu. PE has no version scripts,
# and rustc's export list (list.def) names every #[no_mangle] symbol, so the DLL would also
# export the model binding and fmi-sys' logger shim. Keep only the fmi2* or fmi3* functions, as the
# Linux version script does (crates/fmi/fmu-build/fmi-exports.map), then call the MinGW gcc.
set -euo pipefail
args=()
found=0
for a in "$@"; do
  if [[ "$a" == -Wl,*list.def ]]; then
    def="${a#-Wl,}"
    grep -E '^(EXPORTS|LIBRARY|[[:space:]]*"?fmi[23])' "$def" > "${def%.def}-fmi2.def"
    args+=("-Wl,${def%.def}-fmi2.def")
    found=1
  else
    args+=("$a")
  fi
done
if [[ $found == 0 && " $* " == *" -shared "* ]]; then
  echo "link-win64.sh: rustc passed no list.def; cannot restrict the DLL's exports" >&2
  exit 1
fi
# No link time in the PE header: packaging twice gives byte-identical DLLs.
exec "${MINGW_GCC:-x86_64-w64-mingw32-gcc}" -Wl,--no-insert-timestamp "${args[@]}"
