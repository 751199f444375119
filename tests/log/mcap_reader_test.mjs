#!/usr/bin/env node
// vmsim's MCAP files read by an independent reader (mcap_check.mjs: Foxglove's @mcap/core):
//
//   node mcap_reader_test.mjs MCAP_WRITE_SAMPLE MCAP_CHECK WORKDIR
//
// 1. A file of each compression (zstd, lz4, none): every message, per channel, with the CRCs, the
//    indexes and the statistics verified, and the first payloads decoded from --dump.
// 2. The writer killed (SIGKILL) after 4 chunks: the `.part` file reads with the streaming reader,
//    exactly the chunks and messages the writer had on disk.
// 3. A finished file cut at a random byte inside its last chunk: every message of the chunks before
//    it reads, none of the cut one, and the schema and channel added while recording are known.
// 4. A flipped byte in a chunk of an uncompressed file: the check fails, naming the CRC.
import { spawnSync } from "node:child_process";
import { mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import path from "node:path";

const [writer, check, work] = process.argv.slice(2);
if (!work) {
  process.stderr.write("usage: node mcap_reader_test.mjs MCAP_WRITE_SAMPLE MCAP_CHECK WORKDIR\n");
  process.exit(2);
}
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });

let failures = 0;
function expect(cond, what) {
  if (!cond) {
    ++failures;
    process.stderr.write(`FAIL: ${what}\n`);
  }
}
function run(cmd, args) {
  return spawnSync(cmd, args, { encoding: "utf8" });
}
function write(file, compression, messages, chunkBytes, extra = []) {
  const r = run(writer, [file, compression, String(messages), String(chunkBytes), ...extra]);
  return r;
}
function checkJson(args, wantOk = true) {
  const r = run(process.execPath, [check, ...args]);
  if (wantOk && r.status !== 0) {
    process.stderr.write(`FAIL: mcap_check ${args.join(" ")} exited ${r.status}:\n${r.stderr}\n`);
    process.exit(1);
  }
  return { status: r.status, stderr: r.stderr, json: r.stdout ? JSON.parse(r.stdout) : null };
}
// Messages per channel among the first n (message i on channel i % 5).
const expectedCounts = (n) => [0, 1, 2, 3, 4].map((c) => Math.floor(n / 5) + (c < n % 5 ? 1 : 0));
const countsOf = (j) => [0, 1, 2, 3, 4].map((c) => j.per_channel.find((p) => p.channel_id === c)?.count ?? 0);
const timeOf = (i) => (1000000000n + BigInt(i) * 1000000n).toString();

// 1. Whole files of each compression.
const N = 8000;
const files = {};
for (const compression of ["zstd", "lz4", "none"]) {
  const file = path.join(work, `sample_${compression}.mcap`);
  const w = write(file, compression, N, 16384, ["--close-every", "700"]);
  expect(w.status === 0, `mcap_write_sample ${compression}: ${w.stderr}`);
  const { json } = checkJson([file, "--dump", "/ch2", "3"]);
  files[compression] = { file, json };
  const what = `${compression} file`;
  expect(json.ok && json.crcs_verified, `${what}: not verified: ${json.errors}`);
  expect(json.header.profile === "ros2" && json.header.library.startsWith("vmsim "), `${what}: header ${JSON.stringify(json.header)}`);
  expect(JSON.stringify(json.schemas.map((s) => [s.id, s.name, s.encoding])) ===
         JSON.stringify([[1, "vmsim_msgs/msg/A", "ros2msg"], [2, "vmsim_msgs/msg/B", "ros2msg"], [3, "vmsim_msgs/msg/C", "ros2msg"],
                         [4, "vmsim_msgs/msg/Late", "ros2msg"]]),
         `${what}: schemas ${JSON.stringify(json.schemas)}`);
  expect(json.channels.length === 6 && json.channels.slice(0, 5).every((c, k) =>
    c.id === k && c.topic === `/ch${k}` && c.schema_id === 1 + (k % 3) && c.message_encoding === "cdr" && c.metadata.index === String(k)) &&
    json.channels[5].id === 5 && json.channels[5].topic === "/late" && json.channels[5].schema_id === 4,
    `${what}: channels ${JSON.stringify(json.channels)}`);
  expect(json.messages === N + 3 && json.indexed_messages === N + 3, `${what}: ${json.messages} / ${json.indexed_messages} messages, want ${N + 3}`);
  const late = json.per_channel.find((p) => p.channel_id === 5);
  expect(late && late.count === 3 && late.first_log_time === timeOf(N / 2), `${what}: /late ${JSON.stringify(late)}`);
  expect(JSON.stringify(countsOf(json)) === JSON.stringify(expectedCounts(N)), `${what}: per channel ${countsOf(json)}`);
  const ch4 = json.per_channel.find((p) => p.channel_id === 4);
  expect(ch4.first_log_time === timeOf(4) && ch4.last_log_time === timeOf(N - 1), `${what}: /ch4 times ${ch4.first_log_time}..${ch4.last_log_time}`);
  expect(json.chunks >= 14 && json.chunk_indexes === json.chunks && json.statistics.chunk_count === json.chunks,
         `${what}: ${json.chunks} chunks, ${json.chunk_indexes} chunk indexes`);
  expect(json.statistics_agree && json.statistics.message_count === N + 3 && json.statistics.channel_count === 6 && json.statistics.schema_count === 4,
         `${what}: statistics ${JSON.stringify(json.statistics)}`);
  expect(json.data_section_crc === "verified" && json.summary_crc === "verified", `${what}: CRCs ${json.data_section_crc} ${json.summary_crc}`);
  expect(json.message_index_entries_checked === N + 3, `${what}: ${json.message_index_entries_checked} message index entries checked`);
  // The payloads as written: channel id and sequence (uint32 little-endian), then (i + k) & 0xff.
  const dump = json.dump.messages;
  expect(dump.length === 3, `${what}: dumped ${dump.length} messages`);
  dump.forEach((m, seq) => {
    const b = Buffer.from(m.data_base64, "base64");
    const i = 2 + 5 * seq;
    expect(b.readUInt32LE(0) === 2 && b.readUInt32LE(4) === seq && m.sequence === seq && b.length === 16 + (i % 37) &&
           b[8] === ((i + 8) & 0xff) && m.log_time === timeOf(i), `${what}: message ${seq} of /ch2 decodes wrong`);
  });
}
expect(files.zstd.json.chunks === files.none.json.chunks, "the chunks do not depend on the compression");

// 2. The writer killed after 4 chunks.
{
  const file = path.join(work, "killed.mcap");
  const w = write(file, "zstd", N, 16384, ["--kill-after-chunks", "4"]);
  expect(w.signal === "SIGKILL", `mcap_write_sample --kill-after-chunks: ended by ${w.signal} (status ${w.status})`);
  const m = /on disk: (\d+) chunks, (\d+) messages/.exec(w.stdout);
  expect(m, `mcap_write_sample --kill-after-chunks printed ${w.stdout}`);
  const { json } = checkJson([`${file}.part`, "--truncated"]);
  expect(!json.complete && json.chunks === 4 && json.messages === Number(m[2]) && json.bytes_after_last_record === 0,
         `killed writer: read ${json.chunks} chunks, ${json.messages} messages (on disk: ${m[1]}, ${m[2]}); ${json.bytes_after_last_record} bytes left`);
  expect(JSON.stringify(countsOf(json)) === JSON.stringify(expectedCounts(json.messages)), `killed writer: per channel ${countsOf(json)}`);
  const whole = checkJson([`${file}.part`], false);
  expect(whole.status === 1 && /not closed/.test(whole.stderr), `the killed file read as a finished one: ${whole.stderr}`);
}

// 3. A finished file cut inside its last chunk (a byte chosen at random, printed for a rerun).
for (const compression of ["zstd", "lz4"]) {
  const { file, json } = files[compression];
  const last = json.chunk_list[json.chunk_list.length - 1];
  const cut = last.offset + 1 + Math.floor(Math.random() * (last.length - 1));
  const part = path.join(work, `cut_${compression}.mcap.part`);
  writeFileSync(part, readFileSync(file).subarray(0, cut));
  const complete = json.chunk_list.length - 1;
  const messages = N + 3 - last.messages;  // the 3 on /late are in the middle
  const t = checkJson([part, "--truncated"]).json;
  const what = `${compression} file cut at byte ${cut} (last chunk ${last.offset}..${last.offset + last.length})`;
  expect(t.ok && !t.complete && t.chunks === complete && t.messages === messages && t.bytes_after_last_record === cut - last.offset,
         `${what}: read ${t.chunks} chunks, ${t.messages} messages, want ${complete}, ${messages}; ${t.errors}`);
  expect(JSON.stringify(countsOf(t)) === JSON.stringify(expectedCounts(messages - 3)), `${what}: per channel ${countsOf(t)}`);
  expect(t.channels.length === 6 && t.schemas.length === 4, `${what}: the channel and schema added while recording are missing`);
}

// 4. A corrupted chunk fails the check.
{
  const { file, json } = files.none;
  const bytes = readFileSync(file);
  const c = json.chunk_list[1];
  bytes[c.offset + c.length - 10] ^= 0x5a;  // inside a message's payload
  const bad = path.join(work, "corrupt.mcap");
  writeFileSync(bad, bytes);
  const r = checkJson([bad], false);
  expect(r.status === 1 && /crc/i.test(r.stderr), `a corrupted chunk passed the check (status ${r.status}): ${r.stderr}`);
}

if (failures) {
  process.stderr.write(`${failures} failures\n`);
  process.exit(1);
}
process.stdout.write("mcap_reader_test: all checks passed\n");
