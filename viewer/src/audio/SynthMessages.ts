/** Messages between the main thread and the modal-synth AudioWorklet (processorOptions / port). */
export interface ModelMessage { type: 'model'; frequencies: Float32Array; decayRates: Float32Array }
export interface StrikeMessage { type: 'strike'; gains: Float32Array; widthS: number; impulseNs: number }
export interface ScrapeMessage {
  type: 'scrape'; gains: Float32Array | null; speed: number; force: number;
  a: Float64Array; order: number; sigma: number; step: number;
}
export interface ScaleMessage { type: 'scale'; value: number }
export type SynthMessage = ModelMessage | StrikeMessage | ScrapeMessage | ScaleMessage;

export interface SynthOptions {
  model?: ModelMessage;
  strike?: StrikeMessage;
  /** Output = scale × pressure (Pa); 1 gives pascal (the offline golden test). */
  scale?: number;
  seed?: number;
}

export const PROCESSOR_NAME = 'physcan-modal-synth';
export const MAX_MODES = 1024;
