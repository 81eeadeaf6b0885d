#!/usr/bin/env bash
# Install headless Chromium and its WebDriver from Debian's packages (idempotent).
# Used by the browser test (tests/test_browser.py); needs root and the Debian archive.
set -euo pipefail

if [[ -x /usr/bin/chromium && -x /usr/bin/chromedriver ]]; then
  echo "chromium and chromedriver already installed"
else
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends chromium chromium-driver
fi

/usr/bin/chromium --version
/usr/bin/chromedriver --version
