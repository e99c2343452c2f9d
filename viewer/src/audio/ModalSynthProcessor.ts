import { ModalSynth } from './ModalSynth';
import { PROCESSOR_NAME } from './SynthMessages';

// The worklet module the viewer ships (modal-synth-processor.js): the modal synthesizer alone.
registerProcessor(PROCESSOR_NAME, ModalSynth);
