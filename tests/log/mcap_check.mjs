#!/usr/bin/env node
// An independent check of an MCAP file with Foxglove's TypeScript reader (@mcap/core from npm) and
// decompressors of its own (fzstd, lz4js), for the tests of vmsim's MCAP writer.
//
//   node mcap_check.mjs FILE.mcap [--truncated] [--dump TOPIC N] [--modules DIR]
//
// Prints one JSON object on stdout. A finished file is read twice, with the indexed reader (summary,
// chunk indexes, message indexes) and sequentially with the streaming reader (every chunk CRC); the
// two must agree, as must the summary's statistics, the chunk and message indexes and the data
// section CRC. With --truncated (a cut `.part` file) only the streaming reader reads, up to the first
// incomplete record. --dump adds the first N messages of TOPIC (base64). Exits 1 naming every
// violation; DIR (default: the VMSIM_MCAP_JS environment variable, else ./js/node_modules next to
// this script) holds the npm packages of tests/log/js/package.json.
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";
import { fileURLToPath } from "node:url";

function usage(message) {
  process.stderr.write(`mcap_check: ${message}\nusage: node mcap_check.mjs FILE.mcap [--truncated] [--dump TOPIC N] [--modules DIR]\n`);
  process.exit(2);
}

const args = process.argv.slice(2);
let file;
let truncated = false;
let dumpTopic;
let dumpCount = 0;
let modules = process.env.VMSIM_MCAP_JS || path.join(path.dirname(fileURLToPath(import.meta.url)), "js", "node_modules");
for (let i = 0; i < args.length; ++i) {
  if (args[i] === "--truncated") truncated = true;
  else if (args[i] === "--dump") {
    if (i + 2 >= args.length) usage("--dump needs a topic and a count");
    dumpTopic = args[++i];
    dumpCount = Number(args[++i]);
    if (!Number.isInteger(dumpCount) || dumpCount < 0) usage(`--dump count ${args[i]} is not a count`);
  } else if (args[i] === "--modules") {
    if (i + 1 >= args.length) usage("--modules needs a folder");
    modules = args[++i];
  } else if (args[i].startsWith("--")) usage(`unknown option ${args[i]}`);
  else if (file === undefined) file = args[i];
  else usage(`a second file ${args[i]}`);
}
if (file === undefined) usage("no file given");

const require = createRequire(path.join(path.resolve(modules), "mcap_check.cjs"));
let mcap, fzstd, lz4, crc;
try {
  mcap = require("@mcap/core");
  fzstd = require("fzstd");
  lz4 = require("lz4js");
  crc = require("@foxglove/crc");
} catch (e) {
  process.stderr.write(`mcap_check: the npm packages are missing in ${modules} (npm ci --prefix of tests/log/js): ${e.message}\n`);
  process.exit(2);
}

const decompressHandlers = {
  zstd: (buffer, size) => {
    const out = fzstd.decompress(buffer, new Uint8Array(Number(size)));
    if (out.length !== Number(size)) throw new Error(`zstd chunk: ${out.length} bytes, the chunk says ${size}`);
    return out;
  },
  lz4: (buffer, size) => {
    const out = lz4.decompress(buffer, Number(size));
    if (out.length !== Number(size)) throw new Error(`lz4 chunk: ${out.length} bytes, the chunk says ${size}`);
    return Uint8Array.from(out);
  },
};

const errors = [];
const fail = (message) => errors.push(message);
const time = (t) => (t === undefined ? null : t.toString());  // ns as a decimal string (beyond 2^53)

let bytes;
try {
  bytes = new Uint8Array(readFileSync(file));
} catch (e) {
  process.stderr.write(`mcap_check: cannot read ${file}: ${e.message}\n`);
  process.exit(1);
}

// Messages counted per channel, in file order.
class Tally {
  constructor() {
    this.channels = new Map();
    this.total = 0;
    this.dump = [];
    this.sequenceGaps = 0;
  }
  add(m, channelsById) {
    let c = this.channels.get(m.channelId);
    if (!c) {
      c = { count: 0, first: m.logTime, last: m.logTime, nextSequence: 0 };
      this.channels.set(m.channelId, c);
    }
    if (m.sequence !== c.nextSequence) ++this.sequenceGaps;
    c.nextSequence = m.sequence + 1;
    ++c.count;
    if (m.logTime < c.first) c.first = m.logTime;
    if (m.logTime > c.last) c.last = m.logTime;
    ++this.total;
    const ch = channelsById.get(m.channelId);
    if (!ch) fail(`a message on channel ${m.channelId} before its channel record`);
    else if (dumpTopic !== undefined && ch.topic === dumpTopic && this.dump.length < dumpCount)
      this.dump.push({ log_time: time(m.logTime), publish_time: time(m.publishTime), sequence: m.sequence, data_base64: Buffer.from(m.data).toString("base64") });
  }
  report(channelsById) {
    return [...this.channels.entries()].sort((a, b) => a[0] - b[0]).map(([id, c]) => ({
      channel_id: id, topic: channelsById.get(id)?.topic ?? null, count: c.count, first_log_time: time(c.first), last_log_time: time(c.last) }));
  }
}

const schemaJson = (s) => ({ id: s.id, name: s.name, encoding: s.encoding, data_bytes: s.data.length });
const channelJson = (c) => ({ id: c.id, topic: c.topic, schema_id: c.schemaId, message_encoding: c.messageEncoding, metadata: Object.fromEntries(c.metadata) });

// The streaming reader over the bytes, up to the end or the first incomplete record.
function streamRead() {
  const reader = new mcap.McapStreamReader({ includeChunks: true, decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  const schemas = new Map();
  const channels = new Map();
  const tally = new Tally();
  let header;
  let chunks = 0;
  let messageIndexes = 0;
  let dataEnd;
  let footer;
  for (let r; (r = reader.nextRecord()); ) {
    if (dataEnd) {  // the summary section repeats schemas and channels
      if (r.type === "Footer") footer = r;
      continue;
    }
    switch (r.type) {
      case "Header": header = r; break;
      case "Schema": schemas.set(r.id, r); break;
      case "Channel":
        if (r.schemaId !== 0 && !schemas.has(r.schemaId)) fail(`channel ${r.id} (${r.topic}) before its schema ${r.schemaId}`);
        channels.set(r.id, r);
        break;
      case "Chunk": ++chunks; break;
      case "MessageIndex": ++messageIndexes; break;
      case "Message": tally.add(r, channels); break;
      case "DataEnd": dataEnd = r; break;
      default: break;
    }
  }
  return { header, schemas, channels, tally, chunks, messageIndexes, dataEnd, footer, done: reader.done(), bytesRemaining: reader.bytesRemaining() };
}

const le64 = (view, at) => view.getBigUint64(at, true);

// The chunk and message index records of the summary against the records they point to.
function checkIndexes(reader) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let checked = 0;
  out.chunk_list = [];  // offset, length and messages (from its message indexes) of each chunk
  for (const [k, ci] of reader.chunkIndexes.entries()) {
    const listed = { offset: Number(ci.chunkStartOffset), length: Number(ci.chunkLength), messages: 0 };
    out.chunk_list.push(listed);
    const at = Number(ci.chunkStartOffset);
    if (bytes[at] !== 0x06) { fail(`chunk index ${k}: no chunk record at offset ${at}`); continue; }
    if (le64(view, at + 1) + 9n !== ci.chunkLength) fail(`chunk index ${k}: length ${ci.chunkLength}, the chunk record's is ${le64(view, at + 1) + 9n}`);
    const start = le64(view, at + 9), end = le64(view, at + 17), usize = le64(view, at + 25);
    const clen = view.getUint32(at + 37, true);
    const compression = Buffer.from(bytes.subarray(at + 41, at + 41 + clen)).toString();
    const csize = le64(view, at + 41 + clen);
    if (start !== ci.messageStartTime || end !== ci.messageEndTime) fail(`chunk index ${k}: times differ from its chunk's`);
    if (usize !== ci.uncompressedSize || csize !== ci.compressedSize || compression !== ci.compression) fail(`chunk index ${k}: sizes or compression differ from its chunk's`);
    const data = bytes.subarray(at + 49 + clen, at + 49 + clen + Number(csize));
    const records = compression === "" ? data : decompressHandlers[compression](data, usize);
    const rview = new DataView(records.buffer, records.byteOffset, records.byteLength);
    let indexBytes = 0n;
    let previousEnd = ci.chunkStartOffset + ci.chunkLength;
    for (const [channelId, offset] of [...ci.messageIndexOffsets.entries()].sort((a, b) => Number(a[1] - b[1]))) {
      const o = Number(offset);
      if (offset !== previousEnd) fail(`chunk index ${k}: message index of channel ${channelId} at ${offset}, not right after the previous record (${previousEnd})`);
      if (bytes[o] !== 0x07 || view.getUint16(o + 9, true) !== channelId) { fail(`chunk index ${k}: no message index of channel ${channelId} at ${offset}`); continue; }
      const length = le64(view, o + 1);
      indexBytes += 9n + length;
      previousEnd = offset + 9n + length;
      const n = view.getUint32(o + 11, true) / 16;
      for (let i = 0; i < n; ++i) {
        const logTime = le64(view, o + 15 + 16 * i);
        const mo = Number(le64(view, o + 23 + 16 * i));
        if (records[mo] !== 0x05 || rview.getUint16(mo + 9, true) !== channelId || le64(rview, mo + 15) !== logTime) {
          fail(`chunk index ${k}: message index entry ${i} of channel ${channelId} does not point to its message`);
          break;
        }
        ++checked;
        ++listed.messages;
      }
    }
    if (indexBytes !== ci.messageIndexLength) fail(`chunk index ${k}: message index length ${ci.messageIndexLength}, the records after it take ${indexBytes}`);
  }
  return checked;
}

function checkSummaryOffsets(reader) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  for (const [op, so] of reader.summaryOffsetsByOpcode) {
    let at = Number(so.groupStart);
    const end = at + Number(so.groupLength);
    while (at < end) {
      if (bytes[at] !== op) { fail(`summary offset group 0x${op.toString(16)}: a record of opcode 0x${bytes[at].toString(16)} at ${at}`); break; }
      at += 9 + Number(le64(view, at + 1));
    }
    if (at !== end) fail(`summary offset group 0x${op.toString(16)}: its records do not end at its length`);
  }
}

const out = { file, mode: truncated ? "truncated" : "indexed" };
let stream;
try {
  stream = streamRead();
} catch (e) {
  fail(`streaming reader: ${e.message}`);
}

if (stream) {
  out.header = stream.header ? { profile: stream.header.profile, library: stream.header.library } : null;
  out.schemas = [...stream.schemas.values()].map(schemaJson);
  out.channels = [...stream.channels.values()].map(channelJson);
  out.messages = stream.tally.total;
  out.per_channel = stream.tally.report(stream.channels);
  out.chunks = stream.chunks;
  out.message_indexes = stream.messageIndexes;
  out.sequence_gaps = stream.tally.sequenceGaps;
  out.complete = stream.done;
  if (!stream.header) fail("no header record");
  if (stream.tally.sequenceGaps) fail(`${stream.tally.sequenceGaps} messages whose sequence is not their channel's previous + 1 (from 0)`);
  if (dumpTopic !== undefined) out.dump = { topic: dumpTopic, messages: stream.tally.dump };
}

if (stream && truncated) {
  out.bytes_after_last_record = stream.bytesRemaining;
  out.crcs_verified = errors.length === 0;  // every complete chunk's CRC (the streaming reader checks them)
} else if (stream) {
  if (!stream.done) fail(`the file does not end with a footer and magic (${stream.bytesRemaining} bytes unread): cut or not closed`);
  try {
    const readable = { size: async () => BigInt(bytes.length), read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)) };
    const reader = await mcap.McapIndexedReader.Initialize({ readable, decompressHandlers });
    const counted = new Tally();
    for await (const m of reader.readMessages({ validateCrcs: true })) counted.add(m, reader.channelsById);
    // The data section CRC (the indexed reader does not check it).
    const dataCrc = reader.dataSectionCrc;
    const computed = crc.crc32(bytes.subarray(0, Number(reader.dataEndOffset)));
    out.data_section_crc = dataCrc === undefined ? "absent" : dataCrc === computed ? "verified" : "MISMATCH";
    if (dataCrc !== undefined && dataCrc !== computed) fail(`data section CRC ${computed}, the data end record says ${dataCrc}`);
    out.summary_crc = reader.footer.summaryCrc === 0 ? "absent" : "verified";  // Initialize() checks it
    out.indexed_messages = counted.total;
    out.message_index_entries_checked = checkIndexes(reader);
    checkSummaryOffsets(reader);
    out.chunk_indexes = reader.chunkIndexes.length;
    const streamCounts = JSON.stringify(stream.tally.report(stream.channels));
    if (counted.total !== stream.tally.total || JSON.stringify(counted.report(reader.channelsById)) !== streamCounts)
      fail("the indexed reader and the streaming reader read different messages");
    if (reader.chunkIndexes.length !== stream.chunks) fail(`${reader.chunkIndexes.length} chunk indexes for ${stream.chunks} chunks`);
    const summarySchemas = JSON.stringify([...reader.schemasById.values()].map(schemaJson));
    const summaryChannels = JSON.stringify([...reader.channelsById.values()].map(channelJson));
    if (summarySchemas !== JSON.stringify(out.schemas)) fail("the summary's schemas differ from the data section's");
    if (summaryChannels !== JSON.stringify(out.channels)) fail("the summary's channels differ from the data section's");
    const s = reader.statistics;
    if (s) {
      out.statistics = {
        message_count: Number(s.messageCount), schema_count: s.schemaCount, channel_count: s.channelCount,
        attachment_count: s.attachmentCount, metadata_count: s.metadataCount, chunk_count: s.chunkCount,
        message_start_time: time(s.messageStartTime), message_end_time: time(s.messageEndTime),
        channel_message_counts: Object.fromEntries([...s.channelMessageCounts].map(([k, v]) => [k, Number(v)])),
      };
      const t = stream.tally;
      const times = [...t.channels.values()];
      const first = times.length ? times.reduce((a, c) => (c.first < a ? c.first : a), times[0].first) : 0n;
      const last = times.length ? times.reduce((a, c) => (c.last > a ? c.last : a), times[0].last) : 0n;
      const disagree = [];
      if (Number(s.messageCount) !== t.total) disagree.push(`message_count ${s.messageCount} (counted ${t.total})`);
      if (s.schemaCount !== stream.schemas.size) disagree.push(`schema_count ${s.schemaCount} (counted ${stream.schemas.size})`);
      if (s.channelCount !== stream.channels.size) disagree.push(`channel_count ${s.channelCount} (counted ${stream.channels.size})`);
      if (s.chunkCount !== stream.chunks) disagree.push(`chunk_count ${s.chunkCount} (counted ${stream.chunks})`);
      if (s.messageStartTime !== first || s.messageEndTime !== last) disagree.push(`message times ${s.messageStartTime}..${s.messageEndTime} (counted ${first}..${last})`);
      for (const id of stream.channels.keys()) {
        const stated = Number(s.channelMessageCounts.get(id) ?? 0n);
        const seen = t.channels.get(id)?.count ?? 0;
        if (stated !== seen) disagree.push(`channel ${id}: ${stated} messages (counted ${seen})`);
      }
      out.statistics_agree = disagree.length === 0;
      for (const d of disagree) fail(`statistics: ${d}`);
    } else {
      out.statistics = null;
    }
  } catch (e) {
    fail(`indexed reader: ${e.message}`);
  }
  out.crcs_verified = errors.length === 0;
}

out.ok = errors.length === 0;
out.errors = errors;
process.stdout.write(JSON.stringify(out, null, 1) + "\n");
if (errors.length) {
  for (const e of errors) process.stderr.write(`mcap_check: ${file}: ${e}\n`);
  process.exit(1);
}
