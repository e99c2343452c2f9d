// Node driver for tests/deformation/test_deformation_contact_stand_in.py: the viewer's
// ContactSolver on a model given as JSON (argv[2]); prints the forces (N) of its probe path.
import { readFileSync } from 'node:fs';
import { ContactSolver } from '../../viewer/src/physics/ContactSolver';

const j = JSON.parse(readFileSync(process.argv[2], 'utf8'));
const mesh = { source: 'test', vertices: Float32Array.from(j.vertices), toMeshVertex: null,
  levels: j.levels.map((l: { faces: number[]; count: number }) => ({ faces: Uint32Array.from(l.faces), vertexCount: l.count })) };
const def = { level: j.level, freeIds: Uint32Array.from(j.free_ids), fixedIds: Uint32Array.from(j.fixed_ids),
  vertexAreas: Float32Array.from(j.areas), U: Float32Array.from(j.U), measured: Uint8Array.from(j.measured),
  freeCount: j.free_ids.length, diagnostics: {} };
const solver = new ContactSolver(def, mesh, j.radius, 64);
const out = new Float64Array(j.centres.length);
solver.block(j.centres, out, false);
console.log(JSON.stringify({ force: Array.from(out), stand_in: Array.from(solver.standIn) }));
