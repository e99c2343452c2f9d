import { TestApi } from './TestApi';
import { Viewer } from './Viewer';
import { renderOptionsFrom } from './render/RenderOptions';

/** Entry: build the viewer, load `?model=` (default `model.glb`), accept dropped .glb files. */
const canvas = document.querySelector<HTMLCanvasElement>('#view')!;
const panel = document.querySelector<HTMLElement>('#panel')!;
const params = new URLSearchParams(location.search);
const viewer = new Viewer(canvas, panel, new URL('modal-synth-processor.js', document.baseURI).href,
  renderOptionsFrom(params, Viewer.softwareGl()));
viewer.usePhases = params.get('gains') !== 'real';   // ?gains=real: the paper's real-gain model
const api = new TestApi(viewer);
(window as unknown as { physcan: TestApi }).physcan = api;

function fail(e: unknown): void {
  const msg = e instanceof Error ? e.message : String(e);
  viewer.panel.setStatus(`could not open the model: ${msg}`, true);
  document.body.dataset.state = 'error';
  console.warn(msg);
}

const url = params.get('model') ?? 'model.glb';
viewer.load(url, decodeURIComponent(url.split('/').pop() ?? url))
  .then(() => { document.body.dataset.state = 'ready'; })
  .catch(fail);

window.addEventListener('dragover', (e) => { e.preventDefault(); document.body.classList.add('drop'); });
window.addEventListener('dragleave', () => document.body.classList.remove('drop'));
window.addEventListener('drop', async (e) => {
  e.preventDefault();
  document.body.classList.remove('drop');
  const file = e.dataTransfer?.files[0];
  if (!file) return;
  document.body.dataset.state = 'loading';
  try {
    await viewer.load(await file.arrayBuffer(), file.name);
    document.body.dataset.state = 'ready';
  } catch (err) {
    fail(err);
  }
});
