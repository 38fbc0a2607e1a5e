#!/usr/bin/env bash
# The install and package checks of tests/install/CMakeLists.txt:
#   install_check.sh stage|staged|desktop|man|deb BUILD_DIR WORK_DIR CMAKE [CPACK]
# stage: `cmake --install BUILD_DIR --prefix /usr` into WORK_DIR/stage (DESTDIR);
# staged, desktop, man check that staging root; deb builds the package into
# WORK_DIR/deb. Exit 77 (ctest's SKIP_RETURN_CODE) when a tool is missing.
set -euo pipefail
mode=$1 build=$2 work=$3 cmake=$4 cpack=${5:-}
stage=$work/stage
prefix=$stage/usr
gui=false  # the desktop entry and the icons come with the GUI
if grep -q "^RGBD_BUILD_GUI:BOOL=ON" "$build/CMakeCache.txt" 2>/dev/null; then gui=true; fi

fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIPPED: $*"; exit 77; }
need_file() { [ -f "$1" ] || fail "missing ${1#"$stage"}"; }
# The binary as a user without a display runs it: help must not start Qt.
headless() { env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$@"; }

case $mode in
stage)
  rm -rf "$stage"
  DESTDIR=$stage "$cmake" --install "$build" --prefix /usr >"$work/install.log" \
    || { cat "$work/install.log"; fail "cmake --install"; }
  echo "staged $(find "$stage" -type f | wc -l) files in $stage"
  ;;

staged)
  headless "$prefix/bin/rgbdtrack" --help >"$work/help.txt" || fail "staged rgbdtrack --help"
  grep -q "^Subcommands:" "$work/help.txt" || fail "rgbdtrack --help lists no subcommands"
  headless "$prefix/bin/rgbdtrack" track --help | grep -q -- "--tracker" \
    || fail "staged rgbdtrack track --help"
  # Only the program is installed in bin/: no test binaries, no benchmarks.
  bins=$(cd "$prefix/bin" && ls)
  [ "$bins" = "rgbdtrack" ] || fail "bin/ holds more than rgbdtrack: $bins"
  need_file "$prefix/share/man/man1/rgbdtrack.1.gz"
  subcommands=$(sed -n '/^Subcommands:/,$ s/^  \([a-z]*\) .*/\1/p' "$work/help.txt")
  for sub in $subcommands; do need_file "$prefix/share/man/man1/rgbdtrack-$sub.1.gz"; done
  need_file "$prefix/share/doc/rgbdtrack/README.md"
  need_file "$prefix/share/doc/rgbdtrack/docs/guide.md"
  # The README's links to the guide and its pictures work where it is installed.
  while read -r link; do
    link=${link#](}
    need_file "$prefix/share/doc/rgbdtrack/${link%)}"
  done < <(grep -o '](docs/[^)#]*)' "$prefix/share/doc/rgbdtrack/README.md" | sort -u)
  # And the guide's pictures, beside it.
  while read -r link; do
    link=${link#](}
    need_file "$prefix/share/doc/rgbdtrack/docs/${link%)}"
  done < <(grep -o '](\([A-Za-z0-9_-]*\.\(jpg\|png\)\))' "$prefix/share/doc/rgbdtrack/docs/guide.md" | sort -u)
  completion=$prefix/share/bash-completion/completions/rgbdtrack
  need_file "$completion"
  if $gui; then
    need_file "$prefix/share/applications/rgbdtrack.desktop"
    need_file "$prefix/share/icons/hicolor/scalable/apps/rgbdtrack.svg"
    for size in 16 32 48 64 128 256; do
      png=$prefix/share/icons/hicolor/${size}x$size/apps/rgbdtrack.png
      need_file "$png"
      # The PNG's IHDR width and height (bytes 16-23), big-endian.
      dims=$(od -An -tu1 -j16 -N8 "$png" | awk '{print $3*256+$4 "x" $7*256+$8}')
      [ "$dims" = "${size}x$size" ] || fail "${png#"$stage"} is $dims, not ${size}x$size"
    done
  fi
  # The completion offers a subcommand's options and an option's choices.
  complete_words() {
    bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _rgbdtrack
             echo "${COMPREPLY[*]}"' _ "$completion" "$@"
  }
  [ "$(complete_words rgbdtrack tr)" = "track" ] || fail "completion of 'rgbdtrack tr'"
  got=$(complete_words rgbdtrack track --tr)
  [ "$got" = "--tracker --trace" ] || fail "completion of 'rgbdtrack track --tr': '$got'"
  got=$(complete_words rgbdtrack track --track)
  [ "$got" = "--tracker" ] || fail "completion of 'rgbdtrack track --track': '$got'"
  got=$(complete_words rgbdtrack annotate --view "")
  [ "$got" = "color depth blend side" ] || fail "completion of 'annotate --view': '$got'"
  echo "staged binary runs; $(find "$stage" -type f | wc -l) files in place"
  ;;

desktop)
  command -v desktop-file-validate >/dev/null \
    || skip "desktop-file-validate not found (Debian package desktop-file-utils)"
  desktop=$prefix/share/applications/rgbdtrack.desktop
  [ -f "$desktop" ] || skip "no desktop entry installed (RGBD_BUILD_GUI=OFF)"
  out=$(desktop-file-validate "$desktop" 2>&1) || { echo "$out"; fail "desktop-file-validate"; }
  # Hints are advice; errors and warnings fail.
  if grep -E ": (error|warning):" <<<"$out"; then fail "desktop-file-validate"; fi
  [ -n "$out" ] && echo "$out"
  icon=$(sed -n 's/^Icon=//p' "$desktop")
  need_file "$prefix/share/icons/hicolor/scalable/apps/$icon.svg"
  exec_name=$(sed -n 's/^Exec=\([^ ]*\).*/\1/p' "$desktop")
  need_file "$prefix/bin/$exec_name"
  echo "desktop-file-validate passes on ${desktop#"$stage"}"
  ;;

man)
  command -v man >/dev/null || skip "man not found (Debian package man-db)"
  command -v groff >/dev/null || skip "groff not found (Debian package groff-base)"
  page=$prefix/share/man/man1/rgbdtrack-track.1.gz
  need_file "$page"
  # `man -l` renders the file; `man rgbdtrack-track` finds it on the MANPATH.
  MANWIDTH=80 man -l "$page" >"$work/track.txt" 2>"$work/man.err" || fail "man -l"
  MANPATH=$prefix/share/man MANWIDTH=80 man rgbdtrack-track >"$work/track_by_name.txt" \
    2>>"$work/man.err" || fail "man rgbdtrack-track (MANPATH=${prefix#"$stage"}/share/man)"
  cmp -s "$work/track.txt" "$work/track_by_name.txt" \
    || fail "man rgbdtrack-track differs from man -l"
  if [ -s "$work/man.err" ]; then cat "$work/man.err"; fail "troff warnings"; fi
  grep -q "^NAME" "$work/track.txt" || fail "no NAME section"
  grep -q "rgbdtrack-track - Run trackers" "$work/track.txt" || fail "NAME line"
  # Every option of `track --help` is on the page, as typed.
  options=$(headless "$prefix/bin/rgbdtrack" track --help | grep -o -- ' --[a-z0-9-]*' | sort -u)
  [ -n "$options" ] || fail "track --help shows no options"
  for option in $options; do
    grep -Eq -- "^ *$option( |$)" "$work/track.txt" || fail "$option is not on the page"
  done
  echo "man renders rgbdtrack-track.1 with its $(wc -w <<<"$options") options"
  ;;

deb)
  [ -n "$cpack" ] || skip "cpack not found"
  command -v dpkg-deb >/dev/null || skip "dpkg-deb not found (Debian package dpkg)"
  command -v dpkg-shlibdeps >/dev/null || skip "dpkg-shlibdeps not found (Debian package dpkg-dev)"
  rm -rf "$work/deb"
  start=$(date +%s)
  "$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$work/deb" >"$work/cpack.log" 2>&1 \
    || { cat "$work/cpack.log"; fail "cpack -G DEB"; }
  debs=("$work"/deb/rgbdtrack_*.deb)
  if [ ${#debs[@]} -ne 1 ] || [ ! -f "${debs[0]}" ]; then fail "cpack made no rgbdtrack_*.deb"; fi
  deb=${debs[0]}
  dpkg-deb -c "$deb" >"$work/deb_files.txt"
  files=(./usr/bin/rgbdtrack ./usr/share/man/man1/rgbdtrack-track.1.gz
         ./usr/share/bash-completion/completions/rgbdtrack ./usr/share/doc/rgbdtrack/docs/guide.md)
  if $gui; then files+=(./usr/share/applications/rgbdtrack.desktop); fi
  for file in "${files[@]}"; do
    grep -q " $file\$" "$work/deb_files.txt" || fail "the package lacks $file"
  done
  depends=$(dpkg-deb -f "$deb" Depends)
  for lib in libc6 libstdc++6 libopencv-core libspdlog; do
    grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib: $depends"
  done
  if $gui; then
    grep -q "libqt5widgets5" <<<"$depends" || fail "Depends lacks libqt5widgets5: $depends"
  fi
  [ "$(dpkg-deb -f "$deb" Package)" = rgbdtrack ] || fail "Package is not rgbdtrack"
  echo "$(basename "$deb"): $(du -k "$deb" | cut -f1) KB, $(( $(date +%s) - start )) s"
  echo "Depends: $depends"
  ;;

*) fail "unknown mode $mode" ;;
esac
