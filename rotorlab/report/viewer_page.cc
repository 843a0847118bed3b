#include "rotorlab/report/viewer_page.h"

#include <fmt/format.h>

#include "rotorlab/report/html.h"

namespace rotorlab::report {
namespace {

constexpr std::string_view kStyle = R"css(
* { box-sizing: border-box; }
html, body { margin: 0; height: 100%; font-family: "DejaVu Sans", Helvetica, Arial, sans-serif;
  font-size: 13px; color: #1d1d1f; background: #fff; }
header { padding: 6px 12px; border-bottom: 1px solid #d5d5da; display: flex; gap: 14px;
  align-items: baseline; flex-wrap: wrap; }
header h1 { font-size: 15px; margin: 0; }
header .note { color: #5b5b60; font-size: 12px; }
#main { display: grid; grid-template-columns: minmax(0, 1fr) 430px; height: calc(100% - 82px); }
#scene { position: relative; min-height: 300px; }
#scene canvas { display: block; }
#legend { position: absolute; left: 8px; top: 6px; background: #ffffffd0; padding: 4px 8px;
  border: 1px solid #ddd; border-radius: 4px; font-size: 12px; }
#legend span.sw { display: inline-block; width: 14px; height: 4px; margin-right: 5px;
  vertical-align: middle; }
#rotor-scale { position: absolute; right: 8px; bottom: 8px; background: #ffffffd0; padding: 4px 8px;
  border: 1px solid #ddd; border-radius: 4px; font-size: 11px; }
#rotor-scale .bar { width: 120px; height: 8px;
  background: linear-gradient(90deg, #2c7bb6, #abd9e9, #ffffbf, #fdae61, #d7191c); }
#plots { overflow-y: auto; border-left: 1px solid #d5d5da; padding: 4px 8px; }
#plots canvas { display: block; width: 100%; height: 92px; cursor: crosshair; margin-bottom: 2px; }
#plots .title { font-size: 11px; color: #5b5b60; margin: 4px 0 0; }
#controls { display: flex; gap: 10px; align-items: center; padding: 6px 12px;
  border-top: 1px solid #d5d5da; }
#controls input[type=range] { flex: 1; }
#time { font-variant-numeric: tabular-nums; min-width: 9em; }
#viewer-status { color: #5b5b60; font-size: 12px; }
)css";

// The viewer's own script (issue 17): the scene, the playback, the linked plots.
constexpr std::string_view kScript = R"js(
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('viewer-data').textContent);
  var status = document.getElementById('viewer-status');
  var S = {};  // series index by name
  data.sampled.concat(data.meaned).forEach(function (n, i) { S[n] = i; });
  var scene3 = null, scene = null, renderer, camera, controls, vehicles = [], trails = [];
  var t = 0, playing = false, speed = 1, lastFrame = null, firstFrame = true, tEnd = 0, tStart = 0;
  var plots = [];

  function hashParams() {
    var out = {};
    location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
      var i = kv.indexOf('=');
      if (i > 0) out[decodeURIComponent(kv.slice(0, i))] = decodeURIComponent(kv.slice(i + 1));
    });
    return out;
  }

  // The index of the last sample at or before time `x` in the sorted array `ts`.
  function indexAt(ts, x) {
    var lo = 0, hi = ts.length - 1;
    if (x <= ts[0]) return 0;
    if (x >= ts[hi]) return hi;
    while (hi - lo > 1) { var m = (lo + hi) >> 1; if (ts[m] <= x) lo = m; else hi = m; }
    return lo;
  }
  function lerp(arr, ts, x) {
    var i = indexAt(ts, x);
    if (i + 1 >= ts.length || x <= ts[i]) return arr[i];
    var a = (x - ts[i]) / (ts[i + 1] - ts[i]);
    return arr[i] + a * (arr[i + 1] - arr[i]);
  }

  // Rotor speed -> colour, blue (slow) to red (fast), over the scene's range.
  var ramp = [[0x2c, 0x7b, 0xb6], [0xab, 0xd9, 0xe9], [0xff, 0xff, 0xbf], [0xfd, 0xae, 0x61],
              [0xd7, 0x19, 0x1c]];
  function rampColour(u, c) {
    u = Math.max(0, Math.min(1, u)) * (ramp.length - 1);
    var i = Math.min(ramp.length - 2, Math.floor(u)), a = u - i;
    c.setRGB((ramp[i][0] + a * (ramp[i + 1][0] - ramp[i][0])) / 255,
             (ramp[i][1] + a * (ramp[i + 1][1] - ramp[i][1])) / 255,
             (ramp[i][2] + a * (ramp[i + 1][2] - ramp[i][2])) / 255);
  }

  function line(points, colour, width) {
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
    return new THREE.Line(g, new THREE.LineBasicMaterial({color: colour, linewidth: width || 1}));
  }
  function finitePoints(xs, ys, zs) {
    var p = [];
    for (var i = 0; i < xs.length; ++i) {
      if (xs[i] === null || ys[i] === null || zs[i] === null) continue;
      p.push(xs[i], ys[i], zs[i]);
    }
    return p;
  }

  function makeVehicle(colour, arm) {
    var g = new THREE.Group();
    var armMat = new THREE.MeshBasicMaterial({color: colour});
    var a1 = new THREE.Mesh(new THREE.BoxGeometry(2 * arm, arm * 0.08, arm * 0.05), armMat);
    var a2 = new THREE.Mesh(new THREE.BoxGeometry(arm * 0.08, 2 * arm, arm * 0.05), armMat);
    g.add(a1); g.add(a2);
    // Rotors 1..4 at +x, -y, -x, +y of the body frame (docs/conventions.md).
    var where = [[1, 0], [0, -1], [-1, 0], [0, 1]], rotors = [];
    for (var k = 0; k < 4; ++k) {
      var m = new THREE.Mesh(new THREE.CylinderGeometry(arm * 0.42, arm * 0.42, arm * 0.04, 24),
                             new THREE.MeshBasicMaterial({color: 0x999999}));
      m.rotation.x = Math.PI / 2;  // the disc's axis along z_B
      m.position.set(where[k][0] * arm, where[k][1] * arm, arm * 0.06);
      g.add(m); rotors.push(m);
    }
    // Body axes x_B, y_B, z_B (red, green, blue).
    [[1, 0, 0, 0xd62728], [0, 1, 0, 0x2ca02c], [0, 0, 1, 0x1f5fa8]].forEach(function (a) {
      g.add(new THREE.ArrowHelper(new THREE.Vector3(a[0], a[1], a[2]), new THREE.Vector3(0, 0, 0),
                                  arm * 1.6, a[3], arm * 0.35, arm * 0.2));
    });
    g.rotation.order = 'ZYX';  // R = Rz(psi) Ry(theta) Rx(phi)
    return {group: g, rotors: rotors};
  }

  function buildScene(index) {
    scene = data.scenes[index];
    var host = document.getElementById('scene');
    if (!renderer) {
      renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
      renderer.setPixelRatio(window.devicePixelRatio || 1);
      host.appendChild(renderer.domElement);
    }
    scene3 = new THREE.Scene();
    scene3.background = new THREE.Color(0xffffff);
    // Extent of the reference and the flights.
    var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    function grow(xs, ys, zs) {
      for (var i = 0; i < xs.length; ++i) {
        var p = [xs[i], ys[i], zs[i]];
        for (var k = 0; k < 3; ++k) {
          if (p[k] === null) continue;
          lo[k] = Math.min(lo[k], p[k]); hi[k] = Math.max(hi[k], p[k]);
        }
      }
    }
    grow(scene.x_ref, scene.y_ref, scene.z_ref);
    scene.runs.forEach(function (r) { grow(r.series[S.x], r.series[S.y], r.series[S.z]); });
    var size = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1);
    var centre = new THREE.Vector3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
    // The vehicle is drawn large enough to see: at least 5 % of the scene's size per arm.
    var arm = Math.max(scene.arm, 0.05 * size);
    document.getElementById('scale-note').textContent =
        arm > scene.arm * 1.01 ? 'vehicle drawn ×' + (arm / scene.arm).toFixed(1) + ' (arm ' +
        scene.arm + ' m)' : 'vehicle to scale (arm ' + scene.arm + ' m)';
    var grid = new THREE.GridHelper(Math.ceil(size * 1.4), 14, 0xcccccc, 0xe6e6e6);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(centre.x, centre.y, Math.min(0, lo[2]));
    scene3.add(grid);
    scene3.add(line(finitePoints(scene.x_ref, scene.y_ref, scene.z_ref), 0x9a9a9a));
    vehicles = []; trails = [];
    scene.runs.forEach(function (r) {
      var tr = line(finitePoints(r.series[S.x], r.series[S.y], r.series[S.z]), r.colour);
      tr.geometry.setDrawRange(0, 1);
      scene3.add(tr); trails.push(tr);
      var v = makeVehicle(r.colour, arm);
      scene3.add(v.group); vehicles.push(v);
    });
    var om = [Infinity, -Infinity];
    scene.runs.forEach(function (r) {
      for (var k = 0; k < 4; ++k) r.series[S['Omega' + (k + 1)]].forEach(function (w) {
        if (w !== null) { om[0] = Math.min(om[0], w); om[1] = Math.max(om[1], w); }
      });
    });
    scene.omega = om;
    document.getElementById('omega-lo').textContent = om[0].toFixed(1);
    document.getElementById('omega-hi').textContent = om[1].toFixed(1);
    if (!camera) {
      camera = new THREE.PerspectiveCamera(45, 1, size / 1000, size * 100);
      camera.up.set(0, 0, 1);
      controls = new THREE.OrbitControls(camera, renderer.domElement);
      controls.addEventListener('change', function () { requestRender(); });
    }
    camera.position.set(centre.x + size * 0.75, centre.y - size * 0.9, centre.z + size * 0.55);
    controls.target.copy(centre);
    controls.update();
    tStart = scene.t[0]; tEnd = scene.t[scene.t.length - 1];
    var slider = document.getElementById('slider');
    slider.min = tStart; slider.max = tEnd; slider.step = (tEnd - tStart) / 2000;
    var legend = document.getElementById('legend');
    legend.innerHTML = '';
    scene.runs.forEach(function (r) {
      var d = document.createElement('div');
      var sw = document.createElement('span'); sw.className = 'sw'; sw.style.background = r.colour;
      d.appendChild(sw); d.appendChild(document.createTextNode(r.label + (r.note ? ' (' + r.note + ')' : '')));
      legend.appendChild(d);
    });
    var ref = document.createElement('div');
    var sw = document.createElement('span'); sw.className = 'sw'; sw.style.background = '#9a9a9a';
    ref.appendChild(sw); ref.appendChild(document.createTextNode('reference'));
    legend.appendChild(ref);
    buildPlots();
    resize();
  }

  // ---------------------------------------------------------------- linked time plots
  function errorNorm(r) {
    var out = [];
    for (var i = 0; i < r.t.length; ++i) {
      var j = indexAt(scene.t, r.t[i]);
      var ex = scene.x_ref[j] - r.series[S.x][i], ey = scene.y_ref[j] - r.series[S.y][i],
          ez = scene.z_ref[j] - r.series[S.z][i];
      out.push(Math.sqrt(ex * ex + ey * ey + ez * ez));
    }
    return out;
  }
  function buildPlots() {
    var host = document.getElementById('plots');
    host.innerHTML = '';
    plots = [];
    var specs = [{title: 'position error ‖p_ref − p‖ [m]', lines: scene.runs.map(function (r) {
      return {t: r.t, v: errorNorm(r), colour: r.colour};
    })}];
    ['U1 [N]', 'U2 [N]', 'U3 [N]', 'U4 [N·m]'].forEach(function (title, k) {
      specs.push({title: title + ' (bin means)', lines: scene.runs.map(function (r) {
        return {t: r.t, v: r.series[S['U' + (k + 1)]], colour: r.colour};
      })});
    });
    ['x', 'y', 'z'].forEach(function (c) {
      var lines = [{t: scene.runs[0].t, v: scene.runs[0].series[S['d_' + c]], colour: '#000000',
                    width: 1.6}];
      // Only the runs with an observer: without one d̂ is 0 throughout.
      scene.runs.forEach(function (r) {
        var v = r.series[S['dhat_' + c]];
        if (v.some(function (x) { return x !== null && x !== 0; }))
          lines.push({t: r.t, v: v, colour: r.colour});
      });
      specs.push({title: 'd_' + c + ' (black) and estimate d̂_' + c + ' [m/s²]', lines: lines});
    });
    specs.forEach(function (spec) {
      var p = document.createElement('p'); p.className = 'title'; p.textContent = spec.title;
      var c = document.createElement('canvas');
      host.appendChild(p); host.appendChild(c);
      c.addEventListener('click', function (ev) {
        var rect = c.getBoundingClientRect();
        var u = (ev.clientX - rect.left - spec.left) / (rect.width - spec.left - 6);
        seek(tStart + Math.max(0, Math.min(1, u)) * (tEnd - tStart));
      });
      spec.canvas = c;
      plots.push(spec);
    });
  }
  function drawPlotBase(spec) {
    var c = spec.canvas, dpr = window.devicePixelRatio || 1;
    var w = c.clientWidth, h = c.clientHeight;
    c.width = Math.max(1, Math.round(w * dpr)); c.height = Math.max(1, Math.round(h * dpr));
    var g = c.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    var lo = Infinity, hi = -Infinity;
    spec.lines.forEach(function (l) {
      l.v.forEach(function (v, i) {
        if (v === null || l.t[i] < tStart + 0.03 * (tEnd - tStart) && spec.title.indexOf('error') === 0) return;
        lo = Math.min(lo, v); hi = Math.max(hi, v);
      });
    });
    if (!(hi > lo)) { hi = (isFinite(lo) ? lo : 0) + 1; lo = hi - 2; }
    var pad = 0.06 * (hi - lo); lo -= pad; hi += pad;
    spec.left = 46;
    var x0 = spec.left, x1 = w - 6, y0 = 4, y1 = h - 14;
    spec.box = [x0, x1, y0, y1];
    g.fillStyle = '#ffffff'; g.fillRect(0, 0, w, h);
    g.strokeStyle = '#999'; g.lineWidth = 1; g.strokeRect(x0, y0, x1 - x0, y1 - y0);
    g.fillStyle = '#444'; g.font = '10px DejaVu Sans, sans-serif';
    g.textAlign = 'right';
    g.fillText(hi.toPrecision(3), x0 - 3, y0 + 8); g.fillText(lo.toPrecision(3), x0 - 3, y1);
    g.textAlign = 'center';
    g.fillText(tStart.toFixed(0) + ' s', x0 + 10, h - 2); g.fillText(tEnd.toFixed(0) + ' s', x1 - 14, h - 2);
    spec.lines.forEach(function (l) {
      g.strokeStyle = l.colour; g.lineWidth = l.width || 1.1; g.beginPath();
      var pen = false;
      for (var i = 0; i < l.v.length; ++i) {
        if (l.v[i] === null) { pen = false; continue; }
        var px = x0 + (l.t[i] - tStart) / (tEnd - tStart) * (x1 - x0);
        var py = y1 - (Math.max(lo, Math.min(hi, l.v[i])) - lo) / (hi - lo) * (y1 - y0);
        if (pen) g.lineTo(px, py); else g.moveTo(px, py);
        pen = true;
      }
      g.stroke();
    });
    spec.base = g.getImageData(0, 0, c.width, c.height);
  }
  function drawCursors() {
    plots.forEach(function (spec) {
      if (!spec.base) return;
      var g = spec.canvas.getContext('2d'), dpr = window.devicePixelRatio || 1;
      g.setTransform(1, 0, 0, 1, 0, 0);
      g.putImageData(spec.base, 0, 0);
      g.setTransform(dpr, 0, 0, dpr, 0, 0);
      var b = spec.box, x = b[0] + (t - tStart) / (tEnd - tStart) * (b[1] - b[0]);
      g.strokeStyle = '#d62728'; g.lineWidth = 1.4; g.beginPath();
      g.moveTo(x, b[2]); g.lineTo(x, b[3]); g.stroke();
    });
  }

  // ---------------------------------------------------------------- time and frames
  var renderPending = false;
  function requestRender() {
    if (renderPending) return;
    renderPending = true;
    requestAnimationFrame(frame);
  }
  function place() {
    var colour = new THREE.Color();
    scene.runs.forEach(function (r, k) {
      var v = vehicles[k], sr = r.series, ts = r.t;
      var end = ts[ts.length - 1];
      var tt = Math.min(t, end);
      v.group.position.set(lerp(sr[S.x], ts, tt), lerp(sr[S.y], ts, tt), lerp(sr[S.z], ts, tt));
      v.group.rotation.set(lerp(sr[S.phi], ts, tt), lerp(sr[S.theta], ts, tt), lerp(sr[S.psi], ts, tt));
      for (var i = 0; i < 4; ++i) {
        var w = lerp(sr[S['Omega' + (i + 1)]], ts, tt);
        rampColour((w - scene.omega[0]) / Math.max(1e-9, scene.omega[1] - scene.omega[0]), colour);
        v.rotors[i].material.color.copy(colour);
      }
      trails[k].geometry.setDrawRange(0, indexAt(ts, tt) + 1);
    });
    document.getElementById('time').textContent = 't = ' + t.toFixed(2) + ' s of ' + tEnd.toFixed(1);
    document.getElementById('slider').value = t;
  }
  function frame(now) {
    renderPending = false;
    if (playing) {
      if (lastFrame !== null) t = Math.min(tEnd, t + (now - lastFrame) / 1000 * speed);
      lastFrame = now;
      if (t >= tEnd) setPlaying(false);
    }
    place();
    renderer.render(scene3, camera);
    drawCursors();
    if (firstFrame) {
      firstFrame = false;
      status.textContent = 'ready: ' + scene.t.length + ' samples';
    }
    if (playing) requestRender();
  }
  function seek(x) {
    t = Math.max(tStart, Math.min(tEnd, x));
    requestRender();
  }
  function setPlaying(on) {
    playing = on; lastFrame = null;
    document.getElementById('play').textContent = on ? 'Pause' : 'Play';
    if (on) { if (t >= tEnd) t = tStart; requestRender(); }
  }
  function resize() {
    var host = document.getElementById('scene');
    var w = host.clientWidth, h = host.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    plots.forEach(drawPlotBase);
    requestRender();
  }

  // ---------------------------------------------------------------- start
  document.title = 'rotorlab view: ' + data.title;
  document.getElementById('heading').textContent = 'rotorlab view: ' + data.title;
  document.getElementById('decimation').textContent = data.decimation;
  var select = document.getElementById('scenario');
  data.scenes.forEach(function (s, i) {
    var o = document.createElement('option'); o.value = i; o.textContent = s.name;
    select.appendChild(o);
  });
  if (data.scenes.length < 2) select.style.display = 'none';
  var hp = hashParams(), first = 0;
  data.scenes.forEach(function (s, i) { if (s.name === hp.scenario) first = i; });
  select.value = first;
  buildScene(first);
  select.addEventListener('change', function () {
    buildScene(Number(select.value));
    seek(tStart);
  });
  document.getElementById('play').addEventListener('click', function () { setPlaying(!playing); });
  document.getElementById('speed').addEventListener('change', function (e) {
    speed = Number(e.target.value);
  });
  document.getElementById('slider').addEventListener('input', function (e) {
    seek(Number(e.target.value));
  });
  window.addEventListener('resize', resize);
  window.addEventListener('hashchange', function () {
    var h = hashParams();
    if (h.t !== undefined && isFinite(Number(h.t))) { setPlaying(false); seek(Number(h.t)); }
  });
  if (hp.t !== undefined && isFinite(Number(hp.t))) {
    seek(Number(hp.t));  // opened at a time: shown there, paused
  } else {
    seek(tStart);
    setPlaying(true);
  }
})();
)js";

}  // namespace

std::string ViewerPageHtml(std::string_view title, std::string_view data_json,
                           std::string_view three_js, std::string_view orbit_controls_js) {
  std::string page = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>rotorlab view: {}</title>\n<style>{}</style>\n</head>\n<body>\n",
      EscapeHtml(title), kStyle);
  page +=
      "<header><h1 id=\"heading\">rotorlab view</h1><select id=\"scenario\" "
      "aria-label=\"scenario\"></select><span class=\"note\" id=\"decimation\"></span><span "
      "class=\"note\" id=\"scale-note\"></span><span class=\"note\">Drag to orbit, wheel to zoom, "
      "right-drag to pan; click a plot to move the time.</span></header>\n"
      "<div id=\"main\"><div id=\"scene\"><div id=\"legend\"></div><div id=\"rotor-scale\">rotor "
      "speed [rad/s]<div class=\"bar\"></div><span id=\"omega-lo\"></span> – <span "
      "id=\"omega-hi\"></span></div></div><div id=\"plots\"></div></div>\n"
      "<div id=\"controls\"><button id=\"play\" type=\"button\">Play</button><label>speed "
      "<select id=\"speed\"><option value=\"0.25\">×0.25</option><option "
      "value=\"0.5\">×0.5</option><option value=\"1\" selected>×1</option><option "
      "value=\"2\">×2</option><option value=\"5\">×5</option><option "
      "value=\"10\">×10</option></select></label><input id=\"slider\" type=\"range\" "
      "aria-label=\"time\"><span id=\"time\"></span><span "
      "id=\"viewer-status\">loading</span></div>\n";
  page += "<script type=\"application/json\" id=\"viewer-data\">";
  page += data_json;
  page += "</script>\n<script>\n";
  page += three_js;
  page += "\n</script>\n<script>\n";
  page += orbit_controls_js;
  page += "\n</script>\n<script>";
  page += kScript;
  page += "</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace rotorlab::report
