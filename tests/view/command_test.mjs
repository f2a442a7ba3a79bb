// `ground_world view FILE.mcap` and `ground_world run --view`, driven as a
// user would, with Foxglove's own client: a recording made by `run --record`
// is served with every channel `replay` lists, every message decodes with
// its advertised schema (JSON schema checked; CDR through the IDL), the
// scene's drones stand on the recorded positions; a live run's last metrics
// are the run's own, and Ctrl-C ends it with exit 0.
//   node command_test.mjs GROUND_WORLD WORK_DIR
import assert from "node:assert/strict";
import { spawn, execFileSync } from "node:child_process";
import { join } from "node:path";
import wsProtocol from "@foxglove/ws-protocol";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import WebSocket from "ws";
import { api, conform, main, waitFor } from "./support.mjs";

const { FoxgloveClient } = wsProtocol;
const [bin, work] = process.argv.slice(2);
const scenario = ["--width", "16", "--height", "16", "--drones", "5", "--seed", "3"];

function decoderFor(channel) {
  if (channel.encoding === "json") {
    const schema = JSON.parse(channel.schema);
    return (bytes) => {
      const value = JSON.parse(new TextDecoder().decode(bytes));
      conform(value, schema, channel.topic);
      return value;
    };
  }
  assert.equal(channel.schemaEncoding, "omgidl", channel.topic);
  const reader = new MessageReader(channel.schemaName, parseIDL(channel.schema));
  return (bytes) => reader.readMessage(bytes);
}

// Starts `ground_world ARGS`; resolves with its port once it prints the page's address.
function start(args) {
  const proc = spawn(bin, args, { stdio: ["ignore", "pipe", "pipe"] });
  process.on("exit", () => proc.kill("SIGKILL"));
  let out = "";
  let started = false;
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no address: ${out}`)), 30000);
    proc.on("exit", (code) => reject(new Error(`exited with ${code}: ${out}`)));
    const take = (chunk) => {
      out += chunk;
      const m = out.match(/page at http:\/\/127\.0\.0\.1:(\d+)\//);
      if (!m || started) return;
      started = true;
      clearTimeout(timer);
      proc.removeAllListeners("exit");
      resolve({
        port: Number(m[1]),
        output: () => out,
        stop: () => new Promise((done) => {
          proc.on("exit", (code, signal) => done({ code, signal, out }));
          proc.kill("SIGINT");
        }),
      });
    };
    proc.stdout.on("data", take);
    proc.stderr.on("data", take);
  });
}

// Subscribes to every channel; collects decoded messages by topic.
function subscribeAll(port) {
  const client = new FoxgloveClient({
    ws: new WebSocket(`ws://127.0.0.1:${port}/`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]),
  });
  const state = { channels: [], byTopic: new Map(), errors: [], client };
  const decoders = new Map();
  client.on("error", (e) => state.errors.push(e));
  client.on("advertise", (list) => {
    for (const channel of list) {
      state.channels.push(channel);
      decoders.set(client.subscribe(channel.id), { channel, decode: decoderFor(channel) });
    }
  });
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const { channel, decode } = decoders.get(subscriptionId);
    try {
      const value = decode(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
      if (!state.byTopic.has(channel.topic)) state.byTopic.set(channel.topic, []);
      state.byTopic.get(channel.topic).push({ t: timestamp, value });
    } catch (e) {
      state.errors.push(new Error(`${channel.topic}: ${e.message}`));
    }
  });
  return state;
}

async function replay() {
  const file = join(work, "run.mcap");
  execFileSync(bin, ["run", ...scenario, "--record", file], { stdio: "inherit" });
  const summary = execFileSync(bin, ["replay", file], { encoding: "utf8" });
  const listed = new Map([...summary.matchAll(/^  (\S+)\s+(\d+) messages/gm)].map((m) => [m[1], Number(m[2])]));
  assert.ok(listed.size >= 8, summary);
  const server = await start(["view", file, "--port", "0", "--paused", "--rate", "50"]);
  try {
    const s = subscribeAll(server.port);
    await waitFor("every channel", () => s.channels.length === listed.size);
    assert.deepEqual(new Set(s.channels.map((c) => c.topic)), new Set(listed.keys()));
    const info = await api(server.port, "/api/info");
    assert.equal(info.mode, "replay");
    assert.equal(info.metadata.hexswarm.seed, "3");
    await api(server.port, "/api/control?play=1", "POST");
    const total = [...listed.values()].reduce((a, b) => a + b, 0);
    // Latched state is sent again on subscribe: count at least what the file holds.
    await waitFor("every message", () => {
      let n = 0;
      for (const [topic, count] of listed) n += Math.min(count, s.byTopic.get(topic)?.length ?? 0);
      return n === total;
    }, 60000);
    assert.deepEqual(s.errors, []);
    const positions = new Map(s.byTopic.get("/world/positions").map((m) => [m.t, m.value]));
    let checked = 0;
    for (const { t, value } of s.byTopic.get("/world/scene")) {
      const p = positions.get(t);
      if (!p) continue;
      const drones = value.entities.find((e) => e.id === "drones");
      drones.spheres.forEach((sphere, d) => {
        assert.deepEqual([sphere.pose.position.x, sphere.pose.position.y],
                         [(p.cells[d] % 16) + 0.5, Math.floor(p.cells[d] / 16) + 0.5], `drone ${d} at step ${p.step}`);
      });
      ++checked;
    }
    assert.ok(checked >= listed.get("/world/positions"), `${checked} scenes checked`);
    s.client.close();
  } finally {
    const end = await server.stop();
    assert.equal(end.code, 0, end.out);
  }
}

async function live() {
  const plain = execFileSync(bin, ["run", ...scenario, "--json"], { encoding: "utf8" });
  const steps = JSON.parse(plain).steps;
  const server = await start(["run", ...scenario, "--view", "--port", "0", "--view-rate", "40"]);
  const s = subscribeAll(server.port);
  await waitFor("the run's end", () => server.output().includes("the run is over"), 60000);
  await waitFor("the last metrics", () =>
    (s.byTopic.get("/world/metrics") ?? []).some((m) => m.value.step === steps), 10000);
  const info = await api(server.port, "/api/info");
  assert.equal(info.mode, "live");
  assert.deepEqual(s.errors, []);
  const last = s.byTopic.get("/world/metrics").at(-1).value;
  assert.equal(last.step, steps);
  assert.equal(last.coverage_percent, JSON.parse(plain).finished ? 100 : last.coverage_percent);
  s.client.close();
  const end = await server.stop();
  assert.equal(end.code, 0, end.out);
  assert.ok(end.out.includes(`"steps": ${steps}`) || end.out.includes(`in ${steps} steps`), end.out);
}

main("view_command_test", async () => {
  // An await that can never settle would end node with exit 0: a bound.
  const bound = setTimeout(() => {
    console.log("view_command_test: FAILED (timed out)");
    process.exit(1);
  }, 240000);
  await replay();
  await live();
  clearTimeout(bound);
});
