// What the view's node tests share: synthetic recordings, the server
// process, HTTP calls, and a JSON Schema check.
import { spawn, execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import assert from "node:assert/strict";

// Writes a recording with make_view_recording; returns its path and what it holds.
export function makeRecording(makeBin, dir, name, args = []) {
  const mcap = join(dir, `${name}.mcap`);
  const expectedPath = join(dir, `${name}.json`);
  execFileSync(makeBin, [mcap, expectedPath, ...args], { stdio: "inherit" });
  return { mcap, expected: JSON.parse(readFileSync(expectedPath, "utf8")) };
}

// Starts hexswarm_view_serve on a free port; resolves once it listens.
export function startServer(serveBin, file, args = []) {
  const proc = spawn(serveBin, ["--file", file, "--port", "0", ...args], {
    stdio: ["ignore", "pipe", "inherit"],
  });
  process.on("exit", () => proc.kill("SIGKILL"));  // never left behind
  return new Promise((resolve, reject) => {
    let out = "";
    const timer = setTimeout(() => reject(new Error(`no address from the server: ${out}`)), 30000);
    proc.on("exit", (code) => reject(new Error(`server exited with ${code}: ${out}`)));
    proc.stdout.on("data", (chunk) => {
      out += chunk;
      const m = out.match(/page at http:\/\/127\.0\.0\.1:(\d+)\//);
      if (!m) return;
      clearTimeout(timer);
      const port = Number(m[1]);
      const stop = () =>
        new Promise((done) => {
          proc.removeAllListeners("exit");
          proc.on("exit", (code, signal) => done({ code, signal, out }));
          proc.kill("SIGTERM");
        });
      resolve({ port, proc, stop, output: () => out });
    });
  });
}

export async function api(port, path, method = "GET") {
  const headers = method === "POST" ? { "X-Hexswarm-View": "1" } : {};
  const response = await fetch(`http://127.0.0.1:${port}${path}`, { method, headers });
  const body = await response.json();
  assert.ok(response.ok, `${method} ${path}: ${response.status} ${JSON.stringify(body)}`);
  return body;
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

export async function waitFor(what, condition, timeoutMs = 20000) {
  const end = Date.now() + timeoutMs;
  while (Date.now() < end) {
    if (await condition()) return;
    await sleep(20);
  }
  throw new Error(`timed out waiting for ${what}`);
}

// A value against a (Foxglove) JSON schema: every property the schema lists
// is present, except lists (an absent list of primitives is an empty one),
// no other keys, the types, enums (oneOf consts) and bounds.
export function conform(value, schema, path = "$") {
  if (schema.oneOf) {
    assert.ok(schema.oneOf.some((o) => o.const === value), `${path}: ${value} is not in the enum`);
    return;
  }
  switch (schema.type) {
    case "object":
      assert.ok(value && typeof value === "object" && !Array.isArray(value), `${path}: not an object`);
      for (const [key, p] of Object.entries(schema.properties ?? {})) {
        assert.ok(p.type === "array" || key in value, `${path}.${key} missing`);
      }
      for (const [key, v] of Object.entries(value)) {
        assert.ok(schema.properties && key in schema.properties, `${path}.${key} is not in the schema`);
        conform(v, schema.properties[key], `${path}.${key}`);
      }
      return;
    case "array":
      assert.ok(Array.isArray(value), `${path}: not an array`);
      value.forEach((v, i) => conform(v, schema.items, `${path}[${i}]`));
      return;
    case "integer":
      assert.ok(Number.isInteger(value), `${path}: ${value} is not an integer`);
      break;
    case "number":
      assert.equal(typeof value, "number", `${path}: not a number`);
      break;
    case "string":
      assert.equal(typeof value, "string", `${path}: not a string`);
      return;
    case "boolean":
      assert.equal(typeof value, "boolean", `${path}: not a boolean`);
      return;
    default:
      throw new Error(`${path}: schema type ${schema.type} not handled`);
  }
  if (schema.minimum !== undefined) assert.ok(value >= schema.minimum, `${path}: ${value} < ${schema.minimum}`);
  if (schema.maximum !== undefined) assert.ok(value <= schema.maximum, `${path}: ${value} > ${schema.maximum}`);
}

// Runs `body`; prints the outcome in the form ctest's readers know.
export async function main(name, body) {
  try {
    await body();
    console.log(`${name}: passed`);
    process.exit(0);
  } catch (e) {
    console.error(e);
    console.log(`${name}: FAILED`);
    process.exit(1);
  }
}
