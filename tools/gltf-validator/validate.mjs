#!/usr/bin/env node
// Run the Khronos glTF-Validator on .glb files.
//
// usage: node validate.mjs MODEL.glb [MORE.glb ...]
// stdout: a JSON array with the validator's report for each file, in argument order.
// stderr: one line per file, "<path>: E errors, W warnings, I infos, H hints".
// exit:   0 when no file has an error or a warning, 1 when one has, 2 on a usage or read failure.
import { readFile } from "node:fs/promises";
import { basename } from "node:path";
import validator from "gltf-validator";

const paths = process.argv.slice(2);
if (paths.length === 0) {
  console.error("usage: node validate.mjs MODEL.glb [MORE.glb ...]");
  process.exit(2);
}

const reports = [];
let failed = false;
for (const path of paths) {
  let bytes;
  try {
    bytes = new Uint8Array(await readFile(path));
  } catch (err) {
    console.error(`${path}: cannot read: ${err.message}`);
    process.exit(2);
  }
  let report;
  try {
    report = await validator.validateBytes(bytes, {
      uri: basename(path),
      maxIssues: 0, // report every issue
      externalResourceFunction: (uri) => Promise.reject(`external resource ${uri}: a .glb model embeds everything`),
    });
  } catch (err) {
    console.error(`${path}: the validator could not parse the file: ${err}`);
    process.exit(2);
  }
  const i = report.issues;
  console.error(`${path}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
  if (i.numErrors > 0 || i.numWarnings > 0) failed = true;
  reports.push(report);
}
process.stdout.write(JSON.stringify(reports, null, 2) + "\n");
process.exit(failed ? 1 : 0);
