#!/usr/bin/env bash
# mrknee quick start: installs what is missing (Debian, as root), configures,
# builds with -j2, then runs the program or the test suite.
#   ./mrknee.sh simulate [ARGS]   build the program, then run a scenario (default: the seed's bench test)
#   ./mrknee.sh test              build everything, then run the whole test suite with ctest
#   ./mrknee.sh deps              only install the packages
#   ./mrknee.sh package           build, then the Debian package build/mrknee_VERSION_ARCH.deb (cpack)
#   ./mrknee.sh ARGS              build the program, then run build/mrknee ARGS
# Simbody: built once, in Release with NDEBUG, from Debian's own source package
# of the installed libsimbody-dev (Debian's patches included), into
# ${MRKNEE_CACHE_DIR:-~/.cache/mrknee}/simbody-<Debian version>-release, which
# every later build and every fresh clone reuse (about 5 minutes on 2 cores, the
# first time only). Debian's library is built without NDEBUG and keeps its
# checked casts: 2 to 3 times slower. MRKNEE_SIMBODY=debian keeps the packaged
# library; if the source cannot be had, the build falls back to it with a warning.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(cmake g++ make ccache pkg-config libsimbody-dev libeigen3-dev libyaml-cpp-dev libcli11-dev
          libfmt-dev nlohmann-json3-dev dpkg-dev liblapack-dev libgtest-dev libbenchmark-dev gnuplot-nox
          libosmesa6-dev libassimp-dev libpng-dev libfreetype-dev fonts-dejavu-core ffmpeg
          coinor-libipopt-dev pybind11-dev python3-dev python3-numpy python3-pytest python3-pandas python3-scipy python3-matplotlib)

install_missing() {
  local missing=()
  # MRKNEE_EXTRA_PACKAGES: more to install (.ci/sanitize asks for clang this way).
  for p in "${PACKAGES[@]}" ${MRKNEE_EXTRA_PACKAGES:-}; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "mrknee.sh: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# The Simbody that CMake is given (its SimbodyConfig.cmake's directory), set by select_simbody.
SIMBODY_DIR=""

packaged_simbody_dir() {
  dirname "$(dpkg -L libsimbody-dev | grep '/SimbodyConfig.cmake$' | head -n 1)"
}

# A deb-src entry for this machine's Debian release, if apt has none (as root).
ensure_deb_src() {
  apt-get source --print-uris -qq simbody >/dev/null 2>&1 && return 0
  local sudo="" codename uri
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
  [ -n "$codename" ] || return 1
  # The mirror the machine's own deb entries use, else Debian's.
  uri=$(grep -hsE '^URIs:' /etc/apt/sources.list.d/*.sources | awk '/debian\/?$/ {print $2; exit}')
  [ -n "$uri" ] || uri=$(grep -hsE '^deb (\[[^]]*\] )?[a-z]+://[^ ]*debian/? ' /etc/apt/sources.list | sed -E 's/^deb (\[[^]]*\] )?//' | awk '{print $1; exit}')
  [ -n "$uri" ] || uri=http://deb.debian.org/debian
  echo "mrknee.sh: adding a deb-src entry for Debian $codename ($uri) to fetch Simbody's source" >&2
  printf 'Types: deb-src\nURIs: %s\nSuites: %s\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
    "$uri" "$codename" | $sudo tee /etc/apt/sources.list.d/mrknee-deb-src.sources >/dev/null
  $sudo apt-get update -qq
}

# Builds Simbody from Debian's source of the installed version into $1 (once).
build_release_simbody() {
  local prefix=$1 version=$2 work src t0=$SECONDS
  ensure_deb_src || return 1
  work=$(mktemp -d "${prefix}.work.XXXXXX") || return 1
  echo "mrknee.sh: building Simbody $version in Release from Debian's source, once (about 5 min on 2 cores) into $prefix" >&2
  if ! (cd "$work" && apt-get source -qq "simbody=$version" >"$work/source.log" 2>&1); then
    echo "mrknee.sh: apt-get source simbody=$version failed:" >&2; tail -n 5 "$work/source.log" >&2
    rm -rf "$work"; return 1
  fi
  src=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'simbody-*' | head -n 1)
  rm -rf "$prefix"
  # ccache (with the work directory as its base) makes a rebuild into a new cache directory cheap.
  if ! { cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DBUILD_VISUALIZER=OFF \
           -DBUILD_EXAMPLES=OFF -DBUILD_TESTING=OFF -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib \
           -DCMAKE_INSTALL_RPATH="$prefix/lib" -DSIMBODY_VISUALIZER_INSTALL_DIR="$prefix/libexec" \
           -DCMAKE_CXX_COMPILER_LAUNCHER="$(command -v ccache || true)" &&
         CCACHE_BASEDIR="$work" CCACHE_NOHASHDIR=1 cmake --build "$work/build" -j2 &&
         cmake --install "$work/build"; } >"$work/build.log" 2>&1; then
    echo "mrknee.sh: the Simbody build failed:" >&2; grep -E 'error|Error' "$work/build.log" | head -n 20 >&2
    rm -rf "$work" "$prefix"; return 1
  fi
  rm -rf "$work"
  # Written last: a prefix without it is an interrupted build and is built again.
  echo "simbody $version, CMAKE_BUILD_TYPE=Release (NDEBUG), built by mrknee.sh in $((SECONDS - t0)) s" >"$prefix/mrknee-simbody.txt"
  echo "mrknee.sh: Simbody built in $((SECONDS - t0)) s" >&2
}

select_simbody() {
  SIMBODY_DIR=$(packaged_simbody_dir)
  [ "${MRKNEE_SIMBODY:-release}" = debian ] && return 0
  local version cache prefix
  version=$(dpkg-query -W -f='${Version}' libsimbody-dev)
  cache=${MRKNEE_CACHE_DIR:-$HOME/.cache/mrknee}
  prefix="$cache/simbody-$version-release"
  if [ ! -f "$prefix/mrknee-simbody.txt" ]; then
    mkdir -p "$cache"
    # An attempt that failed is not repeated on every run (no network would cost apt's timeouts each time).
    if [ -f "$prefix.failed" ]; then
      echo "mrknee.sh: WARNING: using the packaged libsimbody-dev, built without NDEBUG (2 to 3 times slower):" \
           "building Simbody from Debian's source failed before; remove $prefix.failed to try again" \
           "(MRKNEE_SIMBODY=debian silences this)." >&2
      return 0
    fi
    # One build at a time (two checkouts, or CI jobs, sharing the cache).
    exec 9>"$cache/simbody.lock"
    flock 9
    if [ ! -f "$prefix/mrknee-simbody.txt" ] && ! build_release_simbody "$prefix" "$version"; then
      date -u +%FT%TZ >"$prefix.failed"
      echo "mrknee.sh: WARNING: could not build Simbody from Debian's source; using the packaged" \
           "libsimbody-dev, built without NDEBUG (2 to 3 times slower). Remove $prefix.failed to try again;" \
           "MRKNEE_SIMBODY=debian silences this." >&2
      exec 9>&-
      return 0
    fi
    exec 9>&-
  fi
  SIMBODY_DIR="$prefix/lib/cmake/simbody"
}

# build [TARGET...]: the whole tree (tests, benchmarks, the Python module) without targets; running the
# program needs only `mrknee`, which skips the 60-odd test and benchmark files, about 40 % of a first build.
build() {
  select_simbody
  # (Re)configure when there is no build yet or it was configured with another Simbody.
  if [ ! -f build/CMakeCache.txt ] ||
     [ "$(sed -n 's/^Simbody_DIR:[A-Z]*=//p' build/CMakeCache.txt)" != "$SIMBODY_DIR" ]; then
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "-DSimbody_DIR:PATH=$SIMBODY_DIR" >/dev/null
  fi
  # The compiler's chatter goes to a log; it is shown only when the build fails.
  local targets=()
  [ $# -gt 0 ] && targets=(--target "$@")
  if ! cmake --build build -j2 "${targets[@]}" >build/build.log 2>&1; then
    grep -E 'error|Error' build/build.log | head -n 40 >&2
    echo "mrknee.sh: the build failed; the whole log is build/build.log" >&2
    exit 1
  fi
}

install_missing
if [ "${1:-}" = deps ]; then exit 0; fi  # only the packages (used by .ci/sanitize)
case "${1:-}" in
  test | package) build ;;
  *) build mrknee ;;
esac
case "${1:-}" in
  test)
    shift
    exec ctest --test-dir build --output-on-failure -j2 "$@"
    ;;
  package)
    # cmake/package.cmake; dpkg-shlibdeps (dpkg-dev) names the libraries' packages.
    (cd build && cpack -G DEB >cpack.log 2>&1) || { tail -n 20 build/cpack.log >&2; exit 1; }
    ls build/mrknee_*.deb
    ;;
  "")
    exec build/mrknee --help
    ;;
  *)
    exec build/mrknee "$@"
    ;;
esac
