// How the test scripts (drive.mjs, tests/export/run_webgl.mjs) get a headless Chromium page (Debian's
// /usr/bin/chromium through playwright-core, WebGL2 on SwiftShader).
//
// Starting Chromium costs about a second (several on a loaded machine) and the suite runs some forty scripts,
// so tests/conftest.py starts one browser per test session (chromium_server.mjs) and hands its endpoint over in
// PRTKIT_CHROMIUM_WS. Each script then opens its own context (no cache, storage, cookies or pages shared with
// any other run, as a fresh profile); without the variable, or if the shared browser is gone, the script
// launches a browser of its own as before (a script run by hand).
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const CHROMIUM = process.env.PRTKIT_CHROMIUM || '/usr/bin/chromium';
export const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
                     '--disable-background-networking', '--disable-component-update', '--disable-sync',
                     '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'];

// {page, close}: a page in a fresh context of the shared browser, or of a browser launched for this run.
// `viewport` ({width, height}) or undefined for playwright's default.
export async function openPage(chromium, viewport) {
  const ws = process.env.PRTKIT_CHROMIUM_WS;
  if (ws) {
    let browser;
    try {
      browser = await chromium.connect(ws, { timeout: 30000 });
      const context = await browser.newContext(viewport ? { viewport } : {});
      const page = await context.newPage();
      return { page, close: async () => { await context.close(); await browser.close(); } };
    } catch (e) {
      if (browser) await browser.close().catch(() => {});
      // fall through: the shared browser is gone, launch one
    }
  }
  const userData = mkdtempSync(join(tmpdir(), 'prtkit-chromium-'));
  const context = await chromium.launchPersistentContext(userData, {
    executablePath: CHROMIUM, headless: true, args: ARGS, ...(viewport ? { viewport } : {}),
  });
  const page = context.pages()[0] ?? await context.newPage();
  return { page, close: async () => { await context.close(); rmSync(userData, { recursive: true, force: true }); } };
}
