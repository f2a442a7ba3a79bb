// The text around the map: step, coverage, links, frames/s, the per-drone
// link chips and the events list. Lists are rebuilt only when they change.
const $ = (id) => document.getElementById(id);

let lastChips = "";
let lastEvents = "";

function escapeHtml(text) {
  return String(text).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

export function formatCoverage(percent) {
  return `${percent.toFixed(2)} %`;
}

function updateChips(scene) {
  const drones = scene ? scene.drones : [];
  const key = drones.map((d) => (d.linkUp ? d.id : `!${d.id}`)).join(",");
  if (key === lastChips) return;
  lastChips = key;
  $("drones").innerHTML = drones
    .map((d) => `<span class="chip${d.linkUp ? "" : " down"}" title="drone ${escapeHtml(d.id)}: ` +
                `link ${d.linkUp ? "up" : "down"}">${escapeHtml(d.id)}</span>`)
    .join("");
  const down = drones.filter((d) => !d.linkUp).map((d) => d.id);
  $("links-down").textContent = down.length ? `down: ${down.join(", ")}` : "all up";
  $("links").textContent = `${drones.length - down.length}/${drones.length}`;
}

function updateEvents(events, count) {
  const key = `${count}:${events.length}:${events.length ? events[events.length - 1].message : ""}`;
  if (key === lastEvents) return;
  lastEvents = key;
  $("events").innerHTML = events
    .slice()
    .reverse()
    .map((e) => `<li class="lvl-${e.level}"><span class="when">${e.step === null ? "–" : `step ${e.step}`}` +
                `</span>${escapeHtml(e.name)}: ${escapeHtml(e.message)}</li>`)
    .join("");
  $("event-count").textContent = count > events.length ? `(last ${events.length} of ${count})` : `(${count})`;
}

export function updatePanels(state, fps) {
  const m = state.metrics;
  $("step").textContent = m ? String(m.step) : "–";
  $("coverage").textContent = m ? formatCoverage(m.coverage_percent) : "–";
  $("fps").textContent = fps.toFixed(1);
  updateChips(state.scene);
  updateEvents(state.events, state.eventCount);
}

export function showMode(info) {
  const badge = $("mode");
  badge.textContent = info.mode === "replay" ? "replay" : "live";
  badge.className = `badge ${info.mode}`;
}

export function showConnection(connected, text) {
  $("connection").textContent = text ?? (connected ? "connected" : "not connected");
}
