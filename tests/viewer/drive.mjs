// Drive headless Chromium (Debian's /usr/bin/chromium) through playwright-core for the viewer tests.
// usage: node drive.mjs spec.json out.json
// spec: {url, width, height, timeoutMs, ready, steps: [{eval: "<async JS body, may return JSON>"} | {screenshot: path}
//        | {drop: {path, name}} | {shiftDrag: [x0, y0, x1, y1]} | {drag: [x0, y0, x1, y1]} (left button)]}
// out:  {results: [...], console: [{type, text}], pageErrors: [...], failedRequests: [...]}
import { createRequire } from 'node:module';
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { openPage } from './chromium.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(resolve(here, '../../viewer/package.json'));
const { chromium } = require('playwright-core');

const spec = JSON.parse(readFileSync(process.argv[2], 'utf8'));
const out = { results: [], console: [], pageErrors: [], failedRequests: [] };
const { page, close } = await openPage(chromium, { width: spec.width || 640, height: spec.height || 480 });
try {
  page.setDefaultTimeout(spec.timeoutMs || 60000);
  page.on('console', (m) => out.console.push({ type: m.type(), text: m.text() }));
  page.on('pageerror', (e) => out.pageErrors.push(String(e)));
  page.on('requestfailed', (r) => out.failedRequests.push(`${r.url()} ${r.failure()?.errorText}`));
  await page.goto(spec.url);
  // spec.ready: a JS expression that is true once the page is ready (default: the prtkit viewer's)
  await page.waitForFunction(spec.ready ?? 'window.prtViewer && (window.prtViewer.ready || window.prtViewer.errors.length)');
  for (const step of spec.steps || []) {
    if (step.eval !== undefined) {
      try {
        out.results.push(await page.evaluate(`(async () => { ${step.eval} })()`));
      } catch (e) {
        out.results.push({ evalError: String(e.message ?? e) });
      }
    } else if (step.screenshot) {
      await page.screenshot({ path: step.screenshot });
      out.results.push(step.screenshot);
    } else if (step.drop) {
      const b64 = readFileSync(step.drop.path).toString('base64');
      out.results.push(await page.evaluate(async ([b64, name]) => {
        const bin = atob(b64); const bytes = new Uint8Array(bin.length);
        for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
        const dt = new DataTransfer();
        dt.items.add(new File([bytes], name));
        const before = window.prtViewer.viewer.probes.length;
        window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
        const t0 = performance.now();
        const msg = document.getElementById('message');
        while (performance.now() - t0 < 30000) {
          await new Promise((r) => setTimeout(r, 50));
          if (window.prtViewer.viewer.probes.length > before) break;
          if (msg.className === 'error' && msg.style.display !== 'none') break;
        }
        return { probes: window.prtViewer.viewer.probes.length - before, message: msg.textContent,
                 messageClass: msg.className, probe: window.prtViewer.viewer.stats.probe };
      }, [b64, step.drop.name]));
    } else if (step.shiftDrag) {
      const [x0, y0, x1, y1] = step.shiftDrag;
      await page.keyboard.down('Shift');
      await page.mouse.move(x0, y0);
      await page.mouse.down();
      await page.mouse.move(x1, y1, { steps: 5 });
      await page.mouse.up();
      await page.keyboard.up('Shift');
      out.results.push(await page.evaluate(() => window.prtViewer.viewer.lightRot));
    } else if (step.drag) {
      const [x0, y0, x1, y1] = step.drag;
      await page.mouse.move(x0, y0);
      await page.mouse.down();
      await page.mouse.move(x1, y1, { steps: 5 });
      await page.mouse.up();
      out.results.push(null);
    }
  }
} finally {
  await close();
  writeFileSync(process.argv[3], JSON.stringify(out));
}
