// The real-time contract (physcan/realtime.py) for every TypeScript renderer: `block` overwrites
// its output; blocks of 1, 37 and 128 samples give the one-shot output; `clear` returns to the
// initial state, after which the renderer repeats its first run exactly. Run by test/run.mjs
// (node --test; tests/viewer/test_viewer_units.py). Allocation is not checked here (no heap
// probe per call in Node); the renderers preallocate in their constructors.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { ModalBank } from '../src/audio/ModalBank';
import { ScrapeExciter } from '../src/audio/ScrapeExciter';
import type { ContactTextureData, DeformationData, MeshData } from '../src/model/BehaviorData';
import { ContactSolver } from '../src/physics/ContactSolver';
import { RngNoise } from '../src/physics/NoiseSource';
import { PortableRng } from '../src/physics/PortableRng';
import { TextureRenderer } from '../src/physics/TextureRenderer';

const T = 1024;
const SIZES = [1, 37, 128];

/** A renderer as the contract sees it: render samples [s, e) into out (overwritten), and clear. */
interface Case {
  name: string;
  width: number;                                   // output values per sample
  render(s: number, e: number, out: Float64Array): void;
  clear(): void;
  start(): void;                                   // after construction / clear: the contact
}

function run(c: Case, size: number): Float64Array {
  const y = new Float64Array(T * c.width).fill(NaN);     // `render` must overwrite, not add
  for (let s = 0; s < T; s += size) {
    const e = Math.min(s + size, T);
    c.render(s, e, y.subarray(s * c.width, e * c.width));
  }
  return y;
}

function normals(n: number, seed: number): Float64Array {
  const r = new PortableRng(seed), out = new Float64Array(n);
  for (let i = 0; i < n; i++) out[i] = r.normal();
  return out;
}

function modalCase(): Case {
  const bank = new ModalBank(64), N = 20, r = new PortableRng(3);
  const f = Float64Array.from({ length: N }, () => 200 + 8000 * r.uniform());
  const d = Float64Array.from({ length: N }, () => 5 + 40 * r.uniform());
  const re = normals(N, 4), im = normals(N, 5), x = normals(T, 6).map((v) => 1e-4 * v);
  bank.setModes(f, d, 44100);
  const out32 = new Float32Array(T);
  return { name: 'ModalBank', width: 1, clear: () => bank.clear(), start: () => bank.setGains(re, im),
    render(s, e, out) {
      const o = out32.subarray(0, e - s);
      bank.block(x.subarray(s, e), o, 1);
      for (let k = 0; k < e - s; k++) out[k] = o[k];
    } };
}

/** A 7 × 7 grid (z = 0, 1 cm spacing) with a Gaussian-kernel compliance: SPD, non-local. */
function contactCase(): Case {
  const G = 7, n = G * G, h = 0.01;
  const V = new Float32Array(3 * n), F: number[] = [];
  for (let j = 0; j < G; j++) for (let i = 0; i < G; i++) {
    const v = j * G + i;
    V[3 * v] = i * h; V[3 * v + 1] = j * h;
    if (i < G - 1 && j < G - 1) F.push(v, v + 1, v + G, v + 1, v + G + 1, v + G);
  }
  const U = new Float32Array(9 * n * n);
  for (let a = 0; a < n; a++) for (let b = 0; b < n; b++) {
    const dx = V[3 * a] - V[3 * b], dy = V[3 * a + 1] - V[3 * b + 1];
    const k = 1e-7 * Math.exp(-(dx * dx + dy * dy) / (2 * h * h));
    for (let c = 0; c < 3; c++) U[(3 * a + c) * 3 * n + 3 * b + c] = k;
  }
  const mesh: MeshData = { source: 'test', vertices: V, levels: [{ faces: Uint32Array.from(F), vertexCount: n }], toMeshVertex: null };
  const def: DeformationData = { level: 0, freeIds: Uint32Array.from({ length: n }, (_, i) => i), fixedIds: new Uint32Array(0),
    vertexAreas: new Float32Array(n).fill(h * h), U, measured: new Uint8Array(n).fill(2), freeCount: n, diagnostics: {} };
  const solver = new ContactSolver(def, mesh, 0.015);
  const c = 3 * h, R = solver.radius, sgn = solver.N[2] > 0 ? 1 : -1;
  const centres = new Float64Array(3 * T);
  for (let t = 0; t < T; t++) {
    const u = t / (T - 1);
    centres[3 * t] = c - 0.015 + 0.03 * u;
    centres[3 * t + 1] = c;
    centres[3 * t + 2] = sgn * (R - 0.002 * Math.sin(Math.PI * u));   // press, slide, lift off
  }
  return { name: 'ContactSolver', width: 3, clear: () => solver.clear(), start: () => {},
    render: (s, e, out) => { solver.block(centres.subarray(3 * s, 3 * e), out); } };
}

function texture(): ContactTextureData {
  return { vertexIds: Uint32Array.from([0, 1, 2]), mu: Float32Array.from([0.2, 0.4, 0.3]),
    reflection: Float32Array.from([-0.5, 0.2, -0.9, 0.4, -0.7, 0.3]), maxOrder: 2, order: Uint8Array.from([2, 2, 2]),
    sigma: Float32Array.from([0.01, 0.03, 0.02]), step: 5e-4, measured: Uint8Array.from([1, 1, 1]), diagnostics: {} };
}

function textureCase(): Case {
  const r = new TextureRenderer(texture(), new RngNoise(7)), rng = new PortableRng(8);
  const faces = new Int32Array(3 * T), bary = new Float64Array(3 * T), dist = new Float64Array(T);
  for (let t = 0; t < T; t++) {
    faces.set([0, 1, 2], 3 * t);
    const a = rng.uniform(), b = (1 - a) * rng.uniform();
    bary.set([a, b, 1 - a - b], 3 * t);
    dist[t] = 2e-3 * rng.uniform();
  }
  return { name: 'TextureRenderer', width: 1, clear: () => r.clear(), start: () => {},
    render: (s, e, out) => { r.block(faces.subarray(3 * s, 3 * e), bary.subarray(3 * s, 3 * e), dist.subarray(s, e), out); } };
}

function scrapeCase(): Case {
  const ex = new ScrapeExciter(9), mix = new TextureRenderer(texture(), new RngNoise(1));
  mix.contact(0, 1, 2, 0.2, 0.5, 0.3);
  const speeds = Float64Array.from({ length: T }, (_, k) => 0.3 + 0.2 * Math.sin(k / 100));
  return { name: 'ScrapeExciter', width: 1, clear: () => ex.clear(),
    start: () => { ex.setTexture(mix.a, mix.P, mix.mu, mix.sigma, mix.step); ex.force = 2; },
    render: (s, e, out) => { ex.block(out, e - s, 44100, speeds, s); } };
}

for (const make of [modalCase, contactCase, textureCase, scrapeCase]) {
  const c = make();
  test(`${c.name}: blocks of ${SIZES.join(', ')} equal one-shot; clear returns to the start`, () => {
    c.start();
    const one = run(c, T);
    let peak = 0;
    for (const v of one) peak = Math.max(peak, Math.abs(v));
    assert.ok(peak > 0, 'the run renders something');
    for (const size of SIZES) {
      c.clear();
      c.start();
      assert.deepEqual(run(c, size), one, `blocks of ${size} differ from one-shot`);
    }
  });
}
