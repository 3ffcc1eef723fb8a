/*
 * chute's report page (cli/out/html_page.c puts it inline, after the data block). It reads the
 * run's files from the data block (id chute-data), builds a scene in local metres (x east, y north)
 * and draws it on a Leaflet map (geographic runs: Web Mercator, OpenStreetMap tiles when they
 * load, else a latitude/longitude grid; other runs: x/y metres with a grid) or, in a build
 * without Leaflet, in its own SVG view. It writes what it drew into #chute-status (data-state,
 * data-layers) for the tests, and never logs to the console.
 */
(function () {
  'use strict';
  var statusEl = document.createElement('div');
  statusEl.id = 'chute-status';
  statusEl.hidden = true;
  document.body.appendChild(statusEl);
  var problems = [];
  window.addEventListener('error', function (e) {
    problems.push(String(e.message));
    statusEl.setAttribute('data-state', 'error: ' + problems.join('; '));
  });

  function el(tag, attrs, text) {
    var e = document.createElement(tag);
    for (var k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function readJSON(id) {
    var e = document.getElementById(id);
    if (!e) return null;
    try { return JSON.parse(e.textContent); } catch (err) { problems.push(id + ': ' + err.message); return null; }
  }
  function fmt(v, d) { return (typeof v === 'number' && isFinite(v)) ? v.toFixed(d === undefined ? 1 : d) : '\u2013'; }
  function pct(v, d) { return (typeof v === 'number' && isFinite(v)) ? (100 * v).toFixed(d === undefined ? 1 : d) + ' %' : '\u2013'; }

  var data = readJSON('chute-data') || {files: {}};
  var files = data.files || {};
  function json(name) {
    var f = files[name];
    if (f && f.json === null) problems.push(name + ' could not be read');
    return f ? f.json : null;
  }
  function text(name) { return files[name] ? files[name].text : null; }

  function parseCSV(t) {
    var lines = t.split('\n').filter(function (l) { return l.length && l[0] !== '#'; });
    var header = lines.length ? lines[0].split(',') : [];
    var rows = lines.slice(1).map(function (l) { return l.split(','); });
    return {
      header: header, rows: rows,
      col: function (name, numeric) {
        var i = header.indexOf(name);
        if (i < 0) return null;
        return rows.map(function (r) { return numeric === false ? r[i] : (r[i] === '' ? NaN : Number(r[i])); });
      }
    };
  }

  /* WGS84 radii of curvature at a latitude: offsets of a few km about an anchor whose
   * latitude/longitude the tool computed (an ellipse about its mean) are exact to mm. */
  function anchor(lat0, lon0, x0, y0) {
    var a = 6378137, f = 1 / 298.257223563, e2 = f * (2 - f), p = lat0 * Math.PI / 180;
    var w = Math.sqrt(1 - e2 * Math.sin(p) * Math.sin(p)), N = a / w, M = a * (1 - e2) / (w * w * w);
    return function (x, y) {
      return [lat0 + (y - y0) / M * 180 / Math.PI, lon0 + (x - x0) / (N * Math.cos(p)) * 180 / Math.PI];
    };
  }

  /* ------------------------------------------------------------------ the scene */
  var summary = json('summary.json'), carp = json('carp.json'), study = json('study.json'),
      sens = json('sensitivity.json');
  var command = carp ? 'carp' : sens ? 'sensitivity' : study ? 'study' : summary ? (summary.command || 'mc') : null;
  var cfg = (carp || summary || sens || study || {}).config || {};
  var release = cfg.release || {};
  var geo = typeof release.latitude_deg === 'number' && typeof release.longitude_deg === 'number';
  var gj = json('landings.geojson') || json('carp.geojson');
  var landT = text('landings.csv'), inT = text('inputs.csv');
  var land = landT ? parseCSV(landT) : null;
  /* The drawn inputs of each sample (inputs.csv), by sample index. */
  var inputs = inT ? parseCSV(inT) : null, inputOf = {};
  if (inputs) inputs.rows.forEach(function (r) { inputOf[r[0]] = r; });
  var layers = [];          /* {id, name, color, items: [...], on} */
  function layer(id, name, color, on) {
    var l = {id: id, name: name, color: color, items: [], on: on !== false};
    layers.push(l);
    return l;
  }
  /* Items: {t: 'poly'|'line'|'pt'|'cross'|'pts', xy: [[x, y]...] and/or ll: [[lat, lon]...], style, tip}. */

  var stats = summary && summary.stats;
  var ellipses = summary && summary.ellipses;
  var projMean = null;

  /* Landings: from landings.csv (with the tool's latitude/longitude when geographic). */
  var pts = null;
  if (land) {
    var X = land.col('x_m'), Y = land.col('y_m'), S = land.col('status', false), LA = land.col('lat_deg'),
        LO = land.col('lon_deg');
    if (X && Y) {
      pts = [];
      for (var i = 0; i < X.length; i++) {
        if (!isFinite(X[i]) || !isFinite(Y[i])) continue;
        pts.push({x: X[i], y: Y[i], status: S ? S[i] : 'ok', lat: LA ? LA[i] : NaN, lon: LO ? LO[i] : NaN, row: land.rows[i]});
      }
    }
  }
  /* Mean and covariance of the landed points (carp.json has no ellipses: the page's own, same formula). */
  function cloudStats(p) {
    var ok = p.filter(function (q) { return q.status === 'ok'; }), n = ok.length;
    if (n < 2) return null;
    var mx = 0, my = 0, la = 0, lo = 0;
    ok.forEach(function (q) { mx += q.x; my += q.y; la += q.lat; lo += q.lon; });
    mx /= n; my /= n; la /= n; lo /= n;
    var sxx = 0, sxy = 0, syy = 0;
    ok.forEach(function (q) { var dx = q.x - mx, dy = q.y - my; sxx += dx * dx; sxy += dx * dy; syy += dy * dy; });
    sxx /= n - 1; sxy /= n - 1; syy /= n - 1;
    var d = ok.map(function (q) { return Math.hypot(q.x - mx, q.y - my); }).sort(function (a, b) { return a - b; });
    var h = 0.5 * (n - 1), cep = d[Math.floor(h)] + (h - Math.floor(h)) * ((d[Math.ceil(h)] || 0) - d[Math.floor(h)]);
    var tr = 0.5 * (sxx + syy), det = sxx * syy - sxy * sxy, disc = Math.sqrt(Math.max(tr * tr - det, 0));
    var l1 = tr + disc, l2 = Math.max(tr - disc, 0), ang = 0.5 * Math.atan2(2 * sxy, sxx - syy);
    var ell = [0.5, 0.95, 0.99].map(function (pp) {
      var k = -2 * Math.log(1 - pp);
      return {p: pp, semi_major_m: Math.sqrt(k * l1), semi_minor_m: Math.sqrt(k * l2), angle_rad: ang};
    });
    return {n: n, mean: [mx, my], meanLL: [la, lo], std: [Math.sqrt(sxx), Math.sqrt(syy)], cep: cep, ellipses: ell};
  }
  var cloud = pts ? cloudStats(pts) : null;
  var mean = stats ? stats.mean : cloud ? cloud.mean : null;
  if (geo && mean) {
    var mll = summary && summary.geo && typeof summary.geo.mean_latitude_deg === 'number'
      ? [summary.geo.mean_latitude_deg, summary.geo.mean_longitude_deg] : cloud ? cloud.meanLL : null;
    if (mll && isFinite(mll[0])) projMean = anchor(mll[0], mll[1], mean[0], mean[1]);
  }
  var ellList = ellipses || (cloud ? cloud.ellipses : null);
  var cepMean = stats ? stats.cep_mean : cloud ? cloud.cep : NaN;

  function bearing(angleRad) {
    /* The major axis: a math angle from east toward north, as a bearing clockwise from true
     * north folded into [0, 180) (an axis has two ends). */
    var b = 90 - angleRad * 180 / Math.PI;
    b = ((b % 180) + 180) % 180;
    return b;
  }
  function ellipseXY(cx, cy, a, b, t) {
    var out = [], c = Math.cos(t), s = Math.sin(t);
    for (var k = 0; k <= 96; k++) {
      var u = 2 * Math.PI * k / 96, ex = a * Math.cos(u), ey = b * Math.sin(u);
      out.push([cx + ex * c - ey * s, cy + ex * s + ey * c]);
    }
    return out;
  }
  function withLL(xy, proj) { return proj ? xy.map(function (q) { return proj(q[0], q[1]); }) : null; }

  var ZONE = ['#2e7d32', '#6a1b9a', '#00838f', '#ef6c00'];
  /* Drop zones: the GeoJSON's polygons (the tool's latitude/longitude) and the config's metres. */
  var zonesCfg = (summary && summary.zones) || (cfg.zones || []).map(function (z) { return {name: z.name, vertices_m: z.points_m}; });
  var zoneLL = {};
  if (gj && gj.features) gj.features.forEach(function (f) {
    if (f.properties && f.properties.kind === 'zone' && f.geometry && f.geometry.type === 'Polygon')
      zoneLL[f.properties.name] = f.geometry.coordinates[0].map(function (c) { return [c[1], c[0]]; });
  });
  var carpZone = carp && carp.zone ? carp.zone.name : null;
  if (zonesCfg.length) {
    var zl = layer('zones', 'drop zones', ZONE[0]);
    zonesCfg.forEach(function (z, i) {
      var p = z.p !== undefined ? z : null;
      var tip = z.name + (p ? ': P(in zone) ' + pct(p.p) + ' (95 % interval ' + pct(p.lo) + ' \u2013 ' + pct(p.hi) + ')' : '');
      if (carp && carp.p_at_carp && z.name === carpZone) tip = z.name + ': P(in zone) at the CARP ' + pct(carp.p_at_carp.p);
      zl.items.push({t: 'poly', xy: z.vertices_m, ll: zoneLL[z.name] || null, color: ZONE[i % ZONE.length], tip: tip,
                     label: z.name});
    });
  }
  var track = null;
  if (carp) {
    var tl = layer('track', 'aircraft track and release window', '#37474f');
    var h = (carp.heading_deg || 0) * Math.PI / 180, u = [Math.sin(h), Math.cos(h)], half = (cfg.carp && cfg.carp.half_length_m) || 600;
    var c0 = carp.carp, pc = geo ? anchor(c0.latitude_deg, c0.longitude_deg, c0.x_m, c0.y_m) : null;
    var a0 = [c0.x_m - 1.25 * half * u[0], c0.y_m - 1.25 * half * u[1]], a1 = [c0.x_m + 1.25 * half * u[0], c0.y_m + 1.25 * half * u[1]];
    track = [a0, a1];
    tl.items.push({t: 'line', xy: track, ll: withLL(track, pc), color: '#37474f', dash: '8 6', width: 2, nofit: true,
                   tip: 'track ' + fmt(carp.heading_deg, 0) + '\u00b0 true, ground speed ' + fmt(carp.ground_speed_m_s, 1) + ' m/s'});
    if (carp.window && carp.window.start) {
      var w = carp.window, ws = [[w.start.x_m, w.start.y_m], [w.end.x_m, w.end.y_m]];
      tl.items.push({t: 'line', xy: ws, ll: geo ? [[w.start.latitude_deg, w.start.longitude_deg], [w.end.latitude_deg, w.end.longitude_deg]] : null,
                     color: '#f9a825', width: 7,
                     tip: 'release window: P \u2265 ' + fmt(carp.threshold, 2) + ' over ' + fmt(w.length_m, 0) + ' m, ' + fmt(w.duration_s, 1) + ' s'});
    }
  }
  /* The nominal descent (mean wind, no gusts: nominal.csv), release to landing. */
  var nomT = text('nominal.csv');
  if (nomT) {
    var nom = parseCSV(nomT), NX = nom.col('x_m'), NY = nom.col('y_m'), NLA = nom.col('lat_deg'), NLO = nom.col('lon_deg'),
        NT = nom.col('t_s'), nxy = [], nll = [];
    for (var k = 0; NX && k < NX.length; k++) {
      if (!isFinite(NX[k]) || !isFinite(NY[k])) continue;
      nxy.push([NX[k], NY[k]]);
      if (NLA) nll.push([NLA[k], NLO[k]]);
    }
    if (nxy.length > 1) {
      var nl = layer('nominal', 'nominal descent (mean wind)', '#455a64');
      var last = nxy[nxy.length - 1];
      nl.items.push({t: 'line', xy: nxy, ll: geo && NLA ? nll : null, color: '#455a64', width: 2.5,
                     tip: 'nominal descent (mean wind, no gusts, inputs at their base values): lands at ' + fmt(last[0]) + ' m E, ' + fmt(last[1]) + ' m N after ' + fmt(NT[NT.length - 1], 1) + ' s'});
    }
  }
  if (pts) {
    var ll = layer('landings', 'landings', '#1565c0');
    ll.items.push({t: 'pts', pts: pts});
  }
  if (ellList && mean) {
    var el_ = layer('ellipses', 'confidence ellipses', '#6a1b9a');
    var EC = {0.5: '#8e24aa', 0.9: '#5e35b1', 0.95: '#d84315', 0.99: '#6d4c41'};
    ellList.forEach(function (e) {
      if (Math.abs(e.p - 0.9) < 1e-9) return; /* in summary.json; not drawn, as in scatter.svg */
      var xy = ellipseXY(mean[0], mean[1], e.semi_major_m, e.semi_minor_m, e.angle_rad);
      el_.items.push({t: 'poly', xy: xy, ll: withLL(xy, projMean), color: EC[e.p] || '#6a1b9a', fill: 0, dash: e.p === 0.5 ? '3 4' : e.p === 0.99 ? '2 3' : '8 5',
                      tip: Math.round(100 * e.p) + ' % ellipse: ' + fmt(e.semi_major_m) + ' \u00d7 ' + fmt(e.semi_minor_m) + ' m, major axis bearing ' + fmt(bearing(e.angle_rad), 1) + '\u00b0'});
    });
  }
  if (isFinite(cepMean) && mean) {
    var cl = layer('cep', 'CEP circle', '#2e7d32');
    var cxy = ellipseXY(mean[0], mean[1], cepMean, cepMean, 0);
    cl.items.push({t: 'poly', xy: cxy, ll: withLL(cxy, projMean), color: '#2e7d32', fill: 0, width: 2.5, tip: 'CEP ' + fmt(cepMean) + ' m about the mean'});
  }
  var marks = layer('marks', 'target, mean, release, CARP', '#c62828');
  if (mean) marks.items.push({t: 'cross', xy: [mean], ll: projMean ? [projMean(mean[0], mean[1])] : null, color: '#212121', tip: 'mean landing'});
  if (stats && stats.target) {
    var tg = summary.geo ? [[summary.geo.target_latitude_deg, summary.geo.target_longitude_deg]] : null;
    marks.items.push({t: 'cross', xy: [stats.target], ll: tg, color: '#c62828', size: 9, tip: 'target'});
  }
  if (carp) {
    marks.items.push({t: 'cross', xy: [[carp.aim_point.x_m, carp.aim_point.y_m]], ll: geo ? [[carp.aim_point.latitude_deg, carp.aim_point.longitude_deg]] : null,
                      color: '#c62828', size: 9, tip: 'aim point (' + (carp.aim_point_source || '') + ')'});
    marks.items.push({t: 'pt', xy: [[carp.carp.x_m, carp.carp.y_m]], ll: geo ? [[carp.carp.latitude_deg, carp.carp.longitude_deg]] : null,
                      color: '#f9a825', r: 8, tip: 'CARP: release here (' + fmt(carp.carp.latitude_deg, 6) + ', ' + fmt(carp.carp.longitude_deg, 6) + ')'});
  } else if (release.position_m && (summary && summary.geo || !geo)) {
    var rl = geo ? [[summary.geo.release_latitude_deg, summary.geo.release_longitude_deg]] : null;
    marks.items.push({t: 'pt', xy: [[release.position_m[0], release.position_m[1]]], ll: rl, color: '#ffffff', stroke: '#212121', r: 6,
                      tip: 'release point, ' + fmt(release.position_m[2], 0) + ' m'});
  }
  if (!marks.items.length) layers.splice(layers.indexOf(marks), 1);

  /* ------------------------------------------------------------------ colouring of the landings */
  var STATUS = {ok: '#1565c0', diverged: '#c62828', solver_failed: '#ef6c00', time_limit: '#6d4c41', invalid_input: '#ad1457', callback_failed: '#455a64', off_terrain: '#827717'};
  var colorBy = 'status';
  function ramp(t) { /* viridis-like, t in [0, 1] */
    var c = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
    t = Math.min(Math.max(t, 0), 1) * 4;
    var i = Math.min(Math.floor(t), 3), f = t - i, a = c[i], b = c[i + 1];
    return 'rgb(' + [0, 1, 2].map(function (k) { return Math.round(a[k] + f * (b[k] - a[k])); }).join(',') + ')';
  }
  var numericCols = land ? land.header.filter(function (h) {
    if (['index', 'status', 'lat_deg', 'lon_deg'].indexOf(h) >= 0) return false;
    var v = land.col(h); return v && v.some(function (q) { return isFinite(q); });
  }) : [];
  var inputCols = inputs ? inputs.header.slice(1) : [];
  function valueOf(p, c) {
    if (c.indexOf('input: ') === 0) {
      var r = inputOf[p.row[0]], k = inputs.header.indexOf(c.slice(7));
      return r && r[k] !== '' ? Number(r[k]) : NaN;
    }
    var i = land.header.indexOf(c);
    return p.row[i] === '' ? NaN : Number(p.row[i]);
  }
  function pointColor(p) {
    if (colorBy === 'status') return STATUS[p.status] || '#757575';
    var v = valueOf(p, colorBy);
    return isFinite(v) ? ramp((v - colorRange[0]) / ((colorRange[1] - colorRange[0]) || 1)) : '#9e9e9e';
  }
  var colorRange = [0, 1];
  function setColorBy(c) {
    colorBy = c;
    if (c !== 'status') {
      var v = pts.map(function (p) { return valueOf(p, c); }).filter(isFinite);
      colorRange = [Math.min.apply(null, v), Math.max.apply(null, v)];
    }
  }

  /* ------------------------------------------------------------------ page layout */
  var app = document.getElementById('app');
  app.textContent = '';
  var head = el('header');
  var titles = {mc: 'Landing dispersion', merge: 'Landing dispersion', carp: 'Release point (CARP) and release window',
                study: 'Study', sensitivity: 'Sensitivity'};
  head.appendChild(el('h1', {}, 'chute \u2014 ' + (titles[command] || 'report')));
  var cfgFile = cfg.file || (study && study.config) || (cfg.canopy ? 'built-in defaults (reference case P)' : 'not recorded in ' + (sens ? 'sensitivity.json' : 'study.json'));
  head.appendChild(el('p', {'class': 'sub'}, (command || '?') + ' run \u00b7 config ' + cfgFile + ' \u00b7 ' + (data.generator || 'chute')));
  app.appendChild(head);
  document.title = 'chute report \u2014 ' + (titles[command] || 'report') + (cfg.file ? ' (' + cfg.file + ')' : '');
  var main = el('main');
  app.appendChild(main);
  var mapBox = el('section', {'class': 'mapbox'});
  var side = el('aside');
  main.appendChild(mapBox);
  main.appendChild(side);

  function table(rows, cls) {
    var t = el('table', cls ? {'class': cls} : {});
    rows.forEach(function (r) {
      var tr = el('tr');
      tr.appendChild(el('th', {}, r[0]));
      tr.appendChild(el('td', {}, r[1]));
      t.appendChild(tr);
    });
    return t;
  }
  function card(title) {
    var c = el('div', {'class': 'card'});
    c.appendChild(el('h2', {}, title));
    side.appendChild(c);
    return c;
  }

  /* The summary panel. */
  function describeConfig() {
    var parts = [], cn = cfg.canopy || {};
    if (cn.variant) parts.push('canopy ' + cn.variant + (cn.diameter_m ? ' (' + fmt(cn.diameter_m, 2) + ' m)' : ''));
    if (cn.mass_kg !== undefined) parts.push(fmt(cn.mass_kg, 1) + ' kg');
    if (release.position_m) parts.push('released at ' + fmt(release.position_m[2], 0) + ' m' +
      (release.velocity_m_s ? ', ' + fmt(Math.hypot(release.velocity_m_s[0], release.velocity_m_s[1]), 1) + ' m/s horizontal' : ''));
    if (geo) parts.push('over ' + fmt(release.latitude_deg, 5) + '\u00b0, ' + fmt(release.longitude_deg, 5) + '\u00b0');
    var wd = cfg.wind || {}, g = wd.gust || {};
    if (g.mode && g.mode !== 'none') parts.push(g.mode + ' gusts \u03c8 = ' + fmt(g.psi_m_s, 1) + ' m/s');
    if (wd.mean && wd.mean.length) parts.push('mean wind profile of ' + wd.mean.length + ' levels');
    var unc = cfg.uncertain || {}, names = Object.keys(unc).filter(function (k) { return unc[k] && unc[k].distribution && unc[k].distribution !== 'none'; });
    if (names.length) parts.push('uncertain: ' + names.join(', '));
    if (cfg.model) parts.push(String(cfg.model).toUpperCase() + ' model');
    return parts.join('; ');
  }
  var sc = card('Summary');
  /* The figure a planner reads first, large: P(in zone) (at the CARP for carp), else the CEP. */
  function headline(label, value, sub, p) {
    /* A probability is coloured by how it reads: 90 % and above good, below 50 % poor. */
    var h = el('div', {'class': 'headline' + (p === undefined ? '' : p >= 0.9 ? ' good' : p >= 0.5 ? ' fair' : ' poor')});
    h.appendChild(el('div', {'class': 'hl-value'}, value));
    h.appendChild(el('div', {'class': 'hl-label'}, label));
    if (sub) h.appendChild(el('div', {'class': 'hl-sub'}, sub));
    sc.appendChild(h);
  }
  var z0 = summary && summary.zones && summary.zones[0];
  if (carp && carp.p_at_carp) headline('P(in ' + (carpZone || 'zone') + ') released at the CARP', pct(carp.p_at_carp.p), '95 % interval ' + pct(carp.p_at_carp.lo) + ' \u2013 ' + pct(carp.p_at_carp.hi), carp.p_at_carp.p);
  else if (z0) headline('P(in ' + z0.name + ')', pct(z0.p), '95 % interval ' + pct(z0.lo) + ' \u2013 ' + pct(z0.hi) + ', ' + z0.inside + ' of ' + z0.n + ' landings', z0.p);
  else if (stats) headline('CEP about the mean', fmt(stats.cep_mean) + ' m', 'standard error ' + fmt(stats.se_cep_mean, 2) + ' m, ' + stats.n + ' landings');
  var rows = [];
  if (summary && summary.counts) {
    var c = summary.counts;
    rows.push(['samples', c.ok + ' landed of ' + c.requested + (c.failed ? ' (' + c.failed + ' failed)' : '') + (c.not_run ? ', ' + c.not_run + ' not run' : '')]);
  } else if (carp) {
    rows.push(['samples', carp.landed + ' landed of ' + carp.samples + ' a run, ' + (carp.runs ? carp.runs.length : '?') + ' runs']);
  }
  (summary && summary.zones || []).forEach(function (z) {
    rows.push(['P(in ' + z.name + ')', pct(z.p) + '  (' + z.inside + ' of ' + z.n + '; 95 % interval ' + pct(z.lo) + ' \u2013 ' + pct(z.hi) + ')']);
  });
  if (summary && summary.in_any_zone && (summary.zones || []).length > 1) {
    var az = summary.in_any_zone;
    rows.push(['P(in any zone)', pct(az.p) + ' (95 % interval ' + pct(az.lo) + ' \u2013 ' + pct(az.hi) + ')']);
  }
  if (carp) {
    rows.push(['CARP', fmt(carp.carp.x_m) + ' m E, ' + fmt(carp.carp.y_m) + ' m N' + (geo ? '  (' + fmt(carp.carp.latitude_deg, 6) + ', ' + fmt(carp.carp.longitude_deg, 6) + ')' : '')]);
    if (carp.carp.mgrs) rows.push(['CARP (MGRS)', carp.carp.mgrs]);
    rows.push(['track', fmt(carp.heading_deg, 1) + '\u00b0 true at ' + fmt(carp.ground_speed_m_s, 1) + ' m/s']);
    rows.push(['timing', fmt(carp.time_s, 1) + ' s ' + (carp.time_s < 0 ? 'before' : 'after') + ' abeam the aim point']);
    if (carp.p_at_carp) rows.push(['P(in ' + (carpZone || 'zone') + ') at CARP', pct(carp.p_at_carp.p) + ' (95 % interval ' + pct(carp.p_at_carp.lo) + ' \u2013 ' + pct(carp.p_at_carp.hi) + ')']);
    if (carp.window && carp.window.start) rows.push(['release window', 'P \u2265 ' + fmt(carp.threshold, 2) + ': ' + fmt(carp.window.length_m, 0) + ' m, ' + fmt(carp.window.duration_s, 1) + ' s (' + fmt(carp.window.start_time_s, 1) + ' to ' + fmt(carp.window.end_time_s, 1) + ' s)']);
    else if (carp.window === null || (carp.window && !carp.window.start)) rows.push(['release window', 'none above ' + fmt(carp.threshold, 2)]);
  }
  if (stats) {
    rows.push(['mean landing', fmt(stats.mean[0]) + ' m E, ' + fmt(stats.mean[1]) + ' m N (\u00b1 ' + fmt(stats.se_mean[0]) + ', ' + fmt(stats.se_mean[1]) + ')']);
    rows.push(['std', fmt(stats.std[0]) + ' m E, ' + fmt(stats.std[1]) + ' m N']);
    rows.push(['CEP', fmt(stats.cep_mean) + ' m about the mean (\u00b1 ' + fmt(stats.se_cep_mean) + '), ' + fmt(stats.cep_target) + ' m about the target']);
  } else if (cloud) {
    rows.push(['mean landing', fmt(cloud.mean[0]) + ' m E, ' + fmt(cloud.mean[1]) + ' m N']);
    rows.push(['std', fmt(cloud.std[0]) + ' m E, ' + fmt(cloud.std[1]) + ' m N']);
    rows.push(['CEP', fmt(cloud.cep) + ' m about the mean']);
  }
  if (ellList) {
    var e95 = ellList.filter(function (e) { return Math.abs(e.p - 0.95) < 1e-9; })[0];
    if (e95) rows.push(['95 % ellipse', fmt(e95.semi_major_m) + ' \u00d7 ' + fmt(e95.semi_minor_m) + ' m, major axis bearing ' + fmt(bearing(e95.angle_rad), 1) + '\u00b0']);
  }
  if (summary && summary.geo && typeof summary.geo.mean_latitude_deg === 'number')
    rows.push(['mean (map)', fmt(summary.geo.mean_latitude_deg, 6) + ', ' + fmt(summary.geo.mean_longitude_deg, 6)]);
  if (summary && summary.run) rows.push(['run', 'seed ' + summary.run.seed + ', ' + fmt(summary.run.wall_time_s, 2) + ' s on ' + summary.run.threads + ' thread' + (summary.run.threads === 1 ? '' : 's')]);
  if (rows.length) sc.appendChild(table(rows, 'kv'));
  var cd = describeConfig();
  if (cd) sc.appendChild(el('p', {'class': 'cfg'}, cd + '.'));
  if (carp && carp.method) sc.appendChild(el('p', {'class': 'note'}, 'Method: ' + carp.method + '.'));

  /* Study and sensitivity: their tables. */
  function gridTable(head, body) {
    var t = el('table', {'class': 'grid'}), hr = el('tr');
    head.forEach(function (h) { hr.appendChild(el('th', {}, h)); });
    t.appendChild(hr);
    body.forEach(function (r) {
      var tr = el('tr');
      r.forEach(function (v) { tr.appendChild(el('td', {}, String(v))); });
      t.appendChild(tr);
    });
    return t;
  }
  if (study && study.points) {
    /* chute study --sweep: one row per point, with P(in zone) when the config has zones. */
    var keys = study.keys || [], zn = study.points.length && study.points[0].zones ? study.points[0].zones.map(function (z) { return z.name; }) : [];
    rows = [['config', (study.config || 'built-in defaults') + (study.sets && study.sets.length ? ' with ' + study.sets.join(', ') : '')],
            ['points', study.points.length + ' (' + keys.join(' × ') + ')']];
    sc.appendChild(table(rows, 'kv'));
    var st = card('Study points');
    st.appendChild(gridTable(keys.concat(['ok', 'std x', 'std y', 'CEP']).concat(zn.map(function (z) { return 'P(' + z + ')'; })),
      study.points.map(function (q) {
        return keys.map(function (k) { return JSON.stringify(q.values[k]); })
          .concat([q.ok + '/' + q.samples, fmt(q.std && q.std[0]), fmt(q.std && q.std[1]), fmt(q.cep_mean)])
          .concat((q.zones || []).map(function (z) { return pct(z.p); }));
      })));
  } else if (study && study.runs) {
    /* chute study: the paper's Table 3 grid. */
    sc.appendChild(table([['samples', study.samples + ' a point, seed ' + study.seed], ['paper', study.paper || '']], 'kv'));
    var s3 = card('Table 3: std of the landing x, m');
    s3.appendChild(gridTable(['canopy', 'gust', 'ψ', 'std x', 'paper', 'drift est.'], study.runs.map(function (r) {
      return [r.canopy, r.gust, fmt(r.psi_m_s, 0), fmt(r.std_m && r.std_m[0]), fmt(r.paper_std_x_m), fmt(r.drift_std_x_m)];
    })));
  }
  if (sens) {
    sc.appendChild(table([['method', sens.method || '?'], ['samples', sens.samples + ' rows, ' + sens.descents + ' descents']], 'kv'));
    if (sens.estimator) sc.appendChild(el('p', {'class': 'note'}, sens.estimator + '.'));
    var sn = card('Sensitivity indices');
    Object.keys(sens.outputs || {}).forEach(function (k) {
      var o = sens.outputs[k];
      sn.appendChild(el('h3', {}, o.description || k));
      sn.appendChild(gridTable(['input', 'first order', 'total'], (o.indices || []).map(function (ix) {
        return [ix.input, fmt(ix.first, 2) + ' ± ' + fmt(ix.first_se, 2), fmt(ix.total, 2) + ' ± ' + fmt(ix.total_se, 2)];
      })));
    });
  }

  /* Figures of the set (SVG, drawn by the tool). */
  var figs = ['carp.svg', 'convergence.svg', 'fig15-scatter.svg', 'fig12-convergence.svg', 'study.svg', 'sensitivity.svg'].filter(text);
  var figBox = null;
  if (figs.length) {
    figBox = el('section', {'class': 'figs'});
    figs.forEach(function (n) {
      var fig = el('figure');
      var img = el('img', {alt: n});
      img.src = 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(text(n));
      fig.appendChild(img);
      fig.appendChild(el('figcaption', {}, n));
      figBox.appendChild(fig);
    });
  }

  /* ------------------------------------------------------------------ the view */
  var drawn = [];
  var haveView = layers.some(function (l) { return l.items.length; });
  /* #svg in the address: the view of a build without Leaflet (its test). */
  var useLeaflet = typeof window.L !== 'undefined' && location.hash.indexOf('svg') < 0;
  var controls = el('div', {'class': 'controls'});
  var view = null;
  if (!haveView) {
    main.removeChild(mapBox);
    main.classList.add('nomap');
  } else {
    view = useLeaflet ? leafletView(mapBox, geo) : svgView(mapBox);
    if (!useLeaflet) mapBox.appendChild(el('p', {'class': 'note'}, 'This chute was built without Leaflet (Debian: libjs-leaflet), so the view is a plain SVG plot in local metres without a map.'));
    layers.forEach(function (l) { if (l.items.length) view.addLayer(l); });
    view.fit();
  }
  if (figBox) app.appendChild(figBox);

  /* Layer switches and the colouring select. */
  if (view) {
    var lc = card('Layers');
    layers.forEach(function (l) {
      if (!l.items.length) return;
      var lab = el('label', {'class': 'layer'}), cb = el('input', {type: 'checkbox'});
      cb.checked = true;
      cb.addEventListener('change', function () { view.show(l, cb.checked); });
      lab.appendChild(cb);
      var sw = el('span', {'class': 'swatch'});
      sw.style.background = l.color;
      lab.appendChild(sw);
      lab.appendChild(document.createTextNode(' ' + l.name));
      lc.appendChild(lab);
    });
    if (pts && land) {
      var sel = el('select', {id: 'color-by'});
      sel.appendChild(el('option', {value: 'status'}, 'status'));
      inputCols.forEach(function (h) { sel.appendChild(el('option', {value: 'input: ' + h}, 'input: ' + h)); });
      numericCols.forEach(function (h) { sel.appendChild(el('option', {value: h}, h)); });
      sel.addEventListener('change', function () { setColorBy(sel.value); view.recolor(); legendUpdate(); });
      var cl_ = el('label', {'class': 'colorby'}, 'colour landings by ');
      cl_.appendChild(sel);
      lc.appendChild(cl_);
      var leg = el('div', {'class': 'legend'});
      lc.appendChild(leg);
      var legendUpdate = function () {
        leg.textContent = '';
        if (colorBy === 'status') {
          var seen = {};
          pts.forEach(function (p) { seen[p.status] = (seen[p.status] || 0) + 1; });
          Object.keys(seen).forEach(function (s) {
            var it = el('span', {'class': 'key'}), sw = el('span', {'class': 'dot'});
            sw.style.background = STATUS[s] || '#757575';
            it.appendChild(sw);
            it.appendChild(document.createTextNode(s + ' (' + seen[s] + ')'));
            leg.appendChild(it);
          });
        } else {
          var bar = el('span', {'class': 'rampbar'});
          leg.appendChild(el('span', {}, fmt(colorRange[0], 2)));
          leg.appendChild(bar);
          leg.appendChild(el('span', {}, fmt(colorRange[1], 2)));
        }
      };
      legendUpdate();
      var lf = files['landings.csv'];
      if (lf && lf.stride > 1) lc.appendChild(el('p', {'class': 'note'}, 'Showing ' + lf.kept + ' of ' + lf.rows + ' landings (one in ' + lf.stride + ', evenly).'));
    }
  }
  var about = card('About');
  about.appendChild(el('p', {}, 'Made by ' + (data.generator || 'chute') + ' from the files of this output directory; remake it with chute report DIR. Ellipse bearings are of the major axis, degrees clockwise from true north.'));
  if (data.skipped) about.appendChild(el('p', {'class': 'note'}, 'Left out (too large to embed): ' + data.skipped + '.'));
  var notice = readJSON('chute-leaflet-notice');
  if (notice) {
    var det = el('details'), sm = el('summary', {}, 'Leaflet licence (BSD-2-clause)');
    det.appendChild(sm);
    det.appendChild(el('pre', {}, notice));
    about.appendChild(det);
  }
  if (view && view.tilesNote) about.appendChild(view.tilesNote);

  /* The map legend's entries: [css class, colour, text] for what the scene has. */
  function symbols() {
    var out = [], has = function (id) { return layers.some(function (l) { return l.id === id && l.items.length; }); };
    if (has('zones')) out.push(['area', ZONE[0], 'drop zone']);
    if (pts) out.push(['dot', STATUS.ok, 'landing']);
    if (has('nominal')) out.push(['line', '#455a64', 'nominal descent (mean wind)']);
    if (has('ellipses')) out.push(['dash', '#d84315', '50 / 95 / 99 % ellipses']);
    if (has('cep')) out.push(['ring', '#2e7d32', 'CEP about the mean']);
    if (mean) out.push(['cross', '#212121', 'mean landing']);
    if (stats && stats.target) out.push(['cross', '#c62828', 'target']);
    if (carp) {
      out.push(['cross', '#c62828', 'aim point']);
      out.push(['disc', '#f9a825', 'CARP']);
      if (carp.window && carp.window.start) out.push(['bar', '#f9a825', 'release window']);
      out.push(['dash', '#37474f', 'track']);
    } else if (release.position_m) out.push(['disc', '#ffffff', 'release point']);
    return out;
  }

  /* ------------------------------------------------------------------ Leaflet view */
  function niceStep(range, want) {
    var raw = range / want, mag = Math.pow(10, Math.floor(Math.log10(raw))), r = raw / mag;
    return (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * mag;
  }
  function leafletView(box, isGeo) {
    var div = el('div', {id: 'map'});
    box.appendChild(div);
    var map = L.map(div, {crs: isGeo ? L.CRS.EPSG3857 : L.CRS.Simple, zoomSnap: 0.25, minZoom: isGeo ? 2 : -12, maxZoom: isGeo ? 21 : 12,
                          attributionControl: isGeo, preferCanvas: true});
    if (isGeo) map.attributionControl.setPrefix('<a href="https://leafletjs.com">Leaflet</a>');
    L.control.scale({imperial: false, maxWidth: 160}).addTo(map);
    var toLL = function (it, k) {
      if (isGeo) return it.ll ? it.ll[k] : null;
      return [it.xy[k][1], it.xy[k][0]];
    };
    var groups = {}, ptLayers = [], fitTo = [];
    var grid = L.layerGroup().addTo(map);
    var online = false;
    function drawGrid() {
      grid.clearLayers();
      if (online) return;
      var b = map.getBounds(), w = b.getWest(), e = b.getEast(), s = b.getSouth(), n = b.getNorth();
      var sx = niceStep(e - w, 6), sy = isGeo ? sx : niceStep(n - s, 6);
      var style = {color: '#90a4ae', weight: 1, opacity: 0.7, interactive: false};
      var lab = function (v, step) {
        var d = Math.max(0, Math.ceil(-Math.log10(step) - 1e-9));
        return (isGeo ? v.toFixed(d) + '\u00b0' : v.toFixed(d) + ' m');
      };
      for (var x = Math.ceil(w / sx) * sx; x <= e; x += sx) {
        grid.addLayer(L.polyline([[s, x], [n, x]], style));
        grid.addLayer(L.marker([n, x], {interactive: false, icon: L.divIcon({className: 'gridlab gx', html: lab(x, sx) + (isGeo ? (x >= 0 ? ' E' : ' W') : ' E'), iconSize: null})}));
      }
      for (var y = Math.ceil(s / sy) * sy; y <= n; y += sy) {
        grid.addLayer(L.polyline([[y, w], [y, e]], style));
        grid.addLayer(L.marker([y, w], {interactive: false, icon: L.divIcon({className: 'gridlab gy', html: lab(y, sy) + (isGeo ? (y >= 0 ? ' N' : ' S') : ' N'), iconSize: null})}));
      }
    }
    map.on('moveend', drawGrid);
    var note = el('p', {'class': 'note'}, isGeo ? 'Map: a latitude/longitude grid (no map tiles could be loaded: offline).' : 'Local x (east) / y (north) metres about the simulation origin (no geographic release point).');
    if (isGeo && location.hash.indexOf('offline') < 0) {
      /* Tiles only once one has loaded: offline, the page stays quiet on its grid. */
      var probe = new Image();
      probe.onload = function () {
        online = true;
        L.tileLayer('https://tile.openstreetmap.org/{z}/{x}/{y}.png', {maxZoom: 19, maxNativeZoom: 19,
          attribution: '\u00a9 <a href="https://www.openstreetmap.org/copyright">OpenStreetMap</a> contributors'}).addTo(map).bringToBack();
        drawGrid();
        note.textContent = 'Map: OpenStreetMap tiles (online).';
        statusEl.setAttribute('data-tiles', 'online');
      };
      probe.src = 'https://tile.openstreetmap.org/0/0/0.png';
    }
    function addItem(g, it) {
      var n = it.xy ? it.xy.length : 0, lls = [];
      for (var k = 0; k < n; k++) { var q = toLL(it, k); if (q) lls.push(q); }
      var o = null, st = {color: it.color, weight: it.width || 2, dashArray: it.dash || null};
      if (it.t === 'poly') { st.fillOpacity = it.fill === undefined ? 0.18 : it.fill; st.fill = st.fillOpacity > 0; o = L.polygon(lls, st); }
      else if (it.t === 'line') { st.opacity = 0.9; o = L.polyline(lls, st); }
      else if (it.t === 'pt') o = L.circleMarker(lls[0], {radius: it.r || 6, color: it.stroke || '#212121', weight: 2, fillColor: it.color, fillOpacity: 1});
      else if (it.t === 'cross') {
        var sz = it.size || 7;
        o = L.marker(lls[0], {icon: L.divIcon({className: 'cross', html: '<svg width="' + (2 * sz + 4) + '" height="' + (2 * sz + 4) + '"><path d="M2 2L' + (2 * sz + 2) + ' ' + (2 * sz + 2) + 'M2 ' + (2 * sz + 2) + 'L' + (2 * sz + 2) + ' 2" stroke="' + it.color + '" stroke-width="3"/></svg>', iconSize: [2 * sz + 4, 2 * sz + 4]})});
      } else if (it.t === 'pts') {
        var fg = L.featureGroup();
        it.pts.forEach(function (p) {
          var q = isGeo ? (isFinite(p.lat) ? [p.lat, p.lon] : null) : [p.y, p.x];
          if (!q) return;
          var m = L.circleMarker(q, {radius: 3, stroke: false, fillColor: pointColor(p), fillOpacity: 0.75});
          m._chutePt = p;
          var tip = 'sample ' + p.row[0] + ' (' + p.status + '): ' + fmt(p.x) + ' m E, ' + fmt(p.y) + ' m N';
          inputCols.forEach(function (h) { tip += '; ' + h + ' ' + fmt(valueOf(p, 'input: ' + h), 3); });
          m.bindTooltip(tip);
          fg.addLayer(m);
        });
        ptLayers.push(fg);
        o = fg;
      }
      if (!o) return;
      if (it.tip && o.bindTooltip) o.bindTooltip(it.tip, {sticky: true});
      if (!it.nofit) fitTo.push(o);
      g.addLayer(o);
      drawn.push(o);
    }
    /* The symbols, in the map's corner: only those drawn. */
    var legend = L.control({position: 'bottomright'});
    legend.onAdd = function () {
      var d = L.DomUtil.create('div', 'maplegend');
      symbols().forEach(function (s) {
        var row = el('div', {'class': 'ml-row'});
        row.appendChild(el('span', {'class': 'ml-sym ' + s[0]}));
        row.lastChild.style.setProperty('--c', s[1]);
        row.appendChild(document.createTextNode(s[2]));
        d.appendChild(row);
      });
      return d;
    };
    setTimeout(function () { legend.addTo(map); }, 0);
    return {
      tilesNote: note,
      addLayer: function (l) {
        var g = L.featureGroup();
        l.items.forEach(function (it) { addItem(g, it); });
        g.addTo(map);
        groups[l.id] = g;
      },
      show: function (l, on) { if (on) groups[l.id].addTo(map); else map.removeLayer(groups[l.id]); },
      recolor: function () { ptLayers.forEach(function (fg) { fg.eachLayer(function (m) { m.setStyle({fillColor: pointColor(m._chutePt)}); }); }); },
      fit: function () {
        /* Everything but the long track line: the zone, the cloud, the window and the CARP. */
        var gb = L.featureGroup(fitTo).getBounds();
        if (gb.isValid()) map.fitBounds(gb.pad(0.12)); else map.setView([0, 0], 2);
        drawGrid();
      },
      layerIds: function () { return Object.keys(groups); }
    };
  }

  /* ------------------------------------------------------------------ SVG view (no Leaflet) */
  function svgView(box) {
    var NS = 'http://www.w3.org/2000/svg', W = 900, H = 640;
    var svg = document.createElementNS(NS, 'svg');
    svg.setAttribute('viewBox', '0 0 ' + W + ' ' + H);
    svg.setAttribute('id', 'map');
    box.appendChild(svg);
    var groups = {}, all = [];
    function mk(tag, a) { var e = document.createElementNS(NS, tag); for (var k in a) e.setAttribute(k, a[k]); return e; }
    return {
      addLayer: function (l) { groups[l.id] = l; all.push(l); },
      show: function (l, on) { var g = svg.querySelector('[data-layer="' + l.id + '"]'); if (g) g.style.display = on ? '' : 'none'; },
      recolor: function () { this.fit(); },
      fit: function () {
        while (svg.firstChild) svg.removeChild(svg.firstChild);
        var x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
        all.forEach(function (l) { l.items.forEach(function (it) {
          (it.pts || (it.xy || []).map(function (q) { return {x: q[0], y: q[1]}; })).forEach(function (p) {
            if (isFinite(p.x) && isFinite(p.y)) { x0 = Math.min(x0, p.x); x1 = Math.max(x1, p.x); y0 = Math.min(y0, p.y); y1 = Math.max(y1, p.y); }
          });
        }); });
        var pad = 0.08 * Math.max(x1 - x0, y1 - y0, 1), sc = Math.min((W - 80) / (x1 - x0 + 2 * pad), (H - 60) / (y1 - y0 + 2 * pad));
        var cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
        var px = function (x) { return W / 2 + 20 + (x - cx) * sc; }, py = function (y) { return H / 2 - 10 - (y - cy) * sc; };
        var step = niceStep((W - 80) / sc, 8), gg = mk('g', {'class': 'grid'});
        for (var gx = Math.ceil((cx - W / 2 / sc) / step) * step; gx < cx + W / 2 / sc; gx += step) {
          gg.appendChild(mk('line', {x1: px(gx), y1: 0, x2: px(gx), y2: H - 30, stroke: '#cfd8dc'}));
          var t = mk('text', {x: px(gx), y: H - 12, 'text-anchor': 'middle', 'font-size': 11}); t.textContent = gx.toFixed(0) + ' m'; gg.appendChild(t);
        }
        for (var gy = Math.ceil((cy - H / 2 / sc) / step) * step; gy < cy + H / 2 / sc; gy += step) {
          gg.appendChild(mk('line', {x1: 40, y1: py(gy), x2: W, y2: py(gy), stroke: '#cfd8dc'}));
          var u = mk('text', {x: 36, y: py(gy) + 4, 'text-anchor': 'end', 'font-size': 11}); u.textContent = gy.toFixed(0); gg.appendChild(u);
        }
        svg.appendChild(gg);
        all.forEach(function (l) {
          var g = mk('g', {'data-layer': l.id});
          l.items.forEach(function (it) {
            var d = (it.xy || []).map(function (q) { return px(q[0]).toFixed(1) + ',' + py(q[1]).toFixed(1); }).join(' ');
            var e = null;
            if (it.t === 'poly') e = mk('polygon', {points: d, stroke: it.color, fill: it.color, 'fill-opacity': it.fill === undefined ? 0.18 : it.fill, 'stroke-width': it.width || 2, 'stroke-dasharray': it.dash || 'none'});
            else if (it.t === 'line') e = mk('polyline', {points: d, stroke: it.color, fill: 'none', 'stroke-width': it.width || 2, 'stroke-dasharray': it.dash || 'none'});
            else if (it.t === 'pt') e = mk('circle', {cx: px(it.xy[0][0]), cy: py(it.xy[0][1]), r: it.r || 6, fill: it.color, stroke: it.stroke || '#212121', 'stroke-width': 2});
            else if (it.t === 'cross') { var X0 = px(it.xy[0][0]), Y0 = py(it.xy[0][1]), s = it.size || 7; e = mk('path', {d: 'M' + (X0 - s) + ' ' + (Y0 - s) + 'L' + (X0 + s) + ' ' + (Y0 + s) + 'M' + (X0 - s) + ' ' + (Y0 + s) + 'L' + (X0 + s) + ' ' + (Y0 - s), stroke: it.color, 'stroke-width': 3}); }
            else if (it.t === 'pts') { e = mk('g', {}); it.pts.forEach(function (p) { e.appendChild(mk('circle', {cx: px(p.x), cy: py(p.y), r: 2.5, fill: pointColor(p), 'fill-opacity': 0.75})); }); }
            if (e) { if (it.tip) { var ti = mk('title', {}); ti.textContent = it.tip; e.appendChild(ti); } g.appendChild(e); drawn.push(e); }
          });
          svg.appendChild(g);
        });
      },
      layerIds: function () { return all.map(function (l) { return l.id; }); }
    };
  }

  /* ------------------------------------------------------------------ for the tests */
  statusEl.setAttribute('data-command', command || '');
  statusEl.setAttribute('data-view', !view ? 'none' : useLeaflet ? (geo ? 'leaflet-geo' : 'leaflet-local') : 'svg');
  statusEl.setAttribute('data-layers', view ? view.layerIds().join(',') : '');
  statusEl.setAttribute('data-items', String(drawn.length));
  statusEl.setAttribute('data-points', String(pts ? pts.length : 0));
  if (!problems.length) statusEl.setAttribute('data-state', 'ok');
  else statusEl.setAttribute('data-state', 'error: ' + problems.join('; '));
})();
