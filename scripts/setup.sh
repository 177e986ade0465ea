#!/usr/bin/env bash
# wingbeat set-up: installs missing Debian packages, builds Kokkos (OpenMP) once into
# deps/kokkos-install, then configures and builds Release into build/.
# Idempotent: a second run with nothing to do takes seconds.
#
# Environment knobs:
#   WINGBEAT_KOKKOS_ROOT  use an existing Kokkos install (OpenMP or CUDA) instead of building one
#   WINGBEAT_BUILD_TYPE   CMake build type (default Release)
#   WINGBEAT_JOBS         parallel build jobs (default: nproc)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
DEPS="$ROOT/deps"
BUILD="$ROOT/build"
JOBS="${WINGBEAT_JOBS:-$(nproc)}"
BUILD_TYPE="${WINGBEAT_BUILD_TYPE:-Release}"
say() { echo "[setup] $*"; }

# The Debian archive address of this machine's own apt sources (so mirrors and proxies keep
# working): the first URI of an enabled "deb" entry for suite $1, from the deb822 files
# /etc/apt/sources.list.d/*.sources, else the one-line /etc/apt/sources.list(.d/*.list);
# http://deb.debian.org/debian if none names that suite. APT_ETC overrides /etc/apt (tests).
debian_archive_uri() {
  local suite="$1" etc="${APT_ETC:-/etc/apt}" uri=""
  local files=()
  for f in "$etc"/sources.list.d/*.sources; do [ -f "$f" ] && files+=("$f"); done
  if [ "${#files[@]}" -gt 0 ]; then
    uri="$(awk -v suite="$suite" '
      function flush() {
        if (types ~ /(^| )deb( |$)/ && enabled != "no" && (" " suites " ") ~ (" " suite " ") && uris != "" && found == "") {
          split(uris, u, " "); found = u[1]
        }
        types = ""; suites = ""; uris = ""; enabled = ""
      }
      /^[ \t]*#/ { next }
      /^[ \t]*$/ { flush(); next }
      {
        key = tolower($1); sub(/:$/, "", key); $1 = ""; sub(/^[ \t]+/, ""); val = $0
        if (key == "types") types = val
        else if (key == "suites") suites = val
        else if (key == "uris") uris = val
        else if (key == "enabled") enabled = tolower(val)
      }
      END { flush(); print found }' "${files[@]}")"
  fi
  if [ -z "$uri" ]; then
    files=()
    for f in "$etc"/sources.list "$etc"/sources.list.d/*.list; do [ -f "$f" ] && files+=("$f"); done
    if [ "${#files[@]}" -gt 0 ]; then
      uri="$(awk -v suite="$suite" '
        $1 == "deb" {
          i = 2
          if ($i ~ /^\[/) { while (i <= NF && $i !~ /\]$/) i++; i++ }
          if ($(i + 1) == suite) { print $i; exit }
        }' "${files[@]}")"
    fi
  fi
  echo "${uri:-http://deb.debian.org/debian}"
}

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

# ---- 1. Debian packages ---------------------------------------------------------------
PKGS=(build-essential cmake git pkg-config ca-certificates dpkg-dev xz-utils
      libgtest-dev libgmock-dev
      libeigen3-dev libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev
      libvtk9-dev python3-vtk9 python3-matplotlib python3-numpy xvfb xauth
      libopenmpi-dev openmpi-bin)
missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  say "installing missing packages: ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  say "Debian packages: all present"
fi

# ---- 2. Kokkos with the OpenMP backend -----------------------------------------------
# Debian's libtrilinos-kokkos-dev is Kokkos 3.4.01 built Serial-only. We build the same
# Kokkos (from Debian's trilinos source package) with OpenMP + Serial, once.
KOKKOS_PREFIX="${WINGBEAT_KOKKOS_ROOT:-$DEPS/kokkos-install}"
if [ -n "${WINGBEAT_KOKKOS_ROOT:-}" ]; then
  say "using user Kokkos at $KOKKOS_PREFIX"
elif [ -f "$KOKKOS_PREFIX/lib/cmake/Kokkos/KokkosConfig.cmake" ] || \
     [ -f "$KOKKOS_PREFIX/lib64/cmake/Kokkos/KokkosConfig.cmake" ]; then
  say "Kokkos (OpenMP): already built in $KOKKOS_PREFIX"
else
  say "building Kokkos 3.4.01 (OpenMP+Serial) from Debian's trilinos source package"
  SRC="$DEPS/src"
  APTDIR="$DEPS/apt"
  mkdir -p "$SRC" "$APTDIR/lists/partial" "$APTDIR/sources.list.d" "$APTDIR/cache/archives/partial"
  # A private apt configuration with a deb-src entry, leaving the system's sources alone.
  ARCHIVE_URI="$(debian_archive_uri bookworm)"
  say "deb-src archive: $ARCHIVE_URI (from this machine's apt sources)"
  cat > "$APTDIR/sources.list.d/wingbeat-src.sources" <<SRCEOF
Types: deb-src
URIs: $ARCHIVE_URI
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRCEOF
  APTOPT=(-o "Dir::Etc::SourceList=/dev/null" -o "Dir::Etc::SourceParts=$APTDIR/sources.list.d"
          -o "Dir::State::Lists=$APTDIR/lists" -o "Dir::Cache=$APTDIR/cache"
          -o "Dir::State::status=/var/lib/dpkg/status")
  if ! ls "$SRC"/trilinos_*.orig.tar.* >/dev/null 2>&1; then
    apt-get "${APTOPT[@]}" update -q
    (cd "$SRC" && apt-get "${APTOPT[@]}" source --download-only trilinos)
  fi
  TARBALL="$(ls "$SRC"/trilinos_*.orig.tar.* | head -n1)"
  rm -rf "$SRC/kokkos"
  mkdir -p "$SRC/kokkos"
  say "extracting packages/kokkos from $(basename "$TARBALL")"
  tar -xf "$TARBALL" -C "$SRC/kokkos" --strip-components=3 --wildcards '*/packages/kokkos/*'
  cmake -S "$SRC/kokkos" -B "$DEPS/kokkos-build" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_INSTALL_PREFIX="$KOKKOS_PREFIX" \
        -DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_SERIAL=ON \
        -DCMAKE_CXX_STANDARD=17 -DBUILD_SHARED_LIBS=ON -DKokkos_ENABLE_TESTS=OFF > "$DEPS/kokkos-configure.log"
  cmake --build "$DEPS/kokkos-build" -j "$JOBS" > "$DEPS/kokkos-build.log"
  cmake --install "$DEPS/kokkos-build" > "$DEPS/kokkos-install.log"
  rm -rf "$DEPS/kokkos-build"
  say "Kokkos installed in $KOKKOS_PREFIX"
fi

# ---- 3. wingbeat itself --------------------------------------------------------------
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  say "configuring $BUILD_TYPE build in $BUILD"
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" -DKokkos_ROOT="$KOKKOS_PREFIX"
fi
say "building (jobs=$JOBS)"
cmake --build "$BUILD" -j "$JOBS"
say "done: binary $BUILD/wingbeat"
