# Jupyter Book 1.x configuration. Built from the repository root:
#   jupyter-book build . --config book/_config.yml --toc book/_toc.yml --path-output book -W -n --keep-going
title: "A parametric cable-driven planar robot, reproduced"
author: "The cdpr authors"
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv", "_build", "**/_build", "**.ipynb_checkpoints", ".pytest_cache", ".hypothesis",
                   ".ruff_cache", ".git", ".ci", "node_modules", "app", "src", "tests", "benchmarks", "scripts",
                   "data", "README.md"]

execute:
  execute_notebooks: force      # always re-run: every number in the book is computed at build time
  timeout: 180                  # seconds per cell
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
  config:
    numfig: true
    math_numfig: true
    math_eqref_format: "Eq. {number}"
    numfig_secnum_depth: 0
    nb_merge_streams: true
    nb_execution_raise_on_error: true
    bibtex_reference_style: author_year
    suppress_warnings: ["mystnb.unknown_mime_type"]
