// The page: fetches the source's state (/api/info, /api/frame), follows the
// world channels over the Foxglove WebSocket protocol, and draws whenever
// something new arrived, at most once per animation frame.
import { getFrame, getInfo } from "./api.js";
import { drawCurve } from "./draw_curve.js";
import { drawMap } from "./draw_map.js";
import { FoxgloveConnection } from "./foxglove_ws.js";
import { showConnection, showMode, updatePanels } from "./panels.js";
import { ReplayControls } from "./scrubber.js";
import { applyEvent, applyFrame, applyGrid, applyMetrics, applyScene, createState } from "./state.js";

const INFO_POLL_MS = 1000;
const state = createState();
const decoder = new TextDecoder();
// Read by the tests: frames drawn, time per draw, the map's geometry.
const stats = { framesDrawn: 0, drawMs: [], stamps: [], fps: 0, geometry: null, fetches: 0 };
let controls = null;
let fetching = null;   // the step of the /api/frame request in flight
let fetchAgain = null;

function refetch(step) {
  if (fetching !== null) {
    fetchAgain = step;
    return;
  }
  fetching = step;
  stats.fetches++;
  getFrame(step)
    .then((frame) => applyFrame(state, frame))
    .catch((e) => console.error("frame", e))
    .finally(() => {
      fetching = null;
      if (fetchAgain !== null) {
        const next = fetchAgain;
        fetchAgain = null;
        refetch(next);
      }
    });
}

function onMessage(topic, logTime, bytes) {
  const msg = JSON.parse(decoder.decode(bytes));
  if (topic === "/world/grid") applyGrid(state, msg);
  else if (topic === "/world/scene") applyScene(state, msg);
  else if (topic === "/world/events") applyEvent(state, msg);
  else if (topic === "/world/metrics") {
    if (applyMetrics(state, msg)) refetch(msg.step);
    controls?.setStep(msg.step);
  }
}

function draw() {
  const t0 = performance.now();
  stats.geometry = drawMap(document.getElementById("map"), state);
  const info = state.info;
  const last = info && info.mode === "replay" ? info.last_step : null;
  drawCurve(document.getElementById("curve"), state.curve, last, state.metrics?.step);
  updatePanels(state, stats.fps);
  const t1 = performance.now();
  stats.framesDrawn++;
  stats.drawMs.push(t1 - t0);
  if (stats.drawMs.length > 600) stats.drawMs.shift();
  stats.stamps.push(t1);
  const body = document.body.dataset;
  body.step = state.metrics ? String(state.metrics.step) : "";
  body.sceneTime = state.scene ? String(state.scene.time) : "";
  body.framesDrawn = String(stats.framesDrawn);
}

function animate() {
  const now = performance.now();
  while (stats.stamps.length && stats.stamps[0] < now - 1000) stats.stamps.shift();
  stats.fps = stats.stamps.length;
  if (state.dirty) {
    state.dirty = false;
    draw();
  }
  document.body.dataset.idle = fetching === null ? "1" : "0";
  requestAnimationFrame(animate);
}

function onInfo(info) {
  state.info = info;
  showMode(info);
  if (info.mode === "replay" && !controls) controls = new ReplayControls(info, onInfo);
}

async function start() {
  window.hexswarmView = { state, stats, controls: () => controls };
  window.addEventListener("resize", () => (state.dirty = true));
  requestAnimationFrame(animate);
  onInfo(await getInfo());
  applyFrame(state, await getFrame(null));
  const url = `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/`;
  new FoxgloveConnection(url, ["/world/grid", "/world/scene", "/world/metrics", "/world/events"], {
    onMessage,
    onState: (connected) => showConnection(connected),
    onStatus: (level, text) => console.warn("server:", text),
  });
  setInterval(() => getInfo().then((i) => (controls ? controls.show(i) : onInfo(i))).catch(() => {}),
              INFO_POLL_MS);
  setInterval(() => updatePanels(state, stats.fps), 500);
  document.body.dataset.ready = "1";
}

start().catch((e) => showConnection(false, `error: ${e.message}`));
