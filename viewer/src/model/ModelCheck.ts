import { MAX_MODES } from '../audio/SynthMessages';
import type { BehaviorData, BehaviorName } from './BehaviorData';

/**
 * The viewer's check of a model on load, mirroring physcan/modelfile/check.py (which refuses
 * such a file; a file written by another tool may still reach the viewer): the extension
 * version, array shapes, vertex ids, reflection coefficients |k| < 1 (a stable AR filter),
 * friction and roughness ≥ 0, decay rates > 0, mode frequencies in (0, Nyquist), finite numbers,
 * and the modal bank's capacity ({@link MAX_MODES}).
 *
 * What can be clamped is clamped in place (each problem is reported once, with the first
 * offender and how many there were); a behavior whose arrays cannot be used (a shape mismatch,
 * an id past the mesh, a Green's function that is not finite) is dropped and listed in
 * `missing`, so the other behaviors still play. Nothing here runs per sample.
 */

/**
 * Extension versions this viewer reads: physcan/modelfile/fields.py SUPPORTED_VERSIONS
 * (tests/viewer/test_viewer_model_check.py fails when the two differ). 1.5's sound residual is
 * read past, not played.
 */
export const SUPPORTED_VERSIONS = ['1.0', '1.1', '1.2', '1.3', '1.4', '1.5'] as const;
/** What a reflection coefficient with |k| ≥ 1 is clamped to, keeping its sign (|k| < 1 keeps the AR filter stable). */
export const MAX_REFLECTION = 0.999;
/** Decay rate (1/s) a mode with decay ≤ 0 gets: it then falls 60 dB in 6.9 s instead of ringing forever. */
export const MIN_DECAY_PER_S = 1;
/** The lowest common playback rate (Hz): modes at or above its Nyquist (or the model's) would alias. */
export const PLAYBACK_RATE_HZ = 44100;

/** One problem found: `field` (dotted, as check.py names it), what was found, what is allowed, what was done. */
export interface ModelFinding { field: string; found: string; allowed: string; action: string }

const findings = new WeakMap<BehaviorData, ModelFinding[]>();

/** The findings of the last {@link checkModel} of `model` (none for an unchecked model). */
export function modelFindings(model: BehaviorData): readonly ModelFinding[] {
  return findings.get(model) ?? [];
}

/** One line per finding: `field: found; allowed: …; action`. */
export function describeFinding(f: ModelFinding): string {
  return `${f.field}: ${f.found}; allowed: ${f.allowed}; ${f.action}`;
}

/** Index of every entry failing `ok`, so one finding names the first and counts the rest. */
function offenders(a: ArrayLike<number>, ok: (x: number) => boolean): number[] {
  const bad: number[] = [];
  for (let i = 0; i < a.length; i++) if (!ok(a[i])) bad.push(i);
  return bad;
}

class Checker {
  readonly out: ModelFinding[] = [];

  note(field: string, found: string, allowed: string, action: string): void {
    this.out.push({ field, found, allowed, action });
  }

  /** Replace each entry failing `ok` by `fix(x)`; one finding if any did. */
  clamp(field: string, a: Float32Array, ok: (x: number) => boolean, fix: (x: number) => number,
    allowed: string, action: string): number[] {
    const bad = offenders(a, ok);
    if (bad.length) {
      this.note(field, `${a[bad[0]]} at index ${bad[0]}${bad.length > 1 ? ` (and ${bad.length - 1} more)` : ''}`, allowed, action);
      for (const i of bad) a[i] = fix(a[i]);
    }
    return bad;
  }

  /** True when `a` has `n` entries; else a finding. */
  size(field: string, a: ArrayLike<number>, n: number, what: string): boolean {
    if (a.length === n) return true;
    this.note(field, `${a.length} values`, `${n} (${what})`, 'ignored');
    return false;
  }

  /** True when every id is below `count`; else a finding. */
  ids(field: string, ids: Uint32Array, count: number, what: string): boolean {
    const bad = offenders(ids, (x) => x < count);
    if (!bad.length) return true;
    this.note(field, `vertex id ${ids[bad[0]]} at index ${bad[0]}`, `ids < ${count} (the vertex count of ${what})`, 'ignored');
    return false;
  }
}

const finite = Number.isFinite;

function checkSound(c: Checker, m: BehaviorData, vertexCount: number): boolean {
  const s = m.sound!;
  const n = s.frequencies.length, k = s.vertexIds.length;
  if (!c.size('sound.decay_rates', s.decayRates, n, 'one per mode') || !c.size('sound.gains', s.gains, n * k, `${n} modes × ${k} vertices`)
    || !c.ids('sound.vertex_ids', s.vertexIds, vertexCount, 'mesh.vertices')) return false;
  if (s.phases && !c.size('sound.phases', s.phases, n * k, `${n} modes × ${k} vertices`)) {
    s.phases = null;
    c.note('sound.phases', 'dropped', 'one phase per gain', 'playing the real gains (Eq. 3)');
  }
  const fs = finite(s.sampleRate) && s.sampleRate > 0 ? s.sampleRate : PLAYBACK_RATE_HZ;
  const nyquist = 0.5 * Math.min(fs, PLAYBACK_RATE_HZ);
  const silent = c.clamp('sound.frequencies', s.frequencies, (f) => finite(f) && f > 0 && f < nyquist, () => 0,
    `0 < value < ${nyquist} Hz (Nyquist of min(the model's ${fs} Hz, playback ${PLAYBACK_RATE_HZ} Hz))`, 'those modes are silenced');
  for (const i of silent) s.gains.fill(0, i * k, (i + 1) * k);
  c.clamp('sound.decay_rates', s.decayRates, (d) => finite(d) && d > 0, () => MIN_DECAY_PER_S,
    'positive, in 1/s, not dB/s', `clamped to ${MIN_DECAY_PER_S} 1/s`);
  c.clamp('sound.gains', s.gains, finite, () => 0, 'finite numbers', 'set to 0');
  if (s.phases) c.clamp('sound.phases', s.phases, finite, () => 0, 'finite numbers (rad)', 'set to 0');
  if (n > MAX_MODES) {
    c.note('sound.frequencies', `${n} modes`, `at most ${MAX_MODES} (the viewer's modal bank)`,
      `modes ${MAX_MODES}…${n - 1} are not played`);
  }
  return true;
}

function checkContactTexture(c: Checker, m: BehaviorData, vertexCount: number): boolean {
  const t = m.contactTexture!;
  const k = t.vertexIds.length, p = t.maxOrder;
  if (!c.ids('contact_texture.vertex_ids', t.vertexIds, vertexCount, 'mesh.vertices')
    || !c.size('contact_texture.mu', t.mu, k, 'one per vertex_ids entry') || !c.size('contact_texture.order', t.order, k, 'one per vertex_ids entry')
    || !c.size('contact_texture.sigma', t.sigma, k, 'one per vertex_ids entry') || !c.size('contact_texture.reflection', t.reflection, k * p, `${k} × ${p}`)) return false;
  if (!(finite(t.step) && t.step > 0)) {
    c.note('contact_texture.step', String(t.step), 'a finite number > 0 (m)', 'ignored');
    return false;
  }
  c.clamp('contact_texture.reflection', t.reflection, (x) => finite(x) && Math.abs(x) < 1,
    (x) => (finite(x) ? Math.sign(x) * MAX_REFLECTION : 0), '|value| < 1 for a stable filter', `clamped to ±${MAX_REFLECTION}`);
  c.clamp('contact_texture.mu', t.mu, (x) => finite(x) && x >= 0, () => 0, '0 ≤ value (Coulomb coefficient)', 'set to 0');
  c.clamp('contact_texture.sigma', t.sigma, (x) => finite(x) && x >= 0, () => 0, '0 ≤ value', 'set to 0');
  const deep = offenders(t.order, (x) => x <= p);
  if (deep.length) {
    c.note('contact_texture.order', `${t.order[deep[0]]} at index ${deep[0]}`, `at most ${p} (the reflection columns)`, `clamped to ${p}`);
    for (const i of deep) t.order[i] = p;
  }
  return true;
}

function checkDeformation(c: Checker, m: BehaviorData, levelCounts: number[]): boolean {
  const d = m.deformation!;
  const n = d.freeIds.length;
  if (!(d.level >= 0 && d.level < levelCounts.length)) {
    c.note('deformation.level', String(d.level), `0 … ${levelCounts.length - 1} (the mesh levels)`, 'ignored');
    return false;
  }
  const count = levelCounts[d.level];
  if (!c.ids('deformation.free_ids', d.freeIds, count, `level ${d.level}`) || !c.ids('deformation.fixed_ids', d.fixedIds, count, `level ${d.level}`)
    || !c.size('deformation.vertex_areas', d.vertexAreas, n, 'one area per free vertex') || !c.size('deformation.U', d.U, 9 * n * n, `3n × 3n for n = ${n}`)
    || !c.size('deformation.measured', d.measured, n, 'one flag per free vertex')) return false;
  const badU = offenders(d.U, finite);
  if (badU.length) {
    c.note('deformation.U', `${d.U[badU[0]]} at index ${badU[0]}`, 'finite numbers', 'ignored');
    return false;
  }
  const badA = offenders(d.vertexAreas, (x) => finite(x) && x > 0);
  if (badA.length) {
    c.note('deformation.vertex_areas', `${d.vertexAreas[badA[0]]} at index ${badA[0]}`, '0 < value (m²)', 'ignored');
    return false;
  }
  return true;
}

/**
 * Check `model` as loaded (see the module comment), clamp and drop in place, warn once on the
 * console per finding, and return the findings (also kept for {@link modelFindings}).
 */
export function checkModel(model: BehaviorData): ModelFinding[] {
  const c = new Checker();
  if (model.version && !(SUPPORTED_VERSIONS as readonly string[]).includes(model.version)) {
    c.note('version', model.version, SUPPORTED_VERSIONS.join(' | '), 'read as the newest known; fields may be misread');
  }
  const mesh = model.mesh;
  const vertexCount = mesh ? mesh.vertices.length / 3 : 0;
  const levelCounts = mesh ? mesh.levels.map((l) => l.vertexCount) : [];
  const drop = (name: BehaviorName, key: 'sound' | 'contactTexture' | 'deformation') => {
    model[key] = null;
    if (!model.missing.includes(name)) model.missing.push(name);
  };
  if (model.sound && !checkSound(c, model, vertexCount)) drop('sound', 'sound');
  if (model.contactTexture && !checkContactTexture(c, model, vertexCount)) drop('contact_texture', 'contactTexture');
  if (model.deformation && !checkDeformation(c, model, levelCounts)) drop('deformation', 'deformation');
  for (const f of c.out) console.warn(`model check: ${describeFinding(f)}`);
  findings.set(model, c.out);
  return c.out;
}
