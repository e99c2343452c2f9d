import type { SoundData } from '../model/BehaviorData';
import type { ContactGains } from './ContactGains';
import { MuEMessage, PROCESSOR_NAME, ScrapeMessage, StrikeMessage, SynthOptions } from './SynthMessages';

/**
 * Main-thread side of the modal synth: an AudioContext (made on the first gesture), the
 * AudioWorklet node, a gain and an AnalyserNode for the live spectrum. Message objects are
 * preallocated and reused; the browser copies them on `postMessage`.
 */
export class AudioEngine {
  ctx: AudioContext | null = null;
  analyser: AnalyserNode | null = null;
  private node: AudioWorkletNode | null = null;
  private starting: Promise<void> | null = null;
  private sound: SoundData | null = null;
  private scale = 1;
  /** Strikes sent to the worklet (voices started) since the page loaded. */
  strikes = 0;
  /** The scrape exciter's μ_e reported by the worklet (NaN: none yet), and reports received. */
  muE = NaN;
  muEReports = 0;
  /** Called with each μ_e the worklet reports (the rub's friction readout). */
  onMuE: ((muE: number, mu: number) => void) | null = null;
  private readonly strikeMsg: StrikeMessage = { type: 'strike', gains: new Float32Array(0), gainsIm: null, widthS: 0, impulseNs: 0 };
  private readonly scrapeMsg: ScrapeMessage = {
    type: 'scrape', gains: null, gainsIm: null, speed: 0, force: 0, a: new Float64Array(32), order: 0, mu: 0, sigma: 0, step: 1e-4,
    report: false,
  };

  constructor(private readonly processorUrl: string) {}

  /** Use this model from now on; `scale` maps pascal to the output's full scale. */
  setModel(sound: SoundData | null, scale: number): void {
    this.sound = sound;
    this.scale = scale;
    if (this.node && sound) {
      this.node.port.postMessage({ type: 'model', frequencies: sound.frequencies, decayRates: sound.decayRates });
      this.node.port.postMessage({ type: 'scale', value: scale });
    }
  }

  /** Start audio (call from a user gesture); resolves when the worklet runs. */
  start(): Promise<void> {
    if (this.starting) return this.starting;
    this.starting = (async () => {
      const ctx = new AudioContext({ latencyHint: 'interactive' });
      await ctx.audioWorklet.addModule(this.processorUrl);
      const opts: SynthOptions = { scale: this.scale, seed: 1 };
      if (this.sound) opts.model = { type: 'model', frequencies: this.sound.frequencies, decayRates: this.sound.decayRates };
      const node = new AudioWorkletNode(ctx, PROCESSOR_NAME, { numberOfInputs: 0, outputChannelCount: [1], processorOptions: opts });
      const analyser = ctx.createAnalyser();
      analyser.fftSize = 2048;
      analyser.smoothingTimeConstant = 0.6;
      node.port.onmessage = (e: MessageEvent<MuEMessage>) => {
        if (e.data.type !== 'muE') return;
        this.muE = e.data.muE;
        this.muEReports++;
        if (this.onMuE && e.data.muE === e.data.muE) this.onMuE(e.data.muE, e.data.mu);
      };
      node.connect(analyser);
      analyser.connect(ctx.destination);
      this.ctx = ctx;
      this.node = node;
      this.analyser = analyser;
      if (ctx.state !== 'running') await ctx.resume();
    })();
    return this.starting;
  }

  /** An impact: contact gains (ContactGains.at), raised-cosine width τ (s), impulse J (N·s). */
  strike(gains: ContactGains, widthS: number, impulseNs: number): void {
    if (!this.node) return;
    const m = this.strikeMsg;
    m.gains = gains.re;
    m.gainsIm = gains.im;
    m.widthS = widthS;
    m.impulseNs = impulseNs;
    this.node.port.postMessage(m);
    this.strikes++;
  }

  /** True once the worklet runs (strikes and scrapes reach it). */
  get running(): boolean {
    return this.node !== null;
  }

  /**
   * Scraping: gains (ContactGains.at, or null to keep), speed m/s, normal force N (0 ends the contact), AR a (p,), μ, σ, Δ m;
   * `report`: the worklet answers with the μ_e it is sounding (`onMuE`).
   */
  scrape(gains: ContactGains | null, speed: number, force: number, a: Float64Array, order: number,
    mu: number, sigma: number, step: number, report = false): void {
    if (!this.node) return;
    const m = this.scrapeMsg;
    m.report = report;
    m.gains = gains ? gains.re : null;
    m.gainsIm = gains ? gains.im : null;
    m.speed = speed;
    m.force = force;
    m.a.set(a.subarray(0, Math.min(order, 32)));
    m.order = Math.min(order, 32);
    m.mu = mu;
    m.sigma = sigma;
    m.step = step;
    this.node.port.postMessage(m);
  }
}
