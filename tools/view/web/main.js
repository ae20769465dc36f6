// Puts the page together and draws it on every change of the clock, the
// camera or the window.  window.halluxView is the page's handle for tests
// and for the console.
'use strict';
(function () {
  let doc, scene, plots, player, controls, renderCount = 0, drawing = false;

  function draw() {
    if (drawing) return;  // the camera's own moves while drawing must not draw again
    drawing = true;
    try {
      const t = player.time();
      scene.setTime(t);
      const viewports = scene.render();
      plots.draw(t);
      controls.update(t, viewports);
      ++renderCount;
    } finally {
      drawing = false;
    }
  }

  function start() {
    doc = hallux.data.load();
    const canvas = document.getElementById('scene');
    try {
      scene = hallux.scene.create(canvas, doc);
    } catch (e) {
      throw new Error('cannot show the 3D scene (WebGL unavailable?): ' + e.message);
    }
    player = hallux.player.create(doc, draw);
    plots = hallux.plots.create(document.getElementById('plots'), doc, function (t) { player.seek(t); });
    controls = hallux.controls.create(doc, scene, player, draw);
    scene.controls.addEventListener('change', function () { if (!player.playing()) draw(); });
    window.addEventListener('resize', draw);
    document.title = document.title + ' (' + (doc.t1 - doc.t0).toFixed(2) + ' s)';
    draw();
  }

  try {
    start();
  } catch (e) {
    hallux.fail(e.message);
    console.error('hallux-view: ' + e.message);
  }

  window.halluxView = {
    ready: !!scene && hallux.errors.length === 0,
    errors: hallux.errors,
    labels: doc ? doc.robots.map(function (r) { return r.label; }) : [],
    range: doc ? [doc.t0, doc.t1] : [0, 0],
    rate: doc ? doc.rate_hz : 0,
    strikes: doc ? doc.strikes : [],
    time: function () { return player.time(); },
    setTime: function (t) { player.seek(t); return player.time(); },
    play: function () { player.play(); },
    pause: function () { player.pause(); },
    playing: function () { return player.playing(); },
    frameTime: function (i) { const r = scene.robots[i]; return r.data.frames.t[r.frame]; },
    pelvis: function (i) { return scene.pelvis(i); },
    layout: function () { return scene.layout(); },
    renderCount: function () { return renderCount; },
  };
})();
