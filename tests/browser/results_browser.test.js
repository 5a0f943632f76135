// The results browser in Debian's chromium, headless, from file:// with no extra file-access
// flag (tests/browser/test_results_browser.sh runs it on a small E1 sweep).
// Usage: node results_browser.test.js PAGE.html [SCREENSHOT_DIR]
"use strict";
const path = require("path");
const puppeteer = require("puppeteer-core");

const page_file = path.resolve(process.argv[2]);
const shots = process.argv[3] || "";
const failures = [];
function check(ok, what) {
  console.log((ok ? "ok   " : "FAIL ") + what);
  if (!ok) failures.push(what);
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
    if (shots) await page.screenshot({ path: path.join(shots, "results-browser-side-by-side.png") });
    await page.click('#trials tbody tr[data-trial="run/stuck/0/0"] button.replay-a');
    await page.waitForFunction(() => window.HRISIM_VIEW.panes[0].row.fields.variant === "stuck", { timeout: 20000 });
    const shown = await page.$eval("#pane-a p.message", (p) => (p.hidden ? "" : p.textContent));
    check(shown === stuck, `the replay of a timed-out trial shows its message ("${shown}")`);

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
