#!/usr/bin/env bash
# Installs the Debian packages that headless (Mesa EGL) rendering, the plugin build and the
# viewer test need, only when some are missing. Needs root or sudo when it has something
# to install.
set -euo pipefail
# xvfb and x11-apps: a virtual display (and its screenshots) to test `octomj view`
pkgs=(libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1 gcc xvfb x11-apps)
missing=()
for p in "${pkgs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if ! command -v apt-get >/dev/null 2>&1; then
  echo "octomj: missing system packages ${missing[*]} and no apt-get; install them by hand" >&2
  exit 0
fi
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "octomj: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
