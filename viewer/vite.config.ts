// Builds the viewer into the Python package (src/prtkit/viewer/static/), so users need no Node.js.
import { defineConfig } from 'vite';

export default defineConfig({
  base: './',
  build: {
    outDir: '../src/prtkit/viewer/static',
    emptyOutDir: true,
    target: 'es2022',
    assetsDir: 'assets',
    chunkSizeWarningLimit: 1500,
  },
});
