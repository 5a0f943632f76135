// The results browser (docs/results-browser.md): plain JavaScript, no libraries, no network.
// Data come as script files calling HRISIM_INDEX (view/index.js) and HRISIM_SERIES
// (view/series/<experiment>/<trial>.js, inserted as <script> on demand): browsers refuse
// fetch and XHR from file://, not scripts.
"use strict";

const View = {
  data: null,
  rows: [],          // every trial: {exp, fields: {column: text}}
  columns: [],       // "experiment" + the union of every trials.csv's columns, in file order
  numeric: {},       // column -> true when every non-empty value is a number
  filtered: [],
  sort: { column: null, dir: 1 },
  shown: 300,
  series: {},        // "key/stem" -> parsed time series
  waiting: {},       // "key/stem" -> [resolve, reject]
  panes: [],         // the replays on screen (A, then B)
  t: 0, tEnd: 0, playing: false, lastFrame: 0,
};
window.HRISIM_VIEW = View;  // for the browser test and the console

// ---------- CSV (RFC 4180, as hrisim writes it) ----------
function parseCsv(text) {
  const records = [];
  let field = "", record = [], i = 0, quoted = false;
  while (i < text.length) {
    const c = text[i];
    if (quoted) {
      if (c === '"') {
        if (text[i + 1] === '"') { field += '"'; i += 2; continue; }
        quoted = false; i++; continue;
      }
      field += c; i++; continue;
    }
    if (c === '"') { quoted = true; i++; continue; }
    if (c === ",") { record.push(field); field = ""; i++; continue; }
    if (c === "\n" || c === "\r") {
      if (c === "\r" && text[i + 1] === "\n") i++;
      record.push(field); records.push(record); record = []; field = ""; i++; continue;
    }
    field += c; i++;
  }
  if (field !== "" || record.length) { record.push(field); records.push(record); }
  return { header: records.length ? records[0] : [], rows: records.slice(1) };
}

function isNumber(s) { return s !== "" && s.trim() !== "" && !isNaN(Number(s)); }
function el(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "class") e.className = v;
    else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}
function fmtNum(v, text) {
  if (!isFinite(v)) return "";
  if (text !== undefined && Number.isInteger(v)) return text;  // counts and 64-bit seeds as written
  const a = Math.abs(v);
  return a !== 0 && (a >= 1e5 || a < 1e-3) ? v.toExponential(3) : String(Math.round(v * 1000) / 1000);
}

// ---------- data arrival ----------
function HRISIM_INDEX(data) {
  View.data = data;
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
}
function HRISIM_COMPARE(md) {
  View.compareMd = md;
  if (View.started) renderCompare();
}
function hrisimIndexMissing() {
  document.getElementById("warnings").textContent =
    "view/index.js is missing: run `hrisim view DIR` to (re)write this page's data.";
}
function HRISIM_SERIES(key, csv) {
  View.series[key] = parseSeries(csv);
  const w = View.waiting[key];
  if (w) { delete View.waiting[key]; w[0](View.series[key]); }
}
window.HRISIM_INDEX = HRISIM_INDEX;
window.HRISIM_SERIES = HRISIM_SERIES;
window.HRISIM_COMPARE = HRISIM_COMPARE;
window.hrisimIndexMissing = hrisimIndexMissing;

function loadSeries(exp, stem) {
  const key = exp.key + "/" + stem;
  if (View.series[key]) return Promise.resolve(View.series[key]);
  return new Promise((resolve, reject) => {
    View.waiting[key] = [resolve, reject];
    const s = document.createElement("script");
    s.src = "view/series/" + encodeURIComponent(exp.key) + "/" + encodeURIComponent(stem) + ".js";
    s.onerror = () => { delete View.waiting[key]; reject(new Error("cannot load " + s.src)); };
    document.head.appendChild(s);
  });
}

// A time series: t, and per agent (found by its ".x_m" column) x, y, yaw, speed, state, phase
// and its plans [(t, points)]; columns this page does not know are ignored.
function parseSeries(csv) {
  const { header, rows } = parseCsv(csv);
  const col = {};
  header.forEach((h, i) => { col[h] = i; });
  const n = rows.length;
  const num = (i) => { const a = new Float64Array(n); for (let r = 0; r < n; r++) a[r] = Number(rows[r][i]); return a; };
  const text = (i) => rows.map((r) => (i === undefined ? "" : r[i]));
  const agents = [];
  for (const h of header) {
    if (!h.endsWith(".x_m")) continue;
    const name = h.slice(0, -4);
    const a = { name, x: num(col[name + ".x_m"]), y: num(col[name + ".y_m"]),
      yaw: col[name + ".yaw_rad"] !== undefined ? num(col[name + ".yaw_rad"]) : new Float64Array(n),
      speed: col[name + ".speed_mps"] !== undefined ? num(col[name + ".speed_mps"]) : new Float64Array(n),
      state: text(col[name + ".state"]), phase: text(col[name + ".phase"]), plans: [] };
    const p = col[name + ".plan"];
    if (p !== undefined) {
      for (let r = 0; r < n; r++) {
        const v = rows[r][p];
        if (v === "") continue;
        const pts = [];
        if (v !== "-") { const xs = v.split(" ").map(Number); for (let k = 0; k + 1 < xs.length; k += 2) pts.push([xs[k], xs[k + 1]]); }
        a.plans.push({ row: r, points: pts });
      }
    }
    agents.push(a);
  }
  return { t: num(col["t_s"]), agents, n };
}

// ---------- start ----------
function start() {
  const d = View.data;
  document.getElementById("title").textContent = "hrisim results: " + d.title;
  document.title = "hrisim: " + d.title;
  if (d.warnings.length) document.getElementById("warnings").textContent = d.warnings.join("; ");
  const seen = new Set(["experiment"]);
  View.columns = ["experiment"];
  for (const exp of d.experiments) {
    exp.seriesSet = new Set(exp.series);
    const t = parseCsv(exp.trials_csv);
    exp.header = t.header;
    for (const h of t.header) if (!seen.has(h)) { seen.add(h); View.columns.push(h); }
    // A deadlock's or timeout's message says who did not finish, where and in which state
    // (docs/metrics.md#outcome-messages): beside the outcome, not after a hundred metric columns.
    const m = View.columns.indexOf("message"), o = View.columns.indexOf("outcome");
    if (m > o + 1 && o >= 0) View.columns.splice(o + 1, 0, ...View.columns.splice(m, 1));
    for (const r of t.rows) {
      const fields = { experiment: exp.key };
      t.header.forEach((h, i) => { fields[h] = r[i]; });
      View.rows.push({ exp, fields, stem: (fields.trial_id || "").split("/").join("_") });
    }
  }
  for (const c of View.columns) {
    let any = false, all = true;
    for (const r of View.rows) {
      const v = r.fields[c];
      if (v === undefined || v === "") continue;
      any = true;
      if (!isNumber(v)) { all = false; break; }
    }
    View.numeric[c] = any && all && c !== "trial_id" && c !== "experiment";
  }
  fillSelect("f-experiment", "experiment");
  fillSelect("f-variant", "variant");
  fillSelect("f-outcome", "outcome");
  for (const id of ["f-experiment", "f-variant", "f-outcome", "f-replay"])
    document.getElementById(id).addEventListener("change", () => { View.shown = 300; applyFilters(); });
  document.getElementById("f-text").addEventListener("input", () => { View.shown = 300; applyFilters(); });
  document.getElementById("more").addEventListener("click", () => { View.shown += 1000; renderTable(); });
  setupTabs();
  setupReplayControls();
  renderReport(d.report_md);
  View.started = true;
  renderCompare();
  renderSummaries();
  applyFilters();
}

function fillSelect(id, column) {
  const s = document.getElementById(id);
  const values = [...new Set(View.rows.map((r) => r.fields[column]).filter((v) => v !== undefined))].sort();
  s.append(el("option", { value: "" }, "all (" + values.length + ")"));
  for (const v of values) s.append(el("option", { value: v }, v));
  if (!values.length) s.parentElement.hidden = true;
}

function applyFilters() {
  const exp = document.getElementById("f-experiment").value;
  const variant = document.getElementById("f-variant").value;
  const outcome = document.getElementById("f-outcome").value;
  const text = document.getElementById("f-text").value.toLowerCase();
  const replayOnly = document.getElementById("f-replay").checked;
  View.filtered = View.rows.filter((r) =>
    (!exp || r.fields.experiment === exp) && (!variant || r.fields.variant === variant) &&
    (!outcome || r.fields.outcome === outcome) && (!replayOnly || r.exp.seriesSet.has(r.stem)) &&
    (!text || Object.values(r.fields).some((v) => v.toLowerCase().includes(text))));
  sortRows();
  renderTable();
  renderGroups();
}

function sortRows() {
  const c = View.sort.column;
  if (!c) return;
  const dir = View.sort.dir;
  const key = View.numeric[c] ? (r) => (r.fields[c] === "" || r.fields[c] === undefined ? NaN : Number(r.fields[c])) : (r) => r.fields[c] || "";
  View.filtered.sort((a, b) => {
    const x = key(a), y = key(b);
    if (View.numeric[c]) {
      if (isNaN(x)) return isNaN(y) ? 0 : 1;  // blanks last either way
      if (isNaN(y)) return -1;
      return (x - y) * dir;
    }
    return x < y ? -dir : x > y ? dir : 0;
  });
}

function renderTable() {
  const table = document.getElementById("trials");
  // Numbers right-aligned under right-aligned headers, text left under left ones (viewer.css).
  const head = el("tr", {}, el("th", { class: "text" }, "replay"));
  for (const c of View.columns) {
    const th = el("th", { title: "sort by " + c, "data-column": c, class: View.numeric[c] ? "num" : "text" }, c);
    if (View.sort.column === c) th.classList.add(View.sort.dir > 0 ? "sorted-asc" : "sorted-desc");
    th.addEventListener("click", () => {
      View.sort = { column: c, dir: View.sort.column === c ? -View.sort.dir : 1 };
      sortRows(); renderTable();
    });
    head.append(th);
  }
  table.tHead.replaceChildren(head);
  const body = document.createDocumentFragment();
  const a = View.panes[0], b = View.panes[1];
  for (const r of View.filtered.slice(0, View.shown)) {
    const tr = el("tr", { "data-trial": r.fields.experiment + "/" + r.fields.trial_id });
    if (a && a.row === r) tr.className = "sel-a";
    else if (b && b.row === r) tr.className = "sel-b";
    const actions = el("td", { class: "actions text" });
    if (r.exp.seriesSet.has(r.stem)) {
      actions.append(el("button", { class: "replay-a", title: "replay this trial", onclick: () => openReplay(r, 0) }, "▶"),
        el("button", { class: "replay-b", title: "replay beside A, in sync", onclick: () => openReplay(r, 1) }, "B"));
    }
    tr.append(actions);
    for (const c of View.columns) {
      const v = r.fields[c] === undefined ? "" : r.fields[c];
      const td = el("td", { class: View.numeric[c] ? "num" : "text" }, View.numeric[c] && v !== "" ? fmtNum(Number(v), v) : v);
      if (c === "outcome") td.classList.add("outcome-" + v);
      if (c === "message") td.classList.add("message");
      if (View.numeric[c]) td.title = v;
      tr.append(td);
    }
    body.append(tr);
  }
  table.tBodies[0].replaceChildren(body);
  document.getElementById("count").textContent = View.filtered.length + " of " + View.rows.length + " trials";
  document.getElementById("more").hidden = View.filtered.length <= View.shown;
}

// The filtered trials grouped by configuration (experiment, variant, sweep parameters: the
// columns between variant and seed).
function renderGroups() {
  const groups = new Map();
  for (const r of View.filtered) {
    const f = r.fields, params = [];
    const cols = r.exp.header;
    const v = cols.indexOf("variant"), s = cols.indexOf("seed");
    if (v >= 0 && s > v) for (const c of cols.slice(v + 1, s)) params.push(c + "=" + f[c]);
    const key = [f.experiment, f.variant || "", params.join(" ")].join("\u0001");
    if (!groups.has(key)) groups.set(key, { experiment: f.experiment, variant: f.variant || "", point: params.join(" "), rows: [] });
    groups.get(key).rows.push(r);
  }
  const outcomes = [...new Set(View.filtered.map((r) => r.fields.outcome).filter(Boolean))].sort();
  const metrics = View.columns.filter((c) => View.numeric[c] && c !== "seed");
  const table = document.getElementById("groups");
  table.tHead.replaceChildren(el("tr", {}, ...["experiment", "variant", "sweep point"].map((h) => el("th", { class: "text" }, h)),
    ...["trials", ...outcomes, ...metrics.map((m) => "mean " + m)].map((h) => el("th", { class: "num" }, h))));
  const body = document.createDocumentFragment();
  for (const g of groups.values()) {
    const tr = el("tr", {}, el("td", { class: "text" }, g.experiment), el("td", { class: "text" }, g.variant),
      el("td", { class: "text" }, g.point), el("td", { class: "num" }, g.rows.length));
    for (const o of outcomes) tr.append(el("td", { class: "num" }, g.rows.filter((r) => r.fields.outcome === o).length));
    for (const m of metrics) {
      let sum = 0, n = 0;
      for (const r of g.rows) { const v = r.fields[m]; if (v !== undefined && v !== "") { sum += Number(v); n++; } }
      tr.append(el("td", { class: "num" }, n ? fmtNum(sum / n) : ""));
    }
    body.append(tr);
  }
  table.tBodies[0].replaceChildren(body);
}

// summary.csv of every results directory, as hrisim wrote it.
function renderSummaries() {
  const box = document.getElementById("summaries");
  for (const exp of View.data.experiments) {
    if (!exp.summary_csv) continue;
    const t = parseCsv(exp.summary_csv);
    box.append(el("h3", {}, "summary.csv of " + exp.key));
    // A column is numeric when every non-empty value is a number: its header aligns with it.
    const numeric = t.header.map((_, i) => t.rows.some((r) => isNumber(r[i] || "")) && t.rows.every((r) => !r[i] || isNumber(r[i])));
    const table = el("table", {}, el("thead", {}, el("tr", {}, ...t.header.map((h, i) => el("th", { class: numeric[i] ? "num" : "text" }, h)))));
    const body = el("tbody");
    for (const r of t.rows) body.append(el("tr", {}, ...r.map((v, i) => el("td", { class: numeric[i] ? "num" : "text", title: v }, isNumber(v) ? fmtNum(Number(v)) : v))));
    table.append(body);
    box.append(el("div", { class: "table-wrap" }, table));
  }
}

function setupTabs() {
  for (const b of document.querySelectorAll("#tabs button")) {
    b.addEventListener("click", () => {
      for (const o of document.querySelectorAll("#tabs button")) o.classList.toggle("active", o === b);
      for (const s of document.querySelectorAll("main > section")) s.hidden = s.id !== "tab-" + b.dataset.tab;
    });
  }
}

// ---------- REPORT.md, rendered minimally: headings, paragraphs, lists, tables, images, links ----------
// A link or image target from REPORT.md, or null: only relative URLs and http(s) and file links
// (the report's figures, the thesis, docs/), never javascript:, data: or any other scheme that
// runs or smuggles content when clicked (issue 30). Browsers drop control characters, spaces
// and tabs before they read a scheme ("java\tscript:"), so the check does too.
function safeUrl(url) {
  const bare = url.replace(/[\u0000-\u0020\u007f]/g, "");
  const scheme = /^([a-zA-Z][a-zA-Z0-9+.-]*):/.exec(bare);
  if (!scheme) return bare.startsWith("//") ? null : url;  // "//host/x" is another host's
  return ["http", "https", "file"].includes(scheme[1].toLowerCase()) ? url : null;
}
function inline(text, parent) {
  const re = /!\[([^\]]*)\]\(([^)\s]+)\)|\[([^\]]+)\]\(([^)\s]+)\)|\*\*([^*]+)\*\*|`([^`]+)`|\*([^*\s][^*]*)\*/g;
  let last = 0, m;
  while ((m = re.exec(text))) {
    parent.append(text.slice(last, m.index));
    if (m[2] !== undefined) {
      const url = safeUrl(m[2]);
      parent.append(url === null ? m[0] : el("a", { href: url }, el("img", { src: url, alt: m[1], loading: "lazy" })));
    } else if (m[3] !== undefined) {
      const url = safeUrl(m[4]);
      parent.append(url === null ? m[0] : el("a", { href: url }, m[3]));  // refused: shown as text
    }
    else if (m[5] !== undefined) parent.append(el("strong", {}, m[5]));
    else if (m[6] !== undefined) parent.append(el("code", {}, m[6]));
    else parent.append(el("em", {}, m[7]));
    last = re.lastIndex;
  }
  parent.append(text.slice(last));
  return parent;
}
function renderReport(md) {
  if (!md) return;
  document.getElementById("report-tab").hidden = false;
  renderMarkdown(md, document.getElementById("report"));
}
// COMPARE.md (scripts/plots/compare_planners.py), from view/compare.js: `hrisim view` writes it
// from DIR/COMPARE.md (or as HRISIM_COMPARE(null) without one), compare_planners.py with it.
function renderCompare() {
  const md = View.compareMd, out = document.getElementById("compare");
  if (!md || out.childElementCount) return;
  document.getElementById("compare-tab").hidden = false;
  renderMarkdown(md, out);
}
function renderMarkdown(md, out) {
  const lines = md.split("\n");
  const cells = (l) => l.trim().replace(/^\|/, "").replace(/\|$/, "").split("|").map((c) => c.trim());
  for (let i = 0; i < lines.length;) {
    const l = lines[i];
    let h;
    if ((h = /^(#{1,6})\s+(.*)$/.exec(l))) { out.append(inline(h[2], el("h" + h[1].length))); i++; }
    else if (l.trim().startsWith("|") && i + 1 < lines.length && /^\s*\|?\s*:?-{3,}/.test(lines[i + 1])) {
      const table = el("table", {}, el("thead", {}, inline("", el("tr", {}, ...cells(l).map((c) => inline(c, el("th")))))));
      const body = el("tbody");
      i += 2;
      while (i < lines.length && lines[i].trim().startsWith("|")) { body.append(el("tr", {}, ...cells(lines[i]).map((c) => inline(c, el("td"))))); i++; }
      table.append(body);
      out.append(el("div", { class: "table-wrap" }, table));
    } else if (/^\s*[-*]\s+/.test(l)) {
      const ul = el("ul");
      while (i < lines.length && /^\s*[-*]\s+/.test(lines[i])) { ul.append(inline(lines[i].replace(/^\s*[-*]\s+/, ""), el("li"))); i++; }
      out.append(ul);
    } else if (l.startsWith("```")) {
      const code = [];
      for (i++; i < lines.length && !lines[i].startsWith("```"); i++) code.push(lines[i]);
      i++;
      out.append(el("pre", {}, code.join("\n")));
    } else if (l.trim() === "") i++;
    else {
      const para = [];
      while (i < lines.length && lines[i].trim() !== "" && !/^(#|\||```|\s*[-*]\s)/.test(lines[i])) para.push(lines[i++]);
      if (!para.length) para.push(lines[i++]);
      out.append(inline(para.join(" "), el("p")));
    }
  }
}

// ---------- replay ----------
// Agent colours: the rule of the C++ renderer (src/render/palette.h) and the matplotlib plots.
// Agents in scenario order; the k-th robot gets kRobotColors[k % 4], the k-th human
// kHumanColors[k % 10]. Keep the three in step.
const kRobotColors = ["#d62728", "#ff7f0e", "#8c564b", "#e377c2"];
const kHumanColors = ["#1f77b4", "#2ca02c", "#17becf", "#9467bd", "#bcbd22", "#7f7f7f", "#aec7e8", "#98df8a", "#9edae5", "#c5b0d5"];
// More people than this make a crowd: robots on top and labelled, one "nearest person" distance
// per robot, state chips as counts. The same bound as trials.csv's per-person columns
// (kPairColumnsMaxHumans, src/results/crowd_columns.h).
const kCrowdMinHumans = 5;

// Per agent of a series: its kind (the configuration's; without one, an agent that ever
// adopted a plan is a robot) and its colour.
function agentStyles(series, config) {
  let robots = 0, humans = 0;
  return series.agents.map((a) => {
    const info = config ? config.agents.find((c) => c.name === a.name) : null;
    const kind = info ? info.kind : a.plans.some((p) => p.points.length) ? "robot" : "human";
    const color = kind === "robot" ? kRobotColors[robots++ % kRobotColors.length] : kHumanColors[humans++ % kHumanColors.length];
    return { kind, color, info };
  });
}

async function openReplay(row, slot) {
  let series;
  try {
    series = await loadSeries(row.exp, row.stem);
  } catch (e) {
    document.getElementById("warnings").textContent = e.message;
    return;
  }
  if (slot === 1 && !View.panes[0]) slot = 0;
  const config = row.exp.configurations[(row.fields.trial_id || "").split("/").slice(0, 2).join("/")] || null;
  const world = config ? View.data.worlds[config.world] : null;
  const pane = View.panes[slot] || makePane(slot);
  const styles = agentStyles(series, config);
  const crowd = styles.filter((s) => s.kind === "human").length >= kCrowdMinHumans;
  Object.assign(pane, { row, series, config, world, styles, crowd, frame: computeFrame(series, world, config) });
  pane.quantities = plotQuantities(pane);
  pane.title.textContent = (slot ? "B: " : "A: ") + row.fields.experiment + " / " + row.fields.trial_id +
    " — " + (row.fields.outcome || "") + (row.fields.sim_time_s ? ", " + fmtNum(Number(row.fields.sim_time_s)) + " s" : "");
  pane.message.textContent = row.fields.message || "";
  pane.message.hidden = !row.fields.message;
  View.panes[slot] = pane;
  document.getElementById("replay").hidden = false;
  document.getElementById("close-b").hidden = !View.panes[1];
  View.tEnd = Math.max(...View.panes.filter(Boolean).map((p) => (p.series.n ? p.series.t[p.series.n - 1] : 0)));
  if (slot === 0 && !View.panes[1]) setTime(0);
  else setTime(Math.min(View.t, View.tEnd));
  renderTable();
  document.getElementById("replay").scrollIntoView({ block: "nearest" });
}

function makePane(slot) {
  const root = el("div", { class: "pane", id: "pane-" + "ab"[slot] });
  const title = el("h3");
  const message = el("p", { class: "message" });
  const map = el("canvas", { width: 640, height: 480, class: "map" });
  const states = el("div", { class: "states" });
  const plot = el("canvas", { width: 640, height: 250, class: "plot" });
  root.append(title, message, map, states, plot);
  const panes = document.getElementById("panes");
  if (slot === 0) panes.prepend(root); else panes.append(root);
  return { root, title, message, map, states, plot, slot };
}

// World → canvas: the static geometry's bounds and everything the agents and plans reach.
function computeFrame(series, world, config) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  const add = (x, y, r) => { if (isFinite(x) && isFinite(y)) { x0 = Math.min(x0, x - r); y0 = Math.min(y0, y - r); x1 = Math.max(x1, x + r); y1 = Math.max(y1, y + r); } };
  if (world && world.geoms.length) { add(world.bounds[0], world.bounds[1], 0); add(world.bounds[2], world.bounds[3], 0); }
  for (const a of series.agents) {
    for (let i = 0; i < series.n; i++) add(a.x[i], a.y[i], 0.5);
    for (const p of a.plans) for (const q of p.points) add(q[0], q[1], 0.2);
  }
  if (config) for (const a of config.agents) for (const g of a.goals) add(g[0], g[1], 0.3);
  if (!isFinite(x0)) { x0 = -1; y0 = -1; x1 = 1; y1 = 1; }
  return { x0, y0, x1, y1 };
}

// The map's margins hold its axes: tick labels in metres left and below.
const kMapMargin = { left: 34, right: 8, top: 8, bottom: 22 };

function transform(pane) {
  const c = pane.map, f = pane.frame, m = kMapMargin;
  const w = c.width - m.left - m.right, h = c.height - m.top - m.bottom;
  const s = Math.min(w / (f.x1 - f.x0), h / (f.y1 - f.y0));
  const ox = m.left + (w - s * (f.x1 - f.x0)) / 2, oy = m.bottom + (h - s * (f.y1 - f.y0)) / 2;
  return { s, px: (x) => ox + (x - f.x0) * s, py: (y) => c.height - (oy + (y - f.y0) * s),
    wx: (px) => f.x0 + (px - ox) / s, wy: (py) => f.y0 + (c.height - py - oy) / s };
}

// A "nice" step (1, 2 or 5 × 10^k) for about `count` ticks over `span`.
function niceStep(span, count) {
  if (!(span > 0)) return 1;
  const raw = span / Math.max(1, count), p = Math.pow(10, Math.floor(Math.log10(raw)));
  const f = raw / p;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}
function ticks(lo, hi, count) {
  const step = niceStep(hi - lo, count), out = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return out;
}
function tickText(v) { return String(Math.round(v * 1000) / 1000); }

// Axes in metres with ticks and a light grid, and a scale bar (bottom right).
function drawMapAxes(ctx, c, T) {
  const m = kMapMargin, left = m.left, right = c.width - m.right, top = m.top, bottom = c.height - m.bottom;
  const xs = ticks(T.wx(left), T.wx(right), 8), ys = ticks(T.wy(bottom), T.wy(top), 6);
  ctx.save();
  ctx.font = "10px system-ui, sans-serif"; ctx.fillStyle = "#555"; ctx.lineWidth = 1;
  ctx.strokeStyle = "#f0f0f0";
  ctx.beginPath();
  for (const x of xs) { ctx.moveTo(T.px(x) + 0.5, top); ctx.lineTo(T.px(x) + 0.5, bottom); }
  for (const y of ys) { ctx.moveTo(left, T.py(y) + 0.5); ctx.lineTo(right, T.py(y) + 0.5); }
  ctx.stroke();
  ctx.strokeStyle = "#888";
  ctx.strokeRect(left + 0.5, top + 0.5, right - left, bottom - top);
  ctx.beginPath();
  ctx.textAlign = "center"; ctx.textBaseline = "top";
  for (const x of xs) { ctx.moveTo(T.px(x) + 0.5, bottom); ctx.lineTo(T.px(x) + 0.5, bottom + 4); ctx.fillText(tickText(x), T.px(x), bottom + 6); }
  ctx.textAlign = "right"; ctx.textBaseline = "middle";
  for (const y of ys) { ctx.moveTo(left - 4, T.py(y) + 0.5); ctx.lineTo(left, T.py(y) + 0.5); ctx.fillText(tickText(y), left - 6, T.py(y)); }
  ctx.stroke();
  ctx.textAlign = "left"; ctx.textBaseline = "top"; ctx.fillText("[m]", 2, bottom + 6);  // the unit of both axes, in the corner
  ctx.restore();
  return { xs, ys };
}
function drawScaleBar(ctx, c, T) {
  const m = kMapMargin, metres = niceStep((c.width - m.left - m.right) / T.s, 5), len = metres * T.s;
  const x1 = c.width - m.right - 12, x0 = x1 - len, y = c.height - m.bottom - 12;
  ctx.save();
  ctx.fillStyle = "rgba(255,255,255,0.85)"; ctx.fillRect(x0 - 6, y - 18, len + 12, 24);
  ctx.strokeStyle = ctx.fillStyle = "#222"; ctx.lineWidth = 2;
  ctx.beginPath(); ctx.moveTo(x0, y - 4); ctx.lineTo(x0, y); ctx.lineTo(x1, y); ctx.lineTo(x1, y - 4); ctx.stroke();
  ctx.font = "11px system-ui, sans-serif"; ctx.textAlign = "center"; ctx.textBaseline = "bottom";
  ctx.fillText(tickText(metres) + " m", (x0 + x1) / 2, y - 4);
  ctx.restore();
  return { metres, px: len };
}

function sampleAt(series, t) {  // the last sample at or before t
  let lo = 0, hi = series.n - 1;
  if (hi < 0) return -1;
  while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (series.t[mid] <= t + 1e-9) lo = mid; else hi = mid - 1; }
  return lo;
}

function planAt(agent, row) {
  let plan = null;
  for (const p of agent.plans) { if (p.row <= row) plan = p; else break; }
  return plan;
}

function stateLabel(agent, row) {
  const state = agent.state[row] || "", phase = agent.phase[row] || "";
  if (phase === "brake") return { text: "braking", cls: "braking" };
  if (state === "waiting" || phase === "wait") return { text: "waiting", cls: "waiting" };
  if (state === "moving" || state === "safe") return { text: state === "safe" ? "moving (safe plan)" : "moving", cls: "moving" };
  return { text: state, cls: "" };
}

function drawMap(pane, t) {
  const ctx = pane.map.getContext("2d"), c = pane.map, T = transform(pane), series = pane.series;
  ctx.fillStyle = "#ffffff";
  ctx.fillRect(0, 0, c.width, c.height);
  const axes = drawMapAxes(ctx, c, T);
  ctx.save();
  ctx.beginPath();  // nothing drawn over the axes' labels
  ctx.rect(kMapMargin.left, kMapMargin.top, c.width - kMapMargin.left - kMapMargin.right, c.height - kMapMargin.top - kMapMargin.bottom);
  ctx.clip();
  if (pane.world) {
    for (const g of pane.world.geoms) {
      if (g.z_max_m < 0.01 || g.z_min_m > 2.0) continue;  // floor decals, lamps: not obstacles
      ctx.fillStyle = ctx.strokeStyle = g.visual_only ? "#e0e0e0" : "#90a4ae";
      ctx.lineWidth = Math.max(1, 2 * g.radius_m * T.s);
      ctx.lineJoin = ctx.lineCap = "round";
      ctx.beginPath();
      g.hull.forEach((p, i) => (i ? ctx.lineTo(T.px(p[0]), T.py(p[1])) : ctx.moveTo(T.px(p[0]), T.py(p[1]))));
      if (g.hull.length === 1) ctx.lineTo(T.px(g.hull[0][0]) + 0.01, T.py(g.hull[0][1]));
      ctx.closePath();
      if (g.hull.length > 2) ctx.fill();
      if (g.radius_m > 0 || g.hull.length <= 2) ctx.stroke();
    }
  }
  const row = sampleAt(series, t);
  let planPoints = 0;
  // People first, robots last: on top. In a crowd the people are quieter (thin, faint trails, no
  // names) and each robot has a halo and a boxed name.
  const order = series.agents.map((a, k) => k).sort((i, j) => (pane.styles[i].kind === "robot") - (pane.styles[j].kind === "robot"));
  const labels = [];
  for (const k of order) {
    const a = series.agents[k], { kind, color, info } = pane.styles[k];
    const robot = kind === "robot", quiet = pane.crowd && !robot;
    if (info && !quiet) for (const g of info.goals) {  // goals: crosses
      ctx.strokeStyle = color; ctx.lineWidth = 2;
      const x = T.px(g[0]), y = T.py(g[1]);
      ctx.beginPath(); ctx.moveTo(x - 5, y - 5); ctx.lineTo(x + 5, y + 5); ctx.moveTo(x + 5, y - 5); ctx.lineTo(x - 5, y + 5); ctx.stroke();
    }
    if (row < 0) continue;
    const plan = planAt(a, row);
    if (plan && plan.points.length > 1) {  // the plan held now: dashed
      ctx.strokeStyle = color; ctx.lineWidth = 2; ctx.setLineDash([6, 4]);
      ctx.beginPath();
      plan.points.forEach((p, i) => (i ? ctx.lineTo(T.px(p[0]), T.py(p[1])) : ctx.moveTo(T.px(p[0]), T.py(p[1]))));
      ctx.stroke(); ctx.setLineDash([]);
      planPoints += plan.points.length;
    }
    ctx.strokeStyle = color; ctx.lineWidth = quiet ? 1 : robot && pane.crowd ? 2.5 : 1.5; ctx.globalAlpha = quiet ? 0.25 : 0.6;  // the trajectory so far
    ctx.beginPath();
    for (let i = 0; i <= row; i++) (i ? ctx.lineTo(T.px(a.x[i]), T.py(a.y[i])) : ctx.moveTo(T.px(a.x[i]), T.py(a.y[i])));
    ctx.stroke(); ctx.globalAlpha = 1;
    const r = (info ? info.radius_m : 0.25) * T.s, x = T.px(a.x[row]), y = T.py(a.y[row]);
    if (robot && pane.crowd) {  // halo: the robot stands out from the crowd
      ctx.fillStyle = "rgba(255,255,255,0.9)"; ctx.beginPath(); ctx.arc(x, y, r + 5, 0, 2 * Math.PI); ctx.fill();
      ctx.strokeStyle = "#000"; ctx.lineWidth = 1.5; ctx.beginPath(); ctx.arc(x, y, r + 5, 0, 2 * Math.PI); ctx.stroke();
      ctx.strokeStyle = color;
    }
    ctx.fillStyle = color; ctx.globalAlpha = robot ? 0.55 : 0.35;
    ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI); ctx.fill(); ctx.globalAlpha = 1;
    ctx.lineWidth = robot ? 2.5 : quiet ? 1 : 2; ctx.stroke();
    ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(x + Math.cos(a.yaw[row]) * r * 1.4, y - Math.sin(a.yaw[row]) * r * 1.4); ctx.stroke();
    if (!quiet) labels.push({ text: a.name, x: x + r + 4, y: y - r - 3, boxed: robot && pane.crowd, color });
  }
  ctx.font = "12px system-ui, sans-serif";
  for (const l of labels) {  // names last: over every disc and trail
    if (l.boxed) {
      const w = ctx.measureText(l.text).width;
      ctx.fillStyle = "rgba(255,255,255,0.9)"; ctx.fillRect(l.x - 3, l.y - 12, w + 6, 16);
      ctx.strokeStyle = l.color; ctx.lineWidth = 1.5; ctx.strokeRect(l.x - 3, l.y - 12, w + 6, 16);
      ctx.font = "bold 12px system-ui, sans-serif";
    }
    ctx.fillStyle = "#222"; ctx.fillText(l.text, l.x, l.y);
    ctx.font = "12px system-ui, sans-serif";
  }
  ctx.restore();
  const bar = drawScaleBar(ctx, c, T);
  // Read by the browser test.
  Object.assign(pane.map.dataset, { planPoints, row, scaleBarM: bar.metres, scaleBarPx: bar.px.toFixed(2), metresPerPx: (1 / T.s).toFixed(6),
    xTicks: axes.xs.map(tickText).join(" "), yTicks: axes.ys.map(tickText).join(" "), labels: labels.map((l) => l.text).join(" ") });
  drawStates(pane, row);
}

// The execution state of each agent; in a crowd each robot's and the people's as counts per state.
function drawStates(pane, row) {
  const series = pane.series, chips = [];
  const chip = (a) => {
    const s = stateLabel(a, row);
    return el("span", { class: "state " + s.cls, title: "state " + a.state[row] + ", velocity phase " + (a.phase[row] || "none") }, a.name + ": " + s.text);
  };
  const counts = new Map();
  series.agents.forEach((a, k) => {
    if (!(a.state[row] || a.phase[row])) return;
    if (!pane.crowd || pane.styles[k].kind === "robot") { chips.push(chip(a)); return; }
    const s = stateLabel(a, row), c = counts.get(s.text) || { cls: s.cls, n: 0 };
    c.n++; counts.set(s.text, c);
  });
  if (counts.size) {
    const people = [...counts.values()].reduce((n, c) => n + c.n, 0);
    chips.push(el("span", { class: "people" }, "people (" + people + "):"));
    for (const [text, c] of [...counts.entries()].sort((x, y) => y[1].n - x[1].n))
      chips.push(el("span", { class: "state count " + c.cls, title: c.n + " of the people " + text }, text + " × " + c.n));
  }
  pane.states.replaceChildren(...chips);
}

// The plotted quantities of a pane: speed of every agent (in a crowd: each robot's and the
// people's mean), and the centre distance of each robot to each human and to the other robots
// (in a crowd: to the nearest person).
function plotQuantities(pane) {
  const s = pane.series, st = pane.styles, n = s.n;
  const robots = s.agents.map((a, k) => k).filter((k) => st[k].kind === "robot");
  const humans = s.agents.map((a, k) => k).filter((k) => st[k].kind !== "robot");
  const speed = [], dist = [];
  if (pane.crowd) {
    for (const k of robots) speed.push({ v: s.agents[k].speed, color: st[k].color, name: s.agents[k].name, width: 1.8 });
    const mean = new Float64Array(n);
    for (let i = 0; i < n; i++) { let sum = 0; for (const k of humans) sum += s.agents[k].speed[i]; mean[i] = sum / humans.length; }
    speed.push({ v: mean, color: "#607d8b", name: "people (mean)", width: 1.2 });
    for (const k of robots) {
      const a = s.agents[k], d = new Float64Array(n);
      for (let i = 0; i < n; i++) { let m = Infinity; for (const h of humans) m = Math.min(m, Math.hypot(a.x[i] - s.agents[h].x[i], a.y[i] - s.agents[h].y[i])); d[i] = m; }
      dist.push({ v: d, color: st[k].color, name: a.name + "–nearest person", width: 1.8 });
    }
  } else {
    s.agents.forEach((a, k) => speed.push({ v: a.speed, color: st[k].color, name: a.name, width: 1.2 }));
    for (const i of robots) s.agents.forEach((b, j) => {
      if (j === i || (st[j].kind === "robot" && j < i)) return;
      const a = s.agents[i], d = new Float64Array(n);
      for (let k = 0; k < n; k++) d[k] = Math.hypot(a.x[k] - b.x[k], a.y[k] - b.y[k]);
      dist.push({ v: d, color: st[j].color, name: a.name + "–" + b.name, width: 1.2 });
    });
  }
  const max = (lines) => { let m = 0; for (const l of lines) for (const v of l.v) if (isFinite(v)) m = Math.max(m, v); return m; };
  return [{ key: "speed", label: "speed [m/s]", lines: speed, max: max(speed) }, { key: "distance", label: "distance [m]", lines: dist, max: max(dist) }];
}

// Speeds and distances against time, with the time cursor. Side-by-side panes share each
// quantity's y range and the time axis, so equal heights mean equal values.
function drawPlot(pane, t) {
  const c = pane.plot, ctx = c.getContext("2d"), s = pane.series;
  ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, c.width, c.height);
  if (!s.n) return;
  const tMax = Math.max(View.tEnd, 1e-9), left = 44, right = c.width - 8, half = (c.height - 44) / 2;
  const px = (tt) => left + (tt / tMax) * (right - left);
  const times = ticks(0, tMax, 10), ranges = {};
  ctx.font = "10px system-ui, sans-serif";
  pane.quantities.forEach((q, qi) => {
    const top = 4 + qi * (half + 20);
    let vMax = 0;
    for (const p of View.panes) if (p && p.quantities) vMax = Math.max(vMax, p.quantities[qi].max);
    vMax = vMax > 0 ? vMax * 1.05 : 1;
    ranges[q.key] = vMax;
    const py = (v) => top + half - (v / vMax) * half;
    ctx.lineWidth = 1; ctx.strokeStyle = "#f0f0f0"; ctx.beginPath();
    const ys = ticks(0, vMax, 4);
    for (const v of ys) { ctx.moveTo(left, py(v) + 0.5); ctx.lineTo(right, py(v) + 0.5); }
    for (const tt of times) { ctx.moveTo(px(tt) + 0.5, top); ctx.lineTo(px(tt) + 0.5, top + half); }
    ctx.stroke();
    ctx.strokeStyle = "#888"; ctx.strokeRect(left + 0.5, top + 0.5, right - left, half);
    ctx.fillStyle = "#555"; ctx.beginPath();
    ctx.textAlign = "right"; ctx.textBaseline = "middle";
    for (const v of ys) { ctx.moveTo(left - 3, py(v) + 0.5); ctx.lineTo(left, py(v) + 0.5); ctx.fillText(tickText(v), left - 5, py(v)); }
    ctx.textAlign = "center"; ctx.textBaseline = "top";
    for (const tt of times) { ctx.moveTo(px(tt) + 0.5, top + half); ctx.lineTo(px(tt) + 0.5, top + half + 3); ctx.fillText(tickText(tt), px(tt), top + half + 4); }
    ctx.stroke();
    ctx.textAlign = "left"; ctx.textBaseline = "alphabetic";
    for (const l of q.lines) {
      ctx.strokeStyle = l.color; ctx.lineWidth = l.width; ctx.beginPath();
      for (let k = 0; k < s.n; k++) (k ? ctx.lineTo(px(s.t[k]), py(l.v[k])) : ctx.moveTo(px(s.t[k]), py(l.v[k])));
      ctx.stroke();
    }
    // The quantity's name, left, and the lines' names in their colours, right, over the lines.
    ctx.font = "11px system-ui, sans-serif";
    const names = q.lines.map((l) => l.name), widths = names.map((n) => ctx.measureText(n).width);
    const legendWidth = widths.reduce((a, b) => a + b + 10, 0);
    ctx.fillStyle = "rgba(255,255,255,0.85)";
    ctx.fillRect(left + 2, top + 2, ctx.measureText(q.label).width + 4, 14);
    if (names.length) ctx.fillRect(right - 2 - legendWidth, top + 2, legendWidth, 14);
    ctx.fillStyle = "#333"; ctx.fillText(q.label, left + 4, top + 13);
    let legend = right - 4;
    ctx.textAlign = "right";
    for (let i = q.lines.length - 1; i >= 0; i--) { ctx.fillStyle = q.lines[i].color; ctx.fillText(names[i], legend, top + 13); legend -= widths[i] + 10; }
    ctx.textAlign = "left"; ctx.font = "10px system-ui, sans-serif";
  });
  ctx.fillStyle = "#555"; ctx.textAlign = "left"; ctx.textBaseline = "bottom"; ctx.fillText("t [s]", 2, c.height - 2);  // the corner: no tick there
  ctx.textAlign = "left"; ctx.textBaseline = "alphabetic";
  ctx.strokeStyle = "#d32f2f"; ctx.lineWidth = 1.5; ctx.beginPath(); ctx.moveTo(px(t), 0); ctx.lineTo(px(t), c.height - 14); ctx.stroke();
  // Read by the browser test.
  Object.assign(c.dataset, { speedMax: ranges.speed.toFixed(4), distanceMax: ranges.distance.toFixed(4), timeTicks: times.map(tickText).join(" "),
    lines: pane.quantities.map((q) => q.lines.length).join(" ") });
}

function setTime(t) {
  View.t = Math.max(0, Math.min(t, View.tEnd));
  const slider = document.getElementById("slider");
  slider.value = View.tEnd > 0 ? Math.round((View.t / View.tEnd) * Number(slider.max)) : 0;
  document.getElementById("time").textContent = View.t.toFixed(1) + " / " + View.tEnd.toFixed(1) + " s";
  for (const p of View.panes) if (p) { drawMap(p, View.t); drawPlot(p, View.t); }
}

function setPlaying(on) {
  View.playing = on;
  document.getElementById("play").textContent = on ? "❚❚ Pause" : "▶ Play";
  if (on) {
    if (View.t >= View.tEnd) setTime(0);
    View.lastFrame = performance.now();
    requestAnimationFrame(tick);
  }
}

function tick(now) {
  if (!View.playing) return;
  const speed = Number(document.getElementById("speed").value);
  setTime(View.t + ((now - View.lastFrame) / 1000) * speed);
  View.lastFrame = now;
  if (View.t >= View.tEnd) { setPlaying(false); return; }
  requestAnimationFrame(tick);
}

function setupReplayControls() {
  document.getElementById("play").addEventListener("click", () => setPlaying(!View.playing));
  document.getElementById("slider").addEventListener("input", (e) => {
    setTime((Number(e.target.value) / Number(e.target.max)) * View.tEnd);
  });
  document.getElementById("close-replay").addEventListener("click", () => {
    setPlaying(false);
    for (const p of View.panes) if (p) p.root.remove();
    View.panes = [];
    document.getElementById("replay").hidden = true;
    renderTable();
  });
  document.getElementById("close-b").addEventListener("click", () => {
    if (View.panes[1]) View.panes[1].root.remove();
    View.panes.length = 1;
    document.getElementById("close-b").hidden = true;
    const a = View.panes[0];  // A alone: its own clock and y ranges again
    View.tEnd = a && a.series.n ? a.series.t[a.series.n - 1] : 0;
    setTime(Math.min(View.t, View.tEnd));
    renderTable();
  });
  document.addEventListener("keydown", (e) => {
    if (e.key === " " && !document.getElementById("replay").hidden && e.target.tagName !== "INPUT") { e.preventDefault(); setPlaying(!View.playing); }
  });
}
