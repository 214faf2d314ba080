#!/usr/bin/env bash
# Obtain the LAMMPS source release that Debian 13 (trixie) packages, through apt.
#
# The deb-src entry is derived from this machine's own apt sources (the URI of the
# main Debian archive), written to a private apt configuration under the cache
# folder, so the machine's apt setup is left untouched. Only the upstream tarball
# (*.orig.tar.xz) is needed; its SHA-256 is checked against the value below.
#
# usage: get-lammps-source.sh CACHE_DIR [VERSION SUITE TARBALL SHA256]
#   prints the path of the unpacked tree; the default is Debian 13's LAMMPS
#   "4 Feb 2025"; cmake/check-lammps-newer.sh passes sid's "4 Jul 2026".
set -euo pipefail

cache="${1:?usage: $0 CACHE_DIR [VERSION SUITE TARBALL SHA256]}"
VERSION="${2:-20250204+dfsg.1}"
SUITE="${3:-trixie}"
TARBALL="${4:-lammps_${VERSION}.orig.tar.xz}"
SHA256="${5:-3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7}"
mkdir -p "$cache"
cache=$(cd "$cache" && pwd)
tree="$cache/lammps-${VERSION}"

log() { echo "[get-lammps-source] $*" >&2; }

if [ -f "$tree/src/lammps.cpp" ]; then
  echo "$tree"
  exit 0
fi

if [ ! -f "$cache/$TARBALL" ]; then
  # the first Debian archive URI in the machine's sources (deb822 or one-line format)
  uri=""
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    uri=$(awk '/^URIs:/ {for (i = 2; i <= NF; i++) if ($i ~ /\/debian\/?$/) {print $i; exit}}' "$f")
    [ -n "$uri" ] && break
  done
  if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
    uri=$(awk '$1 == "deb" {for (i = 2; i <= NF; i++) if ($i ~ /\/debian\/?$/) {print $i; exit}}' \
      /etc/apt/sources.list)
  fi
  [ -n "$uri" ] || { log "no Debian archive URI found in /etc/apt/sources*"; exit 1; }

  apt_dir="$cache/apt"
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/sources.list.d"
  rm -f "$apt_dir/sources.list.d/"*.sources
  keyring=/usr/share/keyrings/debian-archive-keyring.gpg
  cat > "$apt_dir/sources.list.d/lammps-src.sources" <<SRC
Types: deb-src
URIs: $uri
Suites: $SUITE
Components: main
Signed-By: $keyring
SRC
  aptopts=(-o "Dir::Etc::SourceList=/dev/null"
    -o "Dir::Etc::SourceParts=$apt_dir/sources.list.d"
    -o "Dir::State::Lists=$apt_dir/lists"
    -o "APT::Sandbox::User=root")
  log "reading the $SUITE source index"
  apt-get "${aptopts[@]}" update >&2
  log "downloading $TARBALL"
  # --download-only fetches the orig tarball first; a missing .dsc later is harmless
  (cd "$cache" && apt-get "${aptopts[@]}" source --download-only --tar-only lammps >&2) ||
    (cd "$cache" && apt-get "${aptopts[@]}" source --download-only lammps >&2) || true
  [ -f "$cache/$TARBALL" ] || { log "download of $TARBALL failed"; exit 1; }
fi

actual=$(sha256sum "$cache/$TARBALL" | cut -d' ' -f1)
if [ "$actual" != "$SHA256" ]; then
  log "checksum mismatch for $TARBALL: expected $SHA256, got $actual"
  exit 1
fi

log "unpacking $TARBALL"
tmp="$cache/unpack.$$"
rm -rf "$tmp"
mkdir -p "$tmp"
tar -xaf "$cache/$TARBALL" -C "$tmp"
# one top-level folder, or (newer Debian tarballs) the tree itself
if [ -d "$tmp/src" ]; then
  mv "$tmp" "$tree"
else
  top=$(find "$tmp" -mindepth 1 -maxdepth 1 -type d | head -n 1)
  mv "$top" "$tree"
  rm -rf "$tmp"
fi
echo "$tree"
