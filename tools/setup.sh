#!/usr/bin/env bash
# Installs the Debian packages stringbed needs to build, test and plot. Does nothing when they are
# all present. Usage: tools/setup.sh
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev nlohmann-json3-dev libcli11-dev doctest-dev libtbb-dev libbenchmark-dev
  python3 python3-matplotlib python3-numpy python3-jsonschema
  slurm-wlm munge clang llvm libclang-rt-14-dev time valgrind
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}" >&2
# As root directly, else through sudo; env carries the variable past sudo's reset environment.
as_root=(env DEBIAN_FRONTEND=noninteractive)
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || {
    echo "setup: not root and no sudo: run tools/setup.sh as root, or install: ${missing[*]}" >&2
    exit 1
  }
  as_root=(sudo "${as_root[@]}")
fi
# Wait for a package manager already at work (a fresh machine's automatic upgrades) rather than
# fail on its lock: install waits on dpkg's lock itself; update, whose lists lock that option
# does not cover, is tried again while the lock is what stops it (up to 10 minutes).
apt=(apt-get -o DPkg::Lock::Timeout=600)
for attempt in $(seq 60); do
  if "${as_root[@]}" "${apt[@]}" update -qq 2>"${TMPDIR:-/tmp}/stringbed-setup.$$"; then
    rm -f "${TMPDIR:-/tmp}/stringbed-setup.$$"
    break
  fi
  if ! grep -q "Could not get lock" "${TMPDIR:-/tmp}/stringbed-setup.$$" || [ "$attempt" -eq 60 ]; then
    cat "${TMPDIR:-/tmp}/stringbed-setup.$$" >&2
    rm -f "${TMPDIR:-/tmp}/stringbed-setup.$$"
    exit 1
  fi
  sleep 10
done
"${as_root[@]}" "${apt[@]}" install -y -qq --no-install-recommends "${missing[@]}" >&2
