// replay.html: the run in 3D with three.js. Frames are the rows' poses (W: z up, x to the
// bow at yaw 0, y to port); R_WB = Rz(yaw) Ry(pitch) Rx(roll), three.js Euler order 'ZYX'.
// Writes a self-check into a hidden pre#shipmotion-selfcheck for the browser test: the hull's
// pixels at t = 0 and after seeking to the end; with a lift, the crane's, wire's and load's
// pixels and where they are drawn mid-way through the hang; the drawn sea at the hull.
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

  var cargo = D.cargo.filter(function (c) { return c.lift < 0; }).map(function (c) {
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

  // the ship's cranes (B): a pedestal from the deck to the boom's heel, the boom to its tip;
  // the lifts: the load hangs on its wire from the boom tip or the quay's hook (W), held
  // where it was picked up until the hand-over ends, then swinging as the run's rows say,
  // and on board in its place from its release. Drawn on layer 1 (crane), 2 (wire), 3 (load)
  // and 4 (hook) too, for the self-check's pixel counts.
  var CRANE = 0xf0e442, deck = box.max.z;
  function onLayer(object, layer) { object.layers.enable(layer); return object; }
  var cranes = D.cranes.map(function (c) {
    var r = Math.max(0.25, 0.012 * Math.hypot(c.tip[0] - c.pedestal[0], c.tip[1] - c.pedestal[1],
                                              c.tip[2] - c.pedestal[2]));
    var material = new THREE.MeshLambertMaterial({color: CRANE});
    var height = Math.max(0.5, c.pedestal[2] - deck);
    var pedestal = onLayer(new THREE.Mesh(new THREE.CylinderGeometry(2 * r, 2.4 * r, height, 16),
                                          material), 1);
    pedestal.rotation.x = Math.PI / 2;  // the cylinder's axis (y) to z_B
    pedestal.position.set(c.pedestal[0], c.pedestal[1], c.pedestal[2] - height / 2);
    body.add(pedestal);
    var boom = onLayer(new THREE.Mesh(new THREE.CylinderGeometry(0.7 * r, r, 1, 12), material), 1);
    body.add(boom);
    return {spec: c, boom: boom};
  });
  var lifts = D.lifts.map(function (l) {
    var c = D.cargo[l.item];
    var hanging = onLayer(new THREE.Mesh(new THREE.BoxGeometry(c.size[0], c.size[1], c.size[2]),
                                         new THREE.MeshLambertMaterial({color: 0xe69f00})), 3);
    scene.add(hanging);
    var landed = new THREE.Mesh(hanging.geometry, hanging.material);
    landed.position.set(c.p[0], c.p[1], c.p[2]);
    body.add(landed);
    var wire = onLayer(new THREE.Line(new THREE.BufferGeometry().setFromPoints(
        [new THREE.Vector3(), new THREE.Vector3()]), new THREE.LineBasicMaterial({color: 0x222222})), 2);
    scene.add(wire);
    var hook = onLayer(new THREE.Mesh(new THREE.SphereGeometry(0.5, 12, 8),
                                      new THREE.MeshLambertMaterial({color: 0x333333})), 4);
    scene.add(hook);
    return {spec: l, size: c.size, hanging: hanging, landed: landed, wire: wire, hook: hook};
  });

  // water: a plane of 3 hull lengths, 121 x 121 vertices, moved by the incident wave's
  // components (at most 32, the largest; src/output/replay_data.h): as src/waves/wave_field.h,
  // zeta = r(t) sum a cos(kx x + ky y - omega t + phase), r the ramp-in factor
  var waves = D.waves, waveTerms = waves.components;
  var extent = 3 * Math.max(size.x, size.y), cells = 120;
  var waterGeometry = new THREE.PlaneGeometry(extent, extent, cells, cells);
  var water = new THREE.Mesh(waterGeometry, new THREE.MeshLambertMaterial(
      {color: 0x3d7ea6, transparent: true, opacity: 0.55, side: THREE.DoubleSide,
       flatShading: waves.components.length > 0}));
  scene.add(water);
  function rampFactor(t) {
    var tr = waves.ramp_time || 0;
    if (tr <= 0) return 1;
    return t <= 0 ? 0 : t >= tr ? 1 : 0.5 * (1 - Math.cos(Math.PI * t / tr));
  }
  // the elevation (m) at (x, y) of W at time t, from the drawn components
  function seaElevation(x, y, t) {
    var zeta = 0;
    for (var j = 0; j < waveTerms.length; ++j) {
      var c = waveTerms[j];
      zeta += c[0] * Math.cos(c[2] * x + c[3] * y - c[1] * t + c[4]);
    }
    return rampFactor(t) * zeta;
  }
  function waterNote() {
    if (waves.type === 'calm') return 'Water: calm.';
    var what = waves.type === 'regular' ? 'the incident regular wave (amplitude ' +
        fix(waves.amplitude, 3) + ' m, period ' + fix(waves.period, 2) + ' s)' :
        'the incident ' + waves.type + ' sea (Hs = ' + fix(waves.Hs, 3) + ' m, Tp = ' +
        fix(waves.Tp, 2) + ' s)';
    var drawn = waveTerms.length < waves.components_total ? '; its ' + waveTerms.length +
        ' largest of ' + waves.components_total + ' components are drawn (the others\' ' +
        'amplitudes sum to ' + fix(waves.dropped_amplitude, 3) + ' m)' : '';
    return 'Water: ' + what + drawn + '.';
  }

  var camera = new THREE.PerspectiveCamera(35, view.clientWidth / view.clientHeight, 0.5, 20 * extent);
  camera.up.set(0, 0, 1);
  // from aft on the starboard quarter, or from nearly astern on the port side when a lift
  // hangs to port (so that the load is seen outboard of the hull)
  var liftSide = D.lifts.length ? D.lifts[0].hook[1] - F.y[0] : 0;
  var distance = 1.6 * Math.max(size.x, size.y), azimuth = liftSide > 0 ? 2.75 : -2.2;
  var elevation = 0.35;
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

  // where t falls among the frames: frame lo, the next frame hi and the share s of the way
  function locate(t) {
    if (t <= F.t[0]) return {lo: 0, hi: 0, s: 0};
    if (t >= t_end) return {lo: n - 1, hi: n - 1, s: 0};
    var lo = 0, hi = n - 1;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (F.t[mid] <= t) lo = mid; else hi = mid; }
    return {lo: lo, hi: hi, s: (t - F.t[lo]) / (F.t[hi] - F.t[lo])};
  }
  // a per-frame value at time t, interpolated linearly between frames
  function sample(arr, t) {
    var at = locate(t);
    return arr[at.lo] + at.s * (arr[at.hi] - arr[at.lo]);
  }
  // a per-frame 3-vector (x y z interleaved) at t; with `until`, frames at or after it are
  // not used (a landed lift's wire readings are zero: the hanging place is held up to it)
  function sample3(arr, t, until) {
    var at = locate(t);
    if (until !== undefined && F.t[at.hi] >= until) at.hi = at.lo, at.s = 0;
    return new THREE.Vector3(arr[3 * at.lo] + at.s * (arr[3 * at.hi] - arr[3 * at.lo]),
                             arr[3 * at.lo + 1] + at.s * (arr[3 * at.hi + 1] - arr[3 * at.lo + 1]),
                             arr[3 * at.lo + 2] + at.s * (arr[3 * at.hi + 2] - arr[3 * at.lo + 2]));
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
  var waveExaggerate = document.getElementById('wave-exaggerate');
  // angles x10 unless that would draw more than 12 deg (then x5, or x1)
  var largestAngle = 0;
  for (var r = 0; r < n; ++r)
    largestAngle = Math.max(largestAngle, Math.abs(F.roll[r]), Math.abs(F.pitch[r]));
  largestAngle *= 180 / Math.PI;
  exaggerate.value = largestAngle * 10 <= 12 ? '10' : largestAngle * 5 <= 12 ? '5' : '1';
  var HANG = Math.max(3, 0.6 * size.z);  // how far above its place an item hangs at first

  function draw() {
    var t = time, x = +exaggerate.value;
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
    var tips = cranes.map(function (c) {
      var tip = sample3(c.spec.tip, t), heel = new THREE.Vector3().fromArray(c.spec.pedestal);
      var along = tip.clone().sub(heel), length = along.length();
      c.boom.position.copy(heel).addScaledVector(along, 0.5);
      c.boom.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), along.normalize());
      c.boom.scale.set(1, length, 1);
      return body.localToWorld(tip.clone());
    });
    var shift = new THREE.Vector3(px, py, 0);
    lifts.forEach(function (l) {
      var s = l.spec, landed = t >= s.release;
      l.landed.visible = landed;
      l.hanging.visible = l.wire.visible = l.hook.visible = !landed;
      if (landed) return;
      var hookW = sample3(s.hook, t, s.release), loadW = sample3(s.load, t, s.release);
      // the hook as drawn: a boom tip moves with the (exaggerated) hull; the load hangs from
      // it as the run's wire says; a held load rests where it was picked up
      var hook = s.crane >= 0 ? tips[s.crane] : hookW.clone().sub(shift);
      var load = s.crane >= 0 && t >= s.end ? hook.clone().add(loadW.clone().sub(hookW))
                                            : loadW.clone().sub(shift);
      if (t >= s.end) ++onHook;
      l.hanging.position.copy(load);
      l.hanging.rotation.set(0, 0, yaw);
      l.hook.position.copy(hook);
      var top = load.clone();
      top.z += l.size[2] / 2;
      l.wire.geometry.setFromPoints([hook, top]);
      l.wire.material.color.set(sample(s.slack, t) > 0.5 ? 0x999999 : 0x222222);
      l.drawn = {hook: hook, load: load};
    });
    tanks.forEach(function (k) {
      var v = sample(k.spec.volume, t), a = k.spec.size[0] * k.spec.size[1];
      var h = Math.max(1e-3, v / a);
      k.water.visible = v > 0;
      k.water.scale.set(1, 1, h);
      k.water.position.set(k.spec.centre[0], k.spec.centre[1], k.spec.centre[2] - k.spec.size[2] / 2 + h / 2);
    });
    if (waveTerms.length) {
      var pos = waterGeometry.attributes.position;
      // the wave heights exaggerated for the eye
      var heights = +waveExaggerate.value;
      for (var i = 0; i < pos.count; ++i)
        pos.setZ(i, heights * seaElevation(pos.getX(i) + px, pos.getY(i) + py, t));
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
  waveExaggerate.addEventListener('change', draw);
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
  // pixels that differ from the background when the camera sees only `layer`
  function layerPixels(layer) {
    camera.layers.set(layer);
    renderer.render(scene, camera);
    camera.layers.set(0);
    var gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    var px = new Uint8Array(4 * w * h), count = 0, bg = scene.background;
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    for (var i = 0; i < px.length; i += 4)
      if (Math.abs(px[i] - 255 * bg.r) + Math.abs(px[i + 1] - 255 * bg.g) +
          Math.abs(px[i + 2] - 255 * bg.b) > 40) ++count;
    draw();
    return count;
  }
  var check = {page: 'replay', frames: n, errors: window.shipmotionErrors,
               cranes: cranes.length, lifts: lifts.length};
  seek(t_end);
  check.hull_pixels_end = hullPixels();
  seek(F.t[0]);
  check.hull_pixels_start = hullPixels();
  // the first lift mid-way between the end of its hand-over and its release, at a frame:
  // what is drawn there, in pixels, and where (drawn at angles x1, as the run says)
  if (lifts.length) {
    var l = lifts[0], k = locate(0.5 * (l.spec.end + l.spec.release)).lo, was = exaggerate.value;
    exaggerate.value = '1';
    seek(F.t[k]);
    var hookB = body.worldToLocal(l.drawn.hook.clone());
    check.hang = {t: F.t[k], item: D.cargo[l.spec.item].name,
                  crane: l.spec.crane >= 0 ? D.cranes[l.spec.crane].name : null,
                  crane_pixels: cranes.length ? layerPixels(1) : 0, wire_pixels: layerPixels(2),
                  load_pixels: layerPixels(3),
                  offset: [l.drawn.load.x - l.drawn.hook.x, l.drawn.load.y - l.drawn.hook.y],
                  hook_in_B: [hookB.x, hookB.y, hookB.z]};
    exaggerate.value = was;
    seek(F.t[0]);
  }
  // the drawn sea at the hull's place (Bo's x, y) at a few frames, for timeseries.csv's
  // wave_elevation_m; dropped_amplitude bounds what the components not drawn can add
  check.waves = {type: waves.type, drawn: waveTerms.length, total: waves.components_total,
                 dropped_amplitude: waves.dropped_amplitude || 0, at_hull: []};
  for (var q = 0; q < 5 && waveTerms.length; ++q) {
    var f = Math.round(q * (n - 1) / 4);
    check.waves.at_hull.push([F.t[f], seaElevation(F.x[f], F.y[f], F.t[f])]);
  }
  document.getElementById('water-note').textContent = waterNote();
  var pre = document.createElement('pre');
  pre.id = 'shipmotion-selfcheck';
  pre.hidden = true;
  pre.textContent = JSON.stringify(check);
  document.body.appendChild(pre);
  // replay.html#t=130 opens at t = 130 s, #t=end at the end
  var hash = /#t=([0-9.]+|end)$/.exec(location.hash);
  if (hash) seek(hash[1] === 'end' ? t_end : +hash[1]);
})();
