// A recording read as Foxglove Studio reads one: @mcap/core's indexed reader (summary, chunk
// index, CRCs), the chunks decompressed by @mcap/support's handlers (zstd, lz4), the topic's
// omgidl schema parsed by @foxglove/omgidl-parser and its CDR decoded by
// @foxglove/omgidl-serialization. Writes what it found as JSON.
//   node read_mcap.mjs FILE.mcap TOPIC OUT.json
import { open } from "node:fs/promises";
import { writeFileSync } from "node:fs";
import { McapIndexedReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
import { FileHandleReadable } from "@mcap/nodejs";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

const [file, topic, outFile] = process.argv.slice(2);
const handle = await open(file, "r");
const reader = await McapIndexedReader.Initialize({
  readable: new FileHandleReadable(handle),
  decompressHandlers: await loadDecompressHandlers(),
});
const channel = [...reader.channelsById.values()].find((c) => c.topic === topic);
const schema = reader.schemasById.get(channel.schemaId);
const decoder = new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data)));
const result = {
  channels: reader.channelsById.size,
  schema: { name: schema.name, encoding: schema.encoding },
  messageEncoding: channel.messageEncoding,
  messageCount: Number(reader.statistics?.channelMessageCounts.get(channel.id) ?? -1),
  frames: [],
};
for await (const m of reader.readMessages({ topics: [topic] })) {
  const v = decoder.readMessage(m.data);
  result.frames.push({
    logTime: Number(m.logTime),
    tick: Number(v.stamp.tick),
    station_sf_long: v.bodies[1].specific_force_m_per_s2[2],
    upper_inner_tension: v.segments[1].tension_N,
  });
}
await handle.close();
writeFileSync(outFile, JSON.stringify(result));
