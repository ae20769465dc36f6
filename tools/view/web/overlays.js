// The overlays of hallux-render, per robot: GRF arrows per foot and toe link
// from their CoP, ground markers (CoM, measured/desired ICP, measured CoP =
// CMP, desired CMP), the planned footholds and the knee state.  Ground
// marks are drawn twice: normally, and faintly through the robot, so what a
// foot hides still shows.
'use strict';
hallux.overlays = (function () {
  const kGrfScale = 0.0005;  // m of arrow per N (hallux-render's --grf-scale default)
  const kShaft = 0.012, kHead = 0.03;
  const up = new THREE.Vector3(0, 1, 0);

  function basic(colour, xray) {
    return new THREE.MeshBasicMaterial({
      color: colour, side: THREE.DoubleSide, transparent: xray, opacity: xray ? 0.35 : 1,
      depthTest: !xray, depthWrite: !xray,
    });
  }

  // A mark on the ground and its see-through twin, in one group.
  function groundMark(geometry, colour, z) {
    const g = new THREE.Group();
    g.add(new THREE.Mesh(geometry, basic(colour, false)));
    const xray = new THREE.Mesh(geometry, basic(colour, true));
    xray.renderOrder = 10;
    g.add(xray);
    g.position.z = z;
    return g;
  }

  function arrow(colour) {
    const m = new THREE.MeshPhongMaterial({ color: colour, shininess: 20 });
    const shaft = new THREE.Mesh(new THREE.CylinderBufferGeometry(kShaft, kShaft, 1, 12).translate(0, 0.5, 0), m);
    const head = new THREE.Mesh(new THREE.ConeBufferGeometry(kHead, 1, 16).translate(0, 0.5, 0), m);
    const g = new THREE.Group();
    g.add(shaft, head);
    const dir = new THREE.Vector3();
    g.userData.set = function (x, y, fx, fy, fz) {
      const len = Math.hypot(fx, fy, fz) * kGrfScale;
      g.visible = len > 1e-3;  // NaN (no contact) fails too
      if (!g.visible) return;
      const h = Math.min(0.08, 0.4 * len);
      g.position.set(x, y, 0);
      g.quaternion.setFromUnitVectors(up, dir.set(fx, fy, fz).normalize());
      shaft.scale.set(1, len - h, 1);
      head.scale.set(1, h, 1);
      head.position.set(0, len - h, 0);
    };
    return g;
  }

  // A footprint outline (sole rectangle, 12 mm wide line) as a flat mesh.
  function outlineGeometry(length, width) {
    const w = 0.006, hx = length / 2, hy = width / 2;
    const rect = function (a, b) {
      const s = new THREE.Shape();
      s.moveTo(-a, -b); s.lineTo(a, -b); s.lineTo(a, b); s.lineTo(-a, b); s.lineTo(-a, -b);
      return s;
    };
    const outer = rect(hx + w, hy + w);
    outer.holes.push(rect(hx - w, hy - w));
    return new THREE.ShapeBufferGeometry(outer);
  }

  function build(robot, doc) {
    const P = doc.palette, L = doc.overlay;
    const layers = { grf: new THREE.Group(), markers: new THREE.Group(), footsteps: new THREE.Group(),
                     knee: new THREE.Group() };
    const group = new THREE.Group();
    for (const k in layers) group.add(layers[k]);

    const arrows = [P.grf_foot, P.grf_toe, P.grf_foot, P.grf_toe].map(arrow);
    for (const a of arrows) layers.grf.add(a);

    const disc = new THREE.CircleBufferGeometry(0.04, 24), ring = new THREE.RingBufferGeometry(0.055, 0.08, 32);
    // Stacked a millimetre apart, the measured (filled) ones on top.
    const marks = {
      cmp_des: groundMark(ring, P.cmp, 0.004), icp_des: groundMark(ring, P.icp, 0.005),
      com: groundMark(disc, P.com, 0.006), cop: groundMark(disc, P.cmp, 0.007), icp: groundMark(disc, P.icp, 0.008),
    };
    for (const k in marks) layers.markers.add(marks[k]);

    const outline = outlineGeometry(robot.foot.length, robot.foot.width);
    let most = 0;
    for (const s of robot.footstep_sets) most = Math.max(most, s.length);
    const steps = [];
    for (let i = 0; i < most; ++i) {
      const s = { left: groundMark(outline, P.left_step, 0.003), right: groundMark(outline, P.right_step, 0.003) };
      layers.footsteps.add(s.left, s.right);
      steps.push(s);
    }
    let shownSet = -2;

    const kneeGeometry = new THREE.SphereBufferGeometry(0.05, 16, 12);
    const kneeMaterials = P.knee_states.map(function (c) {
      return new THREE.MeshBasicMaterial({ color: c, depthTest: false, transparent: true, opacity: 0.9 });
    });
    const knees = [0, 1].map(function () {
      const m = new THREE.Mesh(kneeGeometry, kneeMaterials[0]);
      m.renderOrder = 20;  // over the leg that contains it
      layers.knee.add(m);
      return m;
    });

    function showFootsteps(set) {
      if (set === shownSet) return;
      shownSet = set;
      const list = set >= 0 ? robot.footstep_sets[set] : [];
      steps.forEach(function (s, i) {
        const f = list[i];
        s.left.visible = !!f && f.side === 0;
        s.right.visible = !!f && f.side !== 0;
        if (!f) return;
        const m = f.side === 0 ? s.left : s.right;
        m.position.set(f.p[0], f.p[1], f.p[2] + 0.003);
        m.quaternion.set(f.q[1], f.q[2], f.q[3], f.q[0]).normalize();
      });
    }

    const o = robot.frames.overlays, ks = robot.frames.knee_state, fs = robot.frames.footstep_set;
    function update(frame) {
      const b = frame * L.floats;
      for (const k in marks) {
        const x = o[b + L[k]], y = o[b + L[k] + 1];
        marks[k].visible = !isNaN(x) && !isNaN(y);
        marks[k].position.x = x;
        marks[k].position.y = y;
      }
      arrows.forEach(function (a, i) {
        const w = b + L.wrench + L.wrench_stride * i;
        a.userData.set(o[w], o[w + 1], o[w + 2], o[w + 3], o[w + 4]);
      });
      knees.forEach(function (m, side) {
        const s = ks[2 * frame + side], k = b + L.knee + 3 * side;
        m.visible = s >= 0 && s < kneeMaterials.length && !isNaN(o[k]);
        if (!m.visible) return;
        m.material = kneeMaterials[s];
        m.position.set(o[k], o[k + 1], o[k + 2]);
      });
      showFootsteps(fs[frame]);
    }

    return { group: group, layers: layers, update: update };
  }

  return { build: build, grfScale: kGrfScale };
})();
