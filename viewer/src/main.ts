import type { BehaviorData } from './model/BehaviorData';
import { describeFinding, modelFindings } from './model/ModelCheck';
import type { TestApi } from './TestApi';
import { Viewer } from './Viewer';
import { renderOptionsFrom } from './render/RenderOptions';

/**
 * Entry: build the viewer, load `?model=` (default `model.glb`), accept dropped .glb files.
 * `?test=1` first loads the scripted test API (`test-api.js`, built from TestApi.ts as its own
 * bundle, not part of what a user's page runs) as `window.physcan`.
 */
const canvas = document.querySelector<HTMLCanvasElement>('#view')!;
const panel = document.querySelector<HTMLElement>('#panel')!;
const params = new URLSearchParams(location.search);
const viewer = new Viewer(canvas, panel, new URL('modal-synth-processor.js', document.baseURI).href,
  renderOptionsFrom(params, Viewer.softwareGl()));
viewer.usePhases = params.get('gains') !== 'real';   // ?gains=real: the paper's real-gain model

async function loadTestApi(): Promise<void> {
  if (params.get('test') !== '1') return;
  const url = new URL('test-api.js', document.baseURI).href;
  const mod = (await import(url)) as { TestApi: new (v: Viewer) => TestApi };
  (window as unknown as { physcan: TestApi }).physcan = new mod.TestApi(viewer);
}

/** The model check's findings (ModelCheck.ts) under the panel, one line each, and in the status. */
function showFindings(model: BehaviorData, name: string): void {
  const found = modelFindings(model);
  document.body.dataset.modelFindings = String(found.length);
  let box = panel.querySelector<HTMLElement>('#model-check');
  if (!box) {
    box = document.createElement('div');
    box.id = 'model-check';
    box.className = 'missing';
    panel.appendChild(box);
  }
  box.replaceChildren(...found.map((f) => {
    const line = document.createElement('div');
    line.className = 'lack';
    line.dataset.field = f.field;
    line.textContent = describeFinding(f);      // text, never markup: the file wrote it
    return line;
  }));
  if (found.length) viewer.panel.setStatus(`${name} loaded; the model check found ${found.length} problem(s), listed below`, true);
}

function fail(e: unknown): void {
  const msg = e instanceof Error ? e.message : String(e);
  viewer.panel.setStatus(`could not open the model: ${msg}`, true);
  document.body.dataset.state = 'error';
  console.warn(msg);
}

async function open(source: string | ArrayBuffer, name: string): Promise<void> {
  document.body.dataset.state = 'loading';
  try {
    showFindings(await viewer.load(source, name), name);
    document.body.dataset.state = 'ready';
  } catch (err) {
    fail(err);
  }
}

const url = params.get('model') ?? 'model.glb';
loadTestApi().then(() => open(url, decodeURIComponent(url.split('/').pop() ?? url)), fail);

window.addEventListener('dragover', (e) => { e.preventDefault(); document.body.classList.add('drop'); });
window.addEventListener('dragleave', () => document.body.classList.remove('drop'));
window.addEventListener('drop', async (e) => {
  e.preventDefault();
  document.body.classList.remove('drop');
  const file = e.dataTransfer?.files[0];
  if (!file) return;
  await open(await file.arrayBuffer(), file.name);
});
