// Loaded between require.js and embed-amd.js on pages with widget snapshots (nb_ipywidgets_js in
// book/_config.yml). embed-amd.js finds its icon fonts next to the require.js module
// "@jupyter-widgets/html-manager/dist/libembed-amd"; map that module's folder to the vendored copy
// in _static/vendor/html-manager/ (this file's folder + "vendor/html-manager"), whatever the page's depth.
(function () {
  var staticDir = document.currentScript.src.replace(/[^/]*$/, "");
  window.requirejs.config({ paths: { "@jupyter-widgets/html-manager/dist": staticDir + "vendor/html-manager" } });
})();
