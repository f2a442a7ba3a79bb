// Reads an MCAP file written by hexswarm with Foxglove's own TypeScript MCAP
// library, both ways it reads (stream and indexed), and checks every record,
// the summary, the indexes and the message contents against the JSON file
// of what was written (mcap_cross_check_writer).
//   node verify_mcap.mjs FILE.mcap EXPECTED.json
import { readFileSync } from "node:fs";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { crc32 } from "@foxglove/crc";
import * as fzstd from "fzstd";
import lz4 from "lz4js";

const [file, expectedPath] = process.argv.slice(2);
const bytes = new Uint8Array(readFileSync(file));
const expected = JSON.parse(readFileSync(expectedPath, "utf8"));
const decompressHandlers = {
  zstd: (buffer, size) => fzstd.decompress(buffer, new Uint8Array(Number(size))),
  lz4: (buffer, size) => Uint8Array.from(lz4.decompress(buffer, Number(size))),
};

function check(ok, what) {
  if (!ok) throw new Error(what);
}
const b64 = (data) => Buffer.from(data).toString("base64");
const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
const opcodeAt = (offset) => bytes[Number(offset)];
const lengthAt = (offset) => view.getBigUint64(Number(offset) + 1, true);

function checkMessages(got, how) {
  check(got.length === expected.messages.length, `${how}: ${got.length} messages, ${expected.messages.length} written`);
  got.forEach((m, i) => {
    const want = expected.messages[i];
    check(m.channelId === want.channel_id && m.sequence === want.sequence &&
          m.logTime === BigInt(want.log_time) && m.publishTime === BigInt(want.publish_time) &&
          b64(m.data) === want.data, `${how}: message ${i} differs from what was written`);
  });
}

function checkMessageContents(channels) {
  for (const m of expected.messages) {
    const data = Buffer.from(m.data, "base64");
    const channel = channels.get(m.channel_id);
    if (channel.messageEncoding === "json") JSON.parse(data.toString("utf8"));
    else check(data[0] === 0 && data[1] === 1, `CDR message on ${channel.topic} lacks CDR_LE`);
  }
}

// The stream reader: every record in file order, chunk and CRC checks on.
function readStream() {
  const reader = new McapStreamReader({ includeChunks: true, decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  const records = [];
  for (let r; (r = reader.nextRecord()); ) records.push(r);
  check(reader.done(), "stream reader: not done at the end of the file");
  check(records[0].type === "Header" && records.at(-1).type === "Footer", "stream: Header ... Footer");
  const dataEnd = records.findIndex((r) => r.type === "DataEnd");
  check(dataEnd > 0, "stream: no DataEnd");
  const data = records.slice(0, dataEnd);
  check(data.filter((r) => r.type === "Chunk").length === expected.chunk_count, "stream: chunk count");
  check(data.filter((r) => r.type === "Chunk").every((c) => c.compression === expected.compression),
        "stream: chunk compression");
  check(data.filter((r) => r.type === "Metadata").length === expected.metadata.length, "stream: metadata");
  checkMessages(data.filter((r) => r.type === "Message"), "stream");
  const summary = records.slice(dataEnd + 1, -1).map((r) => r.type);
  for (const t of ["Schema", "Channel", "Statistics", "ChunkIndex", "MetadataIndex", "SummaryOffset"]) {
    check(summary.includes(t), `stream: summary lacks ${t}`);
  }
  return records[dataEnd];
}

function checkSchemasAndChannels(reader) {
  check(reader.schemasById.size === expected.schemas.length, "schemas in the summary");
  for (const s of expected.schemas) {
    const got = reader.schemasById.get(s.id);
    check(got && got.name === s.name && got.encoding === s.encoding && b64(got.data) === s.data,
          `schema ${s.id} (${s.name})`);
  }
  check(reader.channelsById.size === expected.channels.length, "channels in the summary");
  for (const c of expected.channels) {
    const got = reader.channelsById.get(c.id);
    check(got && got.topic === c.topic && got.schemaId === c.schema_id &&
          got.messageEncoding === c.message_encoding &&
          JSON.stringify(Object.fromEntries(got.metadata)) === JSON.stringify(c.metadata),
          `channel ${c.id} (${c.topic})`);
  }
}

function checkStatistics(reader) {
  const s = reader.statistics;
  check(s !== undefined, "no Statistics");
  const times = expected.messages.map((m) => BigInt(m.log_time));
  check(s.messageCount === BigInt(expected.messages.length), "statistics: message count");
  check(s.chunkCount === expected.chunk_count && s.metadataCount === expected.metadata.length &&
        s.schemaCount === expected.schemas.length && s.channelCount === expected.channels.length,
        "statistics: counts");
  check(s.messageStartTime === times[0] && s.messageEndTime === times.at(-1), "statistics: times");
  for (const c of expected.channels) {
    const n = expected.messages.filter((m) => m.channel_id === c.id).length;
    check((s.channelMessageCounts.get(c.id) ?? 0n) === BigInt(n), `statistics: count of ${c.topic}`);
  }
}

function checkIndexes(reader) {
  check(reader.chunkIndexes.length === expected.chunk_count, "chunk index count");
  for (const ci of reader.chunkIndexes) {
    check(opcodeAt(ci.chunkStartOffset) === 0x06, `chunk index points to no Chunk at ${ci.chunkStartOffset}`);
    check(lengthAt(ci.chunkStartOffset) + 9n === ci.chunkLength, "chunk index: chunk length");
    check(ci.compression === expected.compression, "chunk index: compression");
    let total = 0n;
    for (const [channel, offset] of ci.messageIndexOffsets) {
      check(opcodeAt(offset) === 0x07 && view.getUint16(Number(offset) + 9, true) === channel,
            `message index of channel ${channel} at ${offset}`);
      total += lengthAt(offset) + 9n;
    }
    check(total === ci.messageIndexLength, "chunk index: message index length");
  }
  check(reader.metadataIndexes.length === expected.metadata.length, "metadata index count");
  for (const mi of reader.metadataIndexes) check(opcodeAt(mi.offset) === 0x0c, "metadata index offset");
  for (const op of [0x03, 0x04, 0x08, 0x0b, 0x0d]) {
    const g = reader.summaryOffsetsByOpcode.get(op);
    check(g && opcodeAt(g.groupStart) === op, `summary offset of opcode ${op}`);
  }
}

async function readIndexed(dataEnd) {
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  check(reader.header.library === expected.library, "header library");
  check(reader.footer.summaryCrc !== 0, "the footer has no summary CRC");
  check(dataEnd.dataSectionCrc !== 0 &&
        crc32(bytes.subarray(0, Number(reader.dataEndOffset))) === dataEnd.dataSectionCrc,
        "data section CRC");
  checkSchemasAndChannels(reader);
  checkStatistics(reader);
  checkIndexes(reader);
  const messages = [];
  for await (const m of reader.readMessages()) messages.push(m);
  checkMessages(messages, "indexed");
  const metadata = [];
  for await (const m of reader.readMetadata()) metadata.push({ name: m.name, values: Object.fromEntries(m.metadata) });
  check(JSON.stringify(metadata) === JSON.stringify(expected.metadata), "metadata records");
  checkMessageContents(reader.channelsById);
  return reader;
}

try {
  const dataEnd = readStream();
  const reader = await readIndexed(dataEnd);
  console.log(`${file}: verified ${expected.messages.length} messages, ${reader.chunkIndexes.length} ` +
              `chunks (${expected.compression || "none"}), ${expected.metadata.length} metadata, ` +
              `${reader.channelsById.size} channels`);
} catch (e) {
  console.error(`${file}: ${e.message}`);
  process.exit(1);
}
