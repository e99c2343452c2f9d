import { AudioEngine } from './audio/AudioEngine';
import type { Mode } from './modes/Mode';
import type { PokeMode } from './modes/PokeMode';
import { ContactSolver } from './physics/ContactSolver';
import { PortableRng } from './physics/PortableRng';
import { RngNoise } from './physics/NoiseSource';
import { TextureRenderer } from './physics/TextureRenderer';
import type { Overlay } from './ui/OverlayColors';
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
 * little-endian bytes).
 */
export class TestApi {
  constructor(readonly viewer: Viewer) {}

  state(): { mode: Mode; overlay: Overlay; missing: string[]; name: string; fps: number } {
    const v = this.viewer;
    return { mode: v.mode, overlay: v.overlay, missing: v.model?.missing ?? [], name: v.model?.name ?? '', fps: v.fps.fps };
  }

  setMode(m: Mode): void { this.viewer.setMode(m); }
  setOverlay(o: Overlay): void { this.viewer.setOverlay(o); }

  /** A strike through an OfflineAudioContext: (T,) float32 Pa as base64. */
  async tapOffline(face: number[], bary: number[], impulseNs: number, widthS: number, durationS: number,
    fs: number): Promise<string> {
    const v = this.viewer;
    if (!v.gainField || !v.model?.sound) throw new Error('no sound in this model');
    const g = Float32Array.from(v.gainField.at(face[0], face[1], face[2], bary[0], bary[1], bary[2]));
    const y = await AudioEngine.renderStrikeOffline(v.processorUrl, v.model.sound, g, widthS, impulseNs, durationS, fs);
    return toBase64(y);
  }

  /**
   * Step the contact solver along probe centres (T·3 m, flattened) from no contact:
   * forces (T·3) N and every step's u (T·3n) m as f64 base64, active-set sizes.
   */
  poke(centres: number[], radius: number | null, maxContacts: number): { force: number[]; u: string; active: number[]; n: number } {
    const v = this.viewer;
    if (!v.model?.deformation || !v.model.mesh) throw new Error('no deformation in this model');
    const s = new ContactSolver(v.model.deformation, v.model.mesh, radius ?? undefined, maxContacts);
    const T = centres.length / 3;
    const us = new Float64Array(T * 3 * s.n);
    const force: number[] = [], active: number[] = [];
    for (let t = 0; t < T; t++) {
      const f = s.step(centres[3 * t], centres[3 * t + 1], centres[3 * t + 2], true);
      force.push(f[0], f[1], f[2]);
      active.push(s.s);
      us.set(s.u, t * 3 * s.n);
    }
    return { force, u: toBase64(us), active, n: s.n };
  }

  /** Show a poke on screen: free vertex `j` pushed `depth` m (mode switches to poke). */
  showPoke(j: number, depth: number): void {
    const v = this.viewer;
    v.setMode('poke');
    const p = v.handlers.poke as PokeMode;
    p.grab(j);
    p.push(depth);
  }

  /** The μ_e sequence for a contact path from the portable generator seeded with `seed`
   * (the same stream physcan.contact_texture.render draws for that seed). */
  rub(seed: number, faces: number[][], bary: number[][], distances: number[]): number[] {
    const tex = this.viewer.model?.contactTexture;
    if (!tex) throw new Error('no contact texture in this model');
    const r = new TextureRenderer(tex, new RngNoise(seed));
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

  /**
   * Frames per second while a poke sweeps back and forth (`amplitude` m) at free vertex
   * `j`, for `seconds`: mean fps, and the mean / 95th-percentile time of the frame's own work.
   */
  benchmarkPoke(j: number, amplitude: number, seconds: number): Promise<{ fps: number; frames: number; workMeanMs: number; workP95Ms: number }> {
    const v = this.viewer;
    this.showPoke(j, amplitude);
    const p = v.handlers.poke as PokeMode;
    const work: number[] = [];
    return new Promise((resolve) => {
      const t0 = performance.now();
      let frames = 0;
      v.onFrame = (now) => {
        const t = (now - t0) / 1000;
        p.push(amplitude * (0.5 + 0.5 * Math.sin(2 * Math.PI * t)));   // every frame deforms anew
        work.push(v.lastWorkMs);
        frames++;
        if (now - t0 >= seconds * 1000) {
          v.onFrame = null;
          work.sort((a, b) => a - b);
          const mean = work.reduce((a, b) => a + b, 0) / work.length;
          resolve({ fps: (1000 * frames) / (now - t0), frames, workMeanMs: mean, workP95Ms: work[Math.floor(0.95 * (work.length - 1))] });
        }
      };
    });
  }
}
