#!/usr/bin/env bash
# What `make test` needs beyond Python 3.11 and make, checked in its first second: Debian's Chromium for the
# real-browser tests (Playwright never downloads a browser), and npm when book/_static/vendor/ does not
# already hold the book's MathJax and widget scripts (scripts/vendor_book_assets.sh fetches them with it).
#   scripts/check_prerequisites.sh          exit 0 when all is there; else say what is missing, end with the
#                                           one line that installs it, exit 1
#   scripts/check_prerequisites.sh --list   print the missing Debian packages, space-separated (.ci/run)
# Environment: CHROMIUM (default /usr/bin/chromium, the browser the tests launch), NPM (default npm),
# VENDOR (default book/_static/vendor).
set -euo pipefail
cd "$(dirname "$0")/.."

CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
NPM=${NPM:-npm}
VENDOR=${VENDOR:-book/_static/vendor}

# bash's `command -v` also names a file that is found but not executable: check the bit too.
runnable() { local path; path=$(command -v "$1" 2>/dev/null) && [ -f "$path" ] && [ -x "$path" ]; }

missing=()
reasons=()
if ! runnable "$CHROMIUM"; then
  missing+=(chromium)
  reasons+=("Chromium at $CHROMIUM: the browser tests drive it")
fi
if ! scripts/vendor_book_assets.sh --check "$VENDOR" && ! runnable "$NPM"; then
  missing+=(npm)
  reasons+=("npm ($NPM): $VENDOR/ lacks the book's MathJax and widget scripts, which npm fetches once")
fi

if [ "${1:-}" = --list ]; then
  echo "${missing[*]}"
  exit 0
fi
[ ${#missing[@]} -eq 0 ] && exit 0
for reason in "${reasons[@]}"; do
  echo "error: make test needs $reason." >&2
done
sudo=$([ "$(id -u)" -eq 0 ] || echo "sudo ")
echo "Install with:  ${sudo}apt-get install ${missing[*]}" >&2
exit 1
