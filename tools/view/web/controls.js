// The page's controls and text: the bar (play, steps, heel strikes, speed,
// slider, views, layout), keyboard shortcuts, the legend with the overlay
// switches, the captions over each viewport and the footer.
'use strict';
hallux.controls = (function () {
  function swatch(colour, shape) {
    return hallux.el('span', { class: 'swatch ' + (shape || ''),
                               style: 'background:' + colour + ';border-color:' + colour });
  }
  function row(colour, shape, text) {
    return hallux.el('div', { class: 'row' }, [swatch(colour, shape), hallux.el('span', { text: text })]);
  }

  function legend(box, doc, scene, redraw) {
    const P = doc.palette;
    const add = function (e) { box.appendChild(e); return e; };
    add(hallux.el('h3', { text: 'Walks' }));
    doc.robots.forEach(function (r, i) {
      add(row(P.robots[i % P.robots.length], 'line',
              r.label + ': ' + r.outcome + ' (' + r.model + (r.has_toes ? ', toe joints' : '') + ')'));
    });
    add(row(P.body, '', 'robot links'));
    add(row(P.toe, '', 'toe links (toe model)'));
    add(hallux.el('h3', { text: 'Overlays' }));
    const toggle = function (layer, title, rows) {
      const box = hallux.el('input', { type: 'checkbox', 'data-layer': layer });
      box.checked = true;
      box.addEventListener('change', function () {
        for (const r of scene.robots) r.marks.layers[layer].visible = box.checked;
        redraw();
      });
      add(hallux.el('label', {}, [box, hallux.el('span', { text: title })]));
      for (const r of rows) add(r);
    };
    const perKn = Math.round(1000 * hallux.overlays.grfScale * 100) / 100;
    toggle('grf', 'ground reaction forces', [
      row(P.grf_foot, '', 'GRF of a foot (sole without the toe link), from its CoP'),
      row(P.grf_toe, '', 'GRF of a toe link'),
      hallux.el('div', { class: 'row', text: 'arrow length ' + perKn + ' m per 1000 N' }),
    ]);
    toggle('markers', 'CoM, ICP, CoP / CMP', [
      row(P.com, 'disc', 'CoM ground projection'),
      row(P.icp, 'disc', 'measured ICP (CoM + CoM velocity / omega)'),
      row(P.icp, 'ring', 'desired ICP (plan)'),
      row(P.cmp, 'disc', 'measured CoP of the net foot wrench = CMP'),
      row(P.cmp, 'ring', 'desired CMP (plan)'),
    ]);
    toggle('footsteps', 'planned footholds', [
      row(P.left_step, 'outline', 'left foot'), row(P.right_step, 'outline', 'right foot'),
    ]);
    toggle('knee', 'knee state (ball at the knee)', doc.knee_states.map(function (name, i) {
      return row(P.knee_states[i], 'disc', name);
    }));
    add(hallux.el('h3', { text: 'Plots' }));
    add(row('rgba(40,40,40,0.85)', 'line', doc.human.description + ', over each complete left stance' +
            (doc.human.has_spread ? ' (band: +- SD)' : '')));
    add(hallux.el('div', { class: 'row', text: 'dotted: heel strikes; click a plot to go to that time' }));
    add(hallux.el('h3', { text: 'Keys' }));
    add(hallux.el('div', { class: 'row', text: 'space play/pause, \u2190 \u2192 one frame, PageUp/PageDown ' +
                                               'previous/next heel strike; drag to orbit, wheel to zoom' }));
  }

  function create(doc, scene, player, redraw) {
    const $ = function (id) { return document.getElementById(id); };
    const slider = $('slider');
    slider.min = doc.t0;
    slider.max = doc.t1;
    // Any value: a grid step would keep the slider off a last frame that is
    // not on it (e.g. 2.999 s); the arrow keys step frames instead.
    slider.step = 'any';
    slider.value = doc.t0;
    slider.addEventListener('input', function () { player.seek(parseFloat(slider.value)); });
    $('play').addEventListener('click', player.toggle);
    $('step-back').addEventListener('click', function () { player.step(-1); });
    $('step-fwd').addEventListener('click', function () { player.step(1); });
    $('prev-strike').addEventListener('click', function () { player.strike(-1); });
    $('next-strike').addEventListener('click', function () { player.strike(1); });
    $('speed').addEventListener('change', function () { player.setSpeed(parseFloat($('speed').value)); });
    const views = document.querySelectorAll('button.view');
    views.forEach(function (b) {
      b.addEventListener('click', function () {
        scene.setView(b.dataset.view);
        views.forEach(function (o) { o.classList.toggle('active', o === b); });
        redraw();
      });
    });
    const layoutButton = $('layout');
    const showLayout = function () {
      layoutButton.textContent = scene.layout() === 'overlay' ? 'side by side' : 'overlay';
      layoutButton.disabled = doc.robots.length < 2;
    };
    layoutButton.addEventListener('click', function () {
      scene.setLayout(scene.layout() === 'overlay' ? 'side-by-side' : 'overlay');
      showLayout();
      redraw();
    });
    showLayout();
    document.addEventListener('keydown', function (e) {
      const t = e.target;  // typing in a field is not a shortcut (the slider's keys are)
      if (t && (t.tagName === 'SELECT' || (t.tagName === 'INPUT' && t.type !== 'range'))) return;
      const keys = { ' ': player.toggle, ArrowLeft: function () { player.step(-1); },
                     ArrowRight: function () { player.step(1); }, PageUp: function () { player.strike(-1); },
                     PageDown: function () { player.strike(1); } };
      if (!keys[e.key]) return;
      e.preventDefault();
      keys[e.key]();
    });
    legend($('legend'), doc, scene, redraw);
    $('about').textContent = 'hallux-view: ' + doc.robots.map(function (r) {
      return r.label + ' ' + r.log + ' (' + r.frames.count + ' frames of ' + r.log_states + ' logged states)';
    }).join('; ') + '. Frames are logged states at up to ' + doc.rate_hz +
      ' per second (exact log times); plots use every state.';

    const captions = $('captions');
    function update(t, viewports) {
      $('play').innerHTML = player.playing() ? '&#x2759;&#x2759;' : '&#x25B6;';
      slider.value = t;
      $('clock').textContent = 't = ' + t.toFixed(3) + ' s';
      captions.textContent = '';
      viewports.forEach(function (vp) {
        vp.robots.forEach(function (r, k) {
          const i = scene.robots.indexOf(r), f = r.frame, ks = r.data.frames.knee_state;
          const knee = function (side) {
            const s = ks[2 * f + side];
            return s >= 0 ? doc.knee_states[s] : '-';
          };
          const text = r.data.label + '   log t = ' + r.data.frames.t[f].toFixed(3) + ' s\n' +
                       'knee L ' + knee(0) + ', R ' + knee(1);
          captions.appendChild(hallux.el('div', {
            class: 'caption', text: text,
            style: 'left:' + (vp.x + 8) + 'px;top:' + (8 + 42 * k) + 'px;border-color:' +
                   doc.palette.robots[i % doc.palette.robots.length],
          }));
        });
      });
    }

    return { update: update };
  }

  return { create: create };
})();
