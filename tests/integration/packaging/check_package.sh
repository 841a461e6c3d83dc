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
         usr/share/icons/hicolor/scalable/apps/io.github.splinecell.SplineCell.svg; do
  [ -e "$work/root/$f" ] || { echo "missing from package: $f" >&2; exit 1; }
done
"$work/root/usr/bin/splinecell" --version | grep -q '^splinecell '
"$work/root/usr/bin/splinecell-cli" --version | grep -q '^splinecell-cli '
desktop-file-validate "$work/root/usr/share/applications/io.github.splinecell.SplineCell.desktop"
appstreamcli validate --no-net "$work/root/usr/share/metainfo/io.github.splinecell.SplineCell.metainfo.xml"
echo "package ok"
