// The results browser in Debian's chromium, headless, from file:// with no extra file-access
// flag (tests/browser/test_results_browser.sh runs it on a small E1 sweep).
// Usage: node results_browser.test.js PAGE.html CROWD_PAGE.html|- [SCREENSHOT_DIR]
"use strict";
const path = require("path");
const puppeteer = require("puppeteer-core");

const page_file = path.resolve(process.argv[2]);
const crowd_file = process.argv[3] && process.argv[3] !== "-" ? path.resolve(process.argv[3]) : "";
const shots = process.argv[4] || "";
const failures = [];
function check(ok, what) {
  console.log((ok ? "ok   " : "FAIL ") + what);
  if (!ok) failures.push(what);
}

// A crowd (scenarios/crowd-crossing.yaml): the robot on top, highlighted and alone labelled,
// one "nearest person" distance per robot, the people's states as counts.
async function crowdView(browser, errors) {
  const page = await browser.newPage();
  page.on("console", (m) => { if (m.type() === "error") errors.push("crowd console: " + m.text()); });
  page.on("pageerror", (e) => errors.push("crowd page error: " + e.message));
  await page.goto("file://" + crowd_file, { waitUntil: "load" });
  await page.waitForSelector("#trials tbody tr button.replay-a", { timeout: 20000 });
  await page.click("#trials tbody tr button.replay-a");
  await page.waitForSelector("#pane-a canvas.map[data-row]", { timeout: 20000 });
  const v = await page.evaluate(() => {
    const V = window.HRISIM_VIEW;
    setTime(V.tEnd * 0.5);
    const p = V.panes[0], c = p.map, T = transform(p), row = Number(c.dataset.row);
    const robots = p.series.agents.filter((a, k) => p.styles[k].kind === "robot");
    const px = (a) => c.getContext("2d").getImageData(Math.round(T.px(a.x[row])), Math.round(T.py(a.y[row])), 1, 1).data;
    return { crowd: p.crowd, people: p.styles.filter((s) => s.kind === "human").length, robots: robots.map((a) => a.name),
      robotColors: robots.map((a, k) => p.styles[p.series.agents.indexOf(a)].color), centre: robots.map((a) => [...px(a)]),
      labels: c.dataset.labels, lines: p.plot.dataset.lines.split(" ").map(Number),
      legend: p.quantities[1].lines.map((l) => l.name),
      chips: [...p.states.querySelectorAll(".state")].map((s) => s.textContent) };
  });
  check(v.crowd && v.people >= 20, `crowd-crossing opens as a crowd (${v.people} people)`);
  check(v.labels === v.robots.join(" "), `only the robots are labelled ("${v.labels}")`);
  check(v.robotColors[0] === "#d62728", `the first robot has the palette's first robot colour (${v.robotColors[0]})`);
  // Drawn on top: the robot's centre shows its own colour (#d62728 at 55 % over white), not a person's.
  check(v.centre.every((p) => p[0] > 200 && p[1] < 170 && p[2] < 170), `each robot is drawn on top of the crowd (centre pixel ${v.centre.map((p) => p.slice(0, 3).join(",")).join("; ")})`);
  check(v.lines[1] === v.robots.length && v.legend.every((n) => n.endsWith("–nearest person")),
    `one "nearest person" distance line per robot (${v.legend.join(", ")})`);
  check(v.lines[0] === v.robots.length + 1, `speeds: each robot's and the people's mean (${v.lines[0]} lines)`);
  const robotChips = v.chips.filter((c) => v.robots.some((r) => c.startsWith(r + ": ")));
  const counts = v.chips.filter((c) => / × \d+$/.test(c));
  const total = counts.reduce((n, c) => n + Number(c.split(" × ")[1]), 0);
  check(robotChips.length === v.robots.length && counts.length >= 1 && counts.length <= 4 && total === v.people && v.chips.length === robotChips.length + counts.length,
    `state chips: the robots' and the people's as counts (${v.chips.join(" | ")})`);
  if (shots) await page.screenshot({ path: path.join(shots, "results-browser-crowd.png") });
  await page.close();
}

(async () => {
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    // --no-sandbox: CI runs as root, where chromium's sandbox cannot start. No flag widens
    // file:// access: the page must work as a user opening it would see it.
    args: ["--no-sandbox", "--disable-gpu", "--window-size=1400,1100"],
    defaultViewport: { width: 1400, height: 1100 },
  });
  try {
    const page = await browser.newPage();
    const errors = [];
    page.on("console", (m) => { if (m.type() === "error") errors.push("console: " + m.text()); });
    page.on("pageerror", (e) => errors.push("page error: " + e.message));
    page.on("requestfailed", (r) => errors.push("request failed: " + r.url() + " " + (r.failure() || {}).errorText));
    await page.goto("file://" + page_file, { waitUntil: "load" });
    await page.waitForSelector("#trials tbody tr", { timeout: 20000 });

    // The list: every trial, and filtering reduces it.
    const rows = async () => page.$$eval("#trials tbody tr", (r) => r.length);
    const all = await rows();
    check(all === 6, `the list shows the 6 trials of the sweep (got ${all})`);
    const columns = await page.$$eval("#trials thead th", (t) => t.map((x) => x.textContent));
    check(columns.includes("outcome") && columns.includes("robot.time_to_goal_s"), "the list has trials.csv's columns");
    check(columns.indexOf("message") === columns.indexOf("outcome") + 1, "the message stands beside the outcome");
    // Every column aligned with its header: numbers right under right-aligned headers, text left.
    const align = await page.evaluate(() => {
      const ths = [...document.querySelectorAll("#trials thead th")];
      const tds = [...document.querySelector("#trials tbody tr").children];
      return ths.map((th, i) => ({ name: th.textContent, th: getComputedStyle(th).textAlign, td: getComputedStyle(tds[i]).textAlign }));
    });
    const byName = Object.fromEntries(align.map((a) => [a.name.replace(/ [▲▼]$/, ""), a]));
    const mismatched = align.filter((a) => a.th !== a.td).map((a) => a.name);
    check(mismatched.length === 0, `every header is aligned as its column (${mismatched.length ? "not: " + mismatched.join(", ") : align.length + " columns"})`);
    check(byName["robot.time_to_goal_s"].td === "right" && byName["outcome"].td === "left" && byName["trial_id"].td === "left",
      `numbers right, text left (time_to_goal ${byName["robot.time_to_goal_s"].td}, outcome ${byName["outcome"].td}, trial_id ${byName["trial_id"].td})`);
    const groupAlign = await page.evaluate(() => {
      const ths = [...document.querySelectorAll("#groups thead th")], tds = [...document.querySelector("#groups tbody tr").children];
      return ths.filter((th, i) => getComputedStyle(th).textAlign !== getComputedStyle(tds[i]).textAlign).map((th) => th.textContent);
    });
    check(groupAlign.length === 0, `the per-configuration table's headers align with their columns${groupAlign.length ? " (not: " + groupAlign.join(", ") + ")" : ""}`);
    const stuck = await page.$eval('#trials tbody tr[data-trial="run/stuck/0/0"] td.message', (td) => td.textContent);
    check(/^timeout at t=4\.0 s: robot at \(-?[0-9.]+, -?[0-9.]+\) [a-z]/.test(stuck),
      `a timeout's message names who did not finish, where and in which state ("${stuck}")`);
    await page.select("#f-variant", "static");
    const filtered = await rows();
    check(filtered > 0 && filtered < all, `filtering by variant reduces the list (${all} -> ${filtered})`);
    const variants = await page.$$eval("#trials tbody tr", (r) => r.map((x) => x.dataset.trial));
    check(variants.every((v) => v.includes("/static/")), "the filtered list holds only that variant");
    await page.select("#f-variant", "");
    // Sorting by a metric column: the values come out ordered.
    await page.evaluate(() => document.querySelector('#trials th[data-column="robot.time_to_goal_s"]').click());
    // (the timed-out trials have no time to goal: blanks come last)
    const sorted = await page.evaluate(() => window.HRISIM_VIEW.filtered.map((r) => r.fields["robot.time_to_goal_s"]));
    const numbers = sorted.filter((v) => v !== "").map(Number);
    check(numbers.length === 4 && sorted.slice(4).every((v) => v === "") && numbers.every((v, i) => i === 0 || numbers[i - 1] <= v),
      `sorting by a metric orders the rows, blanks last (${sorted.join(", ")})`);

    // Replay the first trial: start and end differ where the agents moved, the plan is drawn.
    // A: Static's first repetition; B (below): ContextCost's, the thesis' comparison.
    await page.click('#trials tbody tr[data-trial="run/static/0/0"] button.replay-a');
    await page.waitForSelector("#pane-a canvas.map[data-row]", { timeout: 20000 });
    const at = await page.evaluate(() => {
      const V = window.HRISIM_VIEW, pane = V.panes[0], c = pane.map;
      window.__start = c.getContext("2d").getImageData(0, 0, c.width, c.height).data.slice();
      const T = transformForTest(pane);
      return { tEnd: V.tEnd, row: Number(c.dataset.row), plan0: Number(c.dataset.planPoints),
        agents: pane.series.agents.map((a) => ({ name: a.name, x0: T.px(a.x[0]), y0: T.py(a.y[0]),
          x1: T.px(a.x[pane.series.n - 1]), y1: T.py(a.y[pane.series.n - 1]) })) };
      function transformForTest(p) { return transform(p); }
    });
    check(at.row === 0 && at.tEnd > 5, `the replay opens at the start (row ${at.row}, ${at.tEnd.toFixed(1)} s long)`);
    // The map's metre scale: a bar of a round length, drawn as long as that many metres are on
    // the map, dark where it is drawn; axes with ticks in metres; time ticks under the plots.
    const scale = await page.evaluate(() => {
      const V = window.HRISIM_VIEW, pane = V.panes[0], c = pane.map, d = c.dataset, T = transform(pane);
      const ctx = c.getContext("2d");
      const x1 = c.width - kMapMargin.right - 12, y = c.height - kMapMargin.bottom - 12, len = Number(d.scaleBarPx);
      const dark = (x, yy) => { const p = ctx.getImageData(Math.round(x), Math.round(yy), 1, 1).data; return p[0] + p[1] + p[2] < 200; };
      return { m: Number(d.scaleBarM), px: len, s: T.s, xTicks: d.xTicks.split(" ").map(Number), yTicks: d.yTicks.split(" ").map(Number),
        barDrawn: dark(x1 - len / 2, y) && dark(x1 - len * 0.1, y) && dark(x1 - len * 0.9, y),
        timeTicks: pane.plot.dataset.timeTicks.split(" ").map(Number) };
    });
    const round = (v) => [1, 2, 5].some((f) => Math.abs(Math.log10(v / f) - Math.round(Math.log10(v / f))) < 1e-9);
    check(round(scale.m) && Math.abs(scale.px - scale.m * scale.s) < 0.01 && scale.px > 30 && scale.barDrawn,
      `the map has a scale bar: ${scale.m} m drawn ${scale.px.toFixed(1)} px long at ${scale.s.toFixed(1)} px/m`);
    const even = (v) => v.length >= 3 && v.every((x, i) => i < 2 || Math.abs((x - v[i - 1]) - (v[1] - v[0])) < 1e-9);
    check(even(scale.xTicks) && even(scale.yTicks), `the map's axes have ticks in metres (x ${scale.xTicks.join(" ")}; y ${scale.yTicks.join(" ")})`);
    check(even(scale.timeTicks) && scale.timeTicks[0] === 0 && scale.timeTicks[scale.timeTicks.length - 1] <= at.tEnd + 1e-9,
      `the plots have time ticks (${scale.timeTicks.join(" ")} s)`);
    if (shots) {
      await page.evaluate(() => window.HRISIM_VIEW && setTime(window.HRISIM_VIEW.tEnd * 0.45));
      await page.screenshot({ path: path.join(shots, "results-browser-replay.png") });
      await page.evaluate(() => setTime(0));
    }
    await page.select("#speed", "16");
    await page.click("#play");
    await page.waitForFunction(() => window.HRISIM_VIEW.playing, { timeout: 5000 });
    await page.waitForFunction(() => !window.HRISIM_VIEW.playing, { timeout: 60000, polling: 100 });
    const end = await page.evaluate((agents) => {
      const V = window.HRISIM_VIEW, c = V.panes[0].map;
      const now = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      // Pixels that changed in a 16 px box around a point, as a fraction of the box.
      const changed = (x, y) => {
        let n = 0, d = 0;
        for (let j = Math.round(y) - 8; j < Math.round(y) + 8; j++)
          for (let i = Math.round(x) - 8; i < Math.round(x) + 8; i++) {
            if (i < 0 || j < 0 || i >= c.width || j >= c.height) continue;
            const k = 4 * (j * c.width + i);
            n++;
            if (Math.abs(now[k] - window.__start[k]) + Math.abs(now[k + 1] - window.__start[k + 1]) + Math.abs(now[k + 2] - window.__start[k + 2]) > 30) d++;
          }
        return n ? d / n : 0;
      };
      return { t: V.t, tEnd: V.tEnd, slider: Number(document.getElementById("slider").value),
        moved: agents.filter((a) => Math.hypot(a.x1 - a.x0, a.y1 - a.y0) > 20).map((a) => ({ name: a.name, start: changed(a.x0, a.y0), end: changed(a.x1, a.y1) })),
        planPoints: Number(c.dataset.planPoints) };
    }, at.agents);
    check(Math.abs(end.t - end.tEnd) < 1e-6 && end.slider === 1000, `playing runs to the end (t ${end.t.toFixed(1)} of ${end.tEnd.toFixed(1)} s, slider ${end.slider})`);
    check(end.moved.length >= 2, `at least two agents moved (${end.moved.map((m) => m.name).join(", ")})`);
    for (const m of end.moved)
      check(m.start > 0.2 && m.end > 0.2, `${m.name}: the picture changed at its start (${(100 * m.start).toFixed(0)} %) and its end (${(100 * m.end).toFixed(0)} %)`);
    const mid = await page.evaluate(() => { setTime(window.HRISIM_VIEW.tEnd * 0.3); return Number(window.HRISIM_VIEW.panes[0].map.dataset.planPoints); });
    check(mid >= 2, `the robot's plan is drawn mid-trial (${mid} waypoints)`);
    const states = await page.$eval("#pane-a .states", (s) => s.textContent);
    check(/robot: (moving|waiting|braking)/.test(states), `the robot's execution state is shown ("${states}")`);

    // Side by side: a second trial in sync with the first.
    await page.click('#trials tbody tr[data-trial="run/context/0/0"] button.replay-b');
    await page.waitForSelector("#pane-b canvas.map[data-row]", { timeout: 20000 });
    const sync = await page.evaluate(() => {
      const slider = document.getElementById("slider");
      slider.value = 500;
      slider.dispatchEvent(new Event("input"));
      const V = window.HRISIM_VIEW;
      return V.panes.map((p) => p.series.t[Number(p.map.dataset.row)]).concat([V.t]);
    });
    check(Math.abs(sync[0] - sync[2]) <= 0.1 + 1e-9 && Math.abs(sync[1] - sync[2]) <= 0.1 + 1e-9,
      `A and B show the same moment (${sync.map((v) => v.toFixed(2)).join(", ")})`);
    const ranges = await page.evaluate(() => window.HRISIM_VIEW.panes.map((p) => ({ speed: Number(p.plot.dataset.speedMax),
      distance: Number(p.plot.dataset.distanceMax), own: p.quantities.map((q) => q.max) })));
    check(ranges[0].speed === ranges[1].speed && ranges[0].distance === ranges[1].distance &&
      ranges[0].speed >= Math.max(ranges[0].own[0], ranges[1].own[0]) && ranges[0].distance >= Math.max(ranges[0].own[1], ranges[1].own[1]),
      `A and B share one y range per quantity (speed ${ranges.map((r) => r.speed).join(" / ")} m/s, distance ${ranges.map((r) => r.distance).join(" / ")} m)`);
    if (shots) await page.screenshot({ path: path.join(shots, "results-browser-side-by-side.png") });
    await page.click('#trials tbody tr[data-trial="run/stuck/0/0"] button.replay-a');
    await page.waitForFunction(() => window.HRISIM_VIEW.panes[0].row.fields.variant === "stuck", { timeout: 20000 });
    const shown = await page.$eval("#pane-a p.message", (p) => (p.hidden ? "" : p.textContent));
    check(shown === stuck, `the replay of a timed-out trial shows its message ("${shown}")`);


    // COMPARE.md (the shell script ran compare_planners.py where numpy and matplotlib are).
    const compare = await page.evaluate(() => ({ tab: !document.getElementById("compare-tab").hidden, md: window.HRISIM_VIEW.compareMd }));
    if (compare.md) {
      await page.click("#compare-tab");
      // (the page's images load lazily, as they scroll into view: each is loaded here on its own)
      const shown = await page.evaluate(async () => ({ tables: document.querySelectorAll("#compare table").length,
        text: document.getElementById("compare").textContent,
        images: await Promise.all([...document.querySelectorAll("#compare img")].map((i) => new Promise((done) => {
          const probe = new Image();
          probe.onload = () => done({ src: i.getAttribute("src"), w: probe.naturalWidth });
          probe.onerror = () => done({ src: i.getAttribute("src"), w: 0 });
          probe.src = i.src;
        }))) }));
      check(compare.tab && shown.tables >= 3 && /SPL/.test(shown.text) && /bootstrap 95 % interval/.test(shown.text),
        `the Compare tab shows COMPARE.md (${shown.tables} tables)`);
      check(!/!\[/.test(shown.text), "every figure of COMPARE.md is an image, none left as Markdown text");
      check(shown.images.length >= 20 && shown.images.every((i) => i.w > 0),
        `its box plots load (${shown.images.length}, ${shown.images.filter((i) => i.w > 0).length} with pixels)`);
      if (shots) await page.screenshot({ path: path.join(shots, "results-browser-compare.png") });
    } else console.log("skip the Compare tab: no COMPARE.md (compare_planners.py needs numpy and matplotlib)");

    if (crowd_file) await crowdView(browser, errors);
    check(errors.length === 0, "no console errors" + (errors.length ? ": " + errors.join("; ") : ""));
  } finally {
    await browser.close();
  }
  if (failures.length) {
    console.error(`${failures.length} check(s) failed`);
    process.exit(1);
  }
})().catch((e) => {
  console.error(e);
  process.exit(1);
});
