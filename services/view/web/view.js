// vfleet-view front-end: a live chart of the fleet, drawn on a canvas from the
// latest /api/stream state on requestAnimationFrame. Plain browser JS; the only
// library is d3 (served by vfleet-view at /vendor/d3.min.js).
//
// Conventions: the API gives MATH angles (counter-clockwise from east, degrees)
// in a local frame (metres, x east, y north). The page shows operators compass
// angles (clockwise from north, "°T") in text; the drawing uses the math ones.
'use strict';
(() => {
  const VECTOR_S = 30;          // speed/course vectors show this many seconds ahead
  const TRACK_S = 60;           // tracks keep this many seconds of positions
  const TRACK_BUCKETS = 6;      // fading steps of a track
  const LINK_STALE_S = 3;       // link ages above this are shown red
  const FIELD_PERIOD_MS = 500;  // how often the selected boat's field is fetched
  const FIELD_GRID = 21;
  const PANEL_PERIOD_MS = 250;  // side panel text refresh
  const MAX_EVENTS = 5000;
  const CONTACT_LABEL_MAX = 80; // contact labels only when at most this many are on screen

  const $ = (id) => document.getElementById(id);
  const canvas = $('chart');
  const ctx = canvas.getContext('2d');
  const tl = $('timeline');
  const tctx = tl.getContext('2d');
  const tip = $('tip');

  const PALETTE = ['#4fc3f7', '#ff8a65', '#9ccc65', '#f06292', '#b39ddb', '#4db6ac',
    '#ffb74d', '#e57373', '#81d4fa', '#dce775', '#ce93d8', '#80cbc4'];
  const EVENT_STYLE = {
    collision: { color: '#ff4d4d', lane: 0, label: 'collision' },
    failsafe_entered: { color: '#ff6e40', lane: 0, label: 'failsafe in' },
    failsafe_exited: { color: '#a5d6a7', lane: 0, label: 'failsafe out' },
    watchdog: { color: '#f48fb1', lane: 0, label: 'watchdog' },
    dead_end: { color: '#ffd54f', lane: 0, label: 'dead end' },
    process_fault: { color: '#ff9800', lane: 1, label: 'fault' },
    process_restarted: { color: '#ffe082', lane: 1, label: 'restart' },
    mission_rejected: { color: '#e040fb', lane: 2, label: 'rejected' },
    mission_accepted: { color: '#66bb6a', lane: 2, label: 'accepted' },
    phase_change: { color: '#64b5f6', lane: 2, label: 'phase' },
    info: { color: '#90a4ae', lane: 2, label: 'info' },
  };
  const LANES = ['safety', 'process', 'mission'];
  const CHART_MARK_KINDS = new Set(['collision', 'process_fault', 'mission_rejected']);

  // ---------------------------------------------------------------- state
  const st = {
    scenario: null,
    fleet: null,          // latest fleet message
    fleetSeq: 0,          // increments per received fleet message
    drawnSeq: 0,
    frames: 0,            // fleet updates rendered
    lastMsgWall: 0,       // performance.now() of the latest fleet message
    firstT: null,
    tracks: new Map(),    // id -> {t: [], x: [], y: []}
    colors: new Map(),
    events: [],           // sorted by seq
    eventSeqs: new Set(),
    maxSeq: 0,
    selected: null,
    field: null, fieldErr: '', fieldInFlight: null, fieldSamplesDrawn: 0, fieldRetryAt: 0,
    mission: null, missionKey: '',
    follow: false,
    fitted: false,
    drawnBoats: [],
    mouse: null, dragging: false,
    hover: null,          // {kind, obj, X, Y}
    pinned: null,         // pinned event (timeline click)
    dirty: true,
  };

  // ---------------------------------------------------------------- helpers
  const rad = (d) => d * Math.PI / 180;
  const finite = (v) => typeof v === 'number' && Number.isFinite(v);
  const compass = (mathDeg) => ((90 - mathDeg) % 360 + 360) % 360;
  const CARD16 = ['N', 'NNE', 'NE', 'ENE', 'E', 'ESE', 'SE', 'SSE', 'S', 'SSW', 'SW', 'WSW', 'W', 'WNW', 'NW', 'NNW'];
  const cardinal = (bearing) => CARD16[Math.round(bearing / 22.5) % 16];
  const fmt3 = (b) => String(Math.round(b) % 360).padStart(3, '0');
  function fmtT(t) {
    if (!finite(t)) return '—';
    const s = Math.max(0, t);
    const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), sec = s % 60;
    return `${h > 0 ? h + ':' : ''}${String(m).padStart(2, '0')}:${sec.toFixed(1).padStart(4, '0')}`;
  }
  function fmtDur(s) {
    if (!finite(s)) return '—';
    if (s < 60) return s.toFixed(s < 10 ? 1 : 0) + ' s';
    if (s < 3600) return Math.floor(s / 60) + ' min ' + Math.floor(s % 60) + ' s';
    return (s / 3600).toFixed(1) + ' h';
  }
  const fmtAge = (a) => (finite(a) ? (a < 10 ? a.toFixed(1) : a.toFixed(0)) + ' s' : 'never');
  function fmtDist(m) {
    if (m >= 1000) return (m / 1000).toFixed(m % 1000 === 0 ? 0 : 1) + ' km';
    return (m < 1 ? m.toFixed(1) : Math.round(m)) + ' m';
  }
  function colorOf(id) {
    let c = st.colors.get(id);
    if (!c) {
      const i = st.colors.size;
      c = i < PALETTE.length ? PALETTE[i] : d3.hsl((i * 137.508) % 360, 0.65, 0.65).formatHex();
      st.colors.set(id, c);
    }
    return c;
  }
  function setText(el, s) { if (el._v !== s) { el._v = s; el.textContent = s; } }
  function setClass(el, cls, on) { const k = '_c_' + cls; if (el[k] !== on) { el[k] = on; el.classList.toggle(cls, on); } }

  // ---------------------------------------------------------------- view transform
  // World (x east, y north) -> zoom space (x, -y) -> screen via the d3 zoom transform.
  const view = { w: 1, h: 1, dpr: 1, t: d3.zoomIdentity };
  const SX = (x) => view.t.x + view.t.k * x;
  const SY = (y) => view.t.y - view.t.k * y;
  const WX = (X) => (X - view.t.x) / view.t.k;
  const WY = (Y) => -(Y - view.t.y) / view.t.k;
  const ppm = () => view.t.k; // pixels per metre

  const zoom = d3.zoom()
    .scaleExtent([1e-4, 5e3])
    .on('start', (e) => { if (e.sourceEvent && e.sourceEvent.type !== 'wheel') st.dragging = true; })
    .on('zoom', (e) => {
      view.t = e.transform;
      if (e.sourceEvent && e.sourceEvent.type !== 'wheel' && st.follow) setFollow(false);
      st.dirty = true;
    })
    .on('end', () => { st.dragging = false; });
  const csel = d3.select(canvas).call(zoom);

  function setTransform(k, cx, cy) {
    csel.call(zoom.transform, d3.zoomIdentity.translate(view.w / 2 - k * cx, view.h / 2 + k * cy).scale(k));
  }
  function fitBounds(b) {
    let [x0, x1, y0, y1] = b;
    if (!(x1 - x0 > 1)) { x0 -= 50; x1 += 50; }
    if (!(y1 - y0 > 1)) { y0 -= 50; y1 += 50; }
    const k = 0.9 * Math.min(view.w / (x1 - x0), view.h / (y1 - y0));
    setTransform(k, (x0 + x1) / 2, (y0 + y1) / 2);
  }
  function fit() {
    const sc = st.scenario;
    if (sc && Array.isArray(sc.extent) && sc.extent.length === 4 && sc.extent.every(finite)) { fitBounds(sc.extent); return true; }
    const xs = [], ys = [];
    for (const b of (st.fleet && st.fleet.boats) || []) if (finite(b.x_m) && finite(b.y_m)) { xs.push(b.x_m); ys.push(b.y_m); }
    for (const a of (sc && sc.areas) || []) {
      if (a.kind === 'polygon') for (const p of a.points || []) { xs.push(p[0]); ys.push(p[1]); }
      else if (a.kind === 'circle' && a.center) { xs.push(a.center[0] - a.radius_m, a.center[0] + a.radius_m); ys.push(a.center[1] - a.radius_m, a.center[1] + a.radius_m); }
    }
    if (!xs.length) { if (!st.fleet) return false; fitBounds([-200, 200, -200, 200]); return true; }
    let [x0, x1] = d3.extent(xs), [y0, y1] = d3.extent(ys);
    const mx = Math.max(50, 0.1 * (x1 - x0)), my = Math.max(50, 0.1 * (y1 - y0));
    fitBounds([x0 - mx, x1 + mx, y0 - my, y1 + my]);
    return true;
  }

  function resize() {
    const dpr = window.devicePixelRatio || 1;
    const r = canvas.getBoundingClientRect();
    const cx = WX(view.w / 2), cy = WY(view.h / 2);
    const w = Math.max(1, Math.round(r.width)), h = Math.max(1, Math.round(r.height));
    if (w === view.w && h === view.h && dpr === view.dpr) return;
    const had = view.w > 1;
    view.w = w; view.h = h; view.dpr = dpr;
    canvas.width = Math.round(w * dpr); canvas.height = Math.round(h * dpr);
    const tr = tl.getBoundingClientRect();
    tl.width = Math.round(tr.width * dpr); tl.height = Math.round(tr.height * dpr);
    tl._w = tr.width; tl._h = tr.height;
    if (had && st.fitted) setTransform(view.t.k, cx, cy);
    st.dirty = true;
  }
  new ResizeObserver(resize).observe($('chartwrap'));

  // ---------------------------------------------------------------- data in
  function onFleet(f) {
    if (!f || !Array.isArray(f.boats)) return;
    // A restarted vfleet-view numbers its events from 1 again: forget the old numbers.
    if (st.epoch !== undefined && f.epoch !== st.epoch) {
      st.events.length = 0; st.eventSeqs.clear(); st.maxSeq = 0;
      loadEvents(0);
    }
    st.epoch = f.epoch;
    const prev = st.fleet;
    if (prev && finite(prev.t_s) && finite(f.t_s) && f.t_s + 1 < prev.t_s) st.tracks.clear(); // replay restarted
    st.fleet = f;
    st.fleetSeq++;
    st.lastMsgWall = performance.now();
    if (st.firstT === null && finite(f.t_s)) st.firstT = f.t_s;
    const t = f.t_s;
    for (const b of f.boats) {
      colorOf(b.id);
      if (!finite(b.x_m) || !finite(b.y_m)) continue;
      let tr = st.tracks.get(b.id);
      if (!tr) { tr = { t: [], x: [], y: [] }; st.tracks.set(b.id, tr); }
      const n = tr.t.length;
      if (n && tr.t[n - 1] === t) { tr.x[n - 1] = b.x_m; tr.y[n - 1] = b.y_m; }
      else { tr.t.push(t); tr.x.push(b.x_m); tr.y.push(b.y_m); }
      let cut = 0;
      while (cut < tr.t.length && tr.t[cut] < t - TRACK_S) cut++;
      if (cut > 32 || (cut && tr.t.length > 2000)) { tr.t.splice(0, cut); tr.x.splice(0, cut); tr.y.splice(0, cut); }
    }
    if (st.selected) {
      const b = f.boats.find((q) => q.id === st.selected);
      if (b) {
        const key = `${b.id}|${b.revision}|${b.phase}|${b.mission}`;
        if (key !== st.missionKey) fetchMission(b.id, key);
      }
    }
    if (!st.fitted && st.scenario) st.fitted = fit();
    st.dirty = true;
  }

  function onEvents(list) {
    if (!Array.isArray(list) || !list.length) return;
    let added = false;
    for (const e of list) {
      if (!e || !finite(e.seq) || st.eventSeqs.has(e.seq)) continue;
      st.eventSeqs.add(e.seq);
      st.events.push(e);
      if (e.seq > st.maxSeq) st.maxSeq = e.seq;
      added = true;
    }
    if (!added) return;
    st.events.sort((a, b) => a.seq - b.seq);
    if (st.events.length > MAX_EVENTS) {
      for (const e of st.events.splice(0, st.events.length - MAX_EVENTS)) st.eventSeqs.delete(e.seq);
    }
    st.dirty = true;
  }

  async function getJSON(url, signal) {
    const r = await fetch(url, { cache: 'no-store', signal });
    let body = null;
    try { body = await r.json(); } catch (_) { body = null; }
    if (!r.ok) { const err = new Error((body && body.error) || `HTTP ${r.status}`); err.status = r.status; throw err; }
    return body;
  }

  async function loadScenario() {
    for (;;) {
      try {
        const sc = await getJSON('/api/scenario');
        st.scenario = sc;
        setText($('scn-name'), sc.name || 'scenario');
        for (const b of sc.boats || []) colorOf(b.id);
        if (!st.fitted) st.fitted = fit();
        st.dirty = true;
        return;
      } catch (e) {
        await new Promise((res) => setTimeout(res, 2000));
      }
    }
  }
  async function loadEvents(since) {
    try {
      const r = await getJSON(`/api/events?since=${since}`);
      onEvents(r.events);
    } catch (_) { /* the stream carries the next ones */ }
  }

  // SSE stream, with a polling fallback while it is silent.
  let es = null, pollTimer = null;
  function connect() {
    es = new EventSource('/api/stream');
    es.addEventListener('fleet', (m) => { try { onFleet(JSON.parse(m.data)); } catch (e) { console.warn('bad fleet message', e); } });
    es.addEventListener('events', (m) => { try { onEvents(JSON.parse(m.data)); } catch (e) { console.warn('bad events message', e); } });
    es.addEventListener('open', () => { if (st.maxSeq) loadEvents(st.maxSeq); });
  }
  function watchdog() {
    const silent = performance.now() - st.lastMsgWall;
    const down = silent > 2500;
    const banner = $('conn');
    if (banner.hidden === down) { banner.hidden = !down; }
    if (down) {
      setText(banner, st.fleet ? `no update for ${(silent / 1000).toFixed(0)} s — reconnecting…` : 'connecting…');
      if (!pollTimer) pollTimer = setInterval(async () => {
        if (performance.now() - st.lastMsgWall < 2500) { clearInterval(pollTimer); pollTimer = null; return; }
        try { onFleet(await getJSON('/api/fleet')); } catch (_) { /* server down */ }
      }, 1000);
    }
  }

  // ---------------------------------------------------------------- selection, field, mission
  let fieldAbort = null;
  function select(id) {
    id = id == null || id === '' ? null : String(id);
    if (id === st.selected) return st.selected;
    st.selected = id;
    st.field = null; st.fieldErr = ''; st.fieldSamplesDrawn = 0; st.fieldRetryAt = 0;
    st.mission = null; st.missionKey = '';
    if (fieldAbort) { fieldAbort.abort(); fieldAbort = null; }
    st.fieldInFlight = null;
    for (const [bid, c] of cards) setClass(c.el, 'sel', bid === id);
    $('selbox').hidden = !id;
    setText($('sel-id'), id || '');
    setText($('sel-status'), id ? 'loading…' : '');
    setText($('sel-tree'), '');
    if (!id) setFollow(false);
    if (id) {
      const b = st.fleet && st.fleet.boats.find((q) => q.id === id);
      if (b) fetchMission(id, `${b.id}|${b.revision}|${b.phase}|${b.mission}`);
      fetchField();
    }
    st.dirty = true;
    return st.selected;
  }
  function fieldExtent() {
    const span = Math.min(view.w, view.h) / ppm();
    const e = Math.max(20, Math.min(20000, 0.45 * span));
    const p = Math.pow(10, Math.floor(Math.log10(e)));
    const m = e / p;
    return (m < 1.25 ? 1 : m < 1.75 ? 1.5 : m < 2.5 ? 2 : m < 4 ? 3 : m < 6 ? 5 : m < 8.5 ? 7.5 : 10) * p;
  }
  async function fetchField() {
    const id = st.selected;
    if (!id || st.fieldInFlight || performance.now() < st.fieldRetryAt) return;
    const ac = new AbortController();
    fieldAbort = ac;
    const extent = fieldExtent();
    st.fieldInFlight = id;
    try {
      const f = await getJSON(`/api/field?boat=${encodeURIComponent(id)}&extent=${extent}&grid=${FIELD_GRID}`, ac.signal);
      if (st.selected !== id) return;
      st.field = f; st.fieldErr = ''; st.fieldRetryAt = 0;
      setText($('sel-tree'), f.tree || '(no tree)');
      setText($('sel-status'), `${f.phase || ''} · ${fmtDist(f.extent_m || extent)} grid ${f.grid || ''}`);
    } catch (e) {
      if (e.name === 'AbortError' || st.selected !== id) return;
      st.field = null; st.fieldErr = e.message;
      st.fieldRetryAt = performance.now() + 3000; // e.g. the boat runs no mission: ask again later, not at 2 Hz
      setText($('sel-status'), e.status === 404 ? 'no field: ' + e.message : 'field: ' + e.message);
      setText($('sel-tree'), (st.mission && st.mission.tree) || '');
    } finally {
      if (fieldAbort === ac) fieldAbort = null;
      if (st.fieldInFlight === id) st.fieldInFlight = null;
      st.dirty = true;
    }
  }
  setInterval(fetchField, FIELD_PERIOD_MS);
  async function fetchMission(id, key) {
    st.missionKey = key;
    try {
      const m = await getJSON(`/api/mission?boat=${encodeURIComponent(id)}`);
      if (st.selected === id && st.missionKey === key) { st.mission = m; if (!st.field) setText($('sel-tree'), m.tree || ''); }
    } catch (_) {
      if (st.selected === id && st.missionKey === key) st.mission = null;
    }
    st.dirty = true;
  }
  function setFollow(on) {
    st.follow = on;
    $('btn-follow').classList.toggle('on', on);
  }
  function centreOn(x, y, ifOffscreen) {
    const X = SX(x), Y = SY(y);
    if (ifOffscreen && X > 40 && X < view.w - 40 && Y > 40 && Y < view.h - 40) return;
    setTransform(view.t.k, x, y);
  }

  // ---------------------------------------------------------------- drawing primitives
  function halo(c, text, x, y, color, font) {
    c.font = font || '11px system-ui, "DejaVu Sans", sans-serif';
    c.lineWidth = 3; c.strokeStyle = 'rgba(6,14,24,0.85)'; c.lineJoin = 'round';
    c.strokeText(text, x, y);
    c.fillStyle = color; c.fillText(text, x, y);
  }
  function arrowHead(c, x, y, ang, size) { // ang: screen radians
    c.moveTo(x, y);
    c.lineTo(x - size * Math.cos(ang - 0.45), y - size * Math.sin(ang - 0.45));
    c.moveTo(x, y);
    c.lineTo(x - size * Math.cos(ang + 0.45), y - size * Math.sin(ang + 0.45));
  }
  function hullPath(c, kind) { // unit length, bow towards +x
    c.beginPath();
    if (kind === 'sailboat') {
      c.moveTo(0.55, 0);
      c.quadraticCurveTo(0.2, 0.2, -0.45, 0.13);
      c.lineTo(-0.45, -0.13);
      c.quadraticCurveTo(0.2, -0.2, 0.55, 0);
    } else {
      c.moveTo(-0.45, -0.2);
      c.lineTo(0.22, -0.2);
      c.quadraticCurveTo(0.5, -0.2, 0.5, 0);
      c.quadraticCurveTo(0.5, 0.2, 0.22, 0.2);
      c.lineTo(-0.45, 0.2);
    }
    c.closePath();
  }
  // Labels are collected while drawing and placed at the end, by priority,
  // skipping any that would overlap one already placed (each may offer a
  // shorter fallback text).
  const labels = [];
  const widthCache = new Map();
  function textW(c, font, s) {
    const key = font + '|' + s;
    let w = widthCache.get(key);
    if (w === undefined) {
      if (widthCache.size > 4000) widthCache.clear();
      c.font = font; w = c.measureText(s).width; widthCache.set(key, w);
    }
    return w;
  }
  const FONT = '11px system-ui, "DejaVu Sans", sans-serif';
  const FONT_SMALL = '10px system-ui, "DejaVu Sans", sans-serif';
  const FONT_BOLD = 'bold 11px system-ui, "DejaVu Sans", sans-serif';
  function addLabel(prio, x, y, color, font, lines, fallback) { labels.push({ prio, x, y, color, font, lines, fallback }); }
  function placeLabels(c) {
    labels.sort((a, b) => a.prio - b.prio);
    const boxes = [];
    const fits = (x0, y0, x1, y1) => {
      if (x1 < 0 || y1 < 0 || x0 > view.w || y0 > view.h) return false;
      for (const b of boxes) if (x0 < b[2] && x1 > b[0] && y0 < b[3] && y1 > b[1]) return false;
      return true;
    };
    c.save();
    c.textAlign = 'left'; c.textBaseline = 'middle';
    for (const l of labels) {
      for (const lines of l.fallback ? [l.lines, l.fallback] : [l.lines]) {
        const lh = 12;
        let w = 0;
        for (const [s, f] of lines) w = Math.max(w, textW(c, f || l.font, s));
        const x0 = l.x - 1, y0 = l.y - lh / 2 - 1, x1 = l.x + w + 1, y1 = l.y + lh * (lines.length - 1) + lh / 2 + 1;
        if (l.prio > 0 && !fits(x0, y0, x1, y1)) continue;
        boxes.push([x0, y0, x1, y1]);
        lines.forEach(([s, f], i) => halo(c, s, l.x, l.y + i * lh, l.color, f || l.font));
        break;
      }
    }
    c.restore();
    labels.length = 0;
  }
  const visible = (X, Y, m) => X > -m && X < view.w + m && Y > -m && Y < view.h + m;

  // ---------------------------------------------------------------- chart layers
  function drawGraticule(c) {
    const sc = st.scenario;
    if (!sc || !sc.origin || !finite(sc.origin.lat_deg) || !finite(sc.origin.lon_deg)) return;
    const lat0 = sc.origin.lat_deg, lon0 = sc.origin.lon_deg;
    const mLat = 111320, mLon = 111320 * Math.cos(rad(lat0));
    if (!(mLon > 1)) return;
    const STEPS = [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 1200];
    const pick = (mPerMin) => STEPS.find((s) => s * mPerMin * ppm() >= 120) || 1200;
    const xw0 = WX(0), xw1 = WX(view.w), yw0 = WY(view.h), yw1 = WY(0);
    c.save();
    c.strokeStyle = 'rgba(120,160,200,0.16)'; c.lineWidth = 1;
    const labels = [];
    const fmt = (valDeg, step, pos, neg) => {
      const dec = step >= 1 ? 0 : Math.min(3, Math.ceil(-Math.log10(step) - 1e-9));
      const scale = Math.pow(10, dec);
      let tot = Math.round(Math.abs(valDeg) * 60 * scale); // minutes * scale
      const deg = Math.floor(tot / (60 * scale));
      const min = (tot - deg * 60 * scale) / scale;
      return `${deg}°${min.toFixed(dec).padStart(dec ? dec + 3 : 2, '0')}'${valDeg < 0 ? neg : pos}`;
    };
    // parallels (horizontal)
    const sLat = pick(mLat / 60);
    const latA = lat0 + yw0 / mLat, latB = lat0 + yw1 / mLat;
    const k0 = Math.ceil(latA * 60 / sLat), k1 = Math.floor(latB * 60 / sLat);
    c.beginPath();
    for (let k = k0; k <= k1 && k - k0 < 200; k++) {
      const lat = k * sLat / 60;
      const Y = Math.round(SY((lat - lat0) * mLat)) + 0.5;
      c.moveTo(0, Y); c.lineTo(view.w, Y);
      if (Y > 92 && Y < view.h - 40) labels.push([fmt(lat, sLat, 'N', 'S'), 4, Y - 3]);
    }
    // meridians (vertical)
    const sLon = pick(mLon / 60);
    const lonA = lon0 + xw0 / mLon, lonB = lon0 + xw1 / mLon;
    const j0 = Math.ceil(lonA * 60 / sLon), j1 = Math.floor(lonB * 60 / sLon);
    for (let j = j0; j <= j1 && j - j0 < 200; j++) {
      const lon = j * sLon / 60;
      const X = Math.round(SX((lon - lon0) * mLon)) + 0.5;
      c.moveTo(X, 0); c.lineTo(X, view.h);
      if (X > 190 && X < view.w - 250) labels.push([fmt(lon, sLon, 'E', 'W'), X + 3, 12]);
    }
    c.stroke();
    c.textAlign = 'left'; c.textBaseline = 'alphabetic';
    for (const [s, x, y] of labels) halo(c, s, x, y, 'rgba(150,185,220,0.75)', '10px system-ui, "DejaVu Sans", sans-serif');
    c.restore();
  }

  function drawAreas(c) {
    const sc = st.scenario;
    if (!sc || !Array.isArray(sc.areas)) return;
    c.save();
    c.textAlign = 'center'; c.textBaseline = 'middle';
    for (const a of sc.areas) {
      let lx, ly;
      c.setLineDash([6, 4]); c.lineWidth = 1.3;
      c.strokeStyle = 'rgba(255,214,102,0.75)'; c.fillStyle = 'rgba(255,214,102,0.05)';
      c.beginPath();
      if (a.kind === 'polygon' && Array.isArray(a.points) && a.points.length) {
        a.points.forEach((p, i) => (i ? c.lineTo(SX(p[0]), SY(p[1])) : c.moveTo(SX(p[0]), SY(p[1]))));
        c.closePath();
        lx = d3.mean(a.points, (p) => p[0]); ly = d3.mean(a.points, (p) => p[1]);
      } else if (a.kind === 'circle' && a.center && finite(a.radius_m)) {
        c.arc(SX(a.center[0]), SY(a.center[1]), Math.max(1, a.radius_m * ppm()), 0, 2 * Math.PI);
        [lx, ly] = a.center;
      } else continue;
      c.fill(); c.stroke();
      if (a.name) halo(c, a.name, SX(lx), SY(ly), 'rgba(255,214,102,0.9)');
    }
    c.restore();
  }

  function drawMission(c) {
    const m = st.mission;
    if (!m || !st.selected) return;
    const col = colorOf(st.selected);
    c.save();
    c.strokeStyle = col; c.lineWidth = 1.5; c.globalAlpha = 0.9; c.setLineDash([2, 3]);
    c.fillStyle = col;
    for (const poly of m.polygons || []) {
      if (!poly.length) continue;
      c.beginPath();
      poly.forEach((p, i) => (i ? c.lineTo(SX(p[0]), SY(p[1])) : c.moveTo(SX(p[0]), SY(p[1]))));
      c.closePath();
      c.globalAlpha = 0.07; c.fill(); c.globalAlpha = 0.9; c.stroke();
    }
    for (const ci of m.circles || []) {
      if (!ci.center || !finite(ci.radius_m)) continue;
      const X = SX(ci.center[0]), Y = SY(ci.center[1]);
      c.beginPath(); c.arc(X, Y, Math.max(2, ci.radius_m * ppm()), 0, 2 * Math.PI);
      c.globalAlpha = 0.07; c.fill(); c.globalAlpha = 0.9; c.stroke();
      c.beginPath(); c.moveTo(X - 4, Y); c.lineTo(X + 4, Y); c.moveTo(X, Y - 4); c.lineTo(X, Y + 4); c.setLineDash([]); c.stroke(); c.setLineDash([2, 3]);
    }
    c.restore();
  }

  function drawField(c, boat) {
    const f = st.field;
    st.fieldSamplesDrawn = 0;
    if (!f || !boat || f.boat !== boat.id) return;
    const k = ppm();
    const X0 = SX(boat.x_m), Y0 = SY(boat.y_m);
    c.save();
    // no-go cone (sailboats): wind_from ± half_angle from the boat
    if (f.no_go && finite(f.no_go.wind_from_deg) && finite(f.no_go.half_angle_deg)) {
      const R = Math.max(60, 0.5 * (f.extent_m || 200) * k);
      const a0 = -rad(f.no_go.wind_from_deg - f.no_go.half_angle_deg);
      const a1 = -rad(f.no_go.wind_from_deg + f.no_go.half_angle_deg);
      c.beginPath(); c.moveTo(X0, Y0); c.arc(X0, Y0, R, a1, a0); c.closePath();
      c.fillStyle = 'rgba(255,80,80,0.10)'; c.fill();
      c.beginPath();
      c.moveTo(X0, Y0); c.lineTo(X0 + R * Math.cos(a0), Y0 + R * Math.sin(a0));
      c.moveTo(X0, Y0); c.lineTo(X0 + R * Math.cos(a1), Y0 + R * Math.sin(a1));
      c.strokeStyle = 'rgba(255,100,100,0.8)'; c.lineWidth = 1.2; c.setLineDash([5, 4]); c.stroke(); c.setLineDash([]);
      const am = (a0 + a1) / 2;
      c.textAlign = 'center'; c.textBaseline = 'middle';
      halo(c, 'no-go', X0 + 0.85 * R * Math.cos(am), Y0 + 0.85 * R * Math.sin(am), 'rgba(255,140,140,0.95)');
    }
    // quiver
    const S = Array.isArray(f.samples) ? f.samples : [];
    const n = f.grid > 1 ? f.grid : Math.max(2, Math.round(Math.sqrt(S.length)));
    const cell = Math.max(4, ((f.extent_m || 200) / (n - 1)) * k);
    const mags = [];
    for (const s of S) { const m = Math.hypot(s[2], s[3]); if (m > 0 && Number.isFinite(m)) mags.push(m); }
    if (mags.length) {
      mags.sort((a, b) => a - b);
      const mmax = mags[mags.length - 1];
      const mref = Math.max(mags[Math.floor(mags.length / 2)] * 0.25, mmax * 1e-3);
      const lmax = Math.log1p(mmax / mref);
      const NB = 4;
      const paths = Array.from({ length: NB }, () => new Path2D());
      let count = 0;
      for (const s of S) {
        const m = Math.hypot(s[2], s[3]);
        if (!(m > 0) || !Number.isFinite(m)) continue;
        const X = SX(s[0]), Y = SY(s[1]);
        if (!visible(X, Y, cell)) continue;
        const g = lmax > 0 ? Math.log1p(m / mref) / lmax : 1; // 0..1, log-ish
        const L = cell * 0.85 * (0.3 + 0.7 * g);
        const ux = s[2] / m, uy = -s[3] / m;
        const x0 = X - ux * L / 2, y0 = Y - uy * L / 2, x1 = X + ux * L / 2, y1 = Y + uy * L / 2;
        const p = paths[Math.min(NB - 1, Math.floor(g * NB))];
        p.moveTo(x0, y0); p.lineTo(x1, y1);
        const hs = Math.min(6, L * 0.35), ang = Math.atan2(uy, ux);
        p.moveTo(x1, y1); p.lineTo(x1 - hs * Math.cos(ang - 0.5), y1 - hs * Math.sin(ang - 0.5));
        p.moveTo(x1, y1); p.lineTo(x1 - hs * Math.cos(ang + 0.5), y1 - hs * Math.sin(ang + 0.5));
        count++;
      }
      c.lineWidth = 1.1;
      for (let i = 0; i < NB; i++) {
        c.strokeStyle = d3.interpolateRgb('rgba(80,130,170,0.55)', 'rgba(170,235,255,0.95)')(i / (NB - 1));
        c.stroke(paths[i]);
      }
      st.fieldSamplesDrawn = count;
    }
    // streamline ahead
    const sl = Array.isArray(f.streamline) ? f.streamline : [];
    if (sl.length > 1) {
      c.beginPath();
      sl.forEach((p, i) => (i ? c.lineTo(SX(p[0]), SY(p[1])) : c.moveTo(SX(p[0]), SY(p[1]))));
      c.strokeStyle = 'rgba(6,14,24,0.8)'; c.lineWidth = 4; c.stroke();
      c.strokeStyle = '#7cf3c0'; c.lineWidth = 2; c.setLineDash([8, 5]); c.stroke(); c.setLineDash([]);
    }
    c.restore();
  }

  function drawTracks(c, boats) {
    const t = st.fleet ? st.fleet.t_s : 0;
    const bw = TRACK_S / TRACK_BUCKETS;
    c.save();
    c.lineWidth = 1.6; c.lineJoin = 'round'; c.lineCap = 'round';
    for (const b of boats) {
      const tr = st.tracks.get(b.id);
      if (!tr || tr.t.length < 2) continue;
      c.strokeStyle = colorOf(b.id);
      let start = 0;
      while (start < tr.t.length && tr.t[start] < t - TRACK_S) start++;
      for (let k = TRACK_BUCKETS - 1; k >= 0; k--) {
        const lo = t - (k + 1) * bw, hi = t - k * bw;
        c.beginPath();
        let open = false;
        for (let i = Math.max(start, 1); i < tr.t.length; i++) {
          const ti = tr.t[i];
          if (ti < lo || tr.t[i - 1] > hi) { open = false; continue; }
          if (!open) { c.moveTo(SX(tr.x[i - 1]), SY(tr.y[i - 1])); open = true; }
          c.lineTo(SX(tr.x[i]), SY(tr.y[i]));
        }
        c.globalAlpha = 0.85 * (1 - k / TRACK_BUCKETS);
        c.stroke();
      }
    }
    c.restore();
  }

  function drawContacts(c, contacts) {
    const k = ppm();
    const groups = {
      ais: { body: new Path2D(), vec: new Path2D(), fill: '#ffcc80', stroke: '#ffcc80' },
      fleet: { body: new Path2D(), vec: new Path2D(), fill: null, stroke: '#80deea' },
      scripted: { body: new Path2D(), vec: new Path2D(), fill: '#ef9a9a', stroke: '#ef9a9a' },
      stale: { body: new Path2D(), vec: new Path2D(), fill: '#6b7b8c', stroke: '#6b7b8c' },
    };
    const circles = new Path2D(), staleCircles = new Path2D();
    const onScreen = [];
    for (const o of contacts) {
      if (!finite(o.x_m) || !finite(o.y_m)) continue;
      const X = SX(o.x_m), Y = SY(o.y_m);
      const R = finite(o.radius_m) ? o.radius_m * k : 0;
      if (!visible(X, Y, 20 + R)) continue;
      onScreen.push([o, X, Y]);
      const g = o.stale ? groups.stale : (groups[o.source] || groups.ais);
      if (o.source === 'scripted') {
        if (R > 2) { const p = o.stale ? staleCircles : circles; p.moveTo(X + R, Y); p.arc(X, Y, R, 0, 2 * Math.PI); }
        g.body.moveTo(X + 3, Y); g.body.arc(X, Y, 3, 0, 2 * Math.PI);
      } else {
        const s = 5;
        g.body.moveTo(X, Y - s); g.body.lineTo(X + s, Y); g.body.lineTo(X, Y + s); g.body.lineTo(X - s, Y); g.body.closePath();
      }
      if (finite(o.speed_mps) && o.speed_mps > 0.05 && finite(o.course_deg)) {
        const L = o.speed_mps * VECTOR_S * k, a = -rad(o.course_deg);
        const X1 = X + L * Math.cos(a), Y1 = Y + L * Math.sin(a);
        g.vec.moveTo(X, Y); g.vec.lineTo(X1, Y1);
      }
    }
    c.save();
    c.lineWidth = 1.2;
    c.setLineDash([3, 3]);
    c.strokeStyle = 'rgba(239,154,154,0.85)'; c.fillStyle = 'rgba(239,154,154,0.10)'; c.fill(circles); c.stroke(circles);
    c.strokeStyle = 'rgba(120,135,150,0.7)'; c.fillStyle = 'rgba(120,135,150,0.08)'; c.fill(staleCircles); c.stroke(staleCircles);
    c.setLineDash([]);
    for (const g of Object.values(groups)) {
      c.strokeStyle = g.stroke; c.globalAlpha = 0.8; c.stroke(g.vec);
      c.globalAlpha = 1;
      if (g.fill) { c.fillStyle = g.fill; c.fill(g.body); }
      c.strokeStyle = g.fill ? 'rgba(6,14,24,0.9)' : g.stroke; c.lineWidth = g.fill ? 1 : 1.4; c.stroke(g.body); c.lineWidth = 1.2;
    }
    if (onScreen.length <= CONTACT_LABEL_MAX) {
      for (const [o, X, Y] of onScreen) {
        if (o.source === 'fleet') continue;
        const col = o.stale ? '#8796a6' : o.source === 'scripted' ? '#f4b4b4' : '#ffd9a8';
        const name = (o.name || o.id) + (o.stale ? ' (stale)' : '');
        if (o.source === 'ais' && o.mmsi) addLabel(o.stale ? 4 : 3, X + 8, Y - 6, col, FONT, [[name], ['MMSI ' + o.mmsi, FONT_SMALL]], [[name]]);
        else addLabel(5, X + 8, Y, col, FONT, [[name]]);
      }
    }
    c.restore();
    return onScreen;
  }

  function drawEventMarks(c) {
    const t = st.fleet ? st.fleet.t_s : 0;
    const marks = [];
    c.save();
    for (let i = st.events.length - 1, n = 0; i >= 0 && n < 300; i--) {
      const e = st.events[i];
      if (!CHART_MARK_KINDS.has(e.kind) || !finite(e.x_m) || !finite(e.y_m)) continue;
      n++;
      const X = SX(e.x_m), Y = SY(e.y_m);
      if (!visible(X, Y, 10)) continue;
      marks.push([e, X, Y]);
      const age = finite(e.t_s) ? t - e.t_s : 0;
      c.globalAlpha = age > 120 ? 0.35 : age > 30 ? 0.6 : 1;
      const col = EVENT_STYLE[e.kind].color;
      c.strokeStyle = col; c.fillStyle = col; c.lineWidth = 2;
      c.beginPath();
      if (e.kind === 'collision') { // a star burst
        for (let a = 0; a < 4; a++) { const an = a * Math.PI / 4; c.moveTo(X - 7 * Math.cos(an), Y - 7 * Math.sin(an)); c.lineTo(X + 7 * Math.cos(an), Y + 7 * Math.sin(an)); }
        c.stroke();
      } else if (e.kind === 'process_fault') { // a triangle
        c.moveTo(X, Y - 7); c.lineTo(X + 6, Y + 4); c.lineTo(X - 6, Y + 4); c.closePath(); c.stroke();
      } else { // rejection: a square
        c.rect(X - 4.5, Y - 4.5, 9, 9); c.stroke();
      }
    }
    const p = st.pinned;
    if (p && finite(p.x_m) && finite(p.y_m)) {
      c.globalAlpha = 1; c.strokeStyle = '#ffd84d'; c.lineWidth = 2;
      c.beginPath(); c.arc(SX(p.x_m), SY(p.y_m), 12, 0, 2 * Math.PI); c.stroke();
    }
    c.restore();
    return marks;
  }

  function drawBoats(c, boats) {
    const k = ppm();
    const size = Math.max(22, 8 * k);
    const drawn = [];
    c.save();
    c.textAlign = 'left'; c.textBaseline = 'middle';
    // speed vectors first, one path per colour is not needed: 50 strokes is cheap
    for (const b of boats) {
      if (!finite(b.x_m) || !finite(b.y_m)) continue;
      const X = SX(b.x_m), Y = SY(b.y_m);
      drawn.push({ id: b.id, x_m: b.x_m, y_m: b.y_m, X, Y, b });
      if (!visible(X, Y, 200)) continue;
      if (finite(b.speed_mps) && b.speed_mps > 0.02 && finite(b.heading_deg)) {
        const a = -rad(b.heading_deg), L = Math.max(size * 0.6, b.speed_mps * VECTOR_S * k);
        c.beginPath(); c.moveTo(X, Y); c.lineTo(X + L * Math.cos(a), Y + L * Math.sin(a));
        c.strokeStyle = colorOf(b.id); c.lineWidth = 1.4; c.globalAlpha = 0.9; c.stroke(); c.globalAlpha = 1;
      }
      // its intent (what its controller steers for), dotted, where it differs from how it goes
      const it = b.intent;
      if (it && finite(it.speed_mps) && it.speed_mps > 0.02 && finite(it.course_deg)) {
        const a = -rad(it.course_deg), L = Math.max(size * 0.6, it.speed_mps * VECTOR_S * k);
        c.beginPath(); c.moveTo(X, Y); c.lineTo(X + L * Math.cos(a), Y + L * Math.sin(a));
        c.strokeStyle = colorOf(b.id); c.lineWidth = 1.2; c.globalAlpha = 0.75; c.setLineDash([2, 4]); c.stroke();
        c.setLineDash([]); c.globalAlpha = 1;
      }
    }
    const sel = drawn.find((d) => d.id === st.selected);
    if (sel) { // desired heading of the selected boat
      const b = sel.b;
      const dh = finite(b.desired_heading_deg) ? b.desired_heading_deg : st.field && st.field.desired_heading_deg;
      if (finite(dh)) {
        const a = -rad(dh), L = Math.max(60, size * 3);
        const X1 = sel.X + L * Math.cos(a), Y1 = sel.Y + L * Math.sin(a);
        c.beginPath(); c.moveTo(sel.X, sel.Y); c.lineTo(X1, Y1); arrowHead(c, X1, Y1, a, 9);
        c.strokeStyle = '#ffd84d'; c.lineWidth = 2; c.setLineDash([4, 3]); c.stroke(); c.setLineDash([]);
      }
    }
    for (const d of drawn) {
      const { X, Y, b } = d;
      if (!visible(X, Y, 60)) continue;
      const col = colorOf(b.id);
      c.save();
      c.translate(X, Y);
      if (d.id === st.selected) {
        c.beginPath(); c.arc(0, 0, size * 0.85, 0, 2 * Math.PI);
        c.strokeStyle = '#ffd84d'; c.lineWidth = 2; c.stroke();
      }
      c.rotate(finite(b.heading_deg) ? -rad(b.heading_deg) : 0);
      c.scale(size, size);
      hullPath(c, b.kind);
      c.fillStyle = col; c.fill();
      c.lineWidth = 1.5 / size; c.strokeStyle = 'rgba(6,14,24,0.95)'; c.stroke();
      if (b.kind === 'sailboat') {
        c.beginPath(); c.arc(0.12, 0, 0.07, 0, 2 * Math.PI); c.fillStyle = '#0d1b2a'; c.fill();
      } else {
        c.beginPath(); c.rect(-0.2, -0.1, 0.25, 0.2); c.fillStyle = 'rgba(13,27,42,0.55)'; c.fill();
      }
      c.restore();
      const bad = b.mode === 'stopped' || b.mode === 'aborted' || (b.failsafe && b.failsafe !== '') || !!b.dead_end;
      const lbl = `${b.id} · ${b.phase || b.mode || '?'} · r${b.revision ?? '?'}`;
      addLabel(d.id === st.selected ? 0 : 1, X + size * 0.5 + 4, Y - size * 0.45, bad ? '#ff8080' : '#e8f0f8', FONT_BOLD, [[lbl]], [[b.id]]);
    }
    c.restore();
    return drawn;
  }

  function drawOverlays(c) {
    // scale bar (bottom left)
    const k = ppm();
    const target = 120 / k;
    const p = Math.pow(10, Math.floor(Math.log10(target)));
    const m = target / p;
    const L = (m >= 5 ? 5 : m >= 2 ? 2 : 1) * p;
    const Lpx = L * k;
    const x0 = 14, y0 = view.h - 18;
    c.save();
    c.strokeStyle = '#e8f0f8'; c.lineWidth = 2; c.lineCap = 'butt';
    c.beginPath(); c.moveTo(x0, y0 - 5); c.lineTo(x0, y0); c.lineTo(x0 + Lpx, y0); c.lineTo(x0 + Lpx, y0 - 5);
    c.moveTo(x0 + Lpx / 2, y0); c.lineTo(x0 + Lpx / 2, y0 - 3);
    c.stroke();
    c.textAlign = 'center'; c.textBaseline = 'bottom';
    halo(c, fmtDist(L), x0 + Lpx / 2, y0 - 4, '#e8f0f8');
    // cursor position
    if (st.mouse) {
      const wx = WX(st.mouse[0]), wy = WY(st.mouse[1]);
      let s = `x ${wx.toFixed(0)} m  y ${wy.toFixed(0)} m`;
      const o = st.scenario && st.scenario.origin;
      if (o && finite(o.lat_deg)) {
        const lat = o.lat_deg + wy / 111320, lon = o.lon_deg + wx / (111320 * Math.cos(rad(o.lat_deg)));
        const dm = (v, pos, neg) => { const a = Math.abs(v), d = Math.floor(a); return `${d}°${((a - d) * 60).toFixed(3).padStart(6, '0')}'${v < 0 ? neg : pos}`; };
        s += `   ${dm(lat, 'N', 'S')} ${dm(lon, 'E', 'W')}`;
      }
      c.textAlign = 'left';
      halo(c, s, x0 + Math.max(Lpx, 40) + 16, y0 + 2, '#b8c8d8', '11px ui-monospace, "DejaVu Sans Mono", monospace');
    }
    // wind (top left)
    const w = st.fleet && st.fleet.wind;
    const cx = 46, cy = 46, r = 30;
    c.beginPath(); c.arc(cx, cy, r, 0, 2 * Math.PI);
    c.fillStyle = 'rgba(8,18,30,0.8)'; c.fill(); c.strokeStyle = 'rgba(120,160,200,0.5)'; c.lineWidth = 1; c.stroke();
    c.textAlign = 'center'; c.textBaseline = 'middle';
    halo(c, 'N', cx, cy - r + 8, 'rgba(150,185,220,0.8)', '9px system-ui, "DejaVu Sans", sans-serif');
    if (w && finite(w.from_deg) && finite(w.speed_mps)) {
      const a = -rad(w.from_deg + 180); // blows towards
      const dx = Math.cos(a), dy = Math.sin(a);
      const X0 = cx - dx * (r - 8), Y0 = cy - dy * (r - 8), X1 = cx + dx * (r - 8), Y1 = cy + dy * (r - 8);
      c.beginPath(); c.moveTo(X0, Y0); c.lineTo(X1, Y1); arrowHead(c, X1, Y1, a, 9);
      c.strokeStyle = '#ffffff'; c.lineWidth = 2.2; c.lineCap = 'round'; c.stroke();
      const brg = compass(w.from_deg);
      c.textAlign = 'left';
      halo(c, `wind ${w.speed_mps.toFixed(1)} m/s`, cx + r + 8, cy - 7, '#ffffff', 'bold 11px system-ui, "DejaVu Sans", sans-serif');
      halo(c, `from ${cardinal(brg)} ${fmt3(brg)}°`, cx + r + 8, cy + 8, '#c8d8e8');
    } else {
      halo(c, 'no wind', cx, cy + 4, '#8aa0b8');
    }
    c.restore();
  }

  // ---------------------------------------------------------------- hover
  function pickAt(X, Y, boatsDrawn, contactsOnScreen, marks) {
    let best = null, bd = 12 * 12;
    const test = (kind, obj, x, y) => { const d = (x - X) ** 2 + (y - Y) ** 2; if (d < bd) { bd = d; best = { kind, obj, X: x, Y: y }; } };
    for (const d of boatsDrawn) test('boat', d.b, d.X, d.Y);
    if (!best) for (const [o, x, y] of contactsOnScreen) test('contact', o, x, y);
    if (!best) for (const [e, x, y] of marks) test('event', e, x, y);
    return best;
  }
  function describe(h) {
    const o = h.obj;
    if (h.kind === 'boat') {
      return `${o.id} (${o.kind})  ${o.mode}\nphase ${o.phase}  mission ${o.mission || '—'} r${o.revision}\n` +
        `hdg ${fmt3(compass(o.heading_deg))}°T  ${(+o.speed_mps).toFixed(2)} m/s\n` +
        (o.intent ? `intent ${fmt3(compass(o.intent.course_deg))}°T  ${(+o.intent.speed_mps).toFixed(2)} m/s\n` : '') +
        `x ${o.x_m.toFixed(1)}  y ${o.y_m.toFixed(1)} m` + (o.failsafe ? `\nFAILSAFE ${o.failsafe}` : '') + (o.rejection ? `\nrejected: ${o.rejection}` : '');
    }
    if (h.kind === 'contact') {
      return `${o.name || o.id}${o.stale ? ' (stale)' : ''}  [${o.source}]` + (o.mmsi ? `\nMMSI ${o.mmsi}` : '') +
        `\ncog ${fmt3(compass(o.course_deg))}°T  ${(+o.speed_mps).toFixed(1)} m/s  r ${o.radius_m} m`;
    }
    return eventText(o);
  }
  function eventText(e) {
    return `#${e.seq} ${e.kind}  t=${fmtT(e.t_s)}\n${e.source || ''}${e.subject ? ' → ' + e.subject : ''}${e.other ? ' / ' + e.other : ''}` +
      (e.detail ? `\n${e.detail}` : '');
  }
  function showTip(text, X, Y, pinned) {
    if (!text) { if (!tip.hidden) tip.hidden = true; return; }
    setText(tip, text);
    tip.hidden = false;
    tip.classList.toggle('pinned', !!pinned);
    const wrap = $('chartwrap');
    const W = wrap.clientWidth, H = wrap.clientHeight;
    const tw = tip.offsetWidth, th = tip.offsetHeight;
    let x = X + 14, y = Y + 14;
    if (x + tw > W - 4) x = X - tw - 14;
    if (y + th > H - 4) y = Y - th - 14;
    tip.style.left = Math.max(4, x) + 'px';
    tip.style.top = Math.max(4, y) + 'px';
  }

  canvas.addEventListener('mousemove', (e) => { st.mouse = [e.offsetX, e.offsetY]; st.dirty = true; });
  canvas.addEventListener('mouseleave', () => { st.mouse = null; st.dirty = true; });
  canvas.addEventListener('click', (e) => {
    const X = e.offsetX, Y = e.offsetY;
    const h = pickAt(X, Y, st.drawnBoats, [], []);
    if (h) select(h.obj.id);
  });

  // ---------------------------------------------------------------- timeline
  const tlState = { x: null, items: [], hover: null };
  function drawTimeline() {
    const c = tctx, W = tl._w || 1, H = tl._h || 1;
    c.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
    c.clearRect(0, 0, W, H);
    const left = 62, right = W - 10, top = 4, laneH = (H - 20) / LANES.length;
    const tNow = st.fleet && finite(st.fleet.t_s) ? st.fleet.t_s : 0;
    let t0 = st.firstT ?? tNow;
    if (st.events.length && finite(st.events[0].t_s)) t0 = Math.min(t0, st.events[0].t_s);
    const t1 = Math.max(tNow, t0 + 10, st.events.length ? st.events[st.events.length - 1].t_s || 0 : 0);
    const x = d3.scaleLinear().domain([t0, t1]).range([left, right]);
    tlState.x = x;
    c.font = '10px system-ui, "DejaVu Sans", sans-serif';
    c.textBaseline = 'middle'; c.textAlign = 'right';
    for (let i = 0; i < LANES.length; i++) {
      const y = top + i * laneH;
      c.fillStyle = i % 2 ? 'rgba(255,255,255,0.02)' : 'rgba(255,255,255,0.045)';
      c.fillRect(left, y, right - left, laneH);
      c.fillStyle = '#8aa0b8'; c.fillText(LANES[i], left - 6, y + laneH / 2);
    }
    // axis
    c.textAlign = 'center'; c.textBaseline = 'top'; c.fillStyle = '#8aa0b8';
    c.strokeStyle = 'rgba(138,160,184,0.25)'; c.lineWidth = 1;
    c.beginPath();
    for (const tk of x.ticks(Math.max(2, Math.floor((right - left) / 90)))) {
      const X = Math.round(x(tk)) + 0.5;
      c.moveTo(X, top); c.lineTo(X, H - 15);
      c.fillText(fmtT(tk), Math.min(X, right - 22), H - 13);
    }
    c.stroke();
    // marks
    const items = [];
    for (const e of st.events) {
      const s = EVENT_STYLE[e.kind] || EVENT_STYLE.info;
      if (!finite(e.t_s)) continue;
      const X = x(e.t_s), y = top + s.lane * laneH;
      items.push([e, X, y + laneH / 2]);
      c.fillStyle = s.color;
      const big = e.kind === 'collision' || e.kind === 'process_fault' || e.kind === 'mission_rejected' || e.kind === 'failsafe_entered';
      c.fillRect(Math.round(X) - (big ? 1.5 : 1), y + (big ? 2 : 5), big ? 3 : 2, laneH - (big ? 4 : 10));
    }
    tlState.items = items;
    // now cursor
    const XN = Math.round(x(tNow)) + 0.5;
    c.strokeStyle = '#ffd84d'; c.lineWidth = 1; c.beginPath(); c.moveTo(XN, top); c.lineTo(XN, H - 15); c.stroke();
    const hv = tlState.hover || (st.pinned && items.find((it) => it[0] === st.pinned));
    if (hv) { c.strokeStyle = '#fff'; c.lineWidth = 1.5; c.strokeRect(hv[1] - 3, hv[2] - laneH / 2 + 1, 6, laneH - 2); }
  }
  function tlPick(ev) {
    const r = tl.getBoundingClientRect();
    const X = ev.clientX - r.left, Y = ev.clientY - r.top;
    let best = null, bd = 7;
    for (const it of tlState.items) {
      const dx = Math.abs(it[1] - X), dy = Math.abs(it[2] - Y);
      if (dy < 12 && dx < bd) { bd = dx; best = it; }
    }
    return best;
  }
  tl.addEventListener('mousemove', (ev) => { tlState.hover = tlPick(ev); tlState.mouse = [ev.clientX, ev.clientY]; st.dirty = true; });
  tl.addEventListener('mouseleave', () => { tlState.hover = null; tlState.mouse = null; st.dirty = true; });
  tl.addEventListener('click', (ev) => {
    const it = tlPick(ev);
    st.pinned = it ? it[0] : null;
    if (it && finite(it[0].x_m) && finite(it[0].y_m)) { setFollow(false); centreOn(it[0].x_m, it[0].y_m, false); }
    st.dirty = true;
  });

  // ---------------------------------------------------------------- side panel
  const cards = new Map(); // id -> {el, refs}
  function card(id, kind) {
    let c = cards.get(id);
    if (c) return c;
    const el = document.createElement('div');
    el.className = 'card';
    el.style.setProperty('--c', colorOf(id));
    el.innerHTML = `<div class="hd"><span><span class="id"></span> <span class="kind"></span></span><span class="mode"></span></div>
<div class="kv"><span>phase</span><b class="phase"></b><span>mission</span><b class="mission"></b><span>motion</span><b class="motion"></b></div>
<div class="fs"></div><div class="rej"></div>
<div class="links">state <b class="sa"></b> · status <b class="ta"></b> · shore <b class="sh"></b></div>`;
    const q = (s) => el.querySelector(s);
    c = { el, id: q('.id'), kind: q('.kind'), mode: q('.mode'), phase: q('.phase'), mission: q('.mission'), motion: q('.motion'),
      fs: q('.fs'), rej: q('.rej'), sa: q('.sa'), ta: q('.ta'), sh: q('.sh'), modeCls: '' };
    setText(c.id, id); setText(c.kind, kind || '');
    el.addEventListener('click', () => {
      select(id);
      const b = st.fleet && st.fleet.boats.find((q2) => q2.id === id);
      if (b) centreOn(b.x_m, b.y_m, true);
    });
    setClass(el, 'sel', id === st.selected);
    $('cards').appendChild(el);
    cards.set(id, c);
    return c;
  }
  function ageCell(el, a) {
    setText(el, fmtAge(a));
    setClass(el, 'stale', !finite(a) || a > LINK_STALE_S);
  }
  let lastPanel = 0;
  function updatePanel(now) {
    if (now - lastPanel < PANEL_PERIOD_MS) return;
    lastPanel = now;
    const f = st.fleet;
    if (!f) return;
    setText($('t-s'), fmtT(f.t_s));
    const badge = $('badge');
    setText(badge, f.source || '?');
    setClass(badge, 'live', f.source === 'live'); setClass(badge, 'replay', f.source === 'replay');
    const fin = $('finished'); if (fin.hidden === !!f.finished) fin.hidden = !f.finished;
    const links = f.links || {};
    ageCell($('link-shore'), links.shore_s); ageCell($('link-contacts'), links.contacts_s);
    setText($('ev-total'), String(f.events_total ?? st.events.length));
    setText($('counts'), `${f.boats.length} boats · ${(f.contacts || []).length} contacts`);
    const w = f.wind;
    setText($('wind-text'), w && finite(w.from_deg) ? `wind ${w.speed_mps.toFixed(1)} m/s from ${fmt3(compass(w.from_deg))}°` : 'wind —');
    if (st.scenario) for (const b of st.scenario.boats || []) card(b.id, b.kind);
    const seen = new Set();
    for (const b of f.boats) {
      seen.add(b.id);
      const c = card(b.id, b.kind);
      setText(c.kind, b.kind || '');
      setText(c.mode, b.mode || '?');
      if (c.modeCls !== b.mode) { if (c.modeCls) c.mode.classList.remove(c.modeCls); if (b.mode) c.mode.classList.add(b.mode); c.modeCls = b.mode; }
      const inPhase = finite(b.phase_since_s) && finite(f.t_s) ? f.t_s - b.phase_since_s : NaN;
      setText(c.phase, `${b.phase || '—'} · ${fmtDur(inPhase)}`);
      setText(c.mission, `${b.mission || '—'} · rev ${b.revision ?? '—'}`);
      setText(c.motion, `${finite(b.speed_mps) ? b.speed_mps.toFixed(1) : '—'} m/s · hdg ${finite(b.heading_deg) ? fmt3(compass(b.heading_deg)) : '—'}°T` +
        (finite(b.desired_heading_deg) ? ` → ${fmt3(compass(b.desired_heading_deg))}°` : ''));
      const alarm = [b.failsafe ? 'FAILSAFE ' + b.failsafe : '', b.dead_end ? 'DEAD END ' + b.dead_end : ''].filter(Boolean).join(' · ');
      setText(c.fs, alarm); setClass(c.fs, 'on', !!alarm);
      setText(c.rej, b.rejection ? 'rejected: ' + b.rejection : ''); setClass(c.rej, 'on', !!b.rejection);
      ageCell(c.sa, b.state_age_s); ageCell(c.ta, b.status_age_s); ageCell(c.sh, links.shore_s);
      c.el.style.opacity = '';
    }
    for (const [id, c] of cards) if (!seen.has(id)) c.el.style.opacity = '0.45';
  }

  // ---------------------------------------------------------------- frame
  let lastTipKey = '';
  function draw(now) {
    const c = ctx;
    c.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
    c.fillStyle = '#0d1b2a';
    c.fillRect(0, 0, view.w, view.h);
    const f = st.fleet;
    const boats = f ? f.boats : [];
    const sel = st.selected && boats.find((b) => b.id === st.selected);
    if (st.follow && sel) {
      const X = SX(sel.x_m), Y = SY(sel.y_m);
      if (Math.abs(X - view.w / 2) > 0.5 || Math.abs(Y - view.h / 2) > 0.5) setTransform(view.t.k, sel.x_m, sel.y_m);
    }
    drawGraticule(c);
    drawAreas(c);
    drawMission(c);
    drawField(c, sel);
    drawTracks(c, boats);
    const contacts = drawContacts(c, f && Array.isArray(f.contacts) ? f.contacts : []);
    const marks = drawEventMarks(c);
    const drawn = drawBoats(c, boats);
    placeLabels(c);
    drawOverlays(c);
    st.drawnBoats = drawn;
    if (f && st.fleetSeq !== st.drawnSeq) { st.drawnSeq = st.fleetSeq; st.frames++; }
    drawTimeline();
    // tooltips: timeline hover, chart hover, or the pinned event
    let text = '', tx = 0, ty = 0, pinned = false;
    const wr = $('chartwrap').getBoundingClientRect();
    if (tlState.hover && tlState.mouse) {
      text = eventText(tlState.hover[0]); tx = tlState.mouse[0] - wr.left; ty = tlState.mouse[1] - wr.top - 60;
    } else if (st.mouse && !st.dragging) {
      const h = pickAt(st.mouse[0], st.mouse[1], drawn, contacts, marks);
      if (h) { text = describe(h); tx = h.X; ty = h.Y; }
    }
    if (!text && st.pinned) {
      const p = st.pinned;
      text = eventText(p); pinned = true;
      if (finite(p.x_m) && finite(p.y_m)) { tx = SX(p.x_m); ty = SY(p.y_m); } else { tx = 70; ty = view.h - 120; }
    }
    const key = `${text}|${Math.round(tx)}|${Math.round(ty)}`;
    if (key !== lastTipKey) { lastTipKey = key; showTip(text, tx, ty, pinned); }
  }
  function loop(now) {
    if (st.dirty) { st.dirty = false; draw(now); }
    updatePanel(now);
    requestAnimationFrame(loop);
  }

  // ---------------------------------------------------------------- controls
  $('btn-fit').addEventListener('click', () => { setFollow(false); fit(); });
  $('btn-follow').addEventListener('click', () => { if (st.selected) setFollow(!st.follow); });
  $('btn-clear').addEventListener('click', () => select(null));
  window.addEventListener('keydown', (e) => {
    if (e.target && (e.target.tagName === 'INPUT' || e.target.tagName === 'TEXTAREA')) return;
    if (e.key === 'f' || e.key === 'F') { setFollow(false); fit(); }
    else if (e.key === 'c' || e.key === 'C') { if (st.selected) setFollow(!st.follow); }
    else if (e.key === 'Escape') { if (st.pinned) { st.pinned = null; st.dirty = true; } else select(null); }
  });
  $('legend').textContent = `vectors ${VECTOR_S} s · tracks ${TRACK_S} s · angles °T`;

  // ---------------------------------------------------------------- test hook
  window.vfleetView = {
    get frames() { return st.frames; },
    boats: () => st.drawnBoats.map((d) => ({ id: d.id, x_m: d.x_m, y_m: d.y_m })),
    get fieldSamples() { return st.fieldSamplesDrawn; },
    get selected() { return st.selected; },
    select,
  };

  // ---------------------------------------------------------------- start
  resize();
  loadScenario();
  getJSON('/api/fleet').then(onFleet).catch(() => {});
  loadEvents(0);
  connect();
  setInterval(watchdog, 1000);
  requestAnimationFrame(loop);
})();
