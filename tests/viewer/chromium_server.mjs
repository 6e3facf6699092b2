// The test session's shared headless Chromium (see chromium.mjs): prints its websocket endpoint on one line,
// then serves until its stdin closes (tests/conftest.py closes it at the end of the session).
// usage: node chromium_server.mjs
import { createRequire } from 'node:module';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { ARGS, CHROMIUM } from './chromium.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(resolve(here, '../../viewer/package.json'));
const { chromium } = require('playwright-core');

const server = await chromium.launchServer({ executablePath: CHROMIUM, headless: true, args: ARGS });
process.stdout.write(server.wsEndpoint() + '\n');
process.stdin.resume();
process.stdin.on('end', async () => {
  await server.close();
  process.exit(0);
});
