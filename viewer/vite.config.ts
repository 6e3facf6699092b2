// Builds the viewer into the Python package (src/prtkit/viewer/static/), so users need no Node.js.
// The PRT shading comes from three-prt (js/three-prt, a local-path dependency), compiled here from its
// TypeScript sources, so the viewer needs no prebuilt dist/ and uses exactly the package's code; three.js is
// deduplicated so the bundle holds one copy.
// The build also writes source-hash.txt: SHA-256 over the inputs (sorted relative paths and contents). The
// committed bundle is checked twice in tests/viewer/test_bundle.py: against this input hash, and by rebuilding
// into a temporary folder and comparing every output file's hash.
import { createHash } from 'node:crypto';
import { readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';

const PACKAGE_SRC = '../js/three-prt/src';

function tsFiles(dir: string): string[] {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((e) => e.isFile() && e.name.endsWith('.ts'))
    .map((e) => relative('.', join(e.parentPath, e.name)).split('\\').join('/'));
}

/** Every input of the build, relative to viewer/ (tests/viewer/test_bundle.py lists the same). */
function sourceFiles(): string[] {
  return ['index.html', 'package.json', 'package-lock.json', 'tsconfig.json', 'vite.config.ts',
          '../js/three-prt/package.json', ...tsFiles('src'), ...tsFiles(PACKAGE_SRC)].sort();
}

function sourceHash(): Plugin {
  let outDir = '';
  return {
    name: 'prtkit-source-hash',
    configResolved(config) { outDir = config.build.outDir; },
    closeBundle() {
      const h = createHash('sha256');
      for (const f of sourceFiles()) { h.update(f + '\n'); h.update(readFileSync(f)); }
      writeFileSync(join(outDir, 'source-hash.txt'), h.digest('hex') + '\n');
    },
  };
}

export default defineConfig({
  base: './',
  plugins: [sourceHash()],
  resolve: {
    alias: { 'three-prt': fileURLToPath(new URL(`${PACKAGE_SRC}/index.ts`, import.meta.url)) },
    dedupe: ['three'],
  },
  build: {
    outDir: '../src/prtkit/viewer/static',
    emptyOutDir: true,
    target: 'es2022',
    assetsDir: 'assets',
    chunkSizeWarningLimit: 1500,
  },
});
