// The viewer's model check on load (src/model/ModelCheck.ts, mirroring physcan/modelfile/check.py):
// a good model passes untouched; each bad field is reported once (first offender and count),
// clamped where it can be, and a behavior whose arrays cannot be used is dropped into `missing`.
// Run by test/run.mjs (node --test; tests/viewer/test_viewer_units.py).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { MAX_MODES } from '../src/audio/SynthMessages';
import type { BehaviorData, ContactTextureData, DeformationData, SoundData } from '../src/model/BehaviorData';
import { MAX_REFLECTION, MIN_DECAY_PER_S, PLAYBACK_RATE_HZ, checkModel, modelFindings } from '../src/model/ModelCheck';

const V = 12;   // mesh vertices

function sound(n = 3, k = 2): SoundData {
  return {
    frequencies: Float32Array.from({ length: n }, (_, i) => 200 * (i + 1)), decayRates: new Float32Array(n).fill(5),
    gains: new Float32Array(n * k).fill(0.1), phases: new Float32Array(n * k).fill(0.2),
    vertexIds: Uint32Array.from({ length: k }, (_, i) => i), modeCount: n, vertexCount: k, sampleRate: 44100, diagnostics: {},
  };
}

function texture(k = 2, p = 2): ContactTextureData {
  return {
    vertexIds: Uint32Array.from({ length: k }, (_, i) => i), mu: new Float32Array(k).fill(0.3),
    reflection: new Float32Array(k * p).fill(0.5), maxOrder: p, order: new Uint8Array(k).fill(p),
    sigma: new Float32Array(k).fill(1e-3), step: 1e-4, measured: new Uint8Array(k).fill(1), diagnostics: {},
  };
}

function deformation(n = 2): DeformationData {
  return {
    level: 0, freeIds: Uint32Array.from({ length: n }, (_, i) => i), fixedIds: Uint32Array.from([n]),
    vertexAreas: new Float32Array(n).fill(1e-4), U: new Float32Array(9 * n * n).fill(1e-6),
    measured: new Uint8Array(n).fill(2), freeCount: n, diagnostics: {},
  };
}

function model(parts: Partial<BehaviorData> = {}): BehaviorData {
  return {
    version: '1.3', name: 'ball',
    mesh: { source: 'simplified-truth', vertices: new Float32Array(3 * V), levels: [{ faces: new Uint32Array(3), vertexCount: V }], toMeshVertex: null },
    deformation: deformation(), contactTexture: texture(), sound: sound(), display: null, provenance: {}, missing: [], ...parts,
  };
}

function quietly<T>(f: () => T): T {
  const warn = console.warn;
  console.warn = () => {};
  try { return f(); } finally { console.warn = warn; }
}

test('a good model passes untouched', () => {
  const m = model();
  const before = JSON.stringify([...m.sound!.gains, ...m.contactTexture!.reflection, ...m.sound!.decayRates]);
  assert.deepEqual(checkModel(m), []);
  assert.equal(JSON.stringify([...m.sound!.gains, ...m.contactTexture!.reflection, ...m.sound!.decayRates]), before);
  assert.deepEqual(m.missing, []);
});

test('an unknown version is named with the versions this viewer reads', () => {
  const f = quietly(() => checkModel(model({ version: '9.9' })));
  assert.equal(f.length, 1);
  assert.equal(f[0].field, 'version');
  assert.match(f[0].allowed, /1\.0 \| 1\.1 \| 1\.2 \| 1\.3 \| 1\.4 \| 1\.5/);
});

test('reflection coefficients are clamped inside the unit interval; one finding names the first and counts the rest', () => {
  const m = model();
  m.contactTexture!.reflection.set([1.5, 0.2, -3, NaN]);
  const f = quietly(() => checkModel(m));
  assert.equal(f.length, 1);
  assert.equal(f[0].field, 'contact_texture.reflection');
  assert.match(f[0].found, /^1\.5 at index 0 \(and 2 more\)$/);
  assert.deepEqual([...m.contactTexture!.reflection], [Math.fround(MAX_REFLECTION), Math.fround(0.2), -Math.fround(MAX_REFLECTION), 0]);
  for (const k of m.contactTexture!.reflection) assert.ok(Math.abs(k) < 1);
  const ok = model();
  ok.contactTexture!.reflection.fill(0.9995);                   // inside (−1, 1): what check.py accepts is kept
  assert.deepEqual(checkModel(ok), []);
  assert.equal(ok.contactTexture!.reflection[0], Math.fround(0.9995));
});

test('a decay rate ≤ 0 is clamped; modes at or past Nyquist and non-positive frequencies are silenced', () => {
  const m = model();
  const s = m.sound!;
  s.decayRates[1] = -2;
  s.frequencies[2] = 0.5 * PLAYBACK_RATE_HZ;       // exactly Nyquist: aliases
  s.frequencies[0] = -10;
  const f = quietly(() => checkModel(m));
  assert.deepEqual(f.map((x) => x.field).sort(), ['sound.decay_rates', 'sound.frequencies']);
  assert.equal(s.decayRates[1], MIN_DECAY_PER_S);
  assert.deepEqual([...s.gains.subarray(0, 2)], [0, 0]);       // mode 0 silenced
  assert.deepEqual([...s.gains.subarray(4, 6)], [0, 0]);       // mode 2 silenced
  assert.ok(s.gains[2] > 0 && s.gains[3] > 0);                 // mode 1 still plays
  assert.ok([...s.frequencies].every(Number.isFinite));
  assert.deepEqual(m.missing, []);
});

test('a model past the modal bank says which modes are not played', () => {
  const m = model({ sound: sound(MAX_MODES + 5, 1) });
  m.sound!.frequencies.fill(500);
  const f = quietly(() => checkModel(m));
  assert.equal(f.length, 1);
  assert.match(f[0].action, new RegExp(`modes ${MAX_MODES}…${MAX_MODES + 4} are not played`));
});

test('a behavior whose shapes disagree or whose ids pass the mesh is dropped, the others kept', () => {
  const m = model();
  m.sound!.gains = new Float32Array(5);                        // not N × K
  m.contactTexture!.vertexIds[1] = V;                          // past the mesh
  const f = quietly(() => checkModel(m));
  assert.deepEqual(f.map((x) => x.field), ['sound.gains', 'contact_texture.vertex_ids']);
  assert.equal(m.sound, null);
  assert.equal(m.contactTexture, null);
  assert.ok(m.deformation !== null);
  assert.deepEqual(m.missing, ['sound', 'contact_texture']);
  assert.deepEqual(modelFindings(m), f);
});

test("a Green's function that is not finite drops the deformation; wrong phases fall back to real gains", () => {
  const m = model();
  m.deformation!.U[7] = Infinity;
  m.sound!.phases = new Float32Array(1);
  const f = quietly(() => checkModel(m));
  assert.equal(m.deformation, null);
  assert.equal(m.sound!.phases, null);
  assert.ok(f.some((x) => x.field === 'deformation.U' && /Infinity at index 7/.test(x.found)));
});

test('each finding is warned once on the console', () => {
  const m = model({ version: '2.0' });
  m.contactTexture!.mu[0] = -1;
  const lines: string[] = [];
  const warn = console.warn;
  console.warn = (s: string) => { lines.push(s); };
  try { checkModel(m); } finally { console.warn = warn; }
  assert.equal(lines.length, 2);
  assert.ok(lines.every((l) => l.startsWith('model check: ')));
});
