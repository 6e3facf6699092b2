// Builds the viewer into the Python package (src/prtkit/viewer/static/), so users need no Node.js.
// The build also writes source-hash.txt: SHA-256 over the sources (sorted relative paths and contents), which
// tests/viewer compares with the tree to catch a bundle that was not rebuilt (`make viewer`).
import { createHash } from 'node:crypto';
import { readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { defineConfig, type Plugin } from 'vite';

const OUT = '../src/prtkit/viewer/static';

function sourceFiles(): string[] {
  const src = readdirSync('src', { recursive: true, withFileTypes: true })
    .filter((e) => e.isFile() && e.name.endsWith('.ts'))
    .map((e) => relative('.', join(e.parentPath, e.name)).split('\\').join('/'));
  return ['index.html', 'package-lock.json', 'vite.config.ts', ...src].sort();
}

function sourceHash(): Plugin {
  return {
    name: 'prtkit-source-hash',
    closeBundle() {
      const h = createHash('sha256');
      for (const f of sourceFiles()) { h.update(f + '\n'); h.update(readFileSync(f)); }
      writeFileSync(join(OUT, 'source-hash.txt'), h.digest('hex') + '\n');
    },
  };
}

export default defineConfig({
  base: './',
  plugins: [sourceHash()],
  build: {
    outDir: OUT,
    emptyOutDir: true,
    target: 'es2022',
    assetsDir: 'assets',
    chunkSizeWarningLimit: 1500,
  },
});
