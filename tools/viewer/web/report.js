// SPDX-License-Identifier: MIT
// The dgap results report: summary tables per world (sortable), the plots, and one row per
// episode that opens its viewer page when the batch recorded viewer data (`dgap bench --viewer`).
// The data is the JSON in <script type="application/json" id="dgap-report">, written by
// tools/viewer/src/report.cpp.
'use strict';

(function () {
  function El(tag, attrs, parent) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === 'text') e.textContent = v; else e.setAttribute(k, v);
    }
    if (parent) parent.appendChild(e);
    return e;
  }

  function Cell(v) {
    if (v === null || v === undefined) return '\u2014';
    if (typeof v !== 'number') return String(v);
    if (Number.isInteger(v)) return String(v);
    return Math.abs(v) >= 100 ? v.toFixed(1) : Math.abs(v) >= 1 ? v.toFixed(2)
      : String(Number(v.toPrecision(3)));
  }

  // Clicking a header sorts by that column; clicking again reverses. Numbers sort as numbers.
  function MakeSortable(table, rows, columns, render) {
    const head = El('tr', {}, El('thead', {}, table));
    const body = El('tbody', {}, table);
    let sortKey = null, ascending = true;
    const ths = columns.map(([key, name]) => {
      const th = El('th', { text: name, 'data-key': key }, head);
      th.addEventListener('click', () => {
        ascending = sortKey === key ? !ascending : true;
        sortKey = key;
        ths.forEach((t) => t.classList.remove('asc', 'desc'));
        th.classList.add(ascending ? 'asc' : 'desc');
        Fill();
      });
      return th;
    });
    function Fill() {
      const sorted = rows.slice();
      if (sortKey !== null) {
        sorted.sort((a, b) => {
          const x = a[sortKey], y = b[sortKey];
          const c = typeof x === 'number' && typeof y === 'number' ? x - y
            : String(x ?? '').localeCompare(String(y ?? ''), undefined, { numeric: true });
          return ascending ? c : -c;
        });
      }
      body.replaceChildren(...sorted.map(render));
    }
    Fill();
    return Fill;
  }

  function SummaryTable(world, parent) {
    El('h2', { text: 'Summary: ' + world.world }, parent);
    const columns = [
      ['planner', 'planner'], ['episodes', 'episodes'], ['success_percent', 'success %'],
      ['collision_percent', 'collision %'], ['timeout_percent', 'timeout %'],
      ['mean_collisions', 'collisions / trial'], ['mean_time_to_goal', 'time to goal [s]'],
      ['mean_path_length', 'path length [m]'], ['planning_time_mean_ms', 'planning mean [ms]'],
      ['planning_time_p95_ms', 'planning p95 [ms]'],
    ];
    const table = El('table', { class: 'sortable summary' }, parent);
    MakeSortable(table, world.planners, columns, (row) => {
      const tr = El('tr');
      for (const [key] of columns) El('td', { text: Cell(row[key]) }, tr);
      return tr;
    });
  }

  function EpisodeTable(report, parent) {
    El('h2', { text: 'Episodes (' + report.episodes.length + ')' }, parent);
    const viewers = report.episodes.filter((e) => e.viewer).length;
    El('p', { class: 'note', text: viewers ? viewers + ' episodes have a viewer: click a row.' :
      'No episode has viewer data (run the batch with dgap bench --viewer).' }, parent);
    const filter = El('div', { class: 'filter' }, parent);
    const input = El('input', { type: 'search', id: 'episode-filter',
                                placeholder: 'filter: planner, world, outcome\u2026' }, filter);
    const columns = [['key', 'episode'], ['outcome', 'outcome']].concat(
      report.metric_columns.map((k) => [k, k]));
    const wrap = El('div', { class: 'table-wrap' }, parent);
    const table = El('table', { class: 'sortable episodes', id: 'episodes' }, wrap);
    const rows = report.episodes.slice();
    const fill = MakeSortable(table, rows, columns, (row) => {
      const tr = El('tr', { 'data-key': row.key });
      if (row.viewer) {
        tr.classList.add('has-viewer');
        tr.addEventListener('click', () => { window.location.href = row.viewer; });
      }
      columns.forEach(([key], i) => {
        const td = El('td', { text: Cell(row[key]), class: i < 2 ? 'text' : '' }, tr);
        if (i === 1) td.classList.add('outcome-' + row.outcome);
        if (i === 0 && row.viewer) {
          td.textContent = '';
          El('a', { href: row.viewer, text: row.key }, td);
        }
      });
      return tr;
    });
    input.addEventListener('input', () => {
      const words = input.value.toLowerCase().split(/\s+/).filter(Boolean);
      rows.length = 0;
      for (const e of report.episodes) {
        const text = (e.key + ' ' + e.outcome).toLowerCase();
        if (words.every((w) => text.includes(w))) rows.push(e);
      }
      fill();
    });
  }

  function Main() {
    const report = JSON.parse(document.getElementById('dgap-report').textContent);
    const root = document.getElementById('dgap-viewer');
    const header = El('header', {}, root);
    El('h1', { text: 'dgap results: ' + report.title }, header);
    El('span', { class: 'sub', text: report.subtitle }, header);
    const main = El('main', { class: 'report' }, root);
    for (const section of report.sections) {
      El('h2', { text: section.title, class: 'section' }, main);
      for (const world of section.worlds) SummaryTable(world, main);
      if (section.plots.length) {
        const plots = El('div', { class: 'plots' }, main);
        for (const plot of section.plots) El('img', { src: plot.src, alt: plot.name, title: plot.name }, plots);
      }
      EpisodeTable(section, main);
    }
    window.dgapReport = { ready: true, sections: report.sections.length };
  }

  window.addEventListener('DOMContentLoaded', () => {
    try { Main(); } catch (error) { console.error(error); throw error; }
  });
})();
