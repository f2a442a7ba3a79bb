// The page in a real browser (Debian's chromium, headless, driven by
// playwright-core) against a replay of a synthetic recording: seek with the
// scrubber, take a screenshot, and check from its pixels that every drone is
// drawn in its recorded cell (blue, red while its link is down), that
// obstacles are where the recording has them, and that the coverage text
// equals the recording's metrics. Then measure frames drawn per second with
// 200 drones on 100 x 100 while the replay plays.
//   node browser_test.mjs MAKE_RECORDING SERVE WORK_DIR
// HEXSWARM_VIEW_FIGURE=FILE.png also saves the screenshot there (docs).
import assert from "node:assert/strict";
import { copyFileSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { join } from "node:path";
import { chromium } from "playwright-core";
import { PNG } from "pngjs";
import { main, makeRecording, sleep, startServer, waitFor } from "./support.mjs";

const [makeBin, serveBin, work] = process.argv.slice(2);
const DRONE_UP = [26, 102, 255];  // the scene's sphere colours (0.1, 0.4, 1.0)
const DRONE_DOWN = [255, 26, 26];  // (1.0, 0.1, 0.1)
const OBSTACLE = [91, 97, 109];   // draw_map.js

// A new, empty profile each run (removed after it).
const profile = mkdtempSync(join(work, "profile-"));

async function openBrowser() {
  return chromium.launchPersistentContext(profile, {
    executablePath: "/usr/bin/chromium",
    headless: true,
    viewport: { width: 1280, height: 800 },
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
}

async function openPage(context, port) {
  const page = context.pages()[0] ?? (await context.newPage());
  const problems = [];
  page.on("pageerror", (e) => problems.push(e.message));
  await page.goto(`http://127.0.0.1:${port}/`);
  await page.waitForSelector("body[data-ready='1']", { state: "attached", timeout: 20000 });
  return { page, problems };
}

// Moves the scrubber to `step` as a person would let go of it, and waits
// until the page has drawn that step's scene.
async function seek(page, expected, step) {
  await page.evaluate((s) => {
    const scrubber = document.getElementById("scrubber");
    scrubber.value = String(s);
    scrubber.dispatchEvent(new Event("change"));
  }, step);
  const time = expected.steps[step].log_time;
  await waitFor(`step ${step} drawn`, () =>
    page.evaluate(([s, t]) => {
      const d = document.body.dataset;
      return d.step === String(s) && d.sceneTime === t && d.idle === "1";
    }, [step, time]));
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

function pixelAt(png, x, y) {
  const i = (Math.round(y) * png.width + Math.round(x)) * 4;
  return [png.data[i], png.data[i + 1], png.data[i + 2]];
}

const near = (a, b) => a.every((v, i) => Math.abs(v - b[i]) <= 12);

function checkPixels(png, geometry, canvasBox, expected, step) {
  const { rows } = geometry;
  const centre = (x, y) => [canvasBox.x + geometry.left + (x + 0.5) * geometry.scale,
                            canvasBox.y + geometry.top + (rows - y - 0.5) * geometry.scale];
  const drones = expected.steps[step].drones;
  const occupied = new Set(drones.map(([x, y]) => `${x},${y}`));
  drones.forEach(([x, y, , , up], d) => {
    const got = pixelAt(png, ...centre(x, y));
    assert.ok(near(got, up ? DRONE_UP : DRONE_DOWN), `drone ${d} at (${x},${y}), step ${step}: ${got}`);
    // Where it was three steps before, no drone is drawn (unless another is there).
    const before = expected.steps[step - 3].drones[d];
    if (!occupied.has(`${before[0]},${before[1]}`)) {
      const old = pixelAt(png, ...centre(before[0], before[1]));
      assert.ok(!near(old, DRONE_UP) && !near(old, DRONE_DOWN), `drone ${d} also drawn at (${before})`);
    }
  });
  for (const [x, y] of expected.obstacles.filter((_, i) => i % 7 === 0)) {
    const got = pixelAt(png, ...centre(x, y));
    assert.ok(near(got, OBSTACLE), `obstacle (${x},${y}): ${got}`);
  }
}

async function screenshotCheck(context, expected, port) {
  const { page, problems } = await openPage(context, port);
  const run = expected.run;
  for (const step of [run.link_down + 4, run.link_up + 15]) {
    await seek(page, expected, step);
    const file = join(work, `view_step${step}.png`);
    await page.screenshot({ path: file });
    const png = PNG.sync.read(readFileSync(file));
    const geometry = await page.evaluate(() => window.hexswarmView.stats.geometry);
    const box = await page.locator("#map").boundingBox();
    assert.ok(geometry.left >= 0 && geometry.top >= 0 && geometry.scale > 0, JSON.stringify(geometry));
    assert.ok(geometry.cols * geometry.scale <= box.width + 1, "map wider than its canvas");
    assert.ok(geometry.rows * geometry.scale <= box.height + 1, "map taller than its canvas");
    checkPixels(png, geometry, box, expected, step);
    const metrics = expected.steps[step].metrics;
    assert.equal(await page.textContent("#coverage"), `${metrics.coverage_percent.toFixed(2)} %`);
    assert.equal(await page.textContent("#step"), String(step));
    assert.equal(await page.textContent("#links"), `${metrics.live_drones}/${run.drones}`);
    const events = await page.textContent("#events");
    assert.ok(events.includes(`drone ${run.link_drone}: link down`), events);
    console.log(`browser: step ${step}: ${run.drones} drones, obstacles and coverage ` +
                `${metrics.coverage_percent.toFixed(2)} % as recorded (${file})`);
    if (process.env.HEXSWARM_VIEW_FIGURE && step === run.link_down + 4) {
      copyFileSync(file, process.env.HEXSWARM_VIEW_FIGURE);
    }
  }
  assert.deepEqual(problems, []);
  await page.close();
}

// Frames drawn per second: new steps' scenes drawn, over `seconds` of
// playback; beside it the steps the server played in the same time.
async function measureFps(context, port, seconds) {
  const { page, problems } = await openPage(context, port);
  await page.evaluate(() => fetch("/api/control?play=1", { method: "POST", headers: { "X-Hexswarm-View": "1" } }));
  await sleep(1500);  // playing
  const read = () => page.evaluate(async () => {
    const s = window.hexswarmView.stats;
    const info = await fetch("/api/info").then((r) => r.json());
    return { steps: s.stepsDrawn, draws: s.framesDrawn, raf: s.animationFrames, fetches: s.fetches, t: performance.now(), ms: s.drawMs.slice(),
             decode: s.decodeMs, played: info.step, dropped: info.server.frames_dropped };
  });
  const a = await read();
  await sleep(seconds * 1000);
  const b = await read();
  const secondsTaken = (b.t - a.t) / 1000;
  const draws = b.draws - a.draws;
  const ms = b.ms.slice(-draws).sort((x, y) => x - y);
  assert.deepEqual(problems, []);
  await page.close();
  return { fps: (b.steps - a.steps) / secondsTaken, played: (b.played - a.played) / secondsTaken,
           drawsPerSecond: draws / secondsTaken, rafPerSecond: (b.raf - a.raf) / secondsTaken, median: ms[Math.floor(ms.length / 2)],
           p95: ms[Math.floor(ms.length * 0.95)], decodePerStep: (b.decode - a.decode) / Math.max(1, b.steps - a.steps),
           dropped: b.dropped, fetches: b.fetches - a.fetches };
}

async function run() {
  const small = makeRecording(makeBin, work, "browser_small");
  const big = makeRecording(makeBin, work, "browser_big",
                            ["--drones", "200", "--width", "100", "--height", "100", "--steps", "600", "--no-dds"]);
  const context = await openBrowser();
  try {
    const server = await startServer(serveBin, small.mcap, ["--paused"]);
    try {
      await screenshotCheck(context, small.expected, server.port);
    } finally {
      await server.stop();
    }
    for (const rate of [1, 3, 10]) {
      const bigServer = await startServer(serveBin, big.mcap, ["--paused", "--rate", String(rate)]);
      try {
        const r = await measureFps(context, bigServer.port, 5);
        console.log(`browser: 200 drones on 100x100, replay at ${10 * rate} steps/s ` +
                    `(${r.played.toFixed(1)} played/s): ${r.fps.toFixed(1)} frames (steps) drawn/s ` +
                    `(${r.drawsPerSecond.toFixed(1)} draws/s; the browser's animation frames: ` +
                    `${r.rafPerSecond.toFixed(1)}/s), draw median ${r.median.toFixed(1)} ms, ` +
                    `p95 ${r.p95.toFixed(1)} ms, decode ${r.decodePerStep.toFixed(1)} ms/step, ` +
                    `${r.dropped} frames dropped by the server, ${r.fetches} history fetches`);
      } finally {
        await bigServer.stop();
      }
    }
  } finally {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
  }
}

main("view browser test", run);
