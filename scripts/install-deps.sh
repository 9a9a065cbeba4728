#!/usr/bin/env bash
# Installs every build and test dependency from Debian 12 packages. Idempotent: apt runs only
# when something is missing. Works as root or through sudo.
set -euo pipefail

packages=(
    build-essential cmake ninja-build pkg-config
    libeigen3-dev libusb-1.0-0-dev
    libgtest-dev libgmock-dev libbenchmark-dev
    # Ground station engine (app/station): Qt 6 Core and the swarm file parser.
    qt6-base-dev libyaml-cpp-dev
    # Widgets (widgets/: live plots, swarm table, top view) and their offscreen/Xvfb tests.
    # libqt6opengl6-dev: Debian's Qt6Charts CMake config needs Qt6OpenGL's, which is not pulled in.
    qt6-base-dev qt6-charts-dev libqt6opengl6-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
    libqt6sql6-sqlite xvfb xauth
    # libqt6svg6: Qt's SVG image plugin, without which the window and E-STOP icons (SVG) are blank.
    libqt6svg6
    # Translations (translations/): lupdate/lrelease build the .qm; Qt's own Slovak and German
    # strings (standard buttons, dialogs) come from qt6-translations-l10n.
    qt6-translations-l10n
    # The flight recorder (app/recorder, ns_recorder): SQLite flight logs.
    libsqlite3-dev
    # Gamepad manual flight (app/station/gamepad): SDL2's GameController API.
    libsdl2-dev
    # Crazyflie 2.x cross build (firmware/cf2) and its QEMU tests; python3 runs their scripts.
    gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
    python3
)

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all ${#packages[@]} packages present"
    exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    as_root=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
