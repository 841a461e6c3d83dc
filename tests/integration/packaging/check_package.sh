#!/usr/bin/env bash
# Builds the .deb with CPack from the build folder, checks its control data and contents, runs
# the packaged programs from an extracted copy, and validates the desktop file and metainfo.
set -euo pipefail
build_dir=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

(cd "$build_dir" && cpack -G DEB -B "$work/out" >/dev/null)
deb=$(ls "$work"/out/splinecell_*.deb)
echo "package: $deb"

control=$(dpkg-deb -f "$deb" Package Version Depends)
echo "$control"
grep -q '^Package: splinecell$' <<<"$control"
for dep in libqt6sql6-sqlite qt6-qpa-plugins libqt6core6 libqt6widgets6; do
  grep -q "$dep" <<<"$control" || { echo "missing dependency: $dep" >&2; exit 1; }
done

dpkg-deb -x "$deb" "$work/root"
for f in usr/bin/splinecell usr/bin/splinecell-cli \
         usr/share/applications/io.github.splinecell.SplineCell.desktop \
         usr/share/metainfo/io.github.splinecell.SplineCell.metainfo.xml \
         usr/share/icons/hicolor/scalable/apps/io.github.splinecell.SplineCell.svg \
         usr/share/man/man1/splinecell.1.gz usr/share/man/man1/splinecell-cli.1.gz; do
  [ -e "$work/root/$f" ] || { echo "missing from package: $f" >&2; exit 1; }
done
"$work/root/usr/bin/splinecell" --version | grep -q '^splinecell '
"$work/root/usr/bin/splinecell-cli" --version | grep -q '^splinecell-cli '
desktop-file-validate "$work/root/usr/share/applications/io.github.splinecell.SplineCell.desktop"
appstreamcli validate --no-net "$work/root/usr/share/metainfo/io.github.splinecell.SplineCell.metainfo.xml"

# Manual pages: compressed, rendered without a single warning, and the CLI page names every
# command `splinecell-cli --help` lists.
man1="$work/root/usr/share/man/man1"
for page in splinecell.1.gz splinecell-cli.1.gz; do
  gzip -t "$man1/$page"
  if command -v groff >/dev/null 2>&1; then
    warnings=$(zcat "$man1/$page" | groff -man -Tutf8 -ww -z 2>&1 || true)
    [ -z "$warnings" ] || { echo "groff warns about $page:" >&2; echo "$warnings" >&2; exit 1; }
  fi
  if command -v man >/dev/null 2>&1; then
    warnings=$(MANWIDTH=80 man -l --warnings=w "$man1/$page" 2>&1 >/dev/null || true)
    [ -z "$warnings" ] || { echo "man warns about $page:" >&2; echo "$warnings" >&2; exit 1; }
  fi
done
if command -v groff >/dev/null 2>&1; then
  # Plain text; blanks inside a line squeezed (justification spreads the words of a long tag),
  # the indentation kept: a command's entry is a tag at 7 columns.
  cli_page=$(zcat "$man1/splinecell-cli.1.gz" | groff -man -Tascii -P-cbou 2>/dev/null \
             | sed -E ':a; s/([^ ])  +/\1 /; ta')
  commands=$("$work/root/usr/bin/splinecell-cli" --help | sed -n '/^Commands:/,/^$/p' \
             | sed -n 's/^  \([a-z][a-z -]*[a-z]\)  .*/\1/p')
  [ -n "$commands" ] || { echo "no commands in splinecell-cli --help" >&2; exit 1; }
  while IFS= read -r cmd; do
    grep -q "^       $cmd\( \|\$\)" <<<"$cli_page" \
      || { echo "splinecell-cli.1 does not describe '$cmd'" >&2; exit 1; }
  done <<<"$commands"
  echo "man pages ok: $(wc -l <<<"$commands") commands described"
fi
echo "package ok"
