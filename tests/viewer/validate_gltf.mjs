// Run the Khronos glTF validator (npm gltf-validator) on a .glb; prints its JSON report on stdout.
// usage: node validate_gltf.mjs file.glb
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(resolve(here, '../../viewer/package.json'));
const validator = require('gltf-validator');

const path = process.argv[2];
const report = await validator.validateBytes(new Uint8Array(readFileSync(path)), {
  uri: path, maxIssues: 100, externalResourceFunction: () => Promise.reject(new Error('no external resources')),
});
process.stdout.write(JSON.stringify(report));
