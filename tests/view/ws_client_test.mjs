// Foxglove's own WebSocket client (@foxglove/ws-protocol) against a replay
// of a synthetic recording: serverInfo, every channel advertised as the
// file has it, a subscription to each, and every message decoded with its
// advertised schema (JSON: the schema checked; CDR: the IDL, with
// Foxglove's omgidl parser and CDR reader) and compared with what the
// generator wrote.
//   node ws_client_test.mjs MAKE_RECORDING SERVE WORK_DIR
import assert from "node:assert/strict";
import wsProtocol from "@foxglove/ws-protocol";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;
import { api, conform, main, makeRecording, startServer, waitFor } from "./support.mjs";

const [makeBin, serveBin, work] = process.argv.slice(2);

function decoderFor(channel) {
  if (channel.encoding === "json") {
    assert.equal(channel.schemaEncoding, "jsonschema", channel.topic);
    const schema = JSON.parse(channel.schema);
    const text = new TextDecoder();
    return (bytes) => {
      const value = JSON.parse(text.decode(bytes));
      conform(value, schema, channel.topic);
      return value;
    };
  }
  assert.equal(channel.encoding, "cdr", channel.topic);
  assert.equal(channel.schemaEncoding, "omgidl", channel.topic);
  const definitions = parseIDL(channel.schema);
  assert.ok(definitions.some((d) => d.name === channel.schemaName), `${channel.schemaName} not in the IDL`);
  const reader = new MessageReader(channel.schemaName, definitions);
  return (bytes) => {
    assert.equal(bytes[1], 1, `${channel.topic}: not CDR little endian`);
    return reader.readMessage(bytes);
  };
}

// What each message must say, by topic, from the generator's record.
function checker(expected) {
  const { width } = expected.run;
  const step = (s) => expected.steps[s];
  const cell = (d, s) => step(s).drones[d];
  const index = (d, s) => cell(d, s)[1] * width + cell(d, s)[0];
  return {
    "/world/metrics": (m) => {
      const want = step(m.step).metrics;
      for (const key of Object.keys(want)) assert.equal(m[key], want[key], `metrics ${key} at step ${m.step}`);
    },
    "/world/scene": (m, s) => {
      const drones = m.entities.find((e) => e.id === "drones");
      drones.spheres.forEach((sphere, d) => {
        const [x, y, , , up] = cell(d, s);
        assert.deepEqual([sphere.pose.position.x, sphere.pose.position.y], [x + 0.5, y + 0.5], `drone ${d}`);
        assert.equal(sphere.color.r > 0.5, !up, `drone ${d} colour at step ${s}`);
        assert.equal(drones.texts[d].text, String(d));
      });
    },
    "/world/grid": (m) => {
      assert.equal(m.column_count, width);
      assert.equal(Buffer.from(m.data, "base64").length, width * expected.run.height * m.cell_stride);
    },
    "/dds/0/hexswarm_observation": (o, s) => {
      assert.equal(o.step, s);
      assert.equal(o.position, index(o.drone, s), `observation of drone ${o.drone} at step ${s}`);
      assert.equal(o.link_up, cell(o.drone, s)[4]);
    },
    "/dds/0/hexswarm_tick": (t, s) => {
      assert.equal(t.step, s);
      assert.equal(t.sent.length, expected.run.drones);
    },
    "/dds/0/hexswarm_move": (m, s) => {
      assert.equal(m.step, s);
      const [, y, tx] = cell(m.drone, s);
      assert.equal(m.target, y * width + tx, `move of drone ${m.drone} at step ${s}`);
      assert.equal(m.sent.drone, m.drone);
    },
    "/dds/0/hexswarm_map_delta/zone0": (m, s) => assert.deepEqual(m.cells, [{ cell: index(m.sender, s), state: 2 }]),
    "/dds/0/hexswarm_map_delta/zone1": (m, s) => assert.deepEqual(m.cells, [{ cell: index(m.sender, s), state: 2 }]),
    "/world/events": (m, s) => {
      const want = expected.events.filter((e) => e.step === s).map((e) => [e.level, e.name, e.message]);
      assert.ok(want.some((w) => w[0] === m.level && w[1] === m.name && w[2] === m.message),
                `event at step ${s}: ${JSON.stringify(m)}`);
    },
  };
}

function checkAdvertised(channels, expected) {
  const byTopic = new Map(channels.map((c) => [c.topic, c]));
  assert.equal(channels.length, expected.channels.length, "channel count");
  for (const want of expected.channels) {
    const got = byTopic.get(want.topic);
    assert.ok(got, `${want.topic} not advertised`);
    assert.deepEqual([got.id, got.encoding, got.schemaName, got.schemaEncoding],
                     [want.id, want.encoding, want.schema_name, want.schema_encoding], want.topic);
  }
}

async function run() {
  const { mcap, expected } = makeRecording(makeBin, work, "ws_client");
  const server = await startServer(serveBin, mcap, ["--paused", "--rate", "20"]);
  try {
    const client = new FoxgloveClient({
      ws: new WebSocket(`ws://127.0.0.1:${server.port}/`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]),
    });
    let info = null;
    const channels = [];
    const decoders = new Map();   // subscription id -> { channel, decode }
    const received = new Map();   // topic -> count
    const times = [];
    const checks = checker(expected);
    const errors = [];
    client.on("serverInfo", (i) => (info = i));
    client.on("error", (e) => errors.push(e));
    client.on("advertise", (list) => {
      for (const channel of list) {
        channels.push(channel);
        decoders.set(client.subscribe(channel.id), { channel, decode: decoderFor(channel) });
      }
    });
    client.on("time", (t) => times.push(t.timestamp));
    client.on("message", ({ subscriptionId, timestamp, data }) => {
      const { channel, decode } = decoders.get(subscriptionId);
      try {
        const value = decode(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
        const s = Number((timestamp - BigInt(expected.run.epoch_ns)) / BigInt(expected.run.tick_ns));
        checks[channel.topic](value, s);
        received.set(channel.topic, (received.get(channel.topic) ?? 0) + 1);
      } catch (e) {
        errors.push(e);
      }
    });
    await waitFor("serverInfo and channels", () => info && channels.length === expected.channels.length);
    assert.equal(info.name, "hexswarm");
    assert.ok(info.capabilities.includes("time"));
    checkAdvertised(channels, expected);
    await api(server.port, "/api/control?play=1", "POST");
    const total = expected.channels.reduce((n, c) => n + c.messages, 0);
    await waitFor("every message", () => {
      if (errors.length) throw errors[0];
      return [...received.values()].reduce((a, b) => a + b, 0) >= total;
    }, 60000);
    for (const want of expected.channels) assert.equal(received.get(want.topic), want.messages, want.topic);
    assert.equal(times.length, expected.run.steps, "one Time frame per step");
    for (let i = 1; i < times.length; i++) assert.ok(times[i] > times[i - 1], "time goes forward");
    assert.deepEqual(errors, []);
    const stats = (await api(server.port, "/api/info")).server;
    assert.equal(stats.frames_dropped, 0);
    console.log(`ws_client: ${total} messages on ${channels.length} channels decoded and checked`);
    client.close();
  } finally {
    const end = await server.stop();
    assert.equal(end.code, 0, `server exit: ${end.code} ${end.signal}`);
  }
}

main("view ws_client test", run);
