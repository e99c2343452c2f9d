/**
 * glTF-Transform support for `PHYSCAN_behavior`, physcan's behavior-model extension
 * (docs/format.md). Registered with an `NodeIO`/`WebIO` (or the `gltf-transform` CLI through
 * `gltf-transform.config.mjs`), it reads the extension into a {@link PhyscanBehavior}
 * property on the document root that *references* every accessor and image the behavior
 * uses, so `prune` keeps them, `dedup`/`weld` leave them alone (they only touch primitives),
 * and the writer emits the extension again with the new accessor and image indices.
 *
 * Arrays the behavior shares with the render primitive (POSITION, the finest level's
 * indices, TEXCOORD_0) are copied on read: `weld`, `draco` or `meshopt` may then rewrite the
 * primitive freely while the behavior keeps the multiresolution mesh it was fitted on.
 * `draco` leaves the behavior's own accessors plain; `meshopt` compresses every accessor,
 * which physcan's Python reader does not decode.
 */
import {
  Accessor, Extension, ExtensionProperty, type IProperty, type Nullable, PropertyType, type ReaderContext, RefMap,
  Texture, type WriterContext,
} from '@gltf-transform/core';

export const PHYSCAN_BEHAVIOR = 'PHYSCAN_behavior';

type Json = Record<string, unknown>;

interface IPhyscanBehavior extends IProperty {
  json: Json;
  accessors: RefMap<Accessor>;
  images: RefMap<Texture>;
}

/**
 * The behavior on the document root: the extension's JSON with every `accessor` index
 * replaced by a key into the `accessors` map (`"a12"`) and `mesh.texture_png.image` by a key
 * into `images`.
 */
export class PhyscanBehavior extends ExtensionProperty<IPhyscanBehavior> {
  static EXTENSION_NAME = PHYSCAN_BEHAVIOR;
  declare extensionName: typeof PHYSCAN_BEHAVIOR;
  declare propertyType: 'PhyscanBehavior';
  declare parentTypes: [PropertyType.ROOT];

  protected init(): void {
    this.extensionName = PHYSCAN_BEHAVIOR;
    this.propertyType = 'PhyscanBehavior';
    this.parentTypes = [PropertyType.ROOT];
  }

  protected getDefaults(): Nullable<IPhyscanBehavior> {
    return Object.assign(super.getDefaults() as IProperty, { json: {}, accessors: new RefMap<Accessor>(), images: new RefMap<Texture>() });
  }

  getJSON(): Json { return this.get('json'); }
  setJSON(json: Json): this { return this.set('json', json); }
  getAccessor(key: string): Accessor | null { return this.getRefMap('accessors', key); }
  setAccessor(key: string, accessor: Accessor | null): this {
    return this.setRefMap('accessors', key, accessor, { usage: 'OTHER' });   // not a vertex or index buffer
  }
  listAccessorKeys(): string[] { return this.listRefMapKeys('accessors'); }
  getImage(key: string): Texture | null { return this.getRefMap('images', key); }
  setImage(key: string, texture: Texture | null): this { return this.setRefMap('images', key, texture); }
}

/** Calls `visit(obj)` on every object inside `value` (depth first). */
function eachObject(value: unknown, visit: (obj: Json) => void): void {
  if (Array.isArray(value)) value.forEach((v) => eachObject(v, visit));
  else if (value && typeof value === 'object') {
    visit(value as Json);
    Object.values(value as Json).forEach((v) => eachObject(v, visit));
  }
}

/** The `PHYSCAN_behavior` extension for glTF-Transform (read, keep, write). */
export class PhyscanBehaviorExtension extends Extension {
  static EXTENSION_NAME = PHYSCAN_BEHAVIOR;
  readonly extensionName = PHYSCAN_BEHAVIOR;

  createBehavior(): PhyscanBehavior {
    return new PhyscanBehavior(this.document.getGraph());
  }

  read(context: ReaderContext): this {
    const def = context.jsonDoc.json.extensions?.[PHYSCAN_BEHAVIOR] as Json | undefined;
    if (!def) return this;
    const json = structuredClone(def);
    const behavior = this.createBehavior();
    const copies = new Map<number, Accessor>();
    eachObject(json, (obj) => {
      if (typeof obj.accessor === 'number') {
        const i = obj.accessor;
        let accessor = copies.get(i);
        if (!accessor) {
          const source = context.accessors[i];
          const shared = source.listParents().some((p) => p.propertyType !== PropertyType.ROOT);
          accessor = shared ? source.clone().setName(`${PHYSCAN_BEHAVIOR}:${i}`) : source;
          copies.set(i, accessor);
        }
        behavior.setAccessor(`a${i}`, accessor);
        obj.accessor = `a${i}`;
      }
    });
    const png = (json.mesh as Json | undefined)?.texture_png as Json | undefined;
    if (png && typeof png.image === 'number') {
      behavior.setImage(`i${png.image}`, context.textures[png.image]);
      png.image = `i${png.image}`;
    }
    behavior.setJSON(json);
    this.document.getRoot().setExtension(PHYSCAN_BEHAVIOR, behavior);
    return this;
  }

  write(context: WriterContext): this {
    const behavior = this.document.getRoot().getExtension<PhyscanBehavior>(PHYSCAN_BEHAVIOR);
    if (!behavior) return this;
    const json = structuredClone(behavior.getJSON());
    eachObject(json, (obj) => {
      if (typeof obj.accessor === 'string') {
        const accessor = behavior.getAccessor(obj.accessor);
        const index = accessor ? context.accessorIndexMap.get(accessor) : undefined;
        if (index === undefined) throw new Error(`${PHYSCAN_BEHAVIOR}: accessor ${obj.accessor} was not written`);
        obj.accessor = index;
      }
    });
    const png = (json.mesh as Json | undefined)?.texture_png as Json | undefined;
    if (png && typeof png.image === 'string') {
      const texture = behavior.getImage(png.image);
      const index = texture ? context.imageIndexMap.get(texture) : undefined;
      if (index === undefined) throw new Error(`${PHYSCAN_BEHAVIOR}: image ${png.image} was not written`);
      png.image = index;
    }
    const root = context.jsonDoc.json;
    root.extensions = { ...(root.extensions ?? {}), [PHYSCAN_BEHAVIOR]: json };
    return this;
  }
}
