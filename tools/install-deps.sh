#!/usr/bin/env bash
# Installs the Debian bookworm packages monocle needs to build and test,
# skipping apt entirely when everything is already there. Run as root.
set -euo pipefail

packages=(
  g++ cmake ninja-build pkg-config
  libopencv-dev
  libboost-dev libboost-filesystem-dev libboost-program-options-dev
  libyaml-cpp-dev libspdlog-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # GStreamer elements (videotestsrc, appsink) let tests stand in for a camera;
  # the host runs pipelines itself (appsink, the bus), so it builds against them.
  gstreamer1.0-plugins-base libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev
  # --publish sends decisions over MQTT with the Eclipse Paho C++ client
  # (core/publish); its test runs a real broker and subscribes with
  # mosquitto_sub (tests/mqtt_publish.sh). Debian's libpaho-mqttpp-dev does
  # not depend on the C library's headers, nor on libssl-dev, which its CMake
  # package looks for (it was built with SSL): both are named here.
  libpaho-mqttpp-dev libpaho-mqtt-dev libssl-dev mosquitto mosquitto-clients
  # Tests: decision lines are validated against docs/schema/ with the
  # jsonschema module; `script` gives the progress-line test a terminal;
  # the docs' YAML examples are read with python3-yaml (tests/docs_examples.py).
  python3-jsonschema python3-yaml bsdutils
  # The live view's browser test (tests/web/browser.test.mjs): headless
  # Chromium driven by playwright-core, which never downloads a browser.
  chromium
  # The Debian packages: cpack needs dpkg-shlibdeps for their dependencies.
  dpkg-dev
  # The sanitizer and fuzzing stages (tools/run-tests.sh --sanitize): clang's
  # libFuzzer and its sanitizer runtimes; ccache for rebuilds.
  clang libclang-rt-14-dev ccache
  # The style checks (tools/lint.sh; ctest Lint.*).
  clang-format clang-tidy
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -c "install ok installed" >/dev/null; then
    missing+=("$package")
  fi
done

install_packages() {
  if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all ${#packages[@]} packages present"
    return 0
  fi
  echo "install-deps: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: need root to install packages (try: sudo $0)" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
}
install_packages

# The live view's tests (tests/web) run Foxglove's client library and
# playwright-core on Node.js: installed here, at the versions of
# tests/web/package-lock.json, never at test time. No browser is downloaded
# (the test uses Debian's chromium above).
web_tests="$(cd "$(dirname "$0")/.." && pwd)/tests/web"
if ! command -v npm >/dev/null; then
  echo "install-deps: node/npm not found: skipping tests/web (its tests are left out of the build)"
elif [ "$web_tests/node_modules/.package-lock.json" -nt "$web_tests/package-lock.json" ]; then
  echo "install-deps: tests/web npm packages present"
else
  echo "install-deps: npm ci in tests/web"
  (cd "$web_tests" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
fi
