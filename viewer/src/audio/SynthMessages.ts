/** Messages between the main thread and the modal-synth AudioWorklet (processorOptions / port). */
export interface ModelMessage { type: 'model'; frequencies: Float32Array; decayRates: Float32Array }
/** Contact gains: real parts `gains` (N,) and imaginary parts `gainsIm` (N,), null for real gains (Eq. 3). */
export interface StrikeMessage { type: 'strike'; gains: Float32Array; gainsIm: Float32Array | null; widthS: number; impulseNs: number }
export interface ScrapeMessage {
  type: 'scrape'; gains: Float32Array | null; gainsIm: Float32Array | null; speed: number; force: number;
  a: Float64Array; order: number; mu: number; sigma: number; step: number;
  /** Ask the worklet to answer with a {@link MuEMessage} (the μ_e now sounding). */
  report: boolean;
}
/** Worklet → main thread: μ_e (≥ 0, finite: a not-yet-sounding exciter sends none) of the scrape exciter's last sample and its μ. */
export interface MuEMessage { type: 'muE'; muE: number; mu: number }
/**
 * A scripted scrape for offline rendering (the Python comparison): contact blocks starting at
 * `starts` (samples, multiples of the 128-frame render quantum), each with its gains (N,) (and
 * their imaginary parts in `gainsIm`, empty for real gains),
 * AR coefficients (order,), μ and σ, flattened block-major; per-sample speeds (m/s) for the
 * `speeds.length` samples in contact, after which the contact ends; normal force (N), Δ (m).
 */
export interface ScrapeScript {
  starts: Int32Array; gains: Float32Array; gainsIm: Float32Array; a: Float64Array; order: number;
  mu: Float64Array; sigma: Float64Array; speeds: Float64Array; force: number; step: number;
}
export interface ScaleMessage { type: 'scale'; value: number }
export type SynthMessage = ModelMessage | StrikeMessage | ScrapeMessage | ScaleMessage;

export interface SynthOptions {
  model?: ModelMessage;
  strike?: StrikeMessage;
  scrapeScript?: ScrapeScript;
  /** Output = scale × pressure (Pa); 1 gives pascal (the offline golden test). */
  scale?: number;
  seed?: number;
}

export const PROCESSOR_NAME = 'physcan-modal-synth';
export const MAX_MODES = 1024;
