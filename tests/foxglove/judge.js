// The Foxglove judge of what tacsim writes (docs/foxglove.md): Foxglove's own libraries read
// run.mcap and an exported rosbag MCAP.
//   node judge.js RUN_DIR RUN_MCAP BAG_MCAP    (modules from NODE_PATH: @mcap/core,
//                                              @foxglove/schemas, @foxglove/rosmsg,
//                                              @foxglove/rosmsg2-serialization,
//                                              @foxglove/wasm-zstd)
// run.mcap: the stream reader checks every record (magic, CRCs, zstd chunks decompressed with
// Foxglove's own zstd); the indexed reader finds a Chunk Index per chunk (as many as the
// Statistics count), reads every message through the Message Indexes (per channel the
// Statistics' count and the stream's, in log-time order) and a time-range query and a topic
// query give exactly the messages in that range; the data section CRC is checked; every schema is one of
// Foxglove's published schemas with the same fields and required lists (or tacsim.LogRow with
// one number per log.csv column); every message parses as JSON and has its schema's required
// fields; the topic counts equal log.csv's rows, events.csv's events and fault windows; the
// summary's statistics equal the messages read. The bag: every schema is a non-empty ros2msg
// definition that @foxglove/rosmsg parses, and every message decodes with it. The X19 tip carried
// through the plate and body frames is the log's true_p_WO.
"use strict";
const fs = require("fs");
const path = require("path");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const foxgloveJsonSchemas = require("@foxglove/schemas/jsonschema");
const { parse: parseRosmsg } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");
const { crc32 } = require("@foxglove/crc");
const zstd = require("@foxglove/wasm-zstd");

// chunk decompression as Foxglove does it (its wasm build of zstd)
const decompressHandlers = {
  zstd: (buffer, decompressedSize) => zstd.decompress(buffer, Number(decompressedSize)),
};

let failures = 0;
function check(ok, what) {
  if (!ok) {
    failures++;
    console.error("FAIL: " + what);
  }
}

function readRecords(file) {
  const reader = new McapStreamReader({ validateCrcs: true, decompressHandlers });
  reader.append(new Uint8Array(fs.readFileSync(file)));
  const records = [];
  for (let r; (r = reader.nextRecord()); ) records.push(r);
  check(reader.done(), file + ": the stream reader did not reach the end magic");
  return records;
}

// properties and required lists, recursively, without descriptions
function shape(schema) {
  if (Array.isArray(schema)) return schema.map(shape);
  if (schema && typeof schema === "object") {
    const out = {};
    for (const key of Object.keys(schema).sort()) {
      if (key === "description" || key === "$comment") continue;
      out[key] = shape(schema[key]);
    }
    return out;
  }
  return schema;
}

function requiredFieldsPresent(schema, value, where) {
  if (!schema || schema.type !== "object") return;
  check(value !== null && typeof value === "object", where + ": not an object");
  if (value === null || typeof value !== "object") return;
  for (const key of schema.required || []) {
    check(key in value, where + ": field " + key + " missing");
  }
  for (const [key, sub] of Object.entries(schema.properties || {})) {
    if (!(key in value)) continue;
    if (sub.type === "object") requiredFieldsPresent(sub, value[key], where + "." + key);
    if (sub.type === "array" && Array.isArray(value[key]) && value[key].length > 0) {
      requiredFieldsPresent(sub.items, value[key][0], where + "." + key + "[0]");
    }
    if (sub.type === "number") check(typeof value[key] === "number", where + "." + key + ": not a number");
  }
}

// a FrameTransform applied to a point of its child frame: R(q) p + t
function apply(transform, p) {
  const { x, y, z, w } = transform.rotation, t = transform.translation;
  const tx = 2 * (y * p.z - z * p.y), ty = 2 * (z * p.x - x * p.z), tz = 2 * (x * p.y - y * p.x);
  return { x: p.x + w * tx + (y * tz - z * ty) + t.x, y: p.y + w * ty + (z * tx - x * tz) + t.y,
           z: p.z + w * tz + (x * ty - y * tx) + t.z };
}

function csvRows(file) {
  const lines = fs.readFileSync(file, "utf8").split("\n").filter((l) => l.length > 0);
  const header = lines[0].split(",");
  return { header, rows: lines.slice(1).map((l) => l.split(",")) };
}

function judgeRunMcap(runDir, file) {
  const records = readRecords(file);
  const schemas = new Map(), channels = new Map(), counts = new Map(), decoded = new Map();
  let statistics = null, messages = 0;
  const log = csvRows(path.join(runDir, "log.csv"));
  for (const r of records) {
    if (r.type === "Schema") {
      schemas.set(r.id, r);
      check(r.encoding === "jsonschema", r.name + ": encoding " + r.encoding);
      const ours = JSON.parse(new TextDecoder().decode(r.data));
      if (r.name === "tacsim.LogRow") {
        check(JSON.stringify(Object.keys(ours.properties)) === JSON.stringify(log.header),
              "tacsim.LogRow: properties are not log.csv's columns");
      } else {
        const published = foxgloveJsonSchemas[r.name.replace(/^foxglove\./, "")];
        check(published !== undefined, r.name + ": not a published Foxglove schema");
        if (published) {
          check(JSON.stringify(shape(ours)) === JSON.stringify(shape(published)),
                r.name + ": fields differ from @foxglove/schemas");
        }
      }
    } else if (r.type === "Channel") {
      channels.set(r.id, r);
      check(r.messageEncoding === "json", r.topic + ": message encoding " + r.messageEncoding);
    } else if (r.type === "Message") {
      messages++;
      const channel = channels.get(r.channelId);
      const schema = JSON.parse(new TextDecoder().decode(schemas.get(channel.schemaId).data));
      let value = null;
      try {
        value = JSON.parse(new TextDecoder().decode(r.data));
      } catch (e) {
        check(false, channel.topic + ": message does not parse as JSON: " + e.message);
      }
      if (value !== null) requiredFieldsPresent(schema, value, channel.topic);
      counts.set(channel.topic, (counts.get(channel.topic) || 0) + 1);
      if (!decoded.has(channel.topic)) decoded.set(channel.topic, []);
      decoded.get(channel.topic).push({ value, logTime: r.logTime });
    } else if (r.type === "Statistics") {
      statistics = r;
    }
  }
  const n = (topic) => counts.get(topic) || 0;
  const rows = log.rows.length;
  for (const topic of ["/tacsim/log", "/tacsim/tf/body", "/tacsim/tf/plate", "/tacsim/tf/wall"]) {
    check(n(topic) === rows, topic + ": " + n(topic) + " messages for " + rows + " log rows");
  }
  // the contact phase: rows from t_c (the first contact_detected event) on
  const events = csvRows(path.join(runDir, "events.csv")).rows;
  const faultEvents = events.filter((e) => e[1] === "fault_start" || e[1] === "fault_stop");
  const contactEvent = events.find((e) => e[1] === "contact_detected");
  const tc = contactEvent ? parseFloat(contactEvent[0]) : Infinity;
  const col = (name) => log.header.indexOf(name);
  const phaseRows = log.rows.filter((r) => parseFloat(r[col("t_s")]) >= tc - 1e-9);
  const validRows = phaseRows.filter((r) => r[col("est_valid")] === "1");
  check(n("/tacsim/tcp/true") === phaseRows.length, "/tacsim/tcp/true: " + n("/tacsim/tcp/true") +
        " for " + phaseRows.length + " contact-phase rows");
  check(n("/tacsim/body/true") === phaseRows.length, "/tacsim/body/true count");
  check(n("/tacsim/tcp/estimate") === validRows.length, "/tacsim/tcp/estimate: " +
        n("/tacsim/tcp/estimate") + " for " + validRows.length + " rows with est_valid");
  check(n("/tacsim/body/estimate") === validRows.length, "/tacsim/body/estimate count");
  check(n("/tacsim/events") === events.length, "/tacsim/events: " + n("/tacsim/events") +
        " for " + events.length + " events");
  check(n("/tacsim/faults") === faultEvents.length, "/tacsim/faults: " + n("/tacsim/faults") +
        " for " + faultEvents.length + " fault window edges");
  check(n("/tacsim/scene") >= 1, "/tacsim/scene: no SceneUpdate");
  // the physical truth per row; the motion capture per row the vehicle received it (not while a
  // mocap_dropout fault window, named by events.csv, holds its bit of fault_flags)
  let dropoutBits = 0;
  for (const e of faultEvents) {
    const m = /^faults\[(\d+)\] mocap_dropout/.exec(e.slice(2).join(","));
    if (m) dropoutBits |= 1 << Number(m[1]);
  }
  const received = log.rows.filter((r) => (parseInt(r[col("fault_flags")]) & dropoutBits) === 0);
  for (const topic of ["/tacsim/truth/body", "/tacsim/truth/tcp", "/tacsim/truth/wall"]) {
    check(n(topic) === rows, topic + ": " + n(topic) + " messages for " + rows + " log rows");
  }
  for (const topic of ["/tacsim/mocap/body", "/tacsim/mocap/wall"]) {
    check(n(topic) === received.length, topic + ": " + n(topic) + " messages for " +
          received.length + " rows with the motion capture received");
  }
  check(n("/tacsim/tcp/physical") === phaseRows.length, "/tacsim/tcp/physical count");
  // each carries its own columns of the log (the measurement equals the truth only where the
  // scenario's motion capture has neither noise nor latency)
  const samePosition = (message, row, prefix) => {
    const p = message.value.pose.position;
    return p.x === parseFloat(row[col(prefix + "_x")]) &&
           p.y === parseFloat(row[col(prefix + "_y")]) && p.z === parseFloat(row[col(prefix + "_z")]);
  };
  const positions = [["/tacsim/truth/body", log.rows, "true_p_WB"],
                     ["/tacsim/truth/tcp", log.rows, "true_p_WO"],
                     ["/tacsim/truth/wall", log.rows, "true_p_W_wall"],
                     ["/tacsim/mocap/body", received, "mocap_p_WB"],
                     ["/tacsim/mocap/wall", received, "mocap_p_W_wall"]];
  for (const [topic, topicRows, prefix] of positions) {
    const got = decoded.get(topic) || [];
    const bad = got.findIndex((m, i) => !samePosition(m, topicRows[i], prefix) ||
                                        m.value.frame_id !== "world" ||
                                        m.logTime !== BigInt(Math.round(parseFloat(topicRows[i][0]) * 1e6)) * 1000n);
    check(bad < 0, topic + ": message " + bad + " is not the log's " + prefix + " of its row");
  }
  const contact = phaseRows.length > 0 ? 1 : 0;
  for (const topic of ["/tacsim/tf/S", "/tacsim/path/tcp_true", "/tacsim/path/tcp_estimate",
                       "/tacsim/path/body_true", "/tacsim/path/body_estimate",
                       "/tacsim/path/tcp_physical"]) {
    check(n(topic) === contact, topic + ": " + n(topic) + " messages, expected " + contact);
  }
  if (contact) {
    const poses = decoded.get("/tacsim/path/tcp_true")[0].value.poses.length;
    check(poses === phaseRows.length, "/tacsim/path/tcp_true: " + poses + " poses");
    const estimate = decoded.get("/tacsim/path/tcp_estimate")[0].value.poses;
    const last = validRows[validRows.length - 1];
    const p = estimate[estimate.length - 1].position;
    check(Math.abs(p.x - parseFloat(last[col("est_p_SO_x")])) < 1e-12 &&
          Math.abs(p.z - parseFloat(last[col("est_p_SO_z")])) < 1e-12,
          "/tacsim/path/tcp_estimate: its last pose is not the log's last estimate");
  }
  // every log.csv value is the /tacsim/log field, and the log time the row's t_s
  const logged = decoded.get("/tacsim/log") || [];
  for (let i = 0; i < Math.min(rows, logged.length); i++) {
    for (let c = 0; c < log.header.length; c++) {
      const want = parseFloat(log.rows[i][c]);
      if (logged[i].value[log.header[c]] !== want) {
        check(false, "/tacsim/log row " + i + " " + log.header[c] + ": " +
              logged[i].value[log.header[c]] + " != " + want);
        i = rows;
        break;
      }
    }
  }
  const entities = decoded.get("/tacsim/scene")[0].value.entities.map((e) => e.id).sort();
  check(JSON.stringify(entities) === JSON.stringify(["end_effector", "vehicle", "wall"]),
        "/tacsim/scene entities: " + entities);
  const scene = decoded.get("/tacsim/scene")[0].value.entities;
  const ee = scene.find((e) => e.id === "end_effector");
  check(ee && ee.spheres.length === 2 && ee.frame_id === "plate", "two trackballs in frame plate");
  const vehicle = scene.find((e) => e.id === "vehicle");
  check(vehicle && vehicle.cylinders.length >= 4, "four rotor disks");
  // the X19 ball's tip (its sphere's lowest point along y_E) carried through /tacsim/tf/plate and
  // /tacsim/tf/body is the simulated tip true_p_WO of the same row
  if (ee && ee.spheres.length === 2) {
    const ball = ee.spheres[0];
    const tip = { x: ball.pose.position.x, y: ball.pose.position.y - ball.size.y / 2,
                  z: ball.pose.position.z };
    const bodies = decoded.get("/tacsim/tf/body"), plates = decoded.get("/tacsim/tf/plate");
    let worst = 0;
    for (let i = 0; i < rows; i++) {
      const inBody = apply(plates[i].value, tip), inWorld = apply(bodies[i].value, inBody);
      const row = logged[i].value;
      worst = Math.max(worst, Math.hypot(inWorld.x - row.true_p_WO_x, inWorld.y - row.true_p_WO_y,
                                         inWorld.z - row.true_p_WO_z));
    }
    check(worst < 1e-9, "the X19 tip through the frames is " + worst + " m from true_p_WO");
    console.log("X19 tip through the frames vs true_p_WO: " + worst.toExponential(2) + " m");
  }
  check(statistics !== null, "no Statistics record in the summary");
  if (statistics) {
    check(Number(statistics.messageCount) === messages, "Statistics.messageCount " +
          statistics.messageCount + " != " + messages + " messages read");
    for (const [id, channel] of channels) {
      check(Number(statistics.channelMessageCounts.get(id) || 0n) === n(channel.topic),
            "Statistics count of " + channel.topic);
    }
  }
  console.log(file + ": " + records.length + " records, " + messages + " messages, " +
              schemas.size + " schemas, " + channels.size + " channels: " +
              [...counts].map(([t, c]) => t + " " + c).join(", "));
}

function judgeBag(file) {
  const records = readRecords(file);
  const readers = new Map(), channels = new Map();
  let messages = 0;
  for (const r of records) {
    if (r.type === "Schema") {
      const text = new TextDecoder().decode(r.data);
      check(r.encoding === "ros2msg", r.name + ": schema encoding " + r.encoding);
      check(text.length > 0, r.name + ": empty message definition");
      try {
        readers.set(r.id, new MessageReader(parseRosmsg(text, { ros2: true })));
      } catch (e) {
        check(false, r.name + ": definition does not parse: " + e.message);
      }
    } else if (r.type === "Channel") {
      channels.set(r.id, r);
    } else if (r.type === "Message") {
      const channel = channels.get(r.channelId);
      const reader = readers.get(channel.schemaId);
      if (!reader) continue;
      try {
        const m = reader.readMessage(r.data);
        if (channel.topic !== "/planner/in_contact") {
          check(m.header && m.header.stamp && typeof m.header.stamp.sec === "number",
                channel.topic + ": no header stamp");
        }
        messages++;
      } catch (e) {
        check(false, channel.topic + ": message does not decode: " + e.message);
      }
    }
  }
  check(messages > 0, file + ": no message decoded");
  console.log(file + ": " + readers.size + " ros2msg schemas, " + messages + " messages decoded");
}

// the file as an indexed reader sees it: footer, summary CRC, statistics, channels and the chunk
// indexes; every message read through the Message Indexes; a time-range and a topic query
async function judgeIndexed(file) {
  const buf = fs.readFileSync(file);
  const readable = {
    size: async () => BigInt(buf.length),
    read: async (offset, length) =>
      new Uint8Array(buf.buffer, buf.byteOffset + Number(offset), Number(length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const stats = reader.statistics;
  check(stats !== undefined, file + ": the indexed reader finds no statistics");
  check(reader.channelsById.size > 0 && reader.schemasById.size > 0,
        file + ": the indexed reader finds no channels or schemas in the summary");
  if (!stats) return;
  // the data section's CRC: every byte before the DataEnd record (13 bytes before the summary)
  const dataEnd = Number(reader.footer.summaryStart) - 13;
  check(buf[dataEnd] === 0x0f, file + ": no DataEnd record before the summary");
  check(reader.dataSectionCrc === crc32(buf.subarray(0, dataEnd)),
        file + ": DataEnd's data section CRC " + reader.dataSectionCrc + " is not the data's");
  const chunks = reader.chunkIndexes;
  check(chunks.length > 0, file + ": no Chunk Index in the summary (the messages are not indexed)");
  check(Number(stats.chunkCount) === chunks.length, file + ": Statistics count " +
        stats.chunkCount + " chunks, the summary indexes " + chunks.length);
  for (const c of chunks) {
    check(c.messageIndexOffsets.size > 0, file + ": a chunk without Message Index offsets");
    check(c.messageStartTime <= c.messageEndTime, file + ": a chunk's times are reversed");
  }
  const key = (m) => m.logTime + "/" + m.channelId + "/" + m.sequence;
  const all = [];
  for await (const m of reader.readMessages()) all.push(m);
  check(all.length === Number(stats.messageCount), file + ": the index gives " + all.length +
        " messages, the Statistics count " + stats.messageCount);
  const perChannel = new Map();
  for (const m of all) perChannel.set(m.channelId, (perChannel.get(m.channelId) || 0) + 1);
  for (const [id, channel] of reader.channelsById) {
    const stated = Number(stats.channelMessageCounts.get(id) || 0n);
    check((perChannel.get(id) || 0) === stated, file + ": " + channel.topic + ": " +
          (perChannel.get(id) || 0) + " messages through the index, the Statistics count " + stated);
  }
  for (let i = 1; i < all.length; i++) {
    if (all[i].logTime < all[i - 1].logTime) {
      check(false, file + ": the indexed reader's messages are not in log-time order");
      break;
    }
  }
  // the middle third of the time range, and within it one topic
  const t0 = stats.messageStartTime, span = stats.messageEndTime - stats.messageStartTime;
  const startTime = t0 + span / 3n, endTime = t0 + (2n * span) / 3n;
  const inRange = all.filter((m) => m.logTime >= startTime && m.logTime <= endTime);
  const ranged = [];
  for await (const m of reader.readMessages({ startTime, endTime })) ranged.push(m);
  check(inRange.length > 0 && inRange.length < all.length, file + ": the test range holds " +
        inRange.length + " of " + all.length + " messages");
  check(JSON.stringify(ranged.map(key).sort()) === JSON.stringify(inRange.map(key).sort()),
        file + ": the time-range query gives " + ranged.length + " messages, the range holds " +
        inRange.length);
  const topic = [...reader.channelsById.values()].sort((a, b) =>
    (perChannel.get(b.id) || 0) - (perChannel.get(a.id) || 0))[0].topic;
  const onTopic = inRange.filter((m) => reader.channelsById.get(m.channelId).topic === topic);
  let queried = 0;
  for await (const m of reader.readMessages({ startTime, endTime, topics: [topic] })) {
    check(reader.channelsById.get(m.channelId).topic === topic, "topic query: other topic");
    queried++;
  }
  check(queried === onTopic.length && queried > 0, file + ": the query of " + topic +
        " in the range gives " + queried + " messages, the range holds " + onTopic.length);
  console.log(file + ": " + chunks.length + " chunks (" + [...new Set(chunks.map((c) =>
    c.compression || "none"))].join(", ") + "), " + all.length + " messages through the index, " +
    ranged.length + " in [" + startTime + ", " + endTime + "] ns, " + queried + " of them on " +
    topic);
}

async function main() {
  const [runDir, runMcap, bagMcap] = process.argv.slice(2);
  await zstd.isLoaded;
  judgeRunMcap(runDir, runMcap);
  await judgeIndexed(runMcap);
  if (bagMcap) {
    judgeBag(bagMcap);
    await judgeIndexed(bagMcap);
  }
  if (failures > 0) {
    console.error(failures + " check(s) failed");
    process.exit(1);
  }
  console.log("foxglove judge: ok");
}

main().catch((e) => {
  console.error("FAIL: " + e.stack);
  process.exit(1);
});
