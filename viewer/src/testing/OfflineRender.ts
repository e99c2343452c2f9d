import { PROCESSOR_NAME, SynthOptions } from '../audio/SynthMessages';

/**
 * Render the modal-synth worklet at `processorUrl` offline (an OfflineAudioContext, one
 * channel): `frames` float32 samples at `fs` Hz, in pascal for `opts.scale` = 1. The browser
 * tests' strike uses the shipped worklet (modal-synth-processor.js) against
 * physcan.sound.synth.render_impact, their scripted scrape the test one
 * (test-synth-processor.js) against physcan.sound.render.render_scrape_wav.
 */
export async function renderOffline(processorUrl: string, frames: number, fs: number, opts: SynthOptions): Promise<Float32Array> {
  const ctx = new OfflineAudioContext(1, frames, fs);
  await ctx.audioWorklet.addModule(processorUrl);
  const node = new AudioWorkletNode(ctx, PROCESSOR_NAME, { numberOfInputs: 0, outputChannelCount: [1], processorOptions: opts });
  node.connect(ctx.destination);
  const buf = await ctx.startRendering();
  return buf.getChannelData(0);
}
