#!/usr/bin/env bash
# Installs the Debian packages in scripts/debian-packages.txt that are missing, and the
# npm tools the tests use (gltf-validator, @redocly/cli, kubernetes-models) into tools/node_modules.
# Idempotent: a machine that has everything does nothing and touches no network.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"

missing=()
while read -r pkg; do
  [[ -z "$pkg" || "$pkg" == \#* ]] && continue
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done < "$here/debian-packages.txt"

# Node.js runs only test tooling. A machine may already have its own node and npm (not
# Debian's, which conflict with it); Debian's are installed only when there is no npm.
command -v npm >/dev/null || missing+=(nodejs npm)

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}" >&2
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

if [[ "${SKETCHLIFT_SKIP_NPM:-0}" != 1 ]] && command -v npm >/dev/null; then
  if [[ ! -d "$root/tools/node_modules/gltf-validator" || ! -x "$root/tools/node_modules/.bin/redocly" ||
        ! -d "$root/tools/node_modules/kubernetes-models" ]]; then
    echo "install-deps: installing npm test tools into tools/" >&2
    (cd "$root/tools" && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
