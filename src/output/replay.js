// replay.html: the run in 3D with three.js. Frames are the rows' poses (W: z up, x to the
// bow at yaw 0, y to port); R_WB = Rz(yaw) Ry(pitch) Rx(roll), three.js Euler order 'ZYX'.
// Writes a self-check into a hidden pre#shipmotion-selfcheck for the browser test: the hull's
// pixels at t = 0 and after seeking to the end.
(function () {
  'use strict';
  var D = JSON.parse(document.getElementById('shipmotion-replay').textContent);
  var F = D.frames, n = F.t.length, t_end = F.t[n - 1];
  var HULL = 0xc0392b;
  var view = document.getElementById('view');
  var renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(view.clientWidth, view.clientHeight);
  view.appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdfeaf2);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x445566, 0.9));
  var sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(-50, -80, 120);
  scene.add(sun);

  // hull and its contents move together (B)
  var body = new THREE.Group();
  scene.add(body);
  var geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(D.hull.vertices, 3));
  geometry.setIndex(D.hull.triangles);
  geometry.computeVertexNormals();
  geometry.computeBoundingBox();
  var box = geometry.boundingBox, size = new THREE.Vector3();
  box.getSize(size);
  var hull = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({color: HULL, flatShading: true}));
  body.add(hull);
  body.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 20),
                                  new THREE.LineBasicMaterial({color: 0x5a1a12})));

  var cargo = D.cargo.map(function (c) {
    var m = new THREE.Mesh(new THREE.BoxGeometry(c.size[0], c.size[1], c.size[2]),
                           new THREE.MeshLambertMaterial({color: 0xe69f00}));
    body.add(m);
    var wire = new THREE.Line(new THREE.BufferGeometry().setFromPoints(
        [new THREE.Vector3(), new THREE.Vector3()]), new THREE.LineBasicMaterial({color: 0x222222}));
    scene.add(wire);
    return {spec: c, mesh: m, wire: wire};
  });
  var tanks = D.tanks.map(function (k) {
    var shell = new THREE.LineSegments(new THREE.EdgesGeometry(
        new THREE.BoxGeometry(k.size[0], k.size[1], k.size[2])),
        new THREE.LineBasicMaterial({color: 0x0072b2}));
    shell.position.set(k.centre[0], k.centre[1], k.centre[2]);
    body.add(shell);
    var water = new THREE.Mesh(new THREE.BoxGeometry(k.size[0], k.size[1], 1),
                               new THREE.MeshLambertMaterial({color: 0x56b4e9, transparent: true,
                                                              opacity: 0.8}));
    body.add(water);
    return {spec: k, water: water};
  });

  // water: a plane of 3 hull lengths, moving with the regular wave when there is one
  var extent = 3 * Math.max(size.x, size.y), cells = 120;
  var waterGeometry = new THREE.PlaneGeometry(extent, extent, cells, cells);
  var water = new THREE.Mesh(waterGeometry, new THREE.MeshLambertMaterial(
      {color: 0x3d7ea6, transparent: true, opacity: 0.55, side: THREE.DoubleSide}));
  scene.add(water);
  var waves = D.waves, k_wave = 0, omega = 0;
  if (waves.type === 'regular') {
    omega = 2 * Math.PI / waves.period;
    // dispersion omega^2 = g k tanh(k h), solved by fixed-point iteration (deep: h = 0)
    k_wave = omega * omega / waves.gravity;
    if (waves.depth > 0)
      for (var it = 0; it < 50; ++it) k_wave = omega * omega / (waves.gravity * Math.tanh(k_wave * waves.depth));
  }
  document.getElementById('water-note').textContent =
      waves.type === 'regular' ? 'Water: the incident regular wave (amplitude ' + waves.amplitude +
      ' m, period ' + waves.period + ' s).' : waves.type === 'calm' ? 'Water: calm.' :
      'Water: drawn calm; the irregular sea of the run is not drawn.';

  var camera = new THREE.PerspectiveCamera(35, view.clientWidth / view.clientHeight, 0.5, 20 * extent);
  camera.up.set(0, 0, 1);
  var distance = 1.6 * Math.max(size.x, size.y), azimuth = -2.2, elevation = 0.35;
  function placeCamera() {
    camera.position.set(distance * Math.cos(elevation) * Math.cos(azimuth),
                        distance * Math.cos(elevation) * Math.sin(azimuth),
                        distance * Math.sin(elevation));
    camera.lookAt(0, 0, 0.3 * size.z);
  }
  placeCamera();
  var drag = null;
  renderer.domElement.addEventListener('mousedown', function (e) { drag = [e.clientX, e.clientY]; });
  window.addEventListener('mouseup', function () { drag = null; });
  window.addEventListener('mousemove', function (e) {
    if (!drag) return;
    azimuth -= (e.clientX - drag[0]) * 0.01;
    elevation = Math.min(1.5, Math.max(0.02, elevation + (e.clientY - drag[1]) * 0.01));
    drag = [e.clientX, e.clientY];
    placeCamera();
    draw();
  });
  renderer.domElement.addEventListener('wheel', function (e) {
    e.preventDefault();
    distance *= e.deltaY < 0 ? 0.9 : 1.1;
    placeCamera();
    draw();
  }, {passive: false});

  // the frame at time t, interpolated linearly between rows
  function sample(arr, t) {
    var lo = 0, hi = n - 1;
    if (t <= F.t[0]) return arr[0];
    if (t >= t_end) return arr[n - 1];
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (F.t[mid] <= t) lo = mid; else hi = mid; }
    var s = (t - F.t[lo]) / (F.t[hi] - F.t[lo]);
    return arr[lo] + s * (arr[hi] - arr[lo]);
  }
  // the share of an item's weight the hull carries: 0 -> 1 over the load hand-over
  function supported(c, t) {
    var f = t < c.load[0] ? -1 : c.load[1] > 0 ? Math.min(1, (t - c.load[0]) / c.load[1]) : 1;
    if (c.unload && t >= c.unload[0])
      f = c.unload[1] > 0 ? Math.max(-1, 1 - (t - c.unload[0]) / c.unload[1]) : -1;
    if (c.unload && t >= c.unload[0] + c.unload[1]) f = -1;
    return f;  // -1: not on the hook nor on board
  }

  var time = 0, playing = false, last = null;
  var slider = document.getElementById('slider'), speed = document.getElementById('speed');
  var exaggerate = document.getElementById('exaggerate');
  var HANG = Math.max(3, 0.6 * size.z);  // how far above its place an item hangs at first

  function draw() {
    var t = time, x = exaggerate ? +exaggerate.value : 1;
    var roll = sample(F.roll, t), pitch = sample(F.pitch, t), yaw = sample(F.yaw, t);
    // the view follows the hull's horizontal position, so that it stays in the middle
    var px = sample(F.x, t), py = sample(F.y, t);
    body.position.set(0, 0, sample(F.z, t));
    body.rotation.set(x * roll, x * pitch, yaw, 'ZYX');
    body.updateMatrixWorld(true);
    var onHook = 0;
    cargo.forEach(function (c) {
      var f = supported(c.spec, t), p = c.spec.p;
      c.mesh.visible = f >= 0;
      c.wire.visible = f >= 0 && f < 1;
      if (f < 0) return;
      c.mesh.position.set(p[0], p[1], p[2] + (1 - f) * HANG);
      if (f < 1) {
        ++onHook;
        var top = new THREE.Vector3(p[0], p[1], p[2] + c.spec.size[2] / 2 + (1 - f) * HANG);
        body.localToWorld(top);
        var hook = top.clone();
        hook.z += 3 * HANG;
        c.wire.geometry.setFromPoints([top, hook]);
      }
    });
    tanks.forEach(function (k) {
      var v = sample(k.spec.volume, t), a = k.spec.size[0] * k.spec.size[1];
      var h = Math.max(1e-3, v / a);
      k.water.visible = v > 0;
      k.water.scale.set(1, 1, h);
      k.water.position.set(k.spec.centre[0], k.spec.centre[1], k.spec.centre[2] - k.spec.size[2] / 2 + h / 2);
    });
    if (waves.type === 'regular') {
      var pos = waterGeometry.attributes.position, kx = k_wave * Math.cos(waves.heading),
          ky = k_wave * Math.sin(waves.heading);
      for (var i = 0; i < pos.count; ++i) {
        var wx = pos.getX(i) + px, wy = pos.getY(i) + py;
        pos.setZ(i, waves.amplitude * Math.cos(omega * t - kx * wx - ky * wy + waves.phase));
      }
      pos.needsUpdate = true;
      waterGeometry.computeVertexNormals();
    }
    renderer.render(scene, camera);
    document.getElementById('r-time').textContent = t.toFixed(1);
    document.getElementById('r-heel').textContent = fmtAngle(roll * 180 / Math.PI);
    document.getElementById('r-trim').textContent = fmtAngle(pitch * 180 / Math.PI);
    document.getElementById('r-draft').textContent = fix(sample(F.draft, t), 3);
    document.getElementById('r-hook').textContent = onHook;
  }
  // as src/output/report_format.h: no sign on a zero, 3 decimals below 1 deg
  function fix(v, d) { var s = v.toFixed(d); return /^-[0.]*$/.test(s) ? s.slice(1) : s; }
  function fmtAngle(v) { return fix(v, Math.abs(v) < 1 ? 3 : 2); }

  function seek(t) {
    time = Math.min(t_end, Math.max(F.t[0], t));
    slider.value = String(Math.round(1000 * (time - F.t[0]) / Math.max(1e-12, t_end - F.t[0])));
    draw();
  }
  slider.addEventListener('input', function () {
    time = F.t[0] + (+slider.value / 1000) * (t_end - F.t[0]);
    draw();
  });
  exaggerate.addEventListener('change', draw);
  var play = document.getElementById('play');
  play.addEventListener('click', function () {
    playing = !playing;
    play.textContent = playing ? 'pause' : 'play';
    if (playing && time >= t_end) time = F.t[0];
    last = null;
    if (playing) requestAnimationFrame(tick);
  });
  function tick(now) {
    if (!playing) return;
    if (last !== null) seek(time + (now - last) / 1000 * +speed.value);
    last = now;
    if (time >= t_end) { playing = false; play.textContent = 'play'; return; }
    requestAnimationFrame(tick);
  }
  window.addEventListener('resize', function () {
    renderer.setSize(view.clientWidth, view.clientHeight);
    camera.aspect = view.clientWidth / view.clientHeight;
    camera.updateProjectionMatrix();
    draw();
  });

  // the self-check: pixels of the hull's colour at t = 0 and at the end
  function hullPixels() {
    var gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    var px = new Uint8Array(4 * w * h), count = 0;
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    for (var i = 0; i < px.length; i += 4)
      if (px[i] > 110 && px[i] > 1.6 * px[i + 1] && px[i] > 1.6 * px[i + 2]) ++count;
    return count;
  }
  seek(t_end);
  var end = hullPixels();
  seek(F.t[0]);
  var start = hullPixels();
  var pre = document.createElement('pre');
  pre.id = 'shipmotion-selfcheck';
  pre.hidden = true;
  pre.textContent = JSON.stringify({page: 'replay', frames: n, hull_pixels_start: start,
                                    hull_pixels_end: end, errors: window.shipmotionErrors});
  document.body.appendChild(pre);
  // replay.html#t=130 opens at t = 130 s, #t=end at the end
  var hash = /#t=([0-9.]+|end)$/.exec(location.hash);
  if (hash) seek(hash[1] === 'end' ? t_end : +hash[1]);
})();
