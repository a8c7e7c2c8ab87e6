# cdpr: the two commands are `make book` and `make test`; each sets up .venv first.
PYTHON ?= python3.11
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
BOOK_HTML := book/_build/html/index.html
JB_FLAGS  := --config book/_config.yml --toc book/_toc.yml --path-output book -W -n --keep-going
APP_PORT ?= 8866
LAB_PORT ?= 8888
# The browser the tests launch (exported: tests/browser_support.py reads it); `make test` checks for it first.
CHROMIUM ?= /usr/bin/chromium
export CHROMIUM

.PHONY: book test prerequisites lab app clean lint venv vendor readme-figure
.DEFAULT_GOAL := book

# (Re)create the virtual environment when it is missing or older than requirements.txt (which pins every
# dependency and installs this package editable, so pyproject.toml edits need no new venv).
$(STAMP): requirements.txt
	@command -v $(PYTHON) >/dev/null || { echo "error: $(PYTHON) not found (Python 3.11 is required)"; exit 1; }
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	touch $@

venv: $(STAMP)

# MathJax and the ipywidgets embed scripts, fetched once from the npm registry into book/_static/vendor/
# (gitignored; versions pinned in the script). Without npm and without a filled folder this stops with
# an explanation: the book never falls back to a CDN.
vendor:
	@scripts/vendor_book_assets.sh book/_static/vendor

book: vendor $(STAMP)
	rm -rf book/_build
	$(BIN)/jupyter-book build . $(JB_FLAGS)
	@test -f $(BOOK_HTML)
	@echo "The book is at $(CURDIR)/$(BOOK_HTML)"

# What `make test` needs besides Python 3.11 and make (Chromium; npm while book/_static/vendor/ is empty),
# checked before anything else: a missing one stops the run at once with the line that installs it.
prerequisites:
	@scripts/check_prerequisites.sh

# The whole suite: lint, types, the book (executes every notebook; the browser tests read its HTML), pytest.
# Waits in the tests scale with CDPR_TEST_TIMEOUT_SCALE (tests/conftest.py): on a slow machine, e.g.
# `CDPR_TEST_TIMEOUT_SCALE=5 make test`.
test: prerequisites
	@$(MAKE) --no-print-directory venv
	$(BIN)/ruff check .
	$(BIN)/mypy
	$(MAKE) --no-print-directory book
	$(BIN)/python -m pytest

# JupyterLab on the chapters, their MyST prose rendered by jupyterlab-myst. The token is made here (a new one each
# run, or LAB_TOKEN=...) so that the printed address logs straight in; `jupyter server list` shows it too.
ifndef LAB_TOKEN
LAB_TOKEN := $(shell od -An -N16 -tx1 /dev/urandom | tr -d ' \n')
endif
lab: $(STAMP)
	@echo "JupyterLab: http://127.0.0.1:$(LAB_PORT)/lab?token=$(LAB_TOKEN)"
	$(BIN)/jupyter lab --allow-root --no-browser --ip=127.0.0.1 --port=$(LAB_PORT) \
	  --IdentityProvider.token=$(LAB_TOKEN) notebooks

# The explorers (app/*.ipynb) with Voilà on the loopback interface: / lists them, each has its own URL.
# The page template is the project's (app/.jupyter/share/voila/templates/cdpr): Voilà's lab template without its
# Font Awesome links to a CDN, so the apps ask nothing of the internet. app/.jupyter/voila.json gives a busy or
# slow machine time: a kernel may take 300 s to start, and its outputs 120 s to arrive after a cell (Voilà's 4 s
# default drops a late explorer, and the page shows nothing).
# Each notebook has one kernel preheated (voila.json: it has run the explorer before the page is asked for, and
# a new one heats up behind it); CDPR_APP=1 tells the explorers they run here (links to the index and the book
# instead of "run it live"). A built book is copied where Voilà serves it (the template's static/book/), so that
# each explorer links to its chapter.
APP_BOOK := app/.jupyter/share/voila/templates/cdpr/static/book
app: $(STAMP)
	@rm -rf $(APP_BOOK)
	@if [ -f $(BOOK_HTML) ]; then mkdir -p $(APP_BOOK) && cp -a book/_build/html/. $(APP_BOOK)/ && rm -rf $(APP_BOOK)/_sources; \
	  else echo "(no built book: the explorers' chapter links need make book first)"; fi
	@echo "The explorers: index at http://127.0.0.1:$(APP_PORT)/voila/render/index.ipynb"
	@for nb in app/*.ipynb; do echo "  http://127.0.0.1:$(APP_PORT)/voila/render/$${nb#app/}"; done
	CDPR_APP=1 JUPYTER_PATH=$(CURDIR)/app/.jupyter/share JUPYTER_CONFIG_PATH=$(CURDIR)/app/.jupyter \
	  $(BIN)/voila app --template=cdpr --no-browser --Voila.ip=127.0.0.1 --port=$(APP_PORT)

# The README's picture (committed): redraw it after changing the robot drawing.
readme-figure: $(STAMP)
	$(BIN)/python scripts/make_readme_figure.py book/images/robot.png

lint: $(STAMP)
	$(BIN)/ruff check .

clean:
	rm -rf book/_build .pytest_cache .ruff_cache .hypothesis
	find . -name __pycache__ -not -path './$(VENV)/*' -prune -exec rm -rf {} +

