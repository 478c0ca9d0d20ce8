#!/usr/bin/env bash
# Obtain the Kokkos 3.4.01 source that Debian ships inside the trilinos source package
# (packages/kokkos) and unpack only that directory into a git-ignored cache.
# apt itself downloads and verifies the source package; the deb-src entry is derived
# from this machine's own Debian apt sources, so no mirror host is written anywhere.
# Idempotent: a second call with a complete cache does nothing.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
cache=${SPHFRAC_DEPS_CACHE:-$root/.deps}
dest=$cache/kokkos-src
stamp=$dest/.sphfrac-complete

if [ -f "$stamp" ]; then
  echo "fetch-kokkos: $dest already present"
  exit 0
fi

work=$cache/apt-trilinos
mkdir -p "$work/lists/partial" "$work/archives/partial" "$work/download"

# deb-src entries from every Debian deb entry of this machine (deb822 and one-line formats).
sources=$work/sources.list
: > "$sources"
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] || continue
  awk '
    function flush() {
      if (types ~ /deb/ && uris != "" && suites != "" && uris ~ /debian/) {
        n = split(suites, s, " ")
        for (i = 1; i <= n; i++) {
          line = "deb-src "
          if (signed != "") line = line "[signed-by=" signed "] "
          print line uris " " s[i] " " comps
        }
      }
      types = uris = suites = comps = signed = ""
    }
    /^[[:space:]]*$/ { flush(); next }
    /^[[:space:]]*#/ { next }
    /^Types:/      { sub(/^Types:[[:space:]]*/, "");      types = $0 }
    /^URIs:/       { sub(/^URIs:[[:space:]]*/, "");       uris = $0 }
    /^Suites:/     { sub(/^Suites:[[:space:]]*/, "");     suites = $0 }
    /^Components:/ { sub(/^Components:[[:space:]]*/, ""); comps = $0 }
    /^Signed-By:/  { sub(/^Signed-By:[[:space:]]*/, "");  signed = $0 }
    END { flush() }
  ' "$f" >> "$sources"
done
if [ -f /etc/apt/sources.list ]; then
  sed -n 's/^[[:space:]]*deb[[:space:]]\+\(.*debian.*\)$/deb-src \1/p' /etc/apt/sources.list >> "$sources"
fi
if [ ! -s "$sources" ]; then
  echo "fetch-kokkos: no Debian entry found in this machine's apt sources" >&2
  exit 1
fi

apt_opts=(
  -o "Dir::Etc::SourceList=$sources"
  -o "Dir::Etc::SourceParts=/nonexistent"
  -o "Dir::State::Lists=$work/lists"
  -o "Dir::Cache=$work"
  -o "Dir::Cache::archives=$work/archives"
  -o "APT::Sandbox::User=$(id -un)"
  -o "Debug::NoLocking=1"
)
echo "fetch-kokkos: updating a private source index"
apt-get "${apt_opts[@]}" -qq update
echo "fetch-kokkos: downloading the trilinos source package (apt verifies its checksums)"
(cd "$work/download" && apt-get "${apt_opts[@]}" -qq source --download-only trilinos)

orig=$(ls "$work"/download/trilinos_*.orig.tar.* | head -n 1)
echo "fetch-kokkos: extracting packages/kokkos from $(basename "$orig")"
tmp=$cache/kokkos-src.partial
rm -rf "$tmp"
mkdir -p "$tmp"
tar -xf "$orig" -C "$tmp" --wildcards --strip-components=3 '*/packages/kokkos/*'
test -f "$tmp/CMakeLists.txt"
# Kokkos 3.4.01 predates CUDA 13; these patches let nvcc 13 build it (design.md section 4).
for p in "$root"/cmake/patches/*.patch; do
  patch -d "$tmp" -p1 --forward --quiet < "$p"
done
rm -rf "$dest"
mv "$tmp" "$dest"
rm -rf "$work/download"
touch "$stamp"
echo "fetch-kokkos: Kokkos source in $dest"
