#!/usr/bin/env bash
# The Debian/Ubuntu packages freerot needs beyond Python: Qt's xcb platform
# plugin and its X libraries, Mesa's OpenGL (GLX, EGL and OSMesa for rendering
# with no display), Xvfb for headless tests and openbox to manage its windows as a
# desktop does, a font for the scene's labels and a CJK one for Chinese, chromium,
# in which the tests open the exported web page, and the validators of the desktop
# entry and the AppStream metainfo under share/.
# Installs what is missing when run as root; otherwise prints the command.
set -euo pipefail

packages=(
    xvfb xauth
    libgl1 libglx-mesa0 libgl1-mesa-dri libegl1 libegl-mesa0 libosmesa6
    libxkbcommon0 libxkbcommon-x11-0 libxcb1 libx11-xcb1 libxcb-cursor0 libxcb-icccm4
    libxcb-image0 libxcb-keysyms1 libxcb-randr0 libxcb-render-util0 libxcb-render0
    libxcb-shape0 libxcb-shm0 libxcb-sync1 libxcb-xfixes0 libxcb-xinerama0 libxcb-xkb1
    libxrender1 libxext6 libxi6 libsm6 libice6 libdbus-1-3 libfontconfig1 libglib2.0-0
    fonts-dejavu-core fonts-wqy-microhei openbox x11-utils xdotool
    chromium
    desktop-file-utils appstream
)

if ! command -v dpkg-query >/dev/null 2>&1; then
    echo "system-deps: not a Debian/Ubuntu system; make sure these are installed: ${packages[*]}" >&2
    exit 0
fi

missing=()
for package in "${packages[@]}"; do
    status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
    [[ "$status" == "install ok installed" ]] || missing+=("$package")
done

if ((${#missing[@]} == 0)); then
    exit 0
fi

if [[ $(id -u) -eq 0 ]]; then
    echo "system-deps: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
    echo "system-deps: these system packages are missing. Install them with:" >&2
    echo "  sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
fi
