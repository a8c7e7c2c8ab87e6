# Jupyter Book 1.x configuration. Built from the repository root (see `make book`):
#   jupyter-book build . --config book/_config.yml --toc book/_toc.yml --path-output book -W -n --keep-going
#
# Conventions for chapter notebooks (the book checks them: -W -n turns any broken reference into an error,
# tests/test_book_browser.py checks the rendered pages in Chromium):
# - Figures: the cell that draws ONE figure carries metadata
#     {"mystnb": {"figure": {"caption": "... (counterpart of the paper's Fig. N)", "name": "fig-<ch>-<short>"}}}
#   and is numbered "Fig. N" book-wide (numfig); refer to it with {numref}`fig-<ch>-<short>`.
# - Equations: a display block labelled like the paper's numbering, unique across the book,
#     $$ L = \sqrt{a^2 + d^2} $$ (eq-2-1)
#   is numbered "(N)" book-wide (math_numfig); refer to it with {eq}`eq-2-1` (renders "Eq. N").
# - Numbers in prose: a visible code cell gathers them, `quoted = {"name": value, ...}`, and ends with
#   `cdpr.report.glue_table(quoted, glue)` (glues each and shows them as a table); {glue:text}`name:.3f` in markdown.
# - Citations: {cite}`castrillon2020` (keys in book/references.bib); book/bibliography.md lists them.
#
# Offline assets: MathJax and the ipywidgets embed scripts are served from book/_static/vendor/
# (gitignored), filled from the npm registry by scripts/vendor_book_assets.sh (`make vendor`, run by
# `make book`). No page loads math or widget code from a CDN.
title: "A parametric cable-driven planar robot, reproduced"
author: "The cdpr authors"
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv", "_build", "**/_build", "**.ipynb_checkpoints", ".pytest_cache", ".hypothesis",
                   ".ruff_cache", ".git", ".ci", "node_modules", "app", "src", "tests", "benchmarks", "scripts",
                   "data", "README.md"]

execute:
  execute_notebooks: force      # always re-run: every number in the book is computed at build time
  timeout: 900                  # seconds per cell: only catches a hang (a slow machine needs several times 180)
  allow_errors: false           # a failing cell fails the build
  stderr_output: severe         # any stderr in a cell is a severe warning, hence an error under -W
  run_in_temp: false

parse:
  myst_enable_extensions: [amsmath, dollarmath, colon_fence, deflist, substitution]

bibtex_bibfiles:
  - book/references.bib

html:
  use_repository_button: false
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  thebe: false

sphinx:
  local_extensions:
    cdpr_book: _ext   # (relative to this file) script de-duplication, the bibliography's label style, kernel transport
    cdpr_api: _ext    # the API chapter's ``cdpr-api`` directive (book/api/), and its completeness check
  # The API chapter: autodoc + autosummary, numpydoc sections rendered by napoleon (it ships with Sphinx).
  extra_extensions: [sphinx.ext.autodoc, sphinx.ext.autosummary, sphinx.ext.napoleon]
  config:
    # Types are read in the numpydoc sections, rendered as text: the signatures show none (their annotations name
    # numpy and typing aliases that no page documents, and -n would flag each), and napoleon links no type.
    autodoc_typehints: none
    autodoc_member_order: bysource
    autosummary_generate: false       # the tables link to the entries on the same page; no stub files
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    napoleon_use_param: false
    napoleon_use_rtype: false
    napoleon_use_ivar: false          # Attributes as attribute entries: targets for :attr: references
    # Offline, hence no intersphinx: references to other libraries stay text, and so do the types of the numpydoc
    # Attributes sections ("(n,) ndarray"); every reference to a cdpr name must resolve (book/_ext/cdpr_api.py).
    nitpick_ignore_regex:
      - ["py:.*", "(numpy|np|scipy|control|ct|matplotlib|sympy|ipywidgets|pathlib|collections|typing)(\\..*)?"]
      - ["py:class", "(?!cdpr\\.).*"]
    numfig: true
    math_numfig: true
    math_eqref_format: "Eq. {number}"
    numfig_secnum_depth: 0
    nb_merge_streams: true
    nb_execution_raise_on_error: true
    bibtex_reference_style: author_year
    bibtex_default_style: authoryear   # list labels like the citations (style registered in _ext/cdpr_book.py)
    suppress_warnings: ["mystnb.unknown_mime_type"]
    # MathJax typesets only inside these classes; adding cell_output makes $$...$$ in HTML/markdown outputs
    # (e.g. python-control's TransferFunction) render as math, as in Jupyter.
    nb_render_markdown_format: myst  # markdown outputs (cdpr.ComparisonTable) with tables and math; commonmark has neither
    myst_mathjax_classes: "tex2jax_process|mathjax_process|math|output_area|cell_output"
    # Local copies of the browser assets (relative paths are relative to the HTML's _static/).
    html_static_path: ["book/_static"]
    html_css_files: ["cdpr.css"]      # pages that fit the column at 1280 px (code, tables, images)
    html_js_files: ["cdpr-figures.js"]  # on a phone a figure keeps the width at which its labels show 9 px
    mathjax_path: "vendor/mathjax/tex-mml-chtml.js"
    # Loaded only on pages whose notebook stored widget state (nbclient's store_widget_state, on by default);
    # widgets-offline.js (committed, in book/_static/) points require.js at the vendored html-manager.
    # data-jupyter-widgets-cdn points at a local folder that does not exist: a third-party widget module
    # would then fail loudly in the browser test instead of being fetched from jsDelivr.
    nb_ipywidgets_js:
      "vendor/requirejs/require.js": {}
      "widgets-offline.js": {}
      "vendor/html-manager/embed-amd.js":
        "data-jupyter-widgets-cdn": "_static/vendor/no-cdn/"
