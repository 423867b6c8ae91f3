#!/usr/bin/env bash
# Usage: check_install.sh CMAKE BUILD_DIR PREFIX GUI(ON|OFF)
# `cmake --install` into a fresh PREFIX puts the program in bin/, the documentation in
# share/doc/elaston-workbench and, with the window (GUI), the desktop entry and its icon in
# share/applications and share/icons/hicolor; the installed program runs (`elaston keys`, whose defaults
# and other presets' values come from the presets compiled into it).
set -euo pipefail
cmake="$1" build="$2" prefix="$3" gui="$4"
fail() {
  echo "FAIL: $*"
  exit 1
}
rm -rf "$prefix"
"$cmake" --install "$build" --prefix "$prefix" >"$prefix.log" 2>&1 || {
  cat "$prefix.log"
  fail "cmake --install failed"
}
need() { [ -s "$prefix/$1" ] || fail "not installed: $1"; }
need bin/elaston
[ -x "$prefix/bin/elaston" ] || fail "bin/elaston is not executable"
for doc in README.md pipeline.md engine.md state_h5.md network_vtkhdf.md; do
  need "share/doc/elaston-workbench/$doc"
done
case "$gui" in
  ON | on | 1 | TRUE | true)
    desktop=share/applications/elaston-workbench.desktop
    icon=share/icons/hicolor/scalable/apps/elaston-workbench.svg
    need "$desktop"
    need "$icon"
    grep -qx 'Type=Application' "$prefix/$desktop" || fail "$desktop: no Type=Application"
    grep -qx 'Exec=elaston gui' "$prefix/$desktop" || fail "$desktop: Exec is not the installed program"
    # The desktop finds the icon by its name: Icon= is the icon file's name without .svg.
    grep -qx "Icon=$(basename "$icon" .svg)" "$prefix/$desktop" || fail "$desktop: Icon= names another icon"
    grep -q '<svg' "$prefix/$icon" || fail "$icon is not an SVG"
    ;;
  *)
    [ ! -e "$prefix/share/applications" ] || fail "a desktop entry installed by a build with no window"
    ;;
esac
# The installed program must not find anything in the build tree: run it from elsewhere, with no RUNPATH
# into the build directory.
if readelf -d "$prefix/bin/elaston" | grep -E 'R(UN)?PATH' | grep -qF "$build"; then
  fail "bin/elaston still searches the build tree for libraries"
fi
out="$(cd / && env -u DISPLAY "$prefix/bin/elaston" keys)" || fail "the installed elaston keys exited $?"
grep -q 'material.kn' <<<"$out" || fail "the installed elaston keys lists no material.kn"
# quick's values come from the compiled-in quick.json.
grep -q 'quick: 6' <<<"$out" || fail "the installed elaston keys shows no quick preset values"
echo "OK: installed into $prefix"
find "$prefix" -type f | sed "s|^$prefix/|  |" | sort
