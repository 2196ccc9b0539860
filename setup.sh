#!/bin/sh
# setup.sh: installs the Debian packages tether needs to build and to run
# its tests, as root or, for another user, through sudo.  The README's
# quick start and .ci/run both call it.
set -eu
packages="build-essential cmake pkg-config libnlopt-dev libyaml-dev libgsl-dev libplplot-dev
libxml2-utils chromium python3 python3-yaml python3-jsonschema"
if [ "$(id -u)" -eq 0 ]; then
  as_root=""
else
  as_root="sudo"
fi
# shellcheck disable=SC2086
$as_root env DEBIAN_FRONTEND=noninteractive apt-get update -q
# shellcheck disable=SC2086
$as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $packages
