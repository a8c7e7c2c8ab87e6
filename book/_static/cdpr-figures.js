/* On a phone the column is about 340 px wide, and a figure drawn for the 690 px desktop column would show its
   10 pt labels at about 7 px. There a figure keeps the width at which its labels show at 9 px and scrolls
   sideways in its box instead (as the wide tables do); at the desktop width nothing changes.
   tests/test_book_browser.py checks both widths. */
(function () {
  const DRAWN_TEXT_PX = 10 * 100 / 72;  // matplotlib's 10 pt labels at the inline backend's 100 dpi
  const MIN_TEXT_PX = 9;
  const phone = window.matchMedia("(max-width: 720px)");
  function fit(img) {
    const least = Math.ceil(img.naturalWidth * MIN_TEXT_PX / DRAWN_TEXT_PX);
    const box = img.parentElement;
    if (!img.naturalWidth || !phone.matches || box.clientWidth >= least) return;
    img.style.maxWidth = "none";
    img.style.width = least + "px";
    box.style.overflowX = "auto";
  }
  function fitAll() {
    document.querySelectorAll("article.bd-article div.cell_output img:not(.widget-image)").forEach(img => {
      if (img.complete) fit(img); else img.addEventListener("load", () => fit(img), {once: true});
    });
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", fitAll); else fitAll();
})();
