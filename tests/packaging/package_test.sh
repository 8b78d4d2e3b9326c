#!/bin/sh
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# The Debian package (ctest: package_test, label package; docs/install.md): `cpack -G DEB` from
# BUILD into a temporary folder, then the package's control fields and file list, no path that
# Debian's own pinball package (Emilia Pinball) has, the man page (every command in it), the
# desktop entry and metainfo, and the packaged binary run from the unpacked tree, where it finds
# its tables and shipped agents. With --lintian, lintian too (no errors) and appstreamcli on the
# unpacked tree; .ci/run passes it.
#   tests/packaging/package_test.sh BUILD [--lintian] [--keep DIR]
# Exit 77 (ctest: skipped) when BUILD is not the Debian layout (-DPINBALL_DEBIAN_LAYOUT=ON) or
# cpack, dpkg-deb or dpkg-shlibdeps is missing.
set -eu
build=$(cd "$1" && pwd)
shift
lintian=0
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --lintian) lintian=1 ;;
    --keep) keep="$2"; shift ;;
    *) echo "package_test: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
. "$build/packaging/layout.sh"
skip() { echo "package_test: SKIPPED: $*"; exit 77; }
[ "$PINBALL_DEBIAN_LAYOUT" = "ON" ] ||
  skip "this build has the plain layout; the package is built from one configured with -DPINBALL_DEBIAN_LAYOUT=ON (docs/install.md)"
for tool in "$CPACK_COMMAND" dpkg-deb dpkg-shlibdeps; do
  command -v "$tool" >/dev/null 2>&1 || skip "$tool is not installed (apt-get install cmake dpkg-dev)"
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
errors=0
bad() { echo "package_test: FAIL: $*"; errors=$((errors + 1)); }

(cd "$build" && "$CPACK_COMMAND" -G DEB -B "$tmp/out" >"$tmp/cpack.log" 2>&1) || {
  cat "$tmp/cpack.log"
  echo "package_test: FAIL: cpack -G DEB failed"
  exit 1
}
deb=$(ls "$tmp"/out/*.deb)
echo "package_test: built $(basename "$deb")"
[ -n "$keep" ] && cp "$deb" "$keep/"

# --- control fields ----------------------------------------------------------------------
field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = "$PINBALL_PACKAGE_NAME" ] || bad "Package is '$(field Package)'"
[ "$(field Version)" = "$PROJECT_VERSION" ] || bad "Version is '$(field Version)'"
[ "$(field Section)" = "games" ] || bad "Section is '$(field Section)'"
depends=$(field Depends)
for lib in libc6 libstdc++6 libcairo2 libx11-6 libasound2 libtomlplusplus3; do
  case "$depends" in
    *"$lib"*) ;;
    *) bad "Depends (from dpkg-shlibdeps) lacks $lib: $depends" ;;
  esac
done

# --- files -------------------------------------------------------------------------------
dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' >"$tmp/files"
has() { grep -qx "$1" "$tmp/files" || bad "not in the package: $1"; }
p=$CMAKE_INSTALL_PREFIX
tables="$p/$PINBALL_INSTALL_TABLES_DIR"
has "$p/$CMAKE_INSTALL_BINDIR/$PINBALL_EXE_NAME"
has "$p/$CMAKE_INSTALL_MANDIR/man6/$PINBALL_EXE_NAME.6.gz"
has "$p/$CMAKE_INSTALL_DATAROOTDIR/bash-completion/completions/$PINBALL_EXE_NAME"
has "$p/$PINBALL_ZSH_DIR/_$PINBALL_EXE_NAME"
has "$p/$CMAKE_INSTALL_DATAROOTDIR/metainfo/$PINBALL_APP_ID.metainfo.xml"
has "$p/$CMAKE_INSTALL_DATAROOTDIR/applications/$PINBALL_APP_ID.desktop"
has "$p/$CMAKE_INSTALL_DATAROOTDIR/icons/hicolor/scalable/apps/$PINBALL_APP_ID.svg"
has "$p/$CMAKE_INSTALL_DOCDIR/copyright"
has "$p/$CMAKE_INSTALL_DOCDIR/changelog.gz"
for t in "$PROJECT_SOURCE_DIR"/tables/*.toml; do has "$tables/$(basename "$t")"; done
for a in "$PROJECT_SOURCE_DIR"/tables/agents/*.agent; do has "$tables/agents/$(basename "$a")"; done
if grep -q "composite-test" "$tmp/files"; then bad "the research tables (composite-test/) are packaged"; fi
[ "$p/$CMAKE_INSTALL_DOCDIR" = "/usr/share/doc/$PINBALL_PACKAGE_NAME" ] ||
  bad "the copyright file is not in /usr/share/doc/$PINBALL_PACKAGE_NAME"

# --- beside Debian's pinball (Emilia Pinball) ---------------------------------------------
# Its paths (bookworm's pinball and pinball-data), and the installed lists when it is there.
cat >"$tmp/emilia" <<'EOF'
/usr/games/pinball
/usr/share/applications/pinball.desktop
/usr/share/man/man6/pinball.6.gz
/usr/share/pixmaps/pinball.xpm
/usr/share/doc/pinball/copyright
/usr/share/doc/pinball/changelog.gz
/usr/share/doc/pinball/changelog.Debian.gz
EOF
for pkg in pinball pinball-data pinball-dev; do
  dpkg -L "$pkg" 2>/dev/null >>"$tmp/emilia" || true
done
ours_files=$(dpkg-deb -c "$deb" | awk '$1 !~ /^d/ {print $6}' | sed 's|^\./|/|')
for f in $ours_files; do
  if grep -qx "$f" "$tmp/emilia"; then bad "Debian's pinball package has $f too"; fi
  case "$f" in
    /usr/share/games/pinball/*) bad "$f is in Emilia Pinball's data folder" ;;
  esac
done

# --- unpacked: man page, desktop entry, metainfo, the binary ------------------------------
root="$tmp/root"
dpkg-deb -x "$deb" "$root"
bin="$root$p/$CMAKE_INSTALL_BINDIR/$PINBALL_EXE_NAME"
man="$root$p/$CMAKE_INSTALL_MANDIR/man6/$PINBALL_EXE_NAME.6.gz"
# A reproducible gzip: no time stamp in the header (bytes 5-8).
[ "$(od -An -tx1 -j4 -N4 "$man" | tr -d ' \n')" = "00000000" ] || bad "the man page's gzip has a time stamp"
gzip -dc "$man" >"$tmp/page"
th=$(grep -m1 '^\.TH ' "$tmp/page" | sed 's/\\-/-/g')
case "$th" in
  ".TH $(echo "$PINBALL_EXE_NAME" | tr a-z A-Z) \"6\""*) ;;
  *) bad "the man page is not $PINBALL_EXE_NAME(6): $th" ;;
esac
grep -q "^$PINBALL_EXE_NAME \\\\- " "$tmp/page" ||
  grep -q "^$(echo "$PINBALL_EXE_NAME" | sed 's/-/\\\\-/g') \\\\- " "$tmp/page" ||
  bad "the man page's NAME is not $PINBALL_EXE_NAME"
commands=$("$bin" --help | sed -n '/^Subcommands:/,$p' | sed -n 's/^  \([a-z][a-z0-9-]*\) .*/\1/p')
[ -n "$commands" ] || bad "no commands in $PINBALL_EXE_NAME --help"
for c in $commands; do
  roff=$(echo "$c" | sed 's/-/\\\\-/g')
  grep -q "^\.SS \"$roff\"" "$tmp/page" || bad "the man page has no section for $c"
done
desktop="$root$p/$CMAKE_INSTALL_DATAROOTDIR/applications/$PINBALL_APP_ID.desktop"
grep -qx "Exec=$PINBALL_EXE_NAME play" "$desktop" || bad "the desktop entry's Exec is not '$PINBALL_EXE_NAME play'"
grep -qx "Icon=$PINBALL_APP_ID" "$desktop" || bad "the desktop entry's Icon is not $PINBALL_APP_ID"
metainfo="$root$p/$CMAKE_INSTALL_DATAROOTDIR/metainfo/$PINBALL_APP_ID.metainfo.xml"
grep -q "<id>$PINBALL_APP_ID</id>" "$metainfo" || bad "the metainfo's id is not $PINBALL_APP_ID"
grep -q "<launchable type=\"desktop-id\">$PINBALL_APP_ID.desktop</launchable>" "$metainfo" ||
  bad "the metainfo does not launch $PINBALL_APP_ID.desktop"
grep -q "^Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/" \
  "$root$p/$CMAKE_INSTALL_DOCDIR/copyright" || bad "the copyright file is not DEP-5"
if command -v appstreamcli >/dev/null 2>&1; then
  appstreamcli validate --no-net "$metainfo" >"$tmp/as.log" 2>&1 || {
    cat "$tmp/as.log"
    bad "appstreamcli validate --no-net $metainfo"
  }
fi

# The packaged binary, from the unpacked tree: its tables and shipped agents are found
# relative to it (games/ -> share/games/pinball-rl/tables), with no hint from the environment.
run() {
  env -u PINBALL_TABLES_DIR -u XDG_DATA_HOME -u DISPLAY HOME="$tmp/home" \
    XDG_DATA_DIRS="$tmp/nowhere" "$bin" "$@"
}
out=$(run eval --agent flail --table single --balls 5 --seed 1 2>&1) || bad "eval from the package: $out"
case "$out" in
  *"($root$tables/single.toml)"*) ;;
  *) bad "eval did not play $root$tables/single.toml: $out" ;;
esac
out=$(run eval --agent dqn --table arcade --balls 2 --seed 1 2>&1) || bad "eval --agent dqn: $out"
case "$out" in
  *"agents/arcade-dqn.agent"*) ;;
  *) bad "eval --agent dqn did not play the shipped agents/arcade-dqn.agent: $out" ;;
esac
v=$(run --version | head -1)
[ "$v" = "$PINBALL_EXE_NAME $PROJECT_VERSION" ] || bad "--version says '$v'"

if [ "$lintian" = 1 ]; then
  if command -v lintian >/dev/null 2>&1; then
    lintian --tag-display-limit 0 "$deb" >"$tmp/lintian.log" 2>&1 || true
    echo "--- lintian $(basename "$deb")"
    cat "$tmp/lintian.log"
    if grep -q "^E: " "$tmp/lintian.log"; then bad "lintian reports errors"; fi
  else
    bad "--lintian: lintian is not installed"
  fi
  if command -v appstreamcli >/dev/null 2>&1; then
    echo "--- appstreamcli validate-tree --no-net"
    appstreamcli validate-tree --no-net "$root" || bad "appstreamcli validate-tree"
  fi
fi

if [ "$errors" -ne 0 ]; then
  echo "package_test: $errors failures"
  exit 1
fi
echo "package_test: ok ($(wc -l <"$tmp/files") paths; $(echo "$commands" | wc -w) commands in the man page)"
