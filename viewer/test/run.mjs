// Run the viewer's TypeScript unit tests (test/*.test.ts) with Node's built-in test runner:
// each file is bundled by esbuild (types stripped, imports of src/ resolved) into a temporary
// folder, then `node --test` runs the bundles. tests/viewer/test_viewer_units.py calls this.
import { build } from 'esbuild';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = mkdtempSync(join(tmpdir(), 'physcan-viewer-tests-'));
const files = readdirSync(here).filter((f) => f.endsWith('.test.ts'));
try {
  await build({ entryPoints: files.map((f) => join(here, f)), outdir: out, bundle: true, format: 'esm',
    platform: 'node', target: 'node18', outExtension: { '.js': '.mjs' }, logLevel: 'warning' });
  const r = spawnSync(process.execPath, ['--test', ...files.map((f) => join(out, f.replace(/\.ts$/, '.mjs')))],
    { stdio: 'inherit' });
  process.exitCode = r.status ?? 1;
} finally {
  rmSync(out, { recursive: true, force: true });
}
