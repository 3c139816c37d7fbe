#!/usr/bin/env bash
# Installs what the build and tests need, and only what is missing. Idempotent: a second run on a
# ready machine checks and prints one line. Called by `npm start`, `npm test` and `npm run bench`.
#
#   system packages  Debian's apt (Emscripten, GLM, GLFW, GLES/EGL, stb, GoogleTest, Xvfb, and the
#                    three browser engines the tests run in: Chromium, Firefox ESR, WebKitGTK with
#                    its WebDriver; WebKitGTK's MiniBrowser ships in libwebkit2gtk-4.1-0)
#   Dear ImGui 1.86  Debian's *source* package `imgui`, unpacked into build/deps/imgui (never committed)
#   sample DEM       Debian's python-matplotlib-data: a real elevation model (tests/native/land.test.mjs)
#   npm clients      playwright-core (Chromium), puppeteer-core (Firefox over WebDriver BiDi),
#                    selenium-webdriver (WebKit over WebDriver); none downloads a browser
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

say() { printf '[bootstrap] %s\n' "$*"; }
die() { printf '[bootstrap] ERROR: %s\n' "$*" >&2; exit 1; }

# --- 1. Debian packages -----------------------------------------------------------------------------
# package -> a file that proves it is installed (cheaper and more robust than parsing dpkg output)
declare -A probe=(
  [emscripten]=/usr/bin/em++
  [libglm-dev]=/usr/include/glm/glm.hpp
  [libglfw3-dev]=/usr/include/GLFW/glfw3.h
  [libgles-dev]=/usr/include/GLES3/gl3.h
  [libegl-dev]=/usr/include/EGL/egl.h
  [libstb-dev]=/usr/include/stb/stb_image_write.h
  [libgtest-dev]=/usr/include/gtest/gtest.h
  [chromium]=/usr/bin/chromium
  [firefox-esr]=/usr/bin/firefox-esr
  [webkit2gtk-driver]=/usr/bin/WebKitWebDriver
  [libwebkit2gtk-4.1-0]=/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser
  [xvfb]=/usr/bin/Xvfb
  [xauth]=/usr/bin/xauth
  [cmake]=/usr/bin/cmake
  [ninja-build]=/usr/bin/ninja
  [g++]=/usr/bin/g++
  [xz-utils]=/usr/bin/xz
  [libgl1-mesa-dri]=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
  # Real ground for the land's tests: matplotlib's sample data holds a USGS elevation model of the
  # Jacksboro fault, Tennessee (public domain), read by scripts/real-land.mjs.
  [python-matplotlib-data]=/usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz
)
missing=()
for pkg in "${!probe[@]}"; do
  [ -e "${probe[$pkg]}" ] || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing Debian packages: ${missing[*]}"
  command -v apt-get >/dev/null || die "apt-get not found; install by hand: ${missing[*]}"
  [ "$(id -u)" = 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  ${SUDO:-} apt-get update -qq || die "apt-get update failed (no network to Debian's archive?)"
  ${SUDO:-} apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null \
    || die "apt-get install failed for: ${missing[*]}"
  for pkg in "${missing[@]}"; do
    [ -e "${probe[$pkg]}" ] || die "package '$pkg' installed but ${probe[$pkg]} is still missing"
  done
fi

# --- 2. Dear ImGui 1.86 from Debian's source package ----------------------------------------------
imgui_dir=$root/build/deps/imgui
if [ ! -f "$imgui_dir/imgui.cpp" ] || [ ! -f "$imgui_dir/backends/imgui_impl_opengl3.cpp" ]; then
  d=$root/build/deps/apt
  mkdir -p "$d/lists/partial"
  # A private deb-src list built from the machine's own apt source (the main archive stanza), so the
  # system's apt setup is left untouched and no mirror host is written into the project.
  src=""
  for f in /etc/apt/sources.list.d/debian.sources; do [ -f "$f" ] && src=$f; done
  if [ -n "$src" ]; then
    awk 'BEGIN{RS="";ORS="\n\n"} NR==1' "$src" | sed 's/^Types: deb$/Types: deb-src/' > "$d/debsrc.sources"
    o=(-o Dir::Etc::sourceparts=/dev/null -o "Dir::Etc::sourcelist=$d/debsrc.sources" -o "Dir::State::Lists=$d/lists")
  elif [ -f /etc/apt/sources.list ]; then
    grep -m1 '^deb ' /etc/apt/sources.list | sed 's/^deb /deb-src /' > "$d/debsrc.list"
    o=(-o Dir::Etc::sourceparts=/dev/null -o "Dir::Etc::sourcelist=$d/debsrc.list" -o "Dir::State::Lists=$d/lists")
  else
    die "no apt source found to derive a deb-src entry from (need Debian's imgui source package)"
  fi
  say "fetching Debian source package imgui (Dear ImGui 1.86)"
  apt-get "${o[@]}" update -qq >/dev/null 2>&1 || die "apt-get update for deb-src failed"
  (cd "$d" && apt-get "${o[@]}" source --download-only imgui >/dev/null 2>&1) \
    || die "could not download Debian source package 'imgui'"
  tarball=$(ls "$d"/imgui_*.orig.tar.* 2>/dev/null | head -1)
  [ -n "$tarball" ] || die "imgui source package downloaded but no orig tarball found in $d"
  rm -rf "$imgui_dir" && mkdir -p "$imgui_dir"
  tar -xf "$tarball" -C "$imgui_dir" --strip-components=1
  [ -f "$imgui_dir/imgui.cpp" ] || die "unpacked $tarball but imgui.cpp is missing"
  say "Dear ImGui unpacked into build/deps/imgui"
fi

# --- 3. npm dependencies ----------------------------------------------------------------------------
# Every devDependency of package.json, at the version package-lock.json pins (npm ci).
npm_missing=$(node -e '
  const fs = require("fs");
  const deps = Object.keys(require("./package.json").devDependencies || {});
  console.log(deps.filter((d) => !fs.existsSync("node_modules/" + d + "/package.json")).join(" "));')
if [ -n "$npm_missing" ]; then
  say "installing npm dependencies ($npm_missing)"
  if [ -f package-lock.json ]; then npm ci --no-audit --no-fund --silent; else npm install --no-audit --no-fund --silent; fi \
    || die "npm install failed ($npm_missing)"
fi

say "ok: toolchain, browsers (Chromium, Firefox ESR, WebKitGTK), ImGui 1.86 and the npm clients are present"
