// The embedded data (the JSON of hallux-view's page_data.cpp): typed arrays
// decoded from base64, and per robot the lookups the page needs.
'use strict';
hallux.data = (function () {
  const kinds = { f4: Float32Array, f8: Float64Array, i1: Int8Array, i4: Int32Array, u4: Uint32Array };

  function decode(blob) {
    const bin = atob(blob.b64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    const Kind = kinds[blob.type];
    if (!Kind) throw new Error('hallux-view data: unknown array type ' + blob.type);
    const a = new Kind(bytes.buffer);
    if (a.length !== blob.n) throw new Error('hallux-view data: array of ' + a.length + ' values, expected ' + blob.n);
    return a;
  }

  function robot(r) {
    const frames = {
      count: r.frames.count,
      t: decode(r.frames.t),
      poses: decode(r.frames.poses),
      overlays: decode(r.frames.overlays),
      knee_state: decode(r.frames.knee_state),
      footstep_set: decode(r.frames.footstep_set),
    };
    const series = {};
    for (const k in r.series) series[k] = decode(r.series[k]);
    return Object.assign({}, r, { frames: frames, series: series });
  }

  function load() {
    const doc = JSON.parse(document.getElementById('hallux-data').textContent);
    doc.meshes = doc.meshes.map(function (m) {
      return { key: m.key, positions: decode(m.positions), normals: decode(m.normals), indices: decode(m.indices) };
    });
    doc.robots = doc.robots.map(robot);
    let t0 = Infinity, t1 = -Infinity;
    for (const r of doc.robots) {
      t0 = Math.min(t0, r.frames.t[0]);
      t1 = Math.max(t1, r.frames.t[r.frames.count - 1]);
    }
    doc.t0 = t0;
    doc.t1 = t1;
    // Heel strikes of every robot on the one clock, for the jump buttons.
    doc.strikes = [];
    for (const r of doc.robots) for (const e of r.heel_strikes) doc.strikes.push(e[0]);
    doc.strikes.sort(function (a, b) { return a - b; });
    return doc;
  }

  // The frame a robot shows at time t: its last frame at or before t.
  function frameAt(r, t) { return hallux.lastAtOrBefore(r.frames.t, t); }

  // The time of the nearest frame change of any robot after (dir > 0) or
  // before the frames shown at t; t itself when there is none.
  function stepFrame(doc, t, dir) {
    let best = null;
    for (const r of doc.robots) {
      const ft = r.frames.t, n = r.frames.count, i = hallux.lastAtOrBefore(ft, t);
      const shown = ft[i] <= t + 1e-9;  // false while t is before the robot's first frame
      const c = dir > 0 ? (shown ? (i + 1 < n ? ft[i + 1] : null) : ft[i])
                        : (shown && i > 0 ? ft[i - 1] : null);
      if (c === null) continue;
      if (best === null || (dir > 0 ? c < best : c > best)) best = c;
    }
    return best === null ? t : best;
  }

  return { load: load, frameAt: frameAt, stepFrame: stepFrame };
})();
