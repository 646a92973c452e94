// An independent check of a vfleet recording with the maintained TypeScript MCAP implementation
// (@mcap/core) and Foxglove's OMG IDL parser and CDR deserializer, the libraries Foxglove opens
// MCAP files with. Nothing here shares code with vfleet's own reader.
//
//   node mcap_check.mjs FILE.mcap [--states states.csv]
//
// Checks: every record of the file parses and every chunk CRC, the data section CRC and the
// summary CRC match; the summary's index finds every message the stream holds, per channel as
// its statistics say; every message decodes against its channel's omgidl schema; with --states,
// the vehicle states decoded from vf_fleet_state are states.csv's rows, value for value (to the
// digits the CSV prints). Prints what it found; exits 1 on the first mismatch.
import { open, readFile } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";
import { loadDecompressHandlers } from "@mcap/support";
import { crc32 } from "@foxglove/crc";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

function fail(message) {
  console.error(`mcap_check: FAILED: ${message}`);
  process.exit(1);
}

const args = process.argv.slice(2);
const file = args[0];
const statesCsv = args.includes("--states") ? args[args.indexOf("--states") + 1] : undefined;
if (!file) fail("usage: node mcap_check.mjs FILE.mcap [--states states.csv]");

const decompressHandlers = await loadDecompressHandlers();
const bytes = new Uint8Array(await readFile(file));

// 1. The whole file as a stream: every record, chunk CRCs validated.
const stream = new McapStreamReader({ includeChunks: true, decompressHandlers, validateCrcs: true });
stream.append(bytes);
const counts = {};
const streamMessages = new Map(); // channel id -> count
const schemas = new Map();
const channels = new Map();
let dataEndCrc;
for (let record; (record = stream.nextRecord()) !== undefined; ) {
  counts[record.type] = (counts[record.type] ?? 0) + 1;
  if (record.type === "Schema") schemas.set(record.id, record);
  if (record.type === "Channel") channels.set(record.id, record);
  if (record.type === "Message") streamMessages.set(record.channelId, (streamMessages.get(record.channelId) ?? 0) + 1);
  if (record.type === "DataEnd") dataEndCrc = record.dataSectionCrc;
}
if (!stream.done()) fail(`the stream reader stopped with ${stream.bytesRemaining()} bytes left`);
console.log(`records: ${JSON.stringify(counts)}`);

// 2. The index: summary (its CRC checked by Initialize), statistics, chunk indexes, messages.
const handle = await open(file, "r");
const indexed = await McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle), decompressHandlers });
const dataCrc = crc32(bytes.subarray(0, Number(indexed.dataEndOffset)));
if (dataEndCrc === undefined || dataEndCrc === 0) fail("no data section CRC");
if (dataCrc !== dataEndCrc) fail(`data section CRC ${dataCrc}, the file says ${dataEndCrc}`);
const stats = indexed.statistics;
if (!stats) fail("no statistics record in the summary");
if (indexed.chunkIndexes.length !== counts.Chunk) fail(`${indexed.chunkIndexes.length} chunk indexes for ${counts.Chunk} chunks`);
const total = [...streamMessages.values()].reduce((a, b) => a + b, 0);
if (Number(stats.messageCount) !== total) fail(`statistics count ${stats.messageCount} messages, the stream holds ${total}`);
const indexedCounts = new Map();
const decoders = new Map();
let decoded = 0;
let lastLogTime = -1n;
const fleetStates = [];
for await (const message of indexed.readMessages({ validateCrcs: true })) {
  if (message.logTime < lastLogTime) fail("the index yields messages out of log-time order");
  lastLogTime = message.logTime;
  indexedCounts.set(message.channelId, (indexedCounts.get(message.channelId) ?? 0) + 1);
  const channel = indexed.channelsById.get(message.channelId);
  if (!channel) fail(`message on channel ${message.channelId}, which the summary does not list`);
  if (channel.messageEncoding !== "cdr") fail(`channel ${channel.topic}: message encoding ${channel.messageEncoding}`);
  // 3. Every message against its schema.
  let reader = decoders.get(channel.schemaId);
  if (!reader) {
    const schema = indexed.schemasById.get(channel.schemaId);
    if (!schema || schema.encoding !== "omgidl") fail(`channel ${channel.topic}: no omgidl schema`);
    const definitions = parseIDL(new TextDecoder().decode(schema.data));
    reader = new MessageReader(schema.name, definitions);
    decoders.set(channel.schemaId, reader);
  }
  let value;
  try {
    value = reader.readMessage(message.data);
  } catch (e) {
    fail(`${channel.topic} message ${message.sequence}: does not decode: ${e.message}`);
  }
  ++decoded;
  if (channel.topic === "vf_fleet_state") fleetStates.push(value);
}
await handle.close();
for (const [id, n] of streamMessages) {
  const topic = channels.get(id)?.topic;
  if (indexedCounts.get(id) !== n) fail(`${topic}: the index finds ${indexedCounts.get(id)} messages, the stream ${n}`);
  if (Number(stats.channelMessageCounts.get(id)) !== n) fail(`${topic}: statistics say ${stats.channelMessageCounts.get(id)}, the stream ${n}`);
}
for (const [id, c] of indexed.channelsById) console.log(`  ${c.topic}: ${indexedCounts.get(id) ?? 0} messages`);
console.log(`decoded: ${decoded} messages against ${decoders.size} omgidl schemas`);

// 4. The vehicle states against states.csv (which the launcher writes from the same topic).
if (statesCsv) {
  const lines = (await readFile(statesCsv, "utf8")).trim().split("\n");
  const header = lines.shift().split(",");
  const col = (name) => header.indexOf(name);
  const expected = new Map();
  for (const line of lines) {
    const f = line.split(",");
    expected.set(`${f[col("step")]}/${f[col("vehicle")]}`, f);
  }
  // A CSV value printed with d decimals equals v if they differ by at most half its last digit.
  const near = (text, v) => {
    const decimals = (text.split(".")[1] ?? "").length;
    return Math.abs(Number(text) - v) <= 0.5 * 10 ** -decimals + 1e-9;
  };
  const seen = new Set();
  for (const fleet of fleetStates) {
    for (const s of fleet.states) {
      const key = `${s.step}/${s.vehicle_id}`;
      if (seen.has(key)) continue; // a restarted physics publishes its resume step again
      seen.add(key);
      const row = expected.get(key);
      if (!row) fail(`state ${key} is in the recording but not in ${statesCsv}`);
      const checks = [
        ["t_s", Number(s.stamp_ns) * 1e-9],
        ["x_m", s.x_m],
        ["y_m", s.y_m],
        ["heading_deg", (s.heading_rad * 180) / Math.PI],
        ["speed_mps", Math.hypot(s.vx_mps, s.vy_mps)],
      ];
      for (const [name, v] of checks) {
        if (!near(row[col(name)], v)) fail(`state ${key}: ${name} ${v} decoded, ${row[col(name)]} in ${statesCsv}`);
      }
    }
  }
  if (seen.size !== expected.size) fail(`${expected.size} rows in ${statesCsv}, ${seen.size} states in the recording`);
  console.log(`states: all ${seen.size} rows of ${statesCsv} equal the decoded vehicle states`);
}
console.log("mcap_check: OK");
