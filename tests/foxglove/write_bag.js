// A bag in the authors' layout written by Foxglove's libraries from a run's log.csv, so that
// `tacsim replay` of it can be held against the run's own estimate (docs/foxglove.md):
//   node write_bag.js write RUN_DIR OUT.mcap      (@mcap/core McapWriter, ros2msg schemas parsed
//                                                 by @foxglove/rosmsg, CDR payloads written by
//                                                 @foxglove/rosmsg2-serialization MessageWriter)
//   node write_bag.js compare RUN_LOG REPLAY_LOG  (est_valid and est_slip equal, p_SO within 1e-9 m)
// The topics, types and units are docs/rosbag.md's default mapping, written here from that table
// and not from tacsim's writer: cumulative mouse metres (counts x pi D / N of the run's
// scenario.yaml) with x_O = +mouse Y, z_O = +mouse X; /joint_state [d, -theta] named linear and
// revolute at each joint sample; /imu/data the EE attitude Rx(theta) Ry(phi) at each IMU sample;
// /mocap_pose and /wall_pose at the trackball stamp; /planner/in_contact; the X13 trackball, then
// the X19 trackball last in each row.
"use strict";
const fs = require("fs");
const path = require("path");
const { McapWriter, TempBuffer } = require("@mcap/core");
const { parse: parseRosmsg } = require("@foxglove/rosmsg");
const { MessageWriter } = require("@foxglove/rosmsg2-serialization");

const SEPARATOR = "=".repeat(80);
const HEADER = "builtin_interfaces/Time stamp\nstring frame_id";
const TIME = "int32 sec\nuint32 nanosec";
const POINT = "float64 x\nfloat64 y\nfloat64 z";
const QUATERNION = "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1";
const VECTOR3 = "float64 x\nfloat64 y\nfloat64 z";
// the message definitions in rosbag2's concatenated form (the type's fields, then each type used)
function definition(fields, uses) {
  return [fields, ...uses.map(([name, text]) => SEPARATOR + "\nMSG: " + name + "\n" + text)].join("\n");
}
const headerUses = [["std_msgs/Header", HEADER], ["builtin_interfaces/Time", TIME]];
const TYPES = {
  "geometry_msgs/msg/PointStamped": definition("std_msgs/Header header\ngeometry_msgs/Point point",
                                              [...headerUses, ["geometry_msgs/Point", POINT]]),
  "geometry_msgs/msg/PoseStamped": definition("std_msgs/Header header\ngeometry_msgs/Pose pose", [
    ...headerUses, ["geometry_msgs/Pose", "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation"],
    ["geometry_msgs/Point", POINT], ["geometry_msgs/Quaternion", QUATERNION]]),
  "sensor_msgs/msg/JointState": definition(
      "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort",
      headerUses),
  "sensor_msgs/msg/Imu": definition(
      "std_msgs/Header header\ngeometry_msgs/Quaternion orientation\n" +
          "float64[9] orientation_covariance\ngeometry_msgs/Vector3 angular_velocity\n" +
          "float64[9] angular_velocity_covariance\ngeometry_msgs/Vector3 linear_acceleration\n" +
          "float64[9] linear_acceleration_covariance",
      [...headerUses, ["geometry_msgs/Quaternion", QUATERNION], ["geometry_msgs/Vector3", VECTOR3]]),
  "std_msgs/msg/Bool": definition("bool data", []),
};
const TOPICS = [
  ["/trackballX19/position", "geometry_msgs/msg/PointStamped"],
  ["/trackballX13/position", "geometry_msgs/msg/PointStamped"],
  ["/joint_state", "sensor_msgs/msg/JointState"],
  ["/imu/data", "sensor_msgs/msg/Imu"],
  ["/mocap_pose", "geometry_msgs/msg/PoseStamped"],
  ["/wall_pose", "geometry_msgs/msg/PoseStamped"],
  ["/planner/in_contact", "std_msgs/msg/Bool"],
];

function csvRows(file) {
  const lines = fs.readFileSync(file, "utf8").split("\n").filter((l) => l.length > 0);
  const header = lines[0].split(",");
  return lines.slice(1).map((l) => {
    const values = l.split(","), row = {};
    header.forEach((name, i) => (row[name] = values[i]));
    return row;
  });
}

// estimator.<key> of a run's scenario.yaml
function estimatorValue(scenarioText, key) {
  const section = scenarioText.split(/\n(?=estimator:)/)[1] || "";
  const match = section.match(new RegExp("\\n\\s+" + key + ":\\s*([0-9.eE+-]+)"));
  if (!match) throw new Error("scenario.yaml: no estimator." + key);
  return parseFloat(match[1]);
}

const micros = (seconds) => Math.round(parseFloat(seconds) * 1e6);
const stampOf = (us, frame) => ({
  stamp: { sec: Math.floor(us / 1e6), nanosec: (us % 1e6) * 1000 }, frame_id: frame });
const zeros9 = () => new Array(9).fill(0);

// the EE attitude Rx(theta) Ry(phi) as a quaternion (whose gravity angles are phi and theta)
function eeQuaternion(phi, theta) {
  const cx = Math.cos(theta / 2), sx = Math.sin(theta / 2);
  const cy = Math.cos(phi / 2), sy = Math.sin(phi / 2);
  return { x: sx * cy, y: cx * sy, z: sx * sy, w: cx * cy };
}

function pose(row, prefix, us) {
  const v = (c) => parseFloat(row[prefix + c]);
  const q = prefix.replace("_p_", "_q_");
  return { header: stampOf(us, "world"),
           pose: { position: { x: v("x"), y: v("y"), z: v("z") },
                   orientation: { x: parseFloat(row[q + "x"]), y: parseFloat(row[q + "y"]),
                                  z: parseFloat(row[q + "z"]), w: parseFloat(row[q + "w"]) } } };
}

// the driver's cumulative mouse X and Y in metres: x_O = +mouse Y, z_O = +mouse X
function trackball(us, countsX, countsZ, metresPerCount, frame) {
  return { header: stampOf(us, frame), point: { x: parseInt(countsZ, 10) * metresPerCount,
                                                y: parseInt(countsX, 10) * metresPerCount, z: 0 } };
}

async function writeBag(runDir, out) {
  const scenario = fs.readFileSync(path.join(runDir, "scenario.yaml"), "utf8");
  const x19 = Math.PI * estimatorValue(scenario, "ball_diameter_m") /
              estimatorValue(scenario, "counts_per_rev");
  const x13 = Math.PI * estimatorValue(scenario, "second_ball_diameter_m") /
              estimatorValue(scenario, "second_counts_per_rev");
  const buffer = new TempBuffer();
  const writer = new McapWriter({ writable: buffer });
  await writer.start({ profile: "ros2", library: "write_bag.js (@mcap/core)" });
  const channels = {};
  for (const [topic, type] of TOPICS) {
    const text = TYPES[type];
    const schemaId = await writer.registerSchema({ name: type, encoding: "ros2msg",
                                                   data: new TextEncoder().encode(text) });
    const channelId = await writer.registerChannel({ topic, schemaId, messageEncoding: "cdr",
                                                     metadata: new Map() });
    channels[topic] = { channelId, writer: new MessageWriter(parseRosmsg(text, { ros2: true })),
                        sequence: 0 };
  }
  let messages = 0;
  const write = async (topic, logUs, message) => {
    const c = channels[topic];
    const time = BigInt(logUs) * 1000n;
    await writer.addMessage({ channelId: c.channelId, sequence: c.sequence++, logTime: time,
                              publishTime: time, data: c.writer.writeMessage(message) });
    messages++;
  };
  let previous = null;
  for (const row of csvRows(path.join(runDir, "log.csv"))) {
    const now = micros(row.t_s), tb = micros(row.tb_t_s);
    if (!previous || previous.joint_t_s !== row.joint_t_s) {
      await write("/joint_state", now, {
        header: stampOf(micros(row.joint_t_s), ""), name: ["linear", "revolute"],
        position: [parseFloat(row.joint_d_m), -parseFloat(row.joint_theta_rad)],
        velocity: [parseFloat(row.joint_d_vel_mps), -parseFloat(row.joint_theta_vel_radps)],
        effort: [] });
    }
    if (!previous || previous.imu_t_s !== row.imu_t_s) {
      await write("/imu/data", now, {
        header: stampOf(micros(row.imu_t_s), "imu"),
        orientation: eeQuaternion(parseFloat(row.phi_imu_rad), parseFloat(row.theta_imu_rad)),
        orientation_covariance: zeros9(), angular_velocity: { x: 0, y: 0, z: 0 },
        angular_velocity_covariance: zeros9(), linear_acceleration: { x: 0, y: 0, z: 0 },
        linear_acceleration_covariance: zeros9() });
    }
    await write("/mocap_pose", now, pose(row, "mocap_p_WB_", tb));
    await write("/wall_pose", now, pose(row, "mocap_p_W_wall_", tb));
    await write("/planner/in_contact", now, { data: row.in_contact === "1" });
    await write("/trackballX13/position", now,
                trackball(tb, row.tb2_counts_x, row.tb2_counts_z, x13, "trackball_x13"));
    await write("/trackballX19/position", now,
                trackball(tb, row.tb_counts_x, row.tb_counts_z, x19, "trackball"));
    previous = row;
  }
  await writer.end();
  fs.writeFileSync(out, buffer.get());
  console.log(out + ": " + messages + " messages on " + TOPICS.length + " topics written by " +
              "@mcap/core and @foxglove/rosmsg2-serialization");
}

// the replay's estimate against the run's: est_valid and est_slip equal, p_SO within 1e-9 m
function compare(runLog, replayLog) {
  const flown = csvRows(runLog), replayed = csvRows(replayLog);
  if (flown.length !== replayed.length) {
    console.error("FAIL: the replay has " + replayed.length + " rows, the run " + flown.length);
    return 1;
  }
  let worst = 0, valid = 0;
  for (let i = 0; i < flown.length; i++) {
    const a = flown[i], b = replayed[i];
    if (a.est_valid !== b.est_valid || a.est_slip !== b.est_slip) {
      console.error("FAIL: row " + i + " (t = " + a.t_s + " s): est_valid/est_slip " +
                    b.est_valid + "/" + b.est_slip + ", the run " + a.est_valid + "/" + a.est_slip);
      return 1;
    }
    if (a.est_valid === "1") valid++;
    const error = Math.hypot(...["x", "y", "z"].map(
        (c) => parseFloat(a["est_p_SO_" + c]) - parseFloat(b["est_p_SO_" + c])));
    if (!(error <= 1e-9)) {
      console.error("FAIL: row " + i + " (t = " + a.t_s + " s): p_SO is " + error + " m off the run's");
      return 1;
    }
    worst = Math.max(worst, error);
  }
  if (valid === 0) {
    console.error("FAIL: the run has no estimate to compare");
    return 1;
  }
  console.log("replay of the Foxglove-written bag vs the run: " + flown.length + " rows (" + valid +
              " with an estimate), p_SO at most " + worst.toExponential(2) + " m apart");
  return 0;
}

async function main() {
  const [command, a, b] = process.argv.slice(2);
  if (command === "write") return writeBag(a, b);
  if (command === "compare") process.exit(compare(a, b));
  console.error("usage: write_bag.js write RUN_DIR OUT.mcap | compare RUN_LOG REPLAY_LOG");
  process.exit(2);
}

main().catch((e) => {
  console.error("FAIL: " + e.stack);
  process.exit(1);
});
