#!/usr/bin/env node
// Foxglove's ROS 2 readers over samples the agents put on the wire (ros2_wire_decode_test).
//
//   node decode_check.js <msg dir> <package> <samples.jsonl>
//
// For each message type, the .msg files of <msg dir> are concatenated as rosbag2 stores a
// ROS 2 message definition (the type's own text, then each dependency once, after a line of
// 80 '=' and "MSG: <package>/<Type>"), parsed by @foxglove/rosmsg (ros2: true) and decoded
// by @foxglove/rosmsg2-serialization's MessageReader. Each line of <samples.jsonl> is one
// captured sample: {"topic", "type", "cdr" (hex, encapsulation header included), "cpp"
// (the fields as the C++ generated type decoded them: 64-bit integers as decimal strings,
// doubles exact, NaN/Infinity as strings)}. A sample passes when the decode throws nothing,
// leaves fewer than 4 bytes after the data (CDR end padding) and every field equals the C++
// value (the same keys, doubles compared exactly, -0 included).
// Prints one line per topic; exit 0 when every sample passed, 1 when any failed, 2 on bad
// input. Plain CommonJS for Node 18 and 20.
"use strict";

const fs = require("fs");
const path = require("path");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");

const PRIMITIVES = new Set([
  "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16",
  "int32", "uint32", "int64", "uint64", "string", "wstring",
]);

function usage(msg) {
  process.stderr.write(`decode_check: ${msg}\nusage: node decode_check.js <msg dir> <package> <samples.jsonl>\n`);
  process.exit(2);
}

// The complex types a .msg text uses (its field lines' types that are not primitive).
function dependencies(text, pkg) {
  const deps = [];
  for (const raw of text.split("\n")) {
    const line = raw.replace(/#.*$/, "").trim();
    if (line === "" || line.includes("=")) continue; // blank, comment or constant
    let type = line.split(/\s+/)[0].replace(/\[.*\]$/, "").replace(/<=\d+$/, "");
    if (PRIMITIVES.has(type)) continue;
    if (type.includes("/")) {
      const parts = type.split("/");
      if (parts[0] !== pkg) usage(`type ${type} of another package`);
      type = parts[parts.length - 1];
    }
    deps.push(type);
  }
  return deps;
}

// rosbag2's concatenated definition of `type`: its text, then every dependency once.
function concatenatedDefinition(msgDir, pkg, type) {
  const read = (t) => {
    const file = path.join(msgDir, `${t}.msg`);
    if (!fs.existsSync(file)) usage(`no ${file}`);
    return fs.readFileSync(file, "utf8");
  };
  const root = read(type);
  let text = root;
  const seen = new Set([type]);
  const stack = dependencies(root, pkg);
  while (stack.length > 0) {
    const dep = stack.shift();
    if (seen.has(dep)) continue;
    seen.add(dep);
    const depText = read(dep);
    text += `\n${"=".repeat(80)}\nMSG: ${pkg}/${dep}\n${depText}`;
    stack.push(...dependencies(depText, pkg));
  }
  return text;
}

function hexToBytes(hex) {
  if (typeof hex !== "string" || hex.length % 2 !== 0 || !/^[0-9a-f]*$/.test(hex)) return undefined;
  const out = new Uint8Array(hex.length / 2);
  for (let i = 0; i < out.length; i++) out[i] = parseInt(hex.substr(2 * i, 2), 16);
  return out;
}

const SPECIAL = { NaN: NaN, Infinity: Infinity, "-Infinity": -Infinity };

function show(v) {
  if (typeof v === "bigint") return `${v}n`;
  if (ArrayBuffer.isView(v)) return `[${Array.from(v).join(",")}]`;
  if (typeof v === "number" && Object.is(v, -0)) return "-0";
  return JSON.stringify(v);
}

// Pushes "path: foxglove X, C++ Y" for every difference of `got` (Foxglove) from `want` (C++).
function compare(got, want, where, errors) {
  if (typeof got === "bigint") {
    let ok = false;
    try {
      ok = typeof want === "string" && BigInt(want) === got;
    } catch (e) {
      ok = false;
    }
    if (!ok) errors.push(`${where}: foxglove ${show(got)}, C++ ${show(want)}`);
  } else if (typeof got === "number") {
    const w = typeof want === "string" && want in SPECIAL ? SPECIAL[want] : want;
    if (typeof w !== "number" || !Object.is(got, w)) errors.push(`${where}: foxglove ${show(got)}, C++ ${show(want)}`);
  } else if (typeof got === "boolean" || typeof got === "string") {
    if (got !== want) errors.push(`${where}: foxglove ${show(got)}, C++ ${show(want)}`);
  } else if (ArrayBuffer.isView(got) || Array.isArray(got)) {
    if (!Array.isArray(want) || want.length !== got.length) {
      errors.push(`${where}: foxglove ${show(got)}, C++ ${show(want)}`);
      return;
    }
    for (let i = 0; i < got.length; i++) compare(got[i], want[i], `${where}[${i}]`, errors);
  } else if (got !== null && typeof got === "object") {
    if (want === null || typeof want !== "object" || Array.isArray(want)) {
      errors.push(`${where}: foxglove an object, C++ ${show(want)}`);
      return;
    }
    const gk = Object.keys(got);
    const wk = Object.keys(want);
    if (gk.join(",") !== wk.join(",")) errors.push(`${where}: fields foxglove [${gk}], C++ [${wk}]`);
    for (const k of gk) if (k in want) compare(got[k], want[k], where === "" ? k : `${where}.${k}`, errors);
  } else {
    errors.push(`${where}: foxglove ${show(got)} of an unexpected kind`);
  }
}

function main(argv) {
  if (argv.length !== 3) usage("expected 3 arguments");
  const [msgDir, pkg, samplesFile] = argv;
  if (!fs.existsSync(samplesFile)) usage(`no ${samplesFile}`);
  const readers = new Map();
  const stats = new Map();
  const lines = fs.readFileSync(samplesFile, "utf8").split("\n").filter((l) => l !== "");
  if (lines.length === 0) usage(`${samplesFile} has no samples`);
  for (const line of lines) {
    let s;
    try {
      s = JSON.parse(line);
    } catch (e) {
      usage(`a line of ${samplesFile} is not JSON: ${e.message}`);
    }
    const bytes = hexToBytes(s.cdr);
    if (typeof s.topic !== "string" || typeof s.type !== "string" || bytes === undefined || bytes.length < 4) {
      usage(`a sample without topic, type or CDR bytes in ${samplesFile}`);
    }
    if (!readers.has(s.type)) {
      let reader;
      try {
        reader = new MessageReader(parse(concatenatedDefinition(msgDir, pkg, s.type), { ros2: true }));
      } catch (e) {
        reader = e;
      }
      readers.set(s.type, reader);
    }
    const key = `${s.type} ${s.topic}`;
    if (!stats.has(key)) stats.set(key, { n: 0, failed: 0, maxTrailing: 0, first: [] });
    const st = stats.get(key);
    st.n++;
    const reader = readers.get(s.type);
    const errors = [];
    if (reader instanceof Error) {
      errors.push(`definition: ${reader.message}`);
    } else {
      try {
        const msg = reader.readMessage(bytes);
        const trailing = bytes.length - reader.lastReadByteLength();
        st.maxTrailing = Math.max(st.maxTrailing, trailing);
        if (trailing >= 4) errors.push(`${trailing} bytes after the decoded data (of ${bytes.length})`);
        compare(msg, s.cpp, "", errors);
      } catch (e) {
        errors.push(`decode threw: ${e.message}`);
      }
    }
    if (errors.length > 0) {
      st.failed++;
      if (st.first.length === 0) st.first = errors.slice(0, 4);
    }
  }
  let failed = 0;
  for (const [key, st] of [...stats.entries()].sort()) {
    if (st.failed === 0) {
      console.log(`ok   ${key}: ${st.n} samples decoded, every field equal, trailing bytes <= ${st.maxTrailing}`);
    } else {
      failed++;
      console.log(`FAIL ${key}: ${st.failed} of ${st.n} samples differ; first: ${st.first.join("; ")}`);
    }
  }
  console.log(`${failed === 0 ? "PASS" : "FAIL"}: ${lines.length} samples, ${stats.size} topics, ${failed} failing`);
  return failed === 0 ? 0 : 1;
}

process.exitCode = main(process.argv.slice(2));
