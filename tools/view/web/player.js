// The one clock all robots and plots follow: play at a speed, pause, seek,
// step one frame, jump to heel strikes.  It only keeps time; `onChange`
// (main.js) draws.
'use strict';
hallux.player = (function () {
  function create(doc, onChange) {
    let t = doc.t0, playing = false, speed = 1, last = null;

    function set(x) {
      t = hallux.clamp(x, doc.t0, doc.t1);
      onChange(t);
    }

    function tick(now) {
      if (!playing) return;
      if (last !== null) {
        // At most 0.2 s of wall time per frame: where drawing is slow
        // (software WebGL) the replay slows down instead of jumping.
        const next = t + Math.min(0.2, (now - last) / 1000) * speed;
        if (next >= doc.t1) {
          playing = false;
          set(doc.t1);
          return;
        }
        set(next);
      }
      last = now;
      requestAnimationFrame(tick);
    }

    function play() {
      if (playing) return;
      if (t >= doc.t1) t = doc.t0;
      playing = true;
      last = null;
      onChange(t);
      requestAnimationFrame(tick);
    }

    function pause() {
      playing = false;
      onChange(t);
    }

    // The first heel strike after (dir > 0) or before t, of any robot.
    function strike(dir) {
      const s = doc.strikes;
      if (dir > 0) { for (const x of s) if (x > t + 1e-6) return x; }
      else { for (let i = s.length - 1; i >= 0; --i) if (s[i] < t - 1e-6) return s[i]; }
      return t;
    }

    // Moving the clock by hand stops playing.
    function moveTo(x) {
      playing = false;
      set(x);
    }

    return {
      time: function () { return t; },
      playing: function () { return playing; },
      speed: function () { return speed; },
      setSpeed: function (s) { speed = s; },
      seek: moveTo,
      play: play,
      pause: pause,
      toggle: function () { if (playing) pause(); else play(); },
      step: function (dir) { moveTo(hallux.data.stepFrame(doc, t, dir)); },
      strike: function (dir) { moveTo(strike(dir)); },
    };
  }

  return { create: create };
})();
