"""``make app``'s index in Chromium: "/" leads to app/index.ipynb, which lists each explorer's title, purpose and
chapter; an explorer opened under the app links back to the index and to its chapter, and never says "make app"."""

from __future__ import annotations

import pytest

from cdpr.explorers.where import _explorers
from conftest import RENDER_TIMEOUT_MS

pytestmark = [pytest.mark.browser, pytest.mark.timeout(600)]


def test_root_leads_to_the_index_with_titles_purposes_and_chapters(app_url, browser):
    pg = browser.new_page(viewport={"width": 1280, "height": 800})
    pg.goto(app_url, timeout=RENDER_TIMEOUT_MS)
    pg.wait_for_selector("text=The cdpr explorers", timeout=RENDER_TIMEOUT_MS)
    assert pg.url.endswith("/voila/render/index.ipynb")
    text = pg.inner_text("body")
    for e in _explorers():
        assert e.title in text and e.purpose in text and e.chapter in text, e.notebook
    hrefs = pg.eval_on_selector_all("a", "els => els.map(a => a.getAttribute('href'))")
    assert {e.notebook for e in _explorers()} <= set(hrefs)
    pg.close()
