#!/usr/bin/env bash
# Usage: check_link_deps.sh ELASTON
# Passes when the program links no VTK, OpenGL or X11 library itself: none of its direct dependencies
# (DT_NEEDED) is libvtk*, libGL*, libOpenGL, libEGL, libX11*, libxcb* or libQt6OpenGL*, and nothing it
# loads (ldd) is VTK. Debian's Qt Gui and Qt Charts libraries link X11, GL and Qt OpenGL themselves; those
# are allowed only as dependencies of the Qt libraries the program names, never as its own.
set -euo pipefail
bin="$1"
[ -x "$bin" ] || { echo "no program at $bin"; exit 1; }
bad='^(libvtk|libGL|libOpenGL|libEGL|libX11|libxcb|libQt6OpenGL)'
status=0

needed="$(readelf -d "$bin" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')"
[ -n "$needed" ] || { echo "readelf found no NEEDED entries in $bin"; exit 1; }
echo "direct dependencies of $bin:"
echo "$needed" | sed 's/^/  /'
own="$(echo "$needed" | grep -E "$bad" || true)"
if [ -n "$own" ]; then
  echo "FAIL: the program itself links:"
  echo "$own" | sed 's/^/  /'
  status=1
fi

loaded="$(ldd "$bin")"
vtk="$(echo "$loaded" | awk '$1 ~ /^libvtk/ { print $1 }')"
if [ -n "$vtk" ]; then
  echo "FAIL: $(echo "$vtk" | wc -l) VTK libraries are loaded: $(echo "$vtk" | head -3 | tr '\n' ' ')..."
  status=1
fi

# What the Qt libraries the program names load themselves.
qt_closure=""
for lib in $(echo "$needed" | grep -E '^libQt6'); do
  path="$(echo "$loaded" | awk -v l="$lib" '$1 == l { print $3 }')"
  [ -n "$path" ] && qt_closure+="$(ldd "$path" | awk '{ print $1 }')"$'\n'
done
while read -r name _; do
  [[ "$name" =~ $bad ]] && [[ ! "$name" =~ ^libvtk ]] || continue
  if echo "$qt_closure" | grep -qxF "$name"; then
    echo "note: $name is loaded by Debian's Qt libraries, not linked by the program"
  else
    echo "FAIL: $name is loaded and no Qt library the program names brings it"
    status=1
  fi
done <<<"$(echo "$loaded" | awk '{ print $1 }')"
[ "$status" = 0 ] && echo "OK: no VTK, OpenGL or X11 linked by $bin"
exit "$status"
