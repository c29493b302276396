// Independent check of a heed recording with the official TypeScript MCAP reader.
// Usage: node read_mcap.mjs FILE.mcap [EXPECTED.json]
// Reads the file twice (indexed reader through the summary and indexes, stream reader through
// every record with CRC validation), decodes every protobuf message with the descriptors
// embedded in the file, and compares channels and message counts with EXPECTED.json
// ({"channels": {"topic": {"schema": "...", "count": N}}}) when given. Exit 0 = all agree.
import { readFile, open } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { decompress } from "fzstd";
import protobuf from "protobufjs";
import descriptor from "protobufjs/ext/descriptor/index.js";

const [file, expectedFile] = process.argv.slice(2);
if (!file) {
  console.error("usage: node read_mcap.mjs FILE.mcap [EXPECTED.json]");
  process.exit(2);
}
const decompressHandlers = { zstd: (buf) => decompress(buf) };
const problems = [];

// Indexed reader: summary, chunk indexes, message indexes.
const fh = await open(file, "r");
const readable = {
  size: async () => BigInt((await fh.stat()).size),
  read: async (offset, size) => {
    const buf = Buffer.alloc(Number(size));
    await fh.read(buf, 0, Number(size), Number(offset));
    return new Uint8Array(buf.buffer, buf.byteOffset, buf.byteLength);
  },
};
const indexed = await McapIndexedReader.Initialize({ readable, decompressHandlers });
const types = new Map();  // schema id -> protobufjs Type
for (const [id, schema] of indexed.schemasById) {
  if (schema.encoding !== "protobuf") continue;
  try {
    const set = descriptor.FileDescriptorSet.decode(schema.data);
    const root = protobuf.Root.fromDescriptor(set);
    types.set(id, root.lookupType(schema.name));
  } catch (e) {
    problems.push(`schema ${schema.name}: embedded FileDescriptorSet unusable: ${e.message}`);
  }
}
const indexedCounts = {};
const decodeFailures = {};
let decoded = 0;
for await (const msg of indexed.readMessages({ validateCrcs: true })) {
  const ch = indexed.channelsById.get(msg.channelId);
  indexedCounts[ch.topic] = (indexedCounts[ch.topic] ?? 0) + 1;
  const type = types.get(ch.schemaId);
  if (ch.messageEncoding === "protobuf" && type) {
    try {
      type.decode(msg.data);
      decoded++;
    } catch (e) {
      decodeFailures[ch.topic] = (decodeFailures[ch.topic] ?? 0) + 1;
    }
  }
}
await fh.close();

// Stream reader: every record in file order, CRCs validated.
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(new Uint8Array(await readFile(file)));
const streamCounts = {};
const streamChannels = new Map();
let rec;
while ((rec = stream.nextRecord())) {
  if (rec.type === "Channel") streamChannels.set(rec.id, rec);
  if (rec.type === "Message") {
    const t = streamChannels.get(rec.channelId).topic;
    streamCounts[t] = (streamCounts[t] ?? 0) + 1;
  }
}
if (!stream.done()) problems.push("stream reader: file is not a complete MCAP file");

const channels = {};
for (const ch of indexed.channelsById.values()) {
  const schema = indexed.schemasById.get(ch.schemaId);
  channels[ch.topic] = { schema: schema?.name ?? "", count: indexedCounts[ch.topic] ?? 0 };
  if ((streamCounts[ch.topic] ?? 0) !== (indexedCounts[ch.topic] ?? 0))
    problems.push(`${ch.topic}: indexed reader ${indexedCounts[ch.topic] ?? 0} messages, stream reader ${streamCounts[ch.topic] ?? 0}`);
  const stat = indexed.statistics?.channelMessageCounts.get(ch.id);
  if (stat !== undefined && Number(stat) !== (indexedCounts[ch.topic] ?? 0))
    problems.push(`${ch.topic}: statistics say ${stat} messages, ${indexedCounts[ch.topic] ?? 0} read`);
}
for (const [topic, n] of Object.entries(decodeFailures))
  problems.push(`${topic}: ${n} messages do not decode with the embedded descriptors`);

if (expectedFile) {
  const expected = JSON.parse(await readFile(expectedFile, "utf8")).channels;
  for (const [topic, want] of Object.entries(expected)) {
    const got = channels[topic];
    if (!got) problems.push(`${topic}: expected channel missing`);
    else {
      if (got.count !== want.count) problems.push(`${topic}: ${got.count} messages, expected ${want.count}`);
      if (want.schema && got.schema !== want.schema) problems.push(`${topic}: schema ${got.schema}, expected ${want.schema}`);
    }
  }
  for (const topic of Object.keys(channels))
    if (!(topic in expected)) problems.push(`${topic}: channel not expected`);
}

console.log(JSON.stringify({ file, library: indexed.header.library, channels, decoded, problems }, null, 2));
process.exit(problems.length ? 1 : 0);
