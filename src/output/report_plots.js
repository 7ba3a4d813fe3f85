// report.html's plots: draws every <div class="plot" data-plot="i"> from the page's data
// block (one copy of each column) with uPlot. Zoom: drag or wheel; pan: shift-drag; reset:
// double-click or the reset links; the plots of one time axis follow each other's zoom.
// Writes a self-check into a hidden pre#shipmotion-selfcheck for the browser test.
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('shipmotion-data').textContent);
  var columns = data.columns;
  var plots = [];   // uPlot instances, by data-plot index
  var groups = {};  // time axis -> its plots
  var syncing = false;

  function fullRange(u) {
    var x = u.data[0];
    return {min: x[0], max: x[x.length - 1]};
  }

  function setGroupRange(u, min, max) {
    var members = u.shipmotionGroup ? groups[u.shipmotionGroup] : [u];
    syncing = true;
    members.forEach(function (m) { m.setScale('x', {min: min, max: max}); });
    syncing = false;
  }

  function resetZoom(u) {
    var r = u.shipmotionSpec.x_range ? {min: u.shipmotionSpec.x_range[0],
                                        max: u.shipmotionSpec.x_range[1]} : fullRange(u);
    setGroupRange(u, r.min, r.max);
  }

  // wheel zoom about the cursor and shift-drag pan, on the x axis
  function zoomPanPlugin() {
    return {hooks: {ready: function (u) {
      var over = u.over;
      over.addEventListener('wheel', function (e) {
        e.preventDefault();
        var rect = over.getBoundingClientRect();
        var xVal = u.posToVal(e.clientX - rect.left, 'x');
        var s = u.scales.x, f = e.deltaY < 0 ? 0.8 : 1.25;
        setGroupRange(u, xVal - (xVal - s.min) * f, xVal + (s.max - xVal) * f);
      }, {passive: false});
      over.addEventListener('mousedown', function (e) {
        if (!e.shiftKey) return;
        e.preventDefault();
        e.stopPropagation();
        var x0 = e.clientX, min0 = u.scales.x.min, max0 = u.scales.x.max;
        var perPx = (max0 - min0) / u.bbox.width * (window.devicePixelRatio || 1);
        function move(ev) {
          var d = (ev.clientX - x0) * perPx;
          setGroupRange(u, min0 - d, max0 - d);
        }
        function up() {
          document.removeEventListener('mousemove', move);
          document.removeEventListener('mouseup', up);
        }
        document.addEventListener('mousemove', move);
        document.addEventListener('mouseup', up);
      }, true);
      over.addEventListener('dblclick', function (e) {
        e.preventDefault();
        resetZoom(u);
      });
    }}};
  }

  function plotWidth(el) {
    return Math.max(320, Math.floor(el.clientWidth || 900));
  }

  // tick labels: an exponent beyond 1e5 and below 1e-3 (8e9, not 8,000,000,000)
  function tick(v) {
    if (v == null) return '';
    var a = Math.abs(v);
    if (a !== 0 && (a >= 1e5 || a < 1e-3)) return v.toExponential(2).replace('e+', 'e');
    return String(+v.toPrecision(6));
  }
  function ticks(u, splits) { return splits.map(tick); }

  // uPlot's own y-range of the data in view (10 % padding), widened about the data's centre
  // to the plot's minimum span (src/output/axis_range.h), so that a flat series looks flat
  function yRange(spec) {
    return function (u, min, max) {
      var r = uPlot.rangeNum(min, max, 0.1, true);
      var span = spec.min_y_span;
      if (min == null || max == null || !(span > 0) || r[1] - r[0] >= span) return r;
      var centre = (min + max) / 2;
      return [centre - span / 2, centre + span / 2];
    };
  }

  function makePlot(el, spec) {
    var same = spec.series.every(function (s) { return s.x === spec.series[0].x; });
    var table;
    if (same) {
      table = [columns[spec.series[0].x]].concat(spec.series.map(function (s) {
        return columns[s.y];
      }));
    } else {
      table = uPlot.join(spec.series.map(function (s) { return [columns[s.x], columns[s.y]]; }));
    }
    var series = [{label: spec.x_label}].concat(spec.series.map(function (s) {
      return {label: s.name, stroke: s.colour, width: 1.6, dash: s.dashed ? [7, 4] : undefined,
              spanGaps: !same, points: {show: false}};
    }));
    var opts = {
      title: spec.title,
      width: plotWidth(el),
      height: spec.height,
      series: series,
      scales: {
        x: {time: false, range: spec.x_range ? function () {
          return spec.x_range;
        } : undefined},
        y: spec.y_range ? {range: function () { return spec.y_range; }} :
                          {auto: true, range: yRange(spec)}
      },
      axes: [{label: spec.x_label, values: ticks}, {label: spec.y_label, size: 70, values: ticks}],
      cursor: {drag: {x: true, y: false, setScale: true},
               sync: spec.group ? {key: spec.group} : undefined},
      legend: {live: true},
      plugins: [zoomPanPlugin()],
      hooks: {setScale: [function (u, key) {
        if (key !== 'x' || syncing || !u.shipmotionGroup) return;
        var min = u.scales.x.min, max = u.scales.x.max;
        syncing = true;
        groups[u.shipmotionGroup].forEach(function (m) {
          if (m !== u) m.setScale('x', {min: min, max: max});
        });
        syncing = false;
      }]}
    };
    // a fixed y-range clips: the autoscaled y of a zoomed x would unclip model A
    if (spec.y_range) opts.scales.y.auto = false;
    var u = new uPlot(opts, table, el);
    u.shipmotionSpec = spec;
    u.shipmotionGroup = spec.group;
    if (spec.group) (groups[spec.group] = groups[spec.group] || []).push(u);
    var tools = document.createElement('div');
    tools.className = 'tools';
    var reset = document.createElement('a');
    reset.href = '#';
    reset.textContent = 'reset zoom';
    reset.addEventListener('click', function (e) { e.preventDefault(); resetZoom(u); });
    tools.appendChild(document.createTextNode(spec.group ? 'time axis shared with the other time plots' : ''));
    tools.appendChild(reset);
    el.appendChild(tools);
    return u;
  }

  // count of coloured (saturated) pixels of a plot's canvas, the curves' and not the grey
  // axes' and grid's: the browser test's "has drawn"
  function inkPixels(u) {
    var c = u.ctx.canvas, img = u.ctx.getImageData(0, 0, c.width, c.height).data, n = 0;
    for (var i = 0; i < img.length; i += 4) {
      var hi = Math.max(img[i], img[i + 1], img[i + 2]);
      var lo = Math.min(img[i], img[i + 1], img[i + 2]);
      if (img[i + 3] > 0 && hi - lo > 60) ++n;
    }
    return n;
  }

  var elements = document.querySelectorAll('div.plot[data-plot]');
  elements.forEach(function (el) {
    try {
      plots.push(makePlot(el, data.plots[+el.getAttribute('data-plot')]));
    } catch (e) {
      window.shipmotionErrors.push('plot ' + el.getAttribute('data-plot') + ': ' + e);
    }
  });
  var resetAll = document.getElementById('reset-all');
  if (resetAll) resetAll.addEventListener('click', function (e) {
    e.preventDefault();
    plots.forEach(resetZoom);
  });

  function resizeAll() {
    plots.forEach(function (u) {
      var el = u.root.parentNode;
      u.setSize({width: plotWidth(el), height: u.shipmotionSpec.height});
    });
  }
  window.addEventListener('resize', resizeAll);
  // print: redraw at the paper's width, so that the printed figures are sharp and whole
  window.addEventListener('beforeprint', function () {
    plots.forEach(function (u) { u.setSize({width: 680, height: u.shipmotionSpec.height}); });
  });
  window.addEventListener('afterprint', resizeAll);

  // the browser test's self-check
  requestAnimationFrame(function () {
    // ms since the navigation started: the page's open time, stated in the README
    var check = {page: 'report', open_ms: Math.round(performance.now()),
                 plots_expected: data.plots.length, plots_drawn: 0,
                 blank_plots: [], errors: window.shipmotionErrors,
                 y_spans: [], min_y_spans: []};
    plots.forEach(function (u, i) {
      if (inkPixels(u) > 200) check.plots_drawn++;
      else check.blank_plots.push(i);
      check.y_spans.push(u.scales.y.max - u.scales.y.min);
      check.min_y_spans.push(u.shipmotionSpec.min_y_span);
    });
    var pre = document.createElement('pre');
    pre.id = 'shipmotion-selfcheck';
    pre.hidden = true;
    pre.textContent = JSON.stringify(check);
    document.body.appendChild(pre);
  });
})();
