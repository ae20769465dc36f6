// A robot as three.js objects: one group per drawn link (posed every frame
// from the frames' poses), holding its meshes or URDF primitives.
'use strict';
hallux.robotMesh = (function () {
  // BufferGeometries of the page's meshes, built once and shared by robots.
  function meshGeometries(meshes) {
    return meshes.map(function (m) {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(m.positions, 3));
      g.setAttribute('normal', new THREE.BufferAttribute(m.normals, 3));
      const few = m.positions.length / 3 < 65536;  // 16-bit indices need no WebGL extension
      g.setIndex(new THREE.BufferAttribute(few ? new Uint16Array(m.indices) : m.indices, 1));
      g.computeBoundingSphere();
      return g;
    });
  }

  function primitive(p) {
    if (p.box) return new THREE.BoxBufferGeometry(p.box[0], p.box[1], p.box[2]);
    if (p.sphere !== undefined) return new THREE.SphereBufferGeometry(p.sphere, 20, 14);
    if (p.cylinder) {
      // URDF cylinders run along z, three.js's along y.
      const g = new THREE.CylinderBufferGeometry(p.cylinder[0], p.cylinder[0], p.cylinder[1], 20);
      g.rotateX(Math.PI / 2);
      return g;
    }
    return null;
  }

  function material(colour) {
    return new THREE.MeshPhongMaterial({ color: colour, shininess: 12, specular: 0x202020 });
  }

  // Returns { group, links: [Group], root, materials, setGhost(bool), pose(frame) }.
  function build(robot, geometries, palette) {
    const group = new THREE.Group();
    group.name = robot.label;
    const body = material(palette.body), toe = material(palette.toe);
    const links = robot.links.map(function (link) {
      const lg = new THREE.Group();
      lg.name = link.name;
      for (const p of link.parts) {
        const geometry = p.mesh !== undefined ? geometries[p.mesh] : primitive(p);
        if (!geometry) continue;
        const mesh = new THREE.Mesh(geometry, link.toe ? toe : body);
        mesh.position.set(p.origin[0], p.origin[1], p.origin[2]);
        mesh.quaternion.set(p.origin[3], p.origin[4], p.origin[5], p.origin[6]);
        mesh.scale.set(p.scale[0], p.scale[1], p.scale[2]);
        mesh.castShadow = true;
        lg.add(mesh);
      }
      group.add(lg);
      return lg;
    });
    const poses = robot.frames.poses, n = links.length;
    return {
      group: group,
      links: links,
      root: links[0],
      // A see-through robot, for the overlaid layout.
      setGhost: function (on) {
        for (const m of [body, toe]) {
          m.transparent = on;
          m.opacity = on ? 0.45 : 1;
          m.depthWrite = !on;
          m.needsUpdate = true;
        }
      },
      pose: function (frame) {
        for (let l = 0; l < n; ++l) {
          const k = (frame * n + l) * 7;
          links[l].position.set(poses[k], poses[k + 1], poses[k + 2]);
          links[l].quaternion.set(poses[k + 3], poses[k + 4], poses[k + 5], poses[k + 6]);
        }
      },
    };
  }

  return { meshGeometries: meshGeometries, build: build };
})();
