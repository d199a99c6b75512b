#!/usr/bin/env bash
# mrknee quick start: installs what is missing (Debian, as root), configures,
# builds with -j2, then runs the program or the test suite.
#   ./mrknee.sh simulate [ARGS]   build, then run a scenario (default: the seed's bench test)
#   ./mrknee.sh test              build, then run the whole test suite with ctest
#   ./mrknee.sh deps              only install the packages
#   ./mrknee.sh ARGS              build, then run build/mrknee ARGS
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(cmake g++ make ccache pkg-config libsimbody-dev libeigen3-dev libyaml-cpp-dev libcli11-dev
          libfmt-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev gnuplot-nox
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

build() {
  if [ ! -f build/CMakeCache.txt ]; then
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  # The compiler's chatter goes to a log; it is shown only when the build fails.
  if ! cmake --build build -j2 >build/build.log 2>&1; then
    grep -E 'error|Error' build/build.log | head -n 40 >&2
    echo "mrknee.sh: the build failed; the whole log is build/build.log" >&2
    exit 1
  fi
}

install_missing
if [ "${1:-}" = deps ]; then exit 0; fi  # only the packages (used by .ci/sanitize)
build
case "${1:-}" in
  test)
    shift
    exec ctest --test-dir build --output-on-failure -j2 "$@"
    ;;
  "")
    exec build/mrknee --help
    ;;
  *)
    exec build/mrknee "$@"
    ;;
esac
