#!/usr/bin/env bash
# Fetch the book's browser assets from the npm registry into book/_static/vendor/ (gitignored),
# so the rendered book shows math and widget snapshots without any CDN:
#   mathjax/       MathJax 3 (es5 build: tex-mml-chtml.js, its input/output components and fonts)
#   requirejs/     require.js, which the ipywidgets embed script needs
#   html-manager/  @jupyter-widgets/html-manager's embed-amd.js (+ its font files)
# Sphinx copies book/_static/ into the HTML (html_static_path in book/_config.yml).
#
# Runs npm only when the folder is missing or was filled with other versions. Without npm it
# stops with an error rather than falling back to a CDN: a book that silently needs the internet
# is what this script exists to prevent. Usage: scripts/vendor_book_assets.sh [--check] [DEST]
# (--check: fetch nothing, exit 0 when DEST already holds the wanted versions, 1 otherwise).
set -euo pipefail

CHECK=0
if [ "${1:-}" = --check ]; then CHECK=1; shift; fi

MATHJAX=mathjax@3.2.2
HTML_MANAGER=@jupyter-widgets/html-manager@1.0.15
REQUIREJS=requirejs@2.3.8
WANTED="$MATHJAX $HTML_MANAGER $REQUIREJS"

DEST=${1:-book/_static/vendor}
STAMP="$DEST/VERSIONS"

if [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$WANTED" ]; then
  exit 0
fi
[ "$CHECK" -eq 0 ] || exit 1

if ! command -v npm >/dev/null 2>&1; then
  cat >&2 <<EOF
error: npm not found, and $DEST/ does not hold $WANTED.
  The book serves MathJax and the ipywidgets embed scripts from local files so that it works
  offline; they are fetched once from the npm registry at build time. Either
    - install Node.js and npm (Debian/Ubuntu: apt-get install npm), then run make book again, or
    - copy a filled $DEST/ (with its VERSIONS file) from a machine that has npm.
  There is no CDN fallback by design.
EOF
  exit 1
fi

echo "vendor: fetching $WANTED from the npm registry into $DEST/"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
if ! npm install --prefix "$TMP" --no-save --no-package-lock --ignore-scripts --no-audit --no-fund \
      --loglevel=error $WANTED >"$TMP/npm.log" 2>&1; then
  cat "$TMP/npm.log" >&2
  echo "error: npm could not install $WANTED (is the npm registry reachable?)" >&2
  exit 1
fi

NM="$TMP/node_modules"
STAGE="$TMP/vendor"
mkdir -p "$STAGE/mathjax/output" "$STAGE/requirejs" "$STAGE/html-manager"
# MathJax: the combined component Sphinx loads, plus what it loads on demand
# (TeX extensions via autoload, CHTML fonts, the menu's accessibility modules).
cp "$NM/mathjax/es5/tex-mml-chtml.js" "$STAGE/mathjax/"
cp -r "$NM/mathjax/es5/input" "$NM/mathjax/es5/a11y" "$NM/mathjax/es5/sre" "$NM/mathjax/es5/ui" \
      "$NM/mathjax/es5/adaptors" "$STAGE/mathjax/"
cp -r "$NM/mathjax/es5/output/chtml" "$STAGE/mathjax/output/"
cp "$NM/mathjax/LICENSE" "$STAGE/mathjax/"
cp "$NM/requirejs/require.js" "$STAGE/requirejs/"
# embed-amd.js loads its icon fonts relative to itself: keep the whole dist/ minus the other bundles.
find "$NM/@jupyter-widgets/html-manager/dist" -maxdepth 1 -type f \
     ! -name '*.map' ! -name 'embed.js' ! -name 'embed.js.LICENSE.txt' ! -name 'libembed-amd.js' \
     -exec cp {} "$STAGE/html-manager/" \;
echo "$WANTED" >"$STAGE/VERSIONS"

rm -rf "$DEST"
mkdir -p "$(dirname "$DEST")"
mv "$STAGE" "$DEST"
echo "vendor: $(du -sh "$DEST" | cut -f1) in $DEST/ ($WANTED)"
