/** Fragment shading of the model: PBR (three's MeshStandardMaterial), per-pixel Lambert, or per-vertex Lambert. */
export type MaterialKind = 'standard' | 'lambert' | 'vertexlit';
export const MATERIALS: readonly MaterialKind[] = ['standard', 'lambert', 'vertexlit'];

/**
 * How the viewer draws (fixed when the page loads; a WebGL context's antialiasing cannot
 * change later). On a software rasteriser (SwiftShader: headless Chromium; llvmpipe) every
 * pixel costs CPU time, so the defaults there are the cheap ones: no MSAA, one pixel per
 * CSS pixel, per-vertex Lambert shading (the 8,000-vertex display mesh is finer than its
 * pixels' worth of visible shading change, so per-vertex lighting looks the same). On a GPU:
 * MSAA, up to 2 device pixels per CSS pixel, PBR.
 */
export interface RenderOptions {
  antialias: boolean;
  /** Cap on the device pixels per CSS pixel (the renderer uses min(devicePixelRatio, cap)). */
  maxPixelRatio: number;
  material: MaterialKind;
}

/** Defaults for a software or a hardware rasteriser. */
export function defaultRenderOptions(software: boolean): RenderOptions {
  return software ? { antialias: false, maxPixelRatio: 1, material: 'vertexlit' }
    : { antialias: true, maxPixelRatio: 2, material: 'standard' };
}

/**
 * Defaults overridden by the page's query: `aa=0|1`, `dpr=<cap in 0.25…4>`,
 * `material=standard|lambert|vertexlit` (the benchmark compares them). Bad values are ignored.
 */
export function renderOptionsFrom(params: URLSearchParams, software: boolean): RenderOptions {
  const o = defaultRenderOptions(software);
  const aa = params.get('aa');
  if (aa === '0' || aa === '1') o.antialias = aa === '1';
  const dpr = Number(params.get('dpr'));
  if (params.has('dpr') && dpr >= 0.25 && dpr <= 4) o.maxPixelRatio = dpr;
  const m = params.get('material') as MaterialKind | null;
  if (m && MATERIALS.includes(m)) o.material = m;
  return o;
}
