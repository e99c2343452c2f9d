// gltf-transform CLI config: every built-in extension plus PHYSCAN_behavior, so any command
// (copy, prune, dedup, weld, draco, ...) keeps physcan's behavior model. Usage:
//   npx gltf-transform prune in.glb out.glb --config gltf-transform.config.mjs
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { PhyscanBehaviorExtension } from './dist/index.js';

export default { extensions: [...ALL_EXTENSIONS, PhyscanBehaviorExtension] };
