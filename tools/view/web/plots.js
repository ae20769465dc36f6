// The linked plots under the scene: every robot's series against the one
// clock, the human GRF (BW, laid over each complete left stance) under the
// robot's, heel strikes dotted, a cursor at the current time.  Clicking or
// dragging in a plot moves the clock there.
'use strict';
hallux.plots = (function () {
  const kMargin = { left: 54, right: 12, top: 18, bottom: 18 };

  const kPlots = [
    { key: 'knee_left', title: 'left knee angle', unit: 'rad', digits: 3 },
    { key: 'com_z', title: 'CoM height', unit: 'm', digits: 3 },
    { key: 'grf_z_bw', title: 'left foot vertical GRF (sole + toe link)', unit: 'BW', digits: 2,
      human: ['vertical_mean', 'vertical_sd'] },
    { key: 'grf_x_bw', title: 'left foot fore-aft GRF (+ forward)', unit: 'BW', digits: 2,
      human: ['fore_aft_mean', 'fore_aft_sd'] },
  ];

  function niceStep(range, count) {
    const raw = range / Math.max(1, count), mag = Math.pow(10, Math.floor(Math.log10(raw)));
    for (const m of [1, 2, 2.5, 5, 10]) if (m * mag >= raw) return m * mag;
    return 10 * mag;
  }

  // The human curve over one stance: [t, mean, sd] per profile sample.
  function humanOver(human, keys, on, off) {
    const p = human.percent, mean = human[keys[0]], sd = human[keys[1]];
    return p.map(function (x, i) { return [on + x / 100 * (off - on), mean[i], sd[i]]; });
  }

  function create(container, doc, onSeek) {
    const colours = doc.palette.robots;
    const plots = kPlots.map(function (spec) {
      const canvas = hallux.el('canvas', { 'data-plot': spec.key, title: 'click to jump to that time' });
      container.appendChild(canvas);
      const p = { spec: spec, canvas: canvas, cache: document.createElement('canvas'), lo: 0, hi: 1 };
      range(p);
      hookSeek(p);
      return p;
    });

    // The y range holds 99 % of the robots' samples and the whole human
    // band: the force spikes of a touchdown (a few ms) are clipped rather
    // than squeezing the rest of the stance into a few pixels.
    function range(p) {
      const all = [];
      for (const r of doc.robots) {
        const v = r.series[p.spec.key];
        for (let i = 0; i < v.length; ++i) if (v[i] === v[i]) all.push(v[i]);
      }
      all.sort(function (a, b) { return a - b; });
      let lo = all.length ? all[Math.floor(0.005 * (all.length - 1))] : 0;
      let hi = all.length ? all[Math.ceil(0.995 * (all.length - 1))] : 1;
      if (p.spec.human) {
        const m = doc.human[p.spec.human[0]], s = doc.human[p.spec.human[1]];
        for (let i = 0; i < m.length; ++i) { lo = Math.min(lo, m[i] - s[i]); hi = Math.max(hi, m[i] + s[i]); }
      }
      if (!(hi > lo)) { lo -= 0.5; hi += 0.5; }
      const pad = 0.08 * (hi - lo);
      p.lo = lo - pad;
      p.hi = hi + pad;
    }

    function xOf(p, t) {
      const w = p.width - kMargin.left - kMargin.right;
      return kMargin.left + (t - doc.t0) / Math.max(1e-9, doc.t1 - doc.t0) * w;
    }
    function yOf(p, v) {
      const h = p.height - kMargin.top - kMargin.bottom;
      return kMargin.top + (p.hi - v) / (p.hi - p.lo) * h;
    }
    function tOf(p, x) {
      const w = p.width - kMargin.left - kMargin.right;
      return hallux.clamp(doc.t0 + (x - kMargin.left) / w * (doc.t1 - doc.t0), doc.t0, doc.t1);
    }

    function hookSeek(p) {
      const seek = function (e) {
        const box = p.canvas.getBoundingClientRect();
        onSeek(tOf(p, (e.clientX - box.left) * p.width / box.width));
      };
      p.canvas.addEventListener('pointerdown', function (e) {
        p.canvas.setPointerCapture(e.pointerId);
        seek(e);
      });
      p.canvas.addEventListener('pointermove', function (e) { if (e.buttons & 1) seek(e); });
    }

    // Axes, human band, series and gait events: drawn again only on resize.
    function drawStatic(p) {
      const c = p.cache.getContext('2d'), dpr = window.devicePixelRatio || 1;
      c.setTransform(dpr, 0, 0, dpr, 0, 0);
      c.clearRect(0, 0, p.width, p.height);
      c.font = '11px system-ui, sans-serif';
      c.fillStyle = '#555';
      c.strokeStyle = '#e3e3e3';
      c.lineWidth = 1;
      const ystep = niceStep(p.hi - p.lo, 4);
      c.textAlign = 'right';
      c.textBaseline = 'middle';
      for (let v = Math.ceil(p.lo / ystep) * ystep; v <= p.hi; v += ystep) {
        const y = yOf(p, v);
        c.beginPath(); c.moveTo(kMargin.left, y); c.lineTo(p.width - kMargin.right, y); c.stroke();
        c.fillText(+v.toFixed(3) + '', kMargin.left - 4, y);
      }
      const tstep = niceStep(doc.t1 - doc.t0, 12);
      c.textAlign = 'center';
      c.textBaseline = 'top';
      for (let t = Math.ceil(doc.t0 / tstep) * tstep; t <= doc.t1 + 1e-9; t += tstep) {
        const x = xOf(p, t);
        c.beginPath(); c.moveTo(x, kMargin.top); c.lineTo(x, p.height - kMargin.bottom); c.stroke();
        c.fillText(+t.toFixed(2) + ' s', x, p.height - kMargin.bottom + 3);
      }
      c.save();
      c.beginPath();
      c.rect(kMargin.left, kMargin.top, p.width - kMargin.left - kMargin.right,
             p.height - kMargin.top - kMargin.bottom);
      c.clip();
      if (p.spec.human) drawHuman(c, p);
      doc.robots.forEach(function (r, i) {
        const colour = colours[i % colours.length];
        c.strokeStyle = colour;
        c.globalAlpha = 0.35;
        c.setLineDash([2, 3]);
        for (const e of r.heel_strikes) {
          const x = xOf(p, e[0]);
          c.beginPath(); c.moveTo(x, kMargin.top); c.lineTo(x, p.height - kMargin.bottom); c.stroke();
        }
        c.setLineDash([]);
        c.globalAlpha = 1;
        c.lineWidth = 1.5;
        const t = r.series.t, v = r.series[p.spec.key];
        c.beginPath();
        let pen = false;
        for (let k = 0; k < t.length; ++k) {
          if (v[k] !== v[k]) { pen = false; continue; }
          const x = xOf(p, t[k]), y = yOf(p, v[k]);
          if (pen) c.lineTo(x, y); else c.moveTo(x, y);
          pen = true;
        }
        c.stroke();
        c.lineWidth = 1;
      });
      c.restore();
      c.fillStyle = '#222';
      c.textAlign = 'left';
      c.textBaseline = 'top';
      c.font = '600 11px system-ui, sans-serif';
      c.fillText(p.spec.title + ' [' + p.spec.unit + ']', kMargin.left + 4, 2);
    }

    function drawHuman(c, p) {
      const h = doc.human;
      c.fillStyle = 'rgba(90, 90, 90, 0.18)';
      c.strokeStyle = 'rgba(40, 40, 40, 0.85)';
      c.lineWidth = 1.5;
      c.setLineDash([6, 3]);
      for (const r of doc.robots) {
        for (const st of r.left_stances) {
          const pts = humanOver(h, p.spec.human, st[0], st[1]);
          if (h.has_spread) {
            c.beginPath();
            pts.forEach(function (q, i) { (i ? c.lineTo : c.moveTo).call(c, xOf(p, q[0]), yOf(p, q[1] + q[2])); });
            for (let i = pts.length - 1; i >= 0; --i) c.lineTo(xOf(p, pts[i][0]), yOf(p, pts[i][1] - pts[i][2]));
            c.closePath();
            c.fill();
          }
          c.beginPath();
          pts.forEach(function (q, i) { (i ? c.lineTo : c.moveTo).call(c, xOf(p, q[0]), yOf(p, q[1])); });
          c.stroke();
        }
      }
      c.setLineDash([]);
      c.lineWidth = 1;
    }

    function layout(p) {
      const dpr = window.devicePixelRatio || 1;
      const w = p.canvas.clientWidth, h = p.canvas.clientHeight;
      if (w === p.width && h === p.height) return;
      p.width = w;
      p.height = h;
      for (const c of [p.canvas, p.cache]) {
        c.width = Math.max(1, Math.round(w * dpr));
        c.height = Math.max(1, Math.round(h * dpr));
      }
      drawStatic(p);
    }

    // The cursor and each robot's value at time t.
    function draw(t) {
      for (const p of plots) {
        layout(p);
        const c = p.canvas.getContext('2d'), dpr = window.devicePixelRatio || 1;
        c.setTransform(1, 0, 0, 1, 0, 0);
        c.clearRect(0, 0, p.canvas.width, p.canvas.height);
        c.drawImage(p.cache, 0, 0);
        c.setTransform(dpr, 0, 0, dpr, 0, 0);
        const x = xOf(p, t);
        c.strokeStyle = '#111';
        c.lineWidth = 1;
        c.beginPath(); c.moveTo(x, kMargin.top); c.lineTo(x, p.height - kMargin.bottom); c.stroke();
        c.font = '11px system-ui, sans-serif';
        c.textAlign = 'right';
        c.textBaseline = 'top';
        let right = p.width - kMargin.right - 2;
        for (let i = doc.robots.length - 1; i >= 0; --i) {
          const r = doc.robots[i], v = r.series[p.spec.key][hallux.lastAtOrBefore(r.series.t, t)];
          const text = r.label + ' ' + (v === v ? v.toFixed(p.spec.digits) : '-');
          c.fillStyle = colours[i % colours.length];
          c.fillText(text, right, 2);
          right -= c.measureText(text).width + 12;
        }
      }
    }

    return { draw: draw, plots: plots, keys: kPlots.map(function (s) { return s.key; }) };
  }

  return { create: create };
})();
