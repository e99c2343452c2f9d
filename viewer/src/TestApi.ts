import type { Mode } from './modes/Mode';
import type { PokeMode } from './modes/PokeMode';
import type { RubMode } from './modes/RubMode';
import { ContactSolver } from './physics/ContactSolver';
import { PortableRng } from './physics/PortableRng';
import { RngNoise } from './physics/NoiseSource';
import { TextureRenderer } from './physics/TextureRenderer';
import type { Overlay } from './ui/OverlayColors';
import { renderOffline } from './testing/OfflineRender';
import type { Viewer } from './Viewer';

function toBase64(a: Float32Array | Float64Array): string {
  const b = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
  let s = '';
  for (let i = 0; i < b.length; i += 0x8000) s += String.fromCharCode(...b.subarray(i, i + 0x8000));
  return btoa(s);
}

/**
 * `window.physcan`: scripted access for the browser tests and the benchmark — the same
 * code paths the pointer uses, with inputs and outputs as plain data (arrays as base64
 * little-endian bytes). Its own bundle (test-api.js), loaded only by a page opened with
 * `?test=1` (main.ts); a user's page does not run it.
 */
export class TestApi {
  constructor(readonly viewer: Viewer) {}

  state(): { mode: Mode; overlay: Overlay; missing: string[]; name: string; fps: number } {
    const v = this.viewer;
    return { mode: v.mode, overlay: v.overlay, missing: v.model?.missing ?? [], name: v.model?.name ?? '', fps: v.fps.fps };
  }

  setMode(m: Mode): void { this.viewer.setMode(m); }

  private wave: Float32Array<ArrayBuffer> | null = null;

  /** The live audio: context state and rate, strikes sent, and the peak |sample| of the
   * AnalyserNode's latest window (what is playing now, in output units). */
  audioState(): { state: string; sampleRate: number; strikes: number; peak: number } {
    const a = this.viewer.audio, an = a.analyser;
    let peak = 0;
    if (an) {
      if (!this.wave || this.wave.length !== an.fftSize) this.wave = new Float32Array(an.fftSize);
      an.getFloatTimeDomainData(this.wave);
      for (let i = 0; i < this.wave.length; i++) peak = Math.max(peak, Math.abs(this.wave[i]));
    }
    return { state: a.ctx?.state ?? 'none', sampleRate: a.ctx?.sampleRate ?? 0, strikes: a.strikes, peak };
  }
  setOverlay(o: Overlay): void { this.viewer.setOverlay(o); }

  /** A strike through an OfflineAudioContext: (T,) float32 Pa as base64. */
  async tapOffline(face: number[], bary: number[], impulseNs: number, widthS: number, durationS: number,
    fs: number): Promise<string> {
    const v = this.viewer;
    if (!v.gainField || !v.model?.sound) throw new Error('no sound in this model');
    const c = v.contactGains!.at(face[0], face[1], face[2], bary[0], bary[1], bary[2]);
    const snd = v.model.sound;
    const y = await renderOffline(v.processorUrl, Math.round(durationS * fs), fs, {
      scale: 1, seed: 1, model: { type: 'model', frequencies: snd.frequencies, decayRates: snd.decayRates },
      strike: { type: 'strike', gains: Float32Array.from(c.re), gainsIm: c.im ? Float32Array.from(c.im) : null, widthS, impulseNs },
    });
    return toBase64(y);
  }

  /**
   * Step the contact solver along probe centres (T·3 m, flattened) from no contact:
   * forces (T·3) N and every step's u (T·3n) m as f64 base64, active-set sizes and sorted sets.
   */
  poke(centres: number[], radius: number | null, maxContacts: number): { force: number[]; u: string; active: number[]; sets: number[][]; n: number } {
    const v = this.viewer;
    if (!v.model?.deformation || !v.model.mesh) throw new Error('no deformation in this model');
    const s = new ContactSolver(v.model.deformation, v.model.mesh, radius ?? undefined, maxContacts);
    const T = centres.length / 3;
    const us = new Float64Array(T * 3 * s.n);
    const force: number[] = [], active: number[] = [], sets: number[][] = [];
    for (let t = 0; t < T; t++) {
      const f = s.step(centres[3 * t], centres[3 * t + 1], centres[3 * t + 2], true);
      force.push(f[0], f[1], f[2]);
      active.push(s.s);
      sets.push(Array.from(s.S.subarray(0, s.s)).sort((a, b) => a - b));
      us.set(s.u, t * 3 * s.n);
    }
    return { force, u: toBase64(us), active, sets, n: s.n };
  }

  /**
   * A scripted scrape through an OfflineAudioContext: per contact block (starts, samples) the
   * mesh face (gains) and the texture face (vertex ids the texture rows are looked up by) with
   * barycentric weights; per-sample speeds (m/s); normal force (N); the roughness seed.
   * Returns (frames,) float32 Pa as base64.
   */
  async scrapeOffline(starts: number[], faces: number[][], texFaces: number[][], bary: number[][], speeds: number[],
    force: number, seed: number, frames: number, fs: number): Promise<string> {
    const v = this.viewer, snd = v.model?.sound, tex = v.model?.contactTexture;
    if (!v.gainField || !snd || !tex) throw new Error('a scrape needs sound and a contact texture');
    const nb = starts.length, N = snd.modeCount;
    const mix = new TextureRenderer(tex, new RngNoise(seed), v.textureRows);   // only its contact() mixing is used
    const P = mix.P;
    const script = {
      starts: Int32Array.from(starts), gains: new Float32Array(nb * N),
      gainsIm: new Float32Array(v.contactGains!.im ? nb * N : 0), a: new Float64Array(nb * P), order: P,
      mu: new Float64Array(nb), sigma: new Float64Array(nb), speeds: Float64Array.from(speeds), force, step: mix.step,
    };
    for (let b = 0; b < nb; b++) {
      if (starts[b] % 128 !== 0) throw new Error(`scrape block ${b} starts at sample ${starts[b]}; must be a multiple of 128`);
      const f = faces[b], t = texFaces[b], w = bary[b];
      const c = v.contactGains!.at(f[0], f[1], f[2], w[0], w[1], w[2]);
      script.gains.set(c.re, b * N);
      if (c.im) script.gainsIm.set(c.im, b * N);
      mix.contact(t[0], t[1], t[2], w[0], w[1], w[2]);
      script.a.set(mix.a, b * P);
      script.mu[b] = mix.mu;
      script.sigma[b] = mix.sigma;
    }
    const scripted = new URL('test-synth-processor.js', v.processorUrl).href;   // the shipped worklet + the script
    return toBase64(await renderOffline(scripted, frames, fs, {
      scale: 1, seed, model: { type: 'model', frequencies: snd.frequencies, decayRates: snd.decayRates }, scrapeScript: script,
    }));
  }

  /** Show a poke on screen: free vertex `j` pushed `depth` m (mode switches to poke). */
  showPoke(j: number, depth: number): void {
    const v = this.viewer;
    v.setMode('poke');
    const p = v.handlers.poke as PokeMode;
    p.grab(j);
    p.push(depth);
  }

  /** The μ_e sequence for a contact path (model vertex ids; a vertex without a texture model
   * uses the nearest textured one, as physcan.sound.render does) from the portable generator
   * seeded with `seed` (the same stream physcan.contact_texture.render draws for that seed). */
  rub(seed: number, faces: number[][], bary: number[][], distances: number[]): number[] {
    const tex = this.viewer.model?.contactTexture;
    if (!tex) throw new Error('no contact texture in this model');
    const r = new TextureRenderer(tex, new RngNoise(seed), this.viewer.textureRows);
    const out: number[] = [];
    for (let t = 0; t < distances.length; t++) {
      const f = faces[t], b = bary[t];
      out.push(r.stepTexture(f[0], f[1], f[2], b[0], b[1], b[2], distances[t]));
    }
    return out;
  }

  /** `count` integers then `count` normals from PortableRng(seed) (cross-language check). */
  rngSample(seed: number, count: number): { ints: number[]; normals: number[] } {
    const r = new PortableRng(seed);
    const ints: number[] = [], normals: number[] = [];
    for (let i = 0; i < count; i++) ints.push(r.nextUint32());
    for (let i = 0; i < count; i++) normals.push(r.normal());
    return { ints, normals };
  }

  /** What the page draws with: the GL renderer's name, the render options, canvas pixels, and
   * the last drawn frame's draw calls and triangles (three's renderer.info), frames drawn so far. */
  renderInfo(): { gl: string; antialias: boolean; pixelRatio: number; material: string; width: number; height: number;
    vertices: number; drawnVertices: number; calls: number; triangles: number; renders: number; indexed: boolean } {
    const v = this.viewer, r = v.renderer, gl = r.getContext();
    const ext = gl.getExtension('WEBGL_debug_renderer_info');
    return {
      gl: ext ? String(gl.getParameter(ext.UNMASKED_RENDERER_WEBGL)) : String(gl.getParameter(gl.RENDERER)),
      antialias: gl.getContextAttributes()?.antialias ?? false, pixelRatio: r.getPixelRatio(),
      material: v.options.material, width: gl.drawingBufferWidth, height: gl.drawingBufferHeight,
      vertices: v.positions.length / 3,
      drawnVertices: (v.mesh?.geometry as { getAttribute(n: string): { count: number } } | undefined)?.getAttribute('position').count ?? 0,
      calls: r.info.render.calls, triangles: r.info.render.triangles,
      renders: v.renders, indexed: !!v.geometry?.index,
    };
  }

  /** The live rub's μ_e: last shown, its source ('sound': the worklet's exciter), how many were
   * shown, the worklet's reports, and whether the main thread's own AR process ever ran. */
  rubState(): { muE: number; source: string; shown: number; reports: number; soundMuE: number; textureStarted: boolean } {
    const v = this.viewer, r = v.handlers.rub as RubMode;
    return { muE: r.muE, source: r.muESource, shown: r.shownMuE, reports: v.audio.muEReports, soundMuE: v.audio.muE,
      textureStarted: v.texture?.startedAny ?? false };
  }

  /**
   * Frame rate for `seconds` of one case: 'poke' (free vertex `j` pushed in and out by up to
   * `amplitude` m, deforming every frame), 'orbit' (the camera circles the model, one turn in
   * 4 s; no deformation) or 'idle' (nothing happens: frames drawn should be 0 — render on
   * demand). Mean fps over drawn frames, frames, and the mean / 95th-percentile time of the
   * frame's own work (mode update, deformation, render call).
   */
  benchmark(kind: 'poke' | 'orbit' | 'idle', j: number, amplitude: number, seconds: number): Promise<{ fps: number; frames: number; workMeanMs: number; workP95Ms: number }> {
    const v = this.viewer;
    if (kind === 'idle') {
      const r0 = v.renders, t0 = performance.now();
      return new Promise((resolve) => setTimeout(() => {
        const frames = v.renders - r0;
        resolve({ fps: (1000 * frames) / (performance.now() - t0), frames, workMeanMs: 0, workP95Ms: 0 });
      }, seconds * 1000));
    }
    const p = v.handlers.poke as PokeMode;
    if (kind === 'poke') this.showPoke(j, amplitude);
    const axis = v.camera.up.clone().set(0, 0, 1), target = v.controls.target;   // z up (no three import: test-api.js stays small)
    const work: number[] = [];
    return new Promise((resolve) => {
      // frames are the ones drawn (v.renders); the driver runs at the start of every loop
      // iteration, so each frame's motion is drawn in that frame, and the orbit invalidates
      // itself (OrbitControls reports no change for a step below its epsilon)
      let t0 = -1, r0 = 0, last = 0;
      v.onFrame = (now) => {
        if (t0 < 0) { t0 = now; last = now; r0 = v.renders; }
        else work.push(v.lastWorkMs);
        const t = (now - t0) / 1000;
        if (kind === 'poke') p.push(amplitude * (0.5 + 0.5 * Math.sin(2 * Math.PI * t)));
        else {
          v.camera.position.sub(target).applyAxisAngle(axis, (2 * Math.PI * (now - last)) / 4000).add(target);
          v.controls.update();
          v.invalidate();
        }
        last = now;
        if (now - t0 >= seconds * 1000) {
          v.onFrame = null;
          const frames = v.renders - r0;
          work.sort((a, b) => a - b);
          const mean = work.length ? work.reduce((a, b) => a + b, 0) / work.length : 0;
          resolve({ fps: (1000 * frames) / (now - t0), frames, workMeanMs: mean, workP95Ms: work.length ? work[Math.floor(0.95 * (work.length - 1))] : 0 });
        }
      };
      v.invalidate();
    });
  }
}
