// SPDX-License-Identifier: MIT
// The dgap episode viewer: replays one or more episodes (side by side, in lockstep) from the
// viewer documents embedded in the page. No network, no third-party code.
//
// Each <script type="application/x-dgap-viewer"> holds one document: zlib-deflated JSON in
// base64 (written by tools/viewer/src/viewer_data.cpp). Positions are whole centimetres,
// headings milliradians, times milliseconds; streams are delta-encoded:
//   frames.t          time minus the previous frame's time
//   frames.robot      per frame dx, dy, dheading (from the previous frame), speed [cm/s]
//   frames.peds       per pedestrian (ped_counts per frame) dx, dy from the same pedestrian's
//                     previous position, vx, vy [cm/s], 1 when running (else walking)
//   frames.scan       hits (scan_counts per frame): first minus the robot, then minus the last
//   frames.gaps       left x, y, right x, y minus the robot, 2 * label string + infeasible
//   frames.selected   chosen trajectory (selected_counts), first minus the robot, then deltas
//   frames.mpc        MPC prediction, as selected
//   frames.status     index into strings
// window.dgapViewer exposes the page state for tests and scripting.
'use strict';

(function () {
  const FORMAT_VERSION = 2;
  const CM = 0.01;
  const COLOURS = {
    wall: '#282828', path: '#00a000', goal: '#00a000', start: '#007800', robot: '#1e6ee6',
    heading: '#ffffff', footprint: '#0b3a80', ped: '#e68c1e', pedRunning: '#b4320a',
    velocity: '#783c00',
    scan: '#dc143c', gap: '#00aaaa', gapBad: '#dc0000', selected: '#1414a0', mpc: '#c800c8',
    collision: '#ff0000', text: '#111111',
  };
  const LAYERS = [
    ['map', 'map'], ['path', 'global path'], ['scan', 'scan'], ['gaps', 'gaps'],
    ['labels', 'gap labels'], ['selected', 'trajectory'], ['mpc', 'MPC'],
    ['peds', 'pedestrians'], ['collisions', 'collisions'],
  ];
  const SERIES_COLOURS = ['#1e6ee6', '#e68c1e', '#2a9d3a', '#c800c8', '#7a4b00', '#00aaaa'];

  // ---- decoding -------------------------------------------------------------------------

  async function Inflate(base64) {
    const binary = atob(base64.replace(/\s+/g, ''));
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
    return JSON.parse(await new Response(stream).text());
  }

  // Reads `count` points of a delta stream starting at (x, y) [cm]; returns metres, flat.
  function ReadPolyline(values, offset, count, x, y) {
    const out = new Float64Array(2 * count);
    for (let k = 0; k < count; ++k) {
      x += values[offset + 2 * k];
      y += values[offset + 2 * k + 1];
      out[2 * k] = x * CM;
      out[2 * k + 1] = y * CM;
    }
    return out;
  }

  function DecodeFrames(doc) {
    const f = doc.frames;
    const frames = [];
    let t = 0, x = 0, y = 0, h = 0;
    let pedOffset = 0, scanOffset = 0, gapOffset = 0, selOffset = 0, mpcOffset = 0;
    const pedXY = [];
    for (let i = 0; i < f.count; ++i) {
      t += f.t[i];
      x += f.robot[4 * i];
      y += f.robot[4 * i + 1];
      h += f.robot[4 * i + 2];
      const frame = {
        time: t / 1000, x: x * CM, y: y * CM, heading: h / 1000, speed: f.robot[4 * i + 3] * CM,
        peds: [], gaps: [], status: doc.strings[f.status[i]] || '',
      };
      for (let k = 0; k < f.ped_counts[i]; ++k, pedOffset += 5) {
        if (pedXY.length < 2 * (k + 1)) pedXY.push(0, 0);
        pedXY[2 * k] += f.peds[pedOffset];
        pedXY[2 * k + 1] += f.peds[pedOffset + 1];
        frame.peds.push({
          id: k, x: pedXY[2 * k] * CM, y: pedXY[2 * k + 1] * CM,
          vx: f.peds[pedOffset + 2] * CM, vy: f.peds[pedOffset + 3] * CM,
          running: f.peds[pedOffset + 4] === 1,
        });
      }
      frame.scan = ReadPolyline(f.scan, 2 * scanOffset, f.scan_counts[i], x, y);
      scanOffset += f.scan_counts[i];
      for (let k = 0; k < f.gap_counts[i]; ++k, gapOffset += 5) {
        const g = f.gaps.slice(gapOffset, gapOffset + 5);
        frame.gaps.push({
          lx: (x + g[0]) * CM, ly: (y + g[1]) * CM, rx: (x + g[2]) * CM, ry: (y + g[3]) * CM,
          label: doc.strings[g[4] >> 1] || '', infeasible: (g[4] & 1) === 1,
        });
      }
      frame.selected = ReadPolyline(f.selected, 2 * selOffset, f.selected_counts[i], x, y);
      selOffset += f.selected_counts[i];
      frame.mpc = ReadPolyline(f.mpc, 2 * mpcOffset, f.mpc_counts[i], x, y);
      mpcOffset += f.mpc_counts[i];
      frames.push(frame);
    }
    return frames;
  }

  function NearestPedestrianClearance(frame, doc) {
    let best = Infinity;
    for (const p of frame.peds) {
      const d = Math.hypot(p.x - frame.x, p.y - frame.y) - doc.pedestrian_radius - doc.robot_radius;
      best = Math.min(best, d);
    }
    return best;
  }

  function Decode(doc, index) {
    if (doc.format !== 'dgap-viewer' || doc.version !== FORMAT_VERSION) {
      throw new Error('episode ' + index + ': not a dgap viewer document of version ' +
                      FORMAT_VERSION);
    }
    const frames = DecodeFrames(doc);
    const record = doc.record || {};
    const walls = [];
    for (let i = 0; i + 3 < doc.map.walls.length; i += 4) {
      walls.push(doc.map.walls.slice(i, i + 4).map((v) => v * CM));
    }
    const statuses = [];
    for (const fr of frames) {
      const s = fr.status.split('   ')[0];
      if (!statuses.includes(s)) statuses.push(s);
    }
    return {
      doc, frames, record, walls, statuses,
      planner: record.planner || 'episode ' + (index + 1),
      scenario: record.scenario || '', world: record.world || '',
      outcome: doc.outcome || record.outcome || '',
      min: doc.map.min.map((v) => v * CM), max: doc.map.max.map((v) => v * CM),
      path: doc.global_path.map((v) => v * CM),
      goal: doc.goal.map((v) => v * CM), start: doc.start.map((v) => v * CM),
      collisions: doc.collisions.map((c) => ({ t: c.t, x: c.p[0] * CM, y: c.p[1] * CM })),
      duration: frames.length ? frames[frames.length - 1].time : 0,
      clearance: frames.map((fr) => NearestPedestrianClearance(fr, doc)),
    };
  }

  // Index of the last frame whose time is <= t (binary search).
  function FrameAt(episode, t) {
    const frames = episode.frames;
    let lo = 0, hi = frames.length - 1;
    if (hi < 0) return -1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (frames[mid].time <= t + 1e-9) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  // ---- page -----------------------------------------------------------------------------

  function El(tag, attrs, parent) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === 'text') e.textContent = v; else e.setAttribute(k, v);
    }
    if (parent) parent.appendChild(e);
    return e;
  }

  function FormatNumber(v) {
    if (typeof v !== 'number') return String(v);
    if (Number.isInteger(v)) return String(v);
    return Math.abs(v) >= 100 ? v.toFixed(1) : Math.abs(v) >= 1 ? v.toFixed(3) : v.toPrecision(3);
  }

  // Every scalar of the record (nested objects flattened to "a.b"), for the metrics table.
  function ScalarMetrics(record, prefix, out) {
    for (const [k, v] of Object.entries(record)) {
      if (k === 'config' || k === 'provenance') continue;
      const key = prefix ? prefix + '.' + k : k;
      if (typeof v === 'number' || typeof v === 'boolean' || typeof v === 'string') {
        out.push([key, v]);
      } else if (v && typeof v === 'object' && !Array.isArray(v)) {
        ScalarMetrics(v, key, out);
      }
    }
    return out;
  }

  class Viewer {
    constructor(episodes, root) {
      this.episodes = episodes;
      this.root = root;
      this.time = 0;
      this.speed = 1;
      this.playing = false;
      this.follow = false;
      this.layers = Object.fromEntries(LAYERS.map(([k]) => [k, true]));
      this.duration = Math.max(0, ...episodes.map((e) => e.duration));
      this.view = null;  // {cx, cy, scale}: world centre [m] and zoom relative to the fit
      this.lastTick = null;
      this.Build();
      this.ResetView();
      window.addEventListener('resize', () => this.Draw());
      this.Draw();
    }

    Build() {
      const first = this.episodes[0];
      const header = El('header', {}, this.root);
      El('h1', { text: first.scenario ? first.world + ' / ' + first.scenario : 'dgap episode' },
         header);
      El('span', { class: 'sub', text: this.episodes.map((e) => e.planner).join(' \u00b7 ') }, header);
      const controls = El('div', { class: 'controls' }, this.root);
      this.playButton = El('button', { id: 'play', text: 'Play' }, controls);
      this.playButton.addEventListener('click', () => (this.playing ? this.Pause() : this.Play()));
      const speedLabel = El('label', { text: 'speed ' }, controls);
      this.speedSelect = El('select', { id: 'speed' }, speedLabel);
      for (const s of [0.25, 0.5, 1, 2, 4, 8, 16]) {
        const o = El('option', { value: String(s), text: s + '\u00d7' }, this.speedSelect);
        if (s === 1) o.selected = true;
      }
      this.speedSelect.addEventListener('change', () => {
        this.speed = Number(this.speedSelect.value);
      });
      this.clock = El('span', { class: 'clock', id: 'clock' }, controls);
      const follow = El('label', {}, controls);
      const followBox = El('input', { type: 'checkbox', id: 'follow' }, follow);
      follow.append(' follow robot');
      followBox.addEventListener('change', () => {
        this.follow = followBox.checked;
        if (!this.follow) this.ResetView();
        this.Draw();
      });
      const fit = El('button', { id: 'fit', text: 'Fit map' }, controls);
      fit.addEventListener('click', () => { this.ResetView(); this.Draw(); });
      for (const [key, name] of LAYERS) {
        const label = El('label', {}, controls);
        const box = El('input', { type: 'checkbox', id: 'layer-' + key }, label);
        box.checked = true;
        label.append(' ' + name);
        box.addEventListener('change', () => { this.layers[key] = box.checked; this.Draw(); });
      }
      const timeline = El('div', { class: 'timeline' }, this.root);
      this.slider = El('input', { type: 'range', id: 'timeline', min: '0', step: '0.01',
                                  max: String(this.duration), value: '0' }, timeline);
      this.slider.addEventListener('input', () => this.Seek(Number(this.slider.value)));
      this.marks = El('canvas', { class: 'marks', id: 'marks' }, timeline);
      this.marks.addEventListener('click', (ev) => {
        const r = this.marks.getBoundingClientRect();
        this.Seek(this.duration * (ev.clientX - r.left) / r.width);
      });
      const panes = El('div', { class: 'panes' }, this.root);
      this.panes = this.episodes.map((e, i) => this.BuildPane(e, i, panes));
      window.addEventListener('keydown', (ev) => {
        if (ev.key === ' ' && ev.target === document.body) {
          ev.preventDefault();
          if (this.playing) this.Pause(); else this.Play();
        }
      });
    }

    BuildPane(episode, index, parent) {
      const div = El('div', { class: 'pane', 'data-planner': episode.planner }, parent);
      const title = El('div', { class: 'title' }, div);
      El('b', { text: episode.planner }, title);
      El('span', { class: 'outcome-' + episode.outcome,
                   text: episode.outcome + ' at ' + episode.duration.toFixed(1) + ' s' }, title);
      const scene = El('canvas', { class: 'scene', id: 'scene-' + index }, div);
      const status = El('div', { class: 'status' }, div);
      const series = El('canvas', { class: 'series', id: 'series-' + index }, div);
      series.addEventListener('click', (ev) => {
        const r = series.getBoundingClientRect();
        this.Seek(this.duration * (ev.clientX - r.left) / r.width);
      });
      const details = El('details', { class: 'metrics' }, div);
      El('summary', { text: 'episode record' }, details);
      const table = El('table', {}, details);
      for (const [k, v] of ScalarMetrics(episode.record, '', [])) {
        const tr = El('tr', {}, table);
        El('td', { text: k }, tr);
        El('td', { text: FormatNumber(v) }, tr);
      }
      const pane = { episode, scene, status, series, transform: null };
      this.AttachPanZoom(pane);
      return pane;
    }

    AttachPanZoom(pane) {
      let drag = null;
      pane.scene.addEventListener('mousedown', (ev) => {
        drag = { x: ev.clientX, y: ev.clientY, cx: this.view.cx, cy: this.view.cy };
      });
      window.addEventListener('mouseup', () => { drag = null; });
      window.addEventListener('mousemove', (ev) => {
        if (!drag || !pane.transform) return;
        const s = pane.transform.scale;
        this.view.cx = drag.cx - (ev.clientX - drag.x) / s;
        this.view.cy = drag.cy + (ev.clientY - drag.y) / s;
        this.Draw();
      });
      pane.scene.addEventListener('wheel', (ev) => {
        ev.preventDefault();
        const factor = Math.exp(-ev.deltaY * 0.0015);
        const r = pane.scene.getBoundingClientRect();
        const before = this.ToWorld(pane, ev.clientX - r.left, ev.clientY - r.top);
        this.view.zoom = Math.min(200, Math.max(0.2, this.view.zoom * factor));
        this.Draw();
        const after = this.ToWorld(pane, ev.clientX - r.left, ev.clientY - r.top);
        if (!this.follow) {
          this.view.cx += before[0] - after[0];
          this.view.cy += before[1] - after[1];
        }
        this.Draw();
      }, { passive: false });
    }

    ResetView() {
      const e = this.episodes[0];
      this.view = { cx: (e.min[0] + e.max[0]) / 2, cy: (e.min[1] + e.max[1]) / 2, zoom: 1 };
    }

    ToWorld(pane, px, py) {
      const tr = pane.transform;
      return [tr.left + px / tr.scale, tr.top - py / tr.scale];
    }

    Play() {
      if (this.time >= this.duration) this.time = 0;
      this.playing = true;
      this.playButton.textContent = 'Pause';
      this.lastTick = null;
      requestAnimationFrame((ts) => this.Tick(ts));
    }

    Pause() {
      this.playing = false;
      this.playButton.textContent = 'Play';
    }

    Tick(timestamp) {
      if (!this.playing) return;
      if (this.lastTick !== null) {
        this.time = Math.min(this.duration, this.time + this.speed * (timestamp - this.lastTick) / 1000);
      }
      this.lastTick = timestamp;
      this.Draw();
      if (this.time >= this.duration) { this.Pause(); return; }
      requestAnimationFrame((ts) => this.Tick(ts));
    }

    Seek(t) {
      this.time = Math.max(0, Math.min(this.duration, t));
      this.Draw();
    }

    // ---- drawing ------------------------------------------------------------------------

    Draw() {
      this.slider.value = String(this.time);
      this.clock.textContent = 't = ' + this.time.toFixed(2) + ' / ' + this.duration.toFixed(1) + ' s';
      this.DrawMarks();
      for (const pane of this.panes) {
        this.DrawScene(pane);
        this.DrawSeries(pane);
      }
    }

    Canvas(canvas) {
      const dpr = window.devicePixelRatio || 1;
      const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
      const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
      if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
      const ctx = canvas.getContext('2d');
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      return { ctx, w: canvas.clientWidth, h: canvas.clientHeight };
    }

    DrawMarks() {
      const { ctx, w, h } = this.Canvas(this.marks);
      ctx.clearRect(0, 0, w, h);
      if (this.duration <= 0) return;
      const X = (t) => (t / this.duration) * w;
      this.episodes.forEach((e, i) => {
        ctx.fillStyle = COLOURS.collision;
        for (const c of e.collisions) ctx.fillRect(X(c.t) - 1.5, 0, 3, h);
        ctx.fillStyle = e.outcome === 'success' ? '#087a2c' : '#c01818';
        ctx.beginPath();
        ctx.arc(Math.min(w - 4, X(e.duration)), h / 2, 4, 0, 2 * Math.PI);
        ctx.fill();
        ctx.fillStyle = SERIES_COLOURS[i % SERIES_COLOURS.length];
        ctx.fillRect(0, h - 2, X(e.duration), 2);
      });
      ctx.fillStyle = '#000';
      ctx.fillRect(X(this.time) - 1, 0, 2, h);
    }

    Transform(pane, w, h, frame) {
      const e = this.episodes[0];
      const ex = e.max[0] - e.min[0], ey = e.max[1] - e.min[1];
      const fit = Math.min((w - 20) / ex, (h - 20) / ey);
      const scale = fit * this.view.zoom;
      const cx = this.follow && frame ? frame.x : this.view.cx;
      const cy = this.follow && frame ? frame.y : this.view.cy;
      return { scale, left: cx - w / (2 * scale), top: cy + h / (2 * scale) };
    }

    DrawScene(pane) {
      const { ctx, w, h } = this.Canvas(pane.scene);
      const e = pane.episode;
      const index = FrameAt(e, this.time);
      const frame = index >= 0 ? e.frames[index] : null;
      const tr = this.Transform(pane, w, h, frame);
      pane.transform = tr;
      pane.frameIndex = index;
      const X = (x) => (x - tr.left) * tr.scale;
      const Y = (y) => (tr.top - y) * tr.scale;
      ctx.clearRect(0, 0, w, h);
      ctx.lineCap = 'round';
      ctx.lineJoin = 'round';
      const L = this.layers;
      if (L.map) {
        ctx.strokeStyle = COLOURS.wall;
        ctx.lineWidth = 2;
        ctx.beginPath();
        for (const [ax, ay, bx, by] of e.walls) { ctx.moveTo(X(ax), Y(ay)); ctx.lineTo(X(bx), Y(by)); }
        ctx.stroke();
      }
      if (L.path) this.Polyline(ctx, e.path, X, Y, COLOURS.path, 1.5, [6, 4]);
      this.Circle(ctx, X(e.goal[0]), Y(e.goal[1]), e.doc.goal_radius * tr.scale, COLOURS.goal, 2);
      this.Cross(ctx, X(e.goal[0]), Y(e.goal[1]), 6, COLOURS.goal, 2);
      this.Cross(ctx, X(e.start[0]), Y(e.start[1]), 5, COLOURS.start, 1.5);
      if (!frame) return;
      this.DrawRobot(ctx, frame, e, X, Y, tr.scale, true);
      if (L.scan) {
        ctx.fillStyle = COLOURS.scan;
        const s = Math.max(3, Math.min(5, 0.06 * tr.scale));
        for (let k = 0; k < frame.scan.length; k += 2) {
          ctx.fillRect(X(frame.scan[k]) - s / 2, Y(frame.scan[k + 1]) - s / 2, s, s);
        }
      }
      if (L.gaps) this.DrawGaps(ctx, frame, X, Y, L.labels, w, h);
      if (L.selected) this.Polyline(ctx, frame.selected, X, Y, COLOURS.selected, 3.5, []);
      if (L.mpc) this.Polyline(ctx, frame.mpc, X, Y, COLOURS.mpc, 2, [3, 3]);
      if (L.peds) this.DrawPedestrians(ctx, frame, e, X, Y, tr.scale);
      if (L.collisions) {
        for (const c of e.collisions) {
          if (c.t <= this.time + 1e-9) this.Cross(ctx, X(c.x), Y(c.y), 9, COLOURS.collision, 3);
        }
      }
      this.DrawRobot(ctx, frame, e, X, Y, tr.scale, false);
      const collisions = e.collisions.filter((c) => c.t <= this.time + 1e-9).length;
      pane.status.textContent = frame.status.split('   ')[0] + ' \u00b7 v = ' +
        frame.speed.toFixed(2) + ' m/s \u00b7 nearest pedestrian ' +
        (isFinite(e.clearance[index]) ? e.clearance[index].toFixed(2) + ' m' : '\u2014') +
        ' \u00b7 collisions ' + collisions + ' \u00b7 pedestrians ' + frame.peds.length +
        ' (' + frame.peds.filter((p) => p.running).length + ' running, darker)';
    }

    // With `halo`, only the fixed-size ring that keeps a small robot visible (drawn under the
    // planner's layers); without, the body, footprint and heading.
    DrawRobot(ctx, frame, e, X, Y, scale, halo) {
      const r = e.doc.robot_radius * scale;
      const px = X(frame.x), py = Y(frame.y);
      // A halo of fixed pixel size keeps the robot visible on a whole-map view of a large map.
      if (halo && r < 8) {
        ctx.strokeStyle = COLOURS.wall;
        ctx.lineWidth = 1;
        ctx.beginPath();
        ctx.arc(px, py, 14, 0, 2 * Math.PI);
        ctx.stroke();
        ctx.strokeStyle = COLOURS.robot;
        ctx.globalAlpha = 0.6;
        ctx.lineWidth = 3;
        ctx.beginPath();
        ctx.arc(px, py, 12, 0, 2 * Math.PI);
        ctx.stroke();
        ctx.globalAlpha = 1;
      }
      if (halo) return;
      const body = Math.max(r, 4);
      ctx.fillStyle = COLOURS.robot;
      ctx.beginPath();
      ctx.arc(px, py, body, 0, 2 * Math.PI);
      ctx.fill();
      ctx.strokeStyle = COLOURS.footprint;
      ctx.lineWidth = 1.5;
      ctx.stroke();
      const len = Math.max(body, 8);
      ctx.strokeStyle = r >= 8 ? COLOURS.heading : COLOURS.footprint;
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.moveTo(px, py);
      ctx.lineTo(px + len * Math.cos(frame.heading), py - len * Math.sin(frame.heading));
      ctx.stroke();
    }

    DrawPedestrians(ctx, frame, e, X, Y, scale) {
      const r = Math.max(2.5, e.doc.pedestrian_radius * scale);
      for (const p of frame.peds) {
        ctx.fillStyle = p.running ? COLOURS.pedRunning : COLOURS.ped;
        ctx.beginPath();
        ctx.arc(X(p.x), Y(p.y), r, 0, 2 * Math.PI);
        ctx.fill();
        if (Math.hypot(p.vx, p.vy) > 0.05) {
          this.Arrow(ctx, X(p.x), Y(p.y), X(p.x + p.vx), Y(p.y + p.vy), COLOURS.velocity);
        }
      }
    }

    DrawGaps(ctx, frame, X, Y, withLabels, w, h) {
      const labels = [];
      for (const g of frame.gaps) {
        const colour = g.infeasible ? COLOURS.gapBad : COLOURS.gap;
        ctx.strokeStyle = colour;
        ctx.lineWidth = 2;
        ctx.setLineDash(g.infeasible ? [4, 3] : []);
        ctx.beginPath();
        ctx.moveTo(X(g.lx), Y(g.ly));
        ctx.lineTo(X(g.rx), Y(g.ry));
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.fillStyle = colour;
        for (const [gx, gy] of [[g.lx, g.ly], [g.rx, g.ry]]) {
          ctx.beginPath();
          ctx.arc(X(gx), Y(gy), 3, 0, 2 * Math.PI);
          ctx.fill();
        }
        const mx = X((g.lx + g.rx) / 2), my = Y((g.ly + g.ry) / 2);
        labels.push({ x: mx, y: my, text: g.label, colour,
                      priority: (g.infeasible ? 1000 : 0) + Math.hypot(mx - X(frame.x), my - Y(frame.y)) });
      }
      if (withLabels) this.PlaceLabels(ctx, labels, w, h);
    }

    // Greedy placement by priority (feasible and near gaps first): each label tries four
    // positions around its anchor and is dropped when all of them overlap a placed one.
    PlaceLabels(ctx, labels, w, h) {
      ctx.font = '12px system-ui, sans-serif';
      ctx.textBaseline = 'top';
      labels.sort((a, b) => a.priority - b.priority);
      const placed = [];
      const overlaps = (r) => placed.some((q) => r.x < q.x + q.w && q.x < r.x + r.w &&
                                                 r.y < q.y + q.h && q.y < r.y + r.h);
      for (const l of labels) {
        const tw = ctx.measureText(l.text).width + 6, th = 16;
        const options = [[6, -th - 2], [6, 4], [-tw - 6, -th - 2], [-tw - 6, 4]];
        for (const [dx, dy] of options) {
          const r = { x: l.x + dx, y: l.y + dy, w: tw, h: th };
          if (r.x < 0 || r.y < 0 || r.x + r.w > w || r.y + r.h > h || overlaps(r)) continue;
          placed.push(r);
          ctx.fillStyle = 'rgba(255,255,255,0.85)';
          ctx.fillRect(r.x, r.y, r.w, r.h);
          ctx.fillStyle = l.colour;
          ctx.fillText(l.text, r.x + 3, r.y + 2);
          break;
        }
      }
    }

    Polyline(ctx, pts, X, Y, colour, width, dash) {
      if (pts.length < 4) return;
      ctx.strokeStyle = colour;
      ctx.lineWidth = width;
      ctx.setLineDash(dash);
      ctx.beginPath();
      ctx.moveTo(X(pts[0]), Y(pts[1]));
      for (let k = 2; k < pts.length; k += 2) ctx.lineTo(X(pts[k]), Y(pts[k + 1]));
      ctx.stroke();
      ctx.setLineDash([]);
    }

    Circle(ctx, x, y, r, colour, width) {
      ctx.strokeStyle = colour;
      ctx.lineWidth = width;
      ctx.beginPath();
      ctx.arc(x, y, Math.max(r, 3), 0, 2 * Math.PI);
      ctx.stroke();
    }

    Cross(ctx, x, y, half, colour, width) {
      ctx.strokeStyle = colour;
      ctx.lineWidth = width;
      ctx.beginPath();
      ctx.moveTo(x - half, y - half); ctx.lineTo(x + half, y + half);
      ctx.moveTo(x - half, y + half); ctx.lineTo(x + half, y - half);
      ctx.stroke();
    }

    Arrow(ctx, x0, y0, x1, y1, colour) {
      const a = Math.atan2(y1 - y0, x1 - x0);
      ctx.strokeStyle = colour;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.moveTo(x0, y0); ctx.lineTo(x1, y1);
      ctx.lineTo(x1 - 5 * Math.cos(a - 0.5), y1 - 5 * Math.sin(a - 0.5));
      ctx.moveTo(x1, y1);
      ctx.lineTo(x1 - 5 * Math.cos(a + 0.5), y1 - 5 * Math.sin(a + 0.5));
      ctx.stroke();
    }

    // Speed and nearest-pedestrian clearance over the whole episode, the planner status as a
    // band along the bottom, the collisions as red ticks and the current time as a cursor.
    DrawSeries(pane) {
      const { ctx, w, h } = this.Canvas(pane.series);
      const e = pane.episode;
      ctx.clearRect(0, 0, w, h);
      if (this.duration <= 0 || !e.frames.length) return;
      const band = 10, top = 16, bottom = h - band - 4;
      const X = (t) => (t / this.duration) * w;
      const maxSpeed = Math.max(1, ...e.frames.map((f) => f.speed));
      const finite = e.clearance.filter((c) => isFinite(c));
      const maxClear = Math.max(1, Math.min(10, ...(finite.length ? [Math.max(...finite)] : [1])));
      const plot = (values, max, colour) => {
        ctx.strokeStyle = colour;
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        let pen = false;
        e.frames.forEach((f, i) => {
          const v = values[i];
          if (!isFinite(v)) { pen = false; return; }
          const y = bottom - (Math.min(v, max) / max) * (bottom - top);
          if (pen) ctx.lineTo(X(f.time), y); else ctx.moveTo(X(f.time), y);
          pen = true;
        });
        ctx.stroke();
      };
      ctx.strokeStyle = '#eef0f2';
      ctx.beginPath(); ctx.moveTo(0, bottom); ctx.lineTo(w, bottom); ctx.stroke();
      plot(e.frames.map((f) => f.speed), maxSpeed, SERIES_COLOURS[0]);
      plot(e.clearance, maxClear, SERIES_COLOURS[1]);
      e.frames.forEach((f, i) => {
        const next = i + 1 < e.frames.length ? e.frames[i + 1].time : e.duration;
        const s = e.statuses.indexOf(f.status.split('   ')[0]);
        ctx.fillStyle = SERIES_COLOURS[(s + 2) % SERIES_COLOURS.length];
        ctx.fillRect(X(f.time), h - band, Math.max(1, X(next) - X(f.time)), band);
      });
      ctx.fillStyle = COLOURS.collision;
      for (const c of e.collisions) ctx.fillRect(X(c.t) - 1, top, 2, bottom - top);
      ctx.fillStyle = '#000';
      ctx.fillRect(X(this.time) - 0.5, 0, 1, h);
      ctx.font = '11px system-ui, sans-serif';
      ctx.textBaseline = 'top';
      const legend = [['speed (max ' + maxSpeed.toFixed(1) + ' m/s)', SERIES_COLOURS[0]],
                      ['nearest pedestrian clearance (max ' + maxClear.toFixed(1) + ' m)',
                       SERIES_COLOURS[1]]];
      let lx = 4;
      for (const [text, colour] of legend) {
        ctx.fillStyle = colour;
        ctx.fillText(text, lx, 2);
        lx += ctx.measureText(text).width + 14;
      }
      e.statuses.forEach((s, k) => {
        ctx.fillStyle = SERIES_COLOURS[(k + 2) % SERIES_COLOURS.length];
        ctx.fillText('\u25a0 ' + s, lx, 2);
        lx += ctx.measureText('\u25a0 ' + s).width + 10;
      });
    }

    // ---- scripting ----------------------------------------------------------------------

    State() {
      return {
        time: this.time, duration: this.duration, playing: this.playing, speed: this.speed,
        follow: this.follow, layers: { ...this.layers },
        panes: this.panes.map((pane) => {
          const e = pane.episode;
          const f = pane.frameIndex >= 0 ? e.frames[pane.frameIndex] : null;
          const tr = pane.transform;
          const r = pane.scene.getBoundingClientRect();
          return {
            planner: e.planner, scenario: e.scenario, world: e.world, outcome: e.outcome,
            frames: e.frames.length, frame: pane.frameIndex,
            frame_time: f ? f.time : null,
            robot: f ? { x: f.x, y: f.y, heading: f.heading, speed: f.speed } : null,
            // Where the robot's centre is drawn, in CSS pixels of the page.
            robot_page: f && tr ? { x: r.left + (f.x - tr.left) * tr.scale,
                                    y: r.top + (tr.top - f.y) * tr.scale } : null,
            robot_radius_page: tr ? Math.max(e.doc.robot_radius * tr.scale, 4) : null,
            pedestrians: f ? f.peds.length : 0, gaps: f ? f.gaps.length : 0,
            running: f ? f.peds.filter((p) => p.running).length : 0,
            status: f ? f.status : '', collisions: e.collisions.length,
          };
        }),
      };
    }
  }

  function ShowError(error) {
    console.error(error);
    const div = document.createElement('div');
    div.className = 'error';
    div.textContent = 'dgap viewer: ' + error.message;
    document.body.prepend(div);
  }

  async function Main() {
    const nodes = document.querySelectorAll('script[type="application/x-dgap-viewer"]');
    const docs = await Promise.all(Array.from(nodes, (n) => Inflate(n.textContent)));
    if (!docs.length) throw new Error('the page holds no episode');
    const episodes = docs.map(Decode);
    const viewer = new Viewer(episodes, document.getElementById('dgap-viewer'));
    window.dgapViewer = {
      ready: true,
      state: () => viewer.State(),
      seek: (t) => viewer.Seek(t),
      play: () => viewer.Play(),
      pause: () => viewer.Pause(),
    };
  }

  window.addEventListener('DOMContentLoaded', () => Main().catch(ShowError));
})();
