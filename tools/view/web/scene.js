// The 3D view: ground, lights, the robots with their overlays, and a camera
// that follows them.  Side by side, each robot gets its own viewport with
// the same camera offset; overlaid, all share one viewport and the robots
// after the first are see-through.  The orbit controls set the camera's
// offset from the followed point; the view buttons set hallux-render's
// side, front and three-quarter offsets.
'use strict';
hallux.scene = (function () {
  THREE.Object3D.DefaultUp.set(0, 0, 1);  // the logs' world: z up, x forward

  // hallux-render's camera (render/src/camera.cpp): azimuth from +x towards
  // +y, elevation 12 deg, 4 m away, 40 deg field of view, target at the
  // pelvis in x and y and at a fixed 0.85 m height.
  const kViews = { side: -90, front: 0, 'three-quarter': -45 };
  const kElevation = 12, kDistance = 4, kFov = 40, kTargetHeight = 0.85;

  function viewOffset(name) {
    const az = kViews[name] * Math.PI / 180, el = kElevation * Math.PI / 180;
    return new THREE.Vector3(Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el))
      .multiplyScalar(kDistance);
  }

  // A square of ground covering the walk, with 0.5 m grid squares.  The
  // grid is a repeated texture, not lines: software WebGL (SwiftShader)
  // drops a whole line whose one end is behind the camera.
  function ground(P, x0, x1, anisotropy) {
    const n = 2 * Math.ceil(Math.max(20, x1 - x0 + 12) / 2), cx = Math.round((x0 + x1) / 2);
    const tile = document.createElement('canvas');
    tile.width = tile.height = 128;
    const c = tile.getContext('2d');
    c.fillStyle = P.ground;
    c.fillRect(0, 0, 128, 128);
    c.fillStyle = P.grid;
    c.fillRect(0, 0, 128, 3);
    c.fillRect(0, 0, 3, 128);
    const texture = new THREE.CanvasTexture(tile);
    texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
    texture.repeat.set(2 * n, 2 * n);
    texture.anisotropy = anisotropy;
    const plane = new THREE.Mesh(new THREE.PlaneBufferGeometry(n, n),
                                 new THREE.MeshLambertMaterial({ map: texture }));
    plane.position.set(cx, 0, 0);
    plane.receiveShadow = true;
    return plane;
  }

  function create(canvas, doc) {
    const P = doc.palette;
    const renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.shadowMap.enabled = true;
    renderer.shadowMap.type = THREE.PCFSoftShadowMap;
    renderer.setScissorTest(true);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(P.sky);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x606060, 0.55));
    // From above, front right, as hallux-render's light; it follows the robots.
    const sun = new THREE.DirectionalLight(0xffffff, 0.75);
    sun.castShadow = true;
    sun.shadow.mapSize.set(2048, 2048);
    const sc = sun.shadow.camera;
    sc.left = -3; sc.right = 3; sc.top = 3; sc.bottom = -3; sc.near = 0.5; sc.far = 15;
    scene.add(sun, sun.target);

    let x0 = Infinity, x1 = -Infinity;
    for (const r of doc.robots) {
      const p = r.frames.poses;
      x0 = Math.min(x0, p[0]);
      x1 = Math.max(x1, p[(r.frames.count - 1) * r.links.length * 7]);
    }
    scene.add(ground(P, x0, x1, renderer.capabilities.getMaxAnisotropy()));

    const geometries = hallux.robotMesh.meshGeometries(doc.meshes);
    const robots = doc.robots.map(function (r) {
      const body = hallux.robotMesh.build(r, geometries, P);
      const marks = hallux.overlays.build(r, doc);
      scene.add(body.group, marks.group);
      return { data: r, body: body, marks: marks, frame: 0 };
    });

    const camera = new THREE.PerspectiveCamera(kFov, 1, 0.05, 100);
    const controls = new THREE.OrbitControls(camera, canvas);
    controls.enableDamping = false;
    controls.target.set(0, 0, kTargetHeight);
    camera.position.copy(controls.target).add(viewOffset('side'));
    controls.update();

    let layout = robots.length > 1 ? 'side-by-side' : 'overlay';
    const offset = new THREE.Vector3(), target = new THREE.Vector3(), world = new THREE.Vector3();

    function follow(list) {
      target.set(0, 0, 0);
      for (const r of list) target.add(r.body.root.position);
      target.divideScalar(list.length);
      target.z = kTargetHeight;
      return target;
    }

    function setLayout(name) {
      layout = name;
      robots.forEach(function (r, i) { r.body.setGhost(name === 'overlay' && i > 0); });
    }
    setLayout(layout);

    function viewports() {
      const w = canvas.clientWidth, h = canvas.clientHeight;
      if (layout === 'overlay') return [{ x: 0, y: 0, w: w, h: h, robots: robots }];
      const n = robots.length;
      return robots.map(function (r, i) {
        const x = Math.round(i * w / n);
        return { x: x, y: 0, w: Math.round((i + 1) * w / n) - x, h: h, robots: [r] };
      });
    }

    function setTime(t) {
      for (const r of robots) {
        r.frame = hallux.data.frameAt(r.data, t);
        r.body.pose(r.frame);
        r.marks.update(r.frame);
      }
    }

    function render() {
      const w = canvas.clientWidth, h = canvas.clientHeight;
      if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) ||
          canvas.height !== Math.floor(h * renderer.getPixelRatio()))
        renderer.setSize(w, h, false);
      const vps = viewports();
      // The orbit controls keep their target on the first viewport's robots.
      const first = follow(vps[0].robots).clone();
      camera.position.add(first.clone().sub(controls.target));
      controls.target.copy(first);
      controls.update();
      offset.copy(camera.position).sub(controls.target);
      for (const vp of vps) {
        const shown = new Set(vp.robots);
        for (const r of robots) {
          r.body.group.visible = shown.has(r);
          r.marks.group.visible = shown.has(r);
        }
        const tgt = follow(vp.robots);
        camera.position.copy(tgt).add(offset);
        camera.lookAt(tgt);
        camera.aspect = vp.w / Math.max(1, vp.h);
        camera.updateProjectionMatrix();
        sun.target.position.copy(tgt);
        sun.position.copy(tgt).add(world.set(3, -2, 6));
        renderer.setViewport(vp.x, vp.y, vp.w, vp.h);
        renderer.setScissor(vp.x, vp.y, vp.w, vp.h);
        renderer.render(scene, camera);
      }
      camera.position.copy(controls.target).add(offset);
      camera.lookAt(controls.target);
      return vps;
    }

    function setView(name) {
      camera.position.copy(controls.target).add(viewOffset(name));
      controls.update();
    }

    return {
      robots: robots,
      controls: controls,
      setTime: setTime,
      render: render,
      setView: setView,
      setLayout: setLayout,
      layout: function () { return layout; },
      viewports: viewports,
      // World position of a robot's root link as drawn (the scene graph).
      pelvis: function (i) {
        robots[i].body.root.updateMatrixWorld(true);
        return robots[i].body.root.getWorldPosition(new THREE.Vector3()).toArray();
      },
    };
  }

  return { create: create, views: Object.keys(kViews) };
})();
