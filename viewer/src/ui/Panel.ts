import type { BehaviorData, BehaviorName } from '../model/BehaviorData';
import type { Mode } from '../modes/Mode';
import { OVERLAYS, Overlay, OverlayInfo } from './OverlayColors';

const LACKS: Record<BehaviorName, string> = {
  deformation: 'no deformation in this model (poke is off)',
  contact_texture: 'no contact texture in this model (rub shows no friction)',
  sound: 'no sound in this model (tap and rub are silent)',
};

function range(a: ArrayLike<number>, scale = 1, digits = 3): string {
  if (a.length === 0) return '—';
  let lo = Infinity, hi = -Infinity;
  for (let i = 0; i < a.length; i++) { lo = Math.min(lo, a[i]); hi = Math.max(hi, a[i]); }
  return `${(lo * scale).toPrecision(digits)} – ${(hi * scale).toPrecision(digits)}`;
}

/**
 * The side panel: mode buttons (the current mode always shown), overlay choice, impact
 * speed and rubbing force, the model's figures, what the model lacks, live readouts,
 * the spectrum canvas and the frame-rate meter. Live text nodes are updated in place.
 */
export class Panel {
  readonly root: HTMLElement;
  readonly modeLabel: HTMLElement;
  readonly readout: HTMLElement;
  readonly fps: HTMLElement;
  readonly spectrum: HTMLCanvasElement;
  readonly overlaySelect: HTMLSelectElement;
  readonly speedInput: HTMLInputElement;
  readonly forceInput: HTMLInputElement;
  private readonly figures: HTMLElement;
  private readonly missing: HTMLElement;
  private readonly legend: HTMLElement;
  private readonly status: HTMLElement;
  private readonly modeButtons = new Map<Mode, HTMLButtonElement>();
  onMode: (m: Mode) => void = () => {};
  onOverlay: (o: Overlay) => void = () => {};

  constructor(root: HTMLElement) {
    this.root = root;
    root.innerHTML = `
      <h1>physcan <span id="model-name"></span></h1>
      <div id="status" class="status">loading…</div>
      <div class="modes" role="radiogroup" aria-label="interaction mode"></div>
      <div class="current">mode: <b id="mode"></b></div>
      <label>overlay <select id="overlay"></select></label>
      <div id="legend" class="legend"></div>
      <label>impact speed <input id="speed" type="range" min="0.05" max="3" step="0.05" value="1"> <span id="speed-val">1.00 m/s</span></label>
      <label>rub force <input id="force" type="range" min="0.1" max="5" step="0.1" value="1"> <span id="force-val">1.0 N</span></label>
      <div id="readout" class="readout">—</div>
      <canvas id="spectrum" width="260" height="70" title="live spectrum"></canvas>
      <h2>model</h2><div id="figures" class="figures"></div>
      <div id="missing" class="missing"></div>
      <div class="hint">drop another .glb on the page to open it · <span id="fps">– fps</span></div>`;
    const q = <T extends HTMLElement>(id: string) => root.querySelector<T>(`#${id}`)!;
    this.modeLabel = q('mode');
    this.readout = q('readout');
    this.fps = q('fps');
    this.spectrum = q<HTMLCanvasElement>('spectrum');
    this.overlaySelect = q<HTMLSelectElement>('overlay');
    this.speedInput = q<HTMLInputElement>('speed');
    this.forceInput = q<HTMLInputElement>('force');
    this.figures = q('figures');
    this.missing = q('missing');
    this.legend = q('legend');
    this.status = q('status');
    const modes = root.querySelector('.modes')!;
    for (const m of ['tap', 'poke', 'rub'] as Mode[]) {
      const b = document.createElement('button');
      b.textContent = m;
      b.dataset.mode = m;
      b.addEventListener('click', () => this.onMode(m));
      modes.appendChild(b);
      this.modeButtons.set(m, b);
    }
    for (const o of OVERLAYS) {
      const opt = document.createElement('option');
      opt.value = o;
      opt.textContent = o;
      this.overlaySelect.appendChild(opt);
    }
    this.overlaySelect.addEventListener('change', () => this.onOverlay(this.overlaySelect.value as Overlay));
    this.speedInput.addEventListener('input', () => { q('speed-val').textContent = `${Number(this.speedInput.value).toFixed(2)} m/s`; });
    this.forceInput.addEventListener('input', () => { q('force-val').textContent = `${Number(this.forceInput.value).toFixed(1)} N`; });
  }

  setStatus(text: string, error = false): void {
    this.status.textContent = text;
    this.status.classList.toggle('error', error);
  }

  setMode(m: Mode): void {
    this.modeLabel.textContent = m;
    for (const [k, b] of this.modeButtons) b.classList.toggle('active', k === m);
  }

  setOverlayInfo(info: Map<Overlay, OverlayInfo>, current: Overlay): void {
    for (const opt of Array.from(this.overlaySelect.options)) {
      const i = info.get(opt.value as Overlay);
      opt.disabled = !i?.available;
      opt.textContent = i?.available ? opt.value : `${opt.value} (not in model)`;
    }
    this.overlaySelect.value = current;
    const i = info.get(current);
    this.legend.textContent = !i || current === 'surface' ? '' :
      i.unit || i.hi > i.lo ? `${i.label}: ${i.lo.toPrecision(3)} (purple) … ${i.hi.toPrecision(3)} (yellow) ${i.unit}` : i.label;
  }

  /** Show the model's figures and what it lacks. */
  showModel(m: BehaviorData, file: string): void {
    this.root.querySelector('#model-name')!.textContent = m.name || file;
    const rows: string[] = [];
    const add = (k: string, v: string) => rows.push(`<tr><th>${k}</th><td>${v}</td></tr>`);
    if (m.mesh) {
      const L = m.mesh.levels.length;
      add('mesh', `${m.mesh.levels[L - 1].vertexCount} vertices, ${m.mesh.levels[L - 1].faces.length / 3} triangles, ${L} levels (${m.mesh.source})`);
    }
    const s = m.sound;
    if (s) {
      add('sound', `${s.modeCount} modes at ${s.vertexCount} vertices`);
      add('frequencies', `${range(s.frequencies, 1, 4)} Hz`);
      add('decay rates', `${range(s.decayRates)} 1/s`);
    }
    const c = m.contactTexture;
    if (c) {
      let measured = 0, maxP = 0;
      for (let i = 0; i < c.measured.length; i++) { measured += c.measured[i]; maxP = Math.max(maxP, c.order[i]); }
      add('contact texture', `${c.vertexIds.length} vertices (${measured} rubbed), AR order ≤ ${maxP}, Δ = ${(c.step * 1e3).toPrecision(3)} mm`);
      add('friction μ', range(c.mu));
    }
    const d = m.deformation;
    if (d) {
      let measured = 0;
      for (let i = 0; i < d.measured.length; i++) if (d.measured[i] === 2) measured++;
      add('deformation', `level ${d.level}: ${d.freeCount} free, ${d.fixedIds.length} fixed vertices, ${measured} probed`);
      add("Green's function", `${(d.U.byteLength / 1e6).toFixed(1)} MB`);
    }
    this.figures.innerHTML = `<table>${rows.join('')}</table>`;
    this.missing.innerHTML = m.missing.length === 0 ? '' :
      m.missing.map((b) => `<div class="lack" data-behavior="${b}">${m.version ? LACKS[b] : `no ${b.replace('_', ' ')}: not a physcan model`}</div>`).join('');
    const lacksMode: Record<Mode, boolean> = { tap: !s, poke: !d, rub: !c && !s };
    for (const [k, b] of this.modeButtons) b.title = lacksMode[k] ? 'this model lacks what this mode needs' : '';
  }
}
