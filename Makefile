# cdpr: the two commands are `make book` and `make test`; each sets up .venv first.
PYTHON ?= python3.11
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
BOOK_HTML := book/_build/html/index.html
JB_FLAGS  := --config book/_config.yml --toc book/_toc.yml --path-output book -W -n --keep-going
APP_PORT ?= 8866
LAB_PORT ?= 8888

.PHONY: book test lab app clean lint venv vendor readme-figure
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

book: $(STAMP) vendor
	rm -rf book/_build
	$(BIN)/jupyter-book build . $(JB_FLAGS)
	@test -f $(BOOK_HTML)
	@echo "The book is at $(CURDIR)/$(BOOK_HTML)"

# The whole suite: lint, types, the book (executes every notebook; the browser tests read its HTML), pytest.
test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/mypy
	$(MAKE) --no-print-directory book
	$(BIN)/python -m pytest

lab: $(STAMP)
	$(BIN)/jupyter lab --allow-root --no-browser --ip=127.0.0.1 --port=$(LAB_PORT) notebooks

# The explorers (app/*.ipynb) with Voilà on the loopback interface: / lists them, each has its own URL.
# The page template is the project's (app/.jupyter/share/voila/templates/cdpr): Voilà's lab template without its
# Font Awesome links to a CDN, so the apps ask nothing of the internet.
app: $(STAMP)
	@echo "The explorers: index at http://127.0.0.1:$(APP_PORT)/"
	@for nb in app/*.ipynb; do echo "  http://127.0.0.1:$(APP_PORT)/voila/render/$${nb#app/}"; done
	JUPYTER_PATH=$(CURDIR)/app/.jupyter/share $(BIN)/voila app --template=cdpr --no-browser \
	  --Voila.ip=127.0.0.1 --port=$(APP_PORT)

# The README's picture (committed): redraw it after changing the robot drawing.
readme-figure: $(STAMP)
	$(BIN)/python scripts/make_readme_figure.py book/images/robot.png

lint: $(STAMP)
	$(BIN)/ruff check .

clean:
	rm -rf book/_build .pytest_cache .ruff_cache .hypothesis
	find . -name __pycache__ -not -path './$(VENV)/*' -prune -exec rm -rf {} +

