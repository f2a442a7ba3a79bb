// The view's JSON API on the page's own server (see view_api.h).
async function json(response) {
  const body = await response.json();
  if (!response.ok) throw new Error(body.error || response.statusText);
  return body;
}

export function getInfo() {
  return fetch("/api/info", { cache: "no-store" }).then(json);
}

// Grid, scene, metrics, coverage curve and events at `step` (now when null).
export function getFrame(step) {
  const query = step === null || step === undefined ? "" : `?step=${step}`;
  return fetch(`/api/frame${query}`, { cache: "no-store" }).then(json);
}

// Seek, play/pause, rate of a replay: { step, play, rate }, each optional.
export function control(params) {
  const query = new URLSearchParams();
  if (params.step !== undefined) query.set("step", String(params.step));
  if (params.play !== undefined) query.set("play", params.play ? "1" : "0");
  if (params.rate !== undefined) query.set("rate", String(params.rate));
  return fetch(`/api/control?${query}`, {
    method: "POST",
    headers: { "X-Hexswarm-View": "1" },
  }).then(json);
}
