// Bundles the page's script with three.js into one classic script (an IIFE): file:// pages may
// not load module scripts. Run by the build (cmake/UnboltWebManual.cmake): node bundle.mjs OUT.js
import { build } from 'esbuild';

await build({
  entryPoints: [new URL('src/manual.js', import.meta.url).pathname],
  outfile: process.argv[2],
  bundle: true,
  format: 'iife',
  minify: true,
  target: 'es2020',
  legalComments: 'eof',
  logLevel: 'warning',
});
