// Bundle the viewer into physcan/viewer/static/ (committed, so an installed physcan needs no Node).
import { build } from 'esbuild';
import { copyFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
// PHYSCAN_VIEWER_OUT builds elsewhere (tests/viewer/test_viewer_build.py compares that build with the committed one)
const out = process.env.PHYSCAN_VIEWER_OUT || join(here, '..', 'physcan', 'viewer', 'static');
mkdirSync(out, { recursive: true });

const common = { bundle: true, format: 'esm', target: 'es2022', minify: true, sourcemap: false,
  legalComments: 'eof', logLevel: 'warning' };
await build({ ...common, entryPoints: [join(here, 'src', 'main.ts')], outfile: join(out, 'viewer.js') });
await build({ ...common, entryPoints: [join(here, 'src', 'audio', 'ModalSynthProcessor.ts')],
  outfile: join(out, 'modal-synth-processor.js') });
// The test hooks, loaded only by a page opened with ?test=1 (main.ts): the scripted API and
// the worklet with the scripted scrape. What a user's page runs does not contain them.
await build({ ...common, entryPoints: [join(here, 'src', 'TestApi.ts')], outfile: join(out, 'test-api.js') });
await build({ ...common, entryPoints: [join(here, 'src', 'testing', 'ScriptedSynthProcessor.ts')],
  outfile: join(out, 'test-synth-processor.js') });
for (const f of ['index.html', 'viewer.css']) copyFileSync(join(here, 'src', f), join(out, f));
console.log(`built ${out}`);
