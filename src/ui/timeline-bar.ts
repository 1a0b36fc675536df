/**
 * The timeline at the bottom: step back, play/pause, step forward, loop, a scrub slider, the
 * current frame and time, and the duration (frames) and frames per second. Duration, fps and loop
 * are part of the scene (undoable, in the link); playing and the current frame are the clock's.
 */
import type { SceneStore } from '../sim/store';
import { SCENE_LIMITS } from '../sim/schema';
import { button, element, labelled } from './dom';
import { setTimeline } from '../sim/edits';
import type { Panel } from './context';

/** What the timeline needs of the playback clock (the app's `Playback` implements it). */
export interface PlaybackControl {
  readonly frame: number;
  readonly playing: boolean;
  play(): void;
  pause(): void;
  toggle(): void;
  seek(frame: number): void;
  step(delta: number): void;
  onChange(listener: () => void): () => void;
}

const formatSeconds = (seconds: number): string => `${seconds.toFixed(2)} s`;

/** Parses a whole number in [min, max] typed by the user, or explains why it is not one. */
export function parseBounded(
  text: string,
  min: number,
  max: number,
  integer: boolean,
): { ok: true; value: number } | { ok: false; message: string } {
  const trimmed = text.trim();
  const value = trimmed === '' ? Number.NaN : Number(trimmed);
  if (!Number.isFinite(value)) return { ok: false, message: `“${trimmed}” is not a number.` };
  if (integer && !Number.isInteger(value)) return { ok: false, message: 'Use a whole number.' };
  if (value < min || value > max) {
    return { ok: false, message: `Use a value from ${min} to ${max}.` };
  }
  return { ok: true, value };
}

export function mountTimelineBar(
  container: HTMLElement,
  store: SceneStore,
  playback: PlaybackControl,
): Panel {
  const root = element('div', {
    className: 'timeline',
    attributes: { role: 'group', 'aria-label': 'Timeline' },
  });
  const stepBack = button('◁', 'Previous frame (←)', () => playback.step(-1), {
    className: 'button button--icon',
  });
  const play = button('▶', 'Play (Space)', () => playback.toggle(), {
    className: 'button button--icon button--primary',
  });
  play.dataset.test = 'play';
  const stepForward = button('▷', 'Next frame (→)', () => playback.step(1), {
    className: 'button button--icon',
  });
  const loop = button(
    'Loop',
    'Loop playback',
    () => store.update((scene) => setTimeline(scene, { loop: !scene.timeline.loop })),
    { className: 'button button--toggle' },
  );

  const scrub = element('input', {
    className: 'timeline__scrub',
    attributes: { type: 'range', min: '0', step: '1', 'aria-label': 'Current frame' },
  });
  scrub.addEventListener('input', () => {
    playback.pause();
    playback.seek(Number(scrub.value));
  });

  const readout = element('output', {
    className: 'timeline__readout',
    attributes: { 'aria-label': 'Current frame and time', 'data-test': 'frame-readout' },
  });

  const message = element('span', {
    className: 'field__message',
    attributes: { role: 'alert', 'aria-live': 'assertive' },
  });
  const numberInput = (value: string): HTMLInputElement =>
    element('input', {
      className: 'input input--short',
      attributes: { type: 'text', inputmode: 'numeric', value, autocomplete: 'off' },
    });
  const framesInput = numberInput('');
  const fpsInput = numberInput('');
  const commitNumber = (
    input: HTMLInputElement,
    name: string,
    min: number,
    max: number,
    integer: boolean,
    apply: (value: number) => void,
  ): void => {
    const parsed = parseBounded(input.value, min, max, integer);
    if (!parsed.ok) {
      message.textContent = `${name}: ${parsed.message}`;
      input.setAttribute('aria-invalid', 'true');
      return;
    }
    message.textContent = '';
    input.removeAttribute('aria-invalid');
    apply(parsed.value);
  };
  framesInput.addEventListener('change', () =>
    commitNumber(
      framesInput,
      'Duration',
      SCENE_LIMITS.framesMin,
      SCENE_LIMITS.framesMax,
      true,
      (frames) =>
        store.update((scene) =>
          setTimeline(scene, { frames, frame: Math.min(scene.timeline.frame, frames) }),
        ),
    ),
  );
  fpsInput.addEventListener('change', () =>
    commitNumber(
      fpsInput,
      'Frames per second',
      SCENE_LIMITS.fpsMin,
      SCENE_LIMITS.fpsMax,
      false,
      (fps) => store.update((scene) => setTimeline(scene, { fps })),
    ),
  );

  root.append(
    element('div', {
      className: 'timeline__buttons',
      children: [stepBack, play, stepForward, loop],
    }),
    scrub,
    readout,
    element('div', {
      className: 'timeline__settings',
      children: [
        labelled('Frames', framesInput, { id: 'timeline-frames' }),
        labelled('fps', fpsInput, { id: 'timeline-fps' }),
        message,
      ],
    }),
  );
  container.append(root);

  // Playback calls this every animation frame: touch the DOM only where what it shows changes
  // (while playing that is the readout, and the scrub position once per whole frame).
  let shownState = '';
  let shownWhole = '';
  let shownReadout = '';
  const render = (): void => {
    const { frames, fps, loop: looping } = store.scene.timeline;
    const frame = playback.frame;
    const whole = Math.round(frame);
    const state = `${frames}|${fps}|${looping}|${playback.playing}`;
    if (state !== shownState) {
      shownState = state;
      shownWhole = '';
      scrub.max = String(frames);
      play.textContent = playback.playing ? '❚❚' : '▶';
      const playTitle = playback.playing ? 'Pause (Space)' : 'Play (Space)';
      play.title = playTitle;
      play.setAttribute('aria-label', playTitle);
      play.setAttribute('aria-pressed', String(playback.playing));
      loop.setAttribute('aria-pressed', String(looping));
      if (document.activeElement !== framesInput) framesInput.value = String(frames);
      if (document.activeElement !== fpsInput) fpsInput.value = String(fps);
    }
    const wholeText = String(whole);
    if (wholeText !== shownWhole) {
      shownWhole = wholeText;
      if (scrub.value !== wholeText) scrub.value = wholeText;
      scrub.setAttribute('aria-valuetext', `frame ${whole} of ${frames}`);
    }
    const readoutText = `Frame ${whole} / ${frames} · ${formatSeconds(frame / fps)} / ${formatSeconds(frames / fps)}`;
    if (readoutText !== shownReadout) {
      shownReadout = readoutText;
      readout.textContent = readoutText;
    }
  };
  render();
  const unsubscribers = [playback.onChange(render), store.subscribe(render)];

  return {
    dispose() {
      for (const unsubscribe of unsubscribers) unsubscribe();
      root.remove();
    },
  };
}
