// The display surface's barycentric map against the Python side (tests/golden/viewer_display.json,
// written by tests/viewer/make_display_golden.py from physcan/geometry/display_fields.py): the
// displacement after a poke, μ and the complex contact gains at every display vertex, computed
// by the viewer's own classes (DisplacementField, TextureRenderer, GainField, ContactGains).
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { test } from 'node:test';
import { ContactGains } from '../src/audio/ContactGains';
import type { ContactTextureData, DeformationData, DisplayData, MeshData, SoundData } from '../src/model/BehaviorData';
import { GainField } from '../src/model/GainField';
import { VertexGraph } from '../src/model/VertexGraph';
import { DisplacementField } from '../src/physics/DisplacementField';
import { RngNoise } from '../src/physics/NoiseSource';
import { TextureRenderer } from '../src/physics/TextureRenderer';
import { DisplayMap } from '../src/render/DisplayMap';

// run from viewer/ (test/run.mjs bundles into a temporary folder, so not relative to this file)
const golden = JSON.parse(readFileSync(resolve(process.cwd(), '../tests/golden/viewer_display.json'), 'utf8'));
/** float32 weights and float32 model arrays: agreement to float32 rounding of the largest value */
const REL = 2e-6;

function close(got: ArrayLike<number>, want: number[], what: string): void {
  assert.equal(got.length, want.length, `${what}: length`);
  let scale = 0;
  for (const x of want) scale = Math.max(scale, Math.abs(x));
  for (let i = 0; i < want.length; i++) {
    assert.ok(Math.abs(got[i] - want[i]) <= REL * scale + 1e-30, `${what}[${i}]: ${got[i]} vs ${want[i]} (scale ${scale})`);
  }
}

const levels = golden.levels.map((l: { faces: number[]; vertexCount: number }) => ({ faces: Uint32Array.from(l.faces), vertexCount: l.vertexCount }));
const V = levels[levels.length - 1].vertexCount;
const finest: Uint32Array = levels[levels.length - 1].faces;
const mesh: MeshData = { source: 'user-mesh', vertices: new Float32Array(3 * V), levels, toMeshVertex: null };
const display: DisplayData = { face: Uint32Array.from(golden.display.face), bary: Float32Array.from(golden.display.bary),
  vertexCount: golden.display.face.length, hasAppearance: false };
const map = new DisplayMap(display, finest, V);
const D = map.count;

test('display displacement after a poke equals physcan.geometry.display_fields', () => {
  const d = golden.deformation;
  const def = { level: d.level, freeIds: Uint32Array.from(d.freeIds), fixedIds: Uint32Array.from(d.fixedIds),
    vertexAreas: new Float32Array(d.freeIds.length), U: new Float32Array(0), measured: new Uint8Array(d.freeIds.length),
    freeCount: d.freeIds.length, diagnostics: {} } satisfies DeformationData;
  const field = new DisplacementField(mesh, def);
  field.prolong(Float64Array.from(golden.uFree));
  const out = new Float64Array(3 * D);
  const max = map.triples(field.u, out);
  close(out, golden.expected.displacement, 'displacement');
  assert.ok(max > 1e-4, `the poke moves the display (max ${max} m)`);   // the golden is not all zeros
});

test('display friction equals physcan.geometry.display_fields', () => {
  const t = golden.texture, K = t.vertexIds.length;
  const tex = { vertexIds: Uint32Array.from(t.vertexIds), mu: Float32Array.from(t.mu), reflection: new Float32Array(K),
    maxOrder: 1, order: new Uint8Array(K), sigma: new Float32Array(K).fill(1e-3), step: 1e-4, measured: new Uint8Array(K),
    diagnostics: {} } satisfies ContactTextureData;
  const rows = new VertexGraph(finest, V).nearestSource(tex.vertexIds);
  const r = new TextureRenderer(tex, new RngNoise(1), rows);
  const mu = new Float64Array(D);
  for (let k = 0; k < D; k++) {
    const j = 3 * k;
    r.contact(map.ids[j], map.ids[j + 1], map.ids[j + 2], map.w[j], map.w[j + 1], map.w[j + 2]);
    mu[k] = r.mu;
  }
  close(mu, golden.expected.mu, 'mu');
});

test('display contact gains (complex) equal physcan.geometry.display_fields', () => {
  const s = golden.sound, N = s.modeCount, K = s.vertexIds.length;
  const sound = { frequencies: new Float32Array(N), decayRates: new Float32Array(N), gains: Float32Array.from(s.gains),
    phases: Float32Array.from(s.phases), vertexIds: Uint32Array.from(s.vertexIds), modeCount: N, vertexCount: K,
    sampleRate: 44100, diagnostics: {} } satisfies SoundData;
  const c = new ContactGains(sound, new GainField(sound, new VertexGraph(finest, V)), true);
  const re = new Float64Array(D * N), im = new Float64Array(D * N);
  for (let k = 0; k < D; k++) {
    const j = 3 * k;
    c.at(map.ids[j], map.ids[j + 1], map.ids[j + 2], map.w[j], map.w[j + 1], map.w[j + 2]);
    for (let n = 0; n < N; n++) { re[k * N + n] = c.re[n]; im[k * N + n] = c.im![n]; }
  }
  close(re, golden.expected.gainsRe, 'gains (re)');
  close(im, golden.expected.gainsIm, 'gains (im)');
});

test('a display hit maps to the binding of its nearest corner', () => {
  const hit = { x: 0, y: 0, z: 0, i0: 0, i1: 0, i2: 0, b0: 0, b1: 0, b2: 0 };
  map.hitToModel(5, 9, 11, 0.2, 0.7, 0.1, hit);
  assert.deepEqual([hit.i0, hit.i1, hit.i2], Array.from(map.ids.subarray(27, 30)));
  assert.deepEqual([hit.b0, hit.b1, hit.b2], Array.from(map.w.subarray(27, 30)));
});
