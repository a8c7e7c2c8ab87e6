// Loaded between require.js and embed-amd.js on pages with widget snapshots (nb_ipywidgets_js in
// book/_config.yml).
// 1. embed-amd.js finds its icon fonts next to the require.js module
//    "@jupyter-widgets/html-manager/dist/libembed-amd"; map that module's folder to the vendored copy
//    in _static/vendor/html-manager/ (this file's folder + "vendor/html-manager"), whatever the page's depth.
// 2. The widgets typeset their labels through MathJax 2's MathJax.Hub.Queue; the book loads MathJax 3,
//    which has no Hub. Give it one that forwards to MathJax 3's typesetPromise.
(function () {
  var staticDir = document.currentScript.src.replace(/[^/]*$/, "");
  // Every bundled @jupyter-widgets module (controls, base, ...) computes its public path from its own
  // module URL too: map the whole scope there, so icon fonts (FileUpload, buttons) load from the vendored copy.
  window.requirejs.config({ paths: { "@jupyter-widgets/html-manager/dist": staticDir + "vendor/html-manager",
                                     "@jupyter-widgets": staticDir + "vendor/html-manager" } });

  var hub = {
    Queue: function (job) {
      var mj = window.MathJax;
      var element = job && job[2];
      if (mj && mj.startup && mj.startup.promise && mj.typesetPromise) {
        mj.startup.promise.then(function () { return mj.typesetPromise(element ? [element] : undefined); });
      }
    },
  };
  function install() {
    if (window.MathJax && !window.MathJax.Hub) window.MathJax.Hub = hub;
  }
  install();  // the MathJax 3 configuration object, before MathJax itself has loaded
  var tries = 0;
  var timer = setInterval(function () {  // and the MathJax object that replaces it once loaded
    install();
    if ((window.MathJax && window.MathJax.typesetPromise) || ++tries > 200) clearInterval(timer);
  }, 25);
})();
