/**
 * The application shell: it builds the store, the 3D view with its layers, the toolbar, the side
 * panel with the lecture's panels, the timeline, the pointer editor, the keyboard shortcuts and
 * the link sharing, and ties them to one animation-frame loop. Everything the user changes goes
 * through the store; the view is a function of the scene and the current frame.
 */
import type { Vec3 } from '../core/vector';
import { defaultScene, type SampleScene } from '../sim/default-scene';
import { buildHash, parseHash } from '../sim/sharing/link';
import { SCENE_LIMITS } from '../sim/schema';
import type { Scene } from '../sim/scene';
import { SceneStore } from '../sim/store';
import { createBeadLayer, type BeadSet } from '../scene/arc-length/bead-layer';
import { EQUAL_S_COLOR, EQUAL_U_COLOR } from '../sim/arc-length/palette';
import { createCurveLayer } from '../scene/curves/curve-layer';
import type { LayerContext, SceneLayer } from '../scene/layer';
import { createFitLayer } from '../scene/fitting/fit-layer';
import { createFitTracker, type FitTracker } from '../sim/fitting/fit-tracker';
import { createHeavyWorkClient } from '../sim/work/client';
import { createObjectLayer } from '../scene/object-layer';
import type { OrientationGizmo } from '../scene/orientation/gizmo';
import { createOrientationLayer } from '../scene/orientation/layer';
import { createTrailLayer } from '../scene/speed/trail-layer';
import { createFrameLabLayer, type FrameLabLayer } from '../scene/frames/lab-layer';
import { createCameraLayer, type CameraLayer } from '../scene/camera/camera-layer';
import { Viewport, type CameraView } from '../scene/viewport';
import type { AppContext } from '../ui/context';
import { element } from '../ui/dom';
import { EditorState } from '../ui/editor-state';
import { createNotices, type Notices } from '../ui/notices';
import {
  activeCurveId,
  addCurve,
  deletePoint,
  insertAfter,
  removeCurve,
} from '../sim/curves/edits';
import { setTimeline, setView } from '../sim/edits';
import { mountTimelineBar } from '../ui/timeline-bar';
import { mountToolbar } from '../ui/toolbar';
import { attachEditor } from './editor';
import { attachKeyboard } from './keyboard';
import { Playback } from './playback';
import { startSharing, type Sharing } from './sharing';

export interface AppOptions {
  /** Where the app keeps the last good scene (localStorage in the browser). */
  readonly storage?: Storage | null;
  /** Start playing when the scene opens (default: yes, unless the user prefers reduced motion). */
  readonly autoplay?: boolean;
}

/** What tests and the benchmark read from the running app (`window.__motionLab`). */
export interface MotionLabHandle {
  /** Rendered frame count. */
  readonly frames: number;
  readonly store: SceneStore;
  readonly playback: Playback;
  readonly editor: EditorState;
  readonly viewport: Viewport;
  readonly notices: Notices;
  readonly sharing: Sharing;
  /** The scene's fit as the view shows it: large fits computed in the heavy-work worker. */
  readonly fits: FitTracker;
  /** The rotate gizmo of orientation keys, once the side panels are mounted (null in an embed). */
  orientationGizmo(): OrientationGizmo | null;
  /** Bead centres as drawn. */
  beads(set: BeadSet): Vec3[];
  /** Where each moving object was last drawn, in scene order. */
  objectPositions(): Vec3[];
  /** The frame lab's layer (ribbons, ticks, red flip markers) and the cameras' layer. */
  readonly frameLab: FrameLabLayer;
  readonly cameras: CameraLayer;
  /**
   * Total JavaScript milliseconds spent in animation-frame callbacks and their count, and when
   * the first frame was drawn (milliseconds after navigation start, `performance.now()`).
   */
  readonly stats: {
    readonly ticks: number;
    readonly jsMilliseconds: number;
    readonly firstFrameMilliseconds: number | null;
  };
  /** Where a scene point appears on the page, in CSS pixels (for tests that click on it). */
  screenPosition(point: Vec3): { x: number; y: number };
  /** Resolves once the link written for the current scene is in the address bar. */
  settled(): Promise<void>;
  /** Draws now and reads the canvas back: RGBA rows bottom-up, base64 (for pixel tests). */
  readPixels(): { width: number; height: number; data: string };
}

function base64OfBytes(bytes: Uint8Array): string {
  let text = '';
  const chunk = 0x8000;
  for (let i = 0; i < bytes.length; i += chunk) {
    text += String.fromCharCode(...bytes.subarray(i, i + chunk));
  }
  return btoa(text);
}

const sameVec3 = (a: Vec3, b: Vec3): boolean => a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
const sameCamera = (a: CameraView, b: CameraView): boolean =>
  sameVec3(a.position, b.position) && sameVec3(a.target, b.target);

function prefersReducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}

export async function startApp(
  root: HTMLElement,
  options: AppOptions = {},
): Promise<MotionLabHandle> {
  root.classList.add('app');
  root.replaceChildren();
  const toolbarSlot = element('header', { className: 'app__toolbar' });
  const viewportSlot = element('main', {
    className: 'app__viewport',
    attributes: { 'aria-label': '3D view' },
  });
  const main = element('div', { className: 'app__main', children: [viewportSlot] });
  const timelineSlot = element('footer', { className: 'app__timeline' });
  root.append(toolbarSlot, main, timelineSlot);

  const notices = createNotices(viewportSlot);
  const store = new SceneStore(defaultScene());
  const editor = new EditorState();
  const playback = new Playback(() => store.scene.timeline);
  const viewport = new Viewport(viewportSlot);

  // Title and legend over the canvas: text only (a title may come from anyone's link).
  const title = element('p', { className: 'overlay__title' });
  // Swatch colours through the CSSOM (style.setProperty): a style="…" attribute would need
  // 'unsafe-inline' in the page's style-src (vite.config.ts).
  const swatch = (color: string): HTMLElement => {
    const node = element('span', { className: 'legend__swatch' });
    node.style.setProperty('background-color', color);
    return node;
  };
  const legend = element('ul', {
    className: 'legend',
    attributes: { 'aria-label': 'Legend' },
    children: [
      element('li', { children: [swatch(EQUAL_U_COLOR), 'equal Δu (parameter)'] }),
      element('li', { children: [swatch(EQUAL_S_COLOR), 'equal Δs (arc length)'] }),
    ],
  });
  viewportSlot.append(element('div', { className: 'overlay', children: [title, legend] }));

  // Large fits go to the heavy-work worker (started at the first such fit); the view redraws
  // when a result arrives.
  const fits = createFitTracker({ work: createHeavyWorkClient() });
  // In software WebGL each distinct shader program of a frame costs tens of milliseconds to
  // compile (issue 9 §3): the curves' lines share the grid's program. The other layers are
  // added by addLaterLayers, at present just before the first frame (see there).
  const curveLayer = createCurveLayer();
  viewport.addLayer(curveLayer);
  const beadLayer = createBeadLayer();
  const objectLayer = createObjectLayer();
  const frameLabLayer = createFrameLabLayer();
  const cameraLayer = createCameraLayer();
  const addLaterLayers = (): void => {
    // Captured motion and the surface (issue 11): their layers and the presses their panels ask
    // for, from their own chunk (the surface parser and the capture layer are not needed for the
    // first frame; the first script stays within its size budget).
    void import('./capture-surface').then(({ attachCaptureSurface }) =>
      attachCaptureSurface(viewport, store, (message, kind) =>
        kind === 'error' ? notices.error(message) : notices.info(message),
      ),
    );
    const layers: SceneLayer[] = [beadLayer, objectLayer];
    // A layer that fails to build must not take the editor down with it.
    for (const create of [createTrailLayer, () => createFitLayer(fits), createOrientationLayer]) {
      try {
        layers.push(create());
      } catch (error) {
        console.error(error);
      }
    }
    layers.push(frameLabLayer, cameraLayer);
    for (const layer of layers) viewport.addLayer(layer);
    viewport.setInsetSource(() => {
      const shown = cameraLayer.shown();
      if (shown === null) return null;
      return {
        position: shown.position,
        orientation: shown.orientation,
        fovDegrees: shown.fovDegrees,
        placement: shown.view === 'main' ? 'main' : 'inset',
      };
    });
  };

  const notify = (message: string, kind: 'info' | 'error' = 'info'): void =>
    kind === 'error' ? notices.error(message) : notices.info(message);

  // Every refused edit (sim/store.ts, the one gate) is said somewhere. The field that made it
  // shows it (ui/fields/number-field.ts, the toolbar's curve type); the store calls this before
  // that field has written it, so look a microtask later, when the edit's handler has run, and
  // show a banner only if no message on the page outside the notices already carries the text.
  const refusalShownOnPage = (message: string): boolean => {
    for (const node of root.querySelectorAll('[role="status"], [role="alert"]')) {
      if (notices.element.contains(node)) continue;
      if (node.textContent?.includes(message)) return true;
    }
    return false;
  };
  store.subscribeRefusals((refusal) =>
    queueMicrotask(() => {
      if (!refusalShownOnPage(refusal.message)) notices.error(refusal.message);
    }),
  );

  const context: AppContext = {
    store,
    getFrame: () => playback.frame,
    setFrame: (frame) => playback.seek(frame),
    onFrame: (listener) => playback.onChange(() => listener(playback.frame)),
    getSelection: () => ({ ...editor.selection }),
    onSelection: (listener) => editor.subscribe(listener),
    notify,
    fits,
  };

  // Camera and current frame belong in the link but are not edits: they are written with
  // `replace` (no undo step), and kept when the user undoes an edit.
  const syncViewState = (): void => {
    const scene = store.scene;
    const camera = viewport.cameraView();
    const frame = playback.playing ? scene.timeline.frame : playback.frame;
    let next: Scene = scene;
    if (!sameCamera(camera, scene.view.camera)) next = setView(next, { camera });
    if (frame !== scene.timeline.frame) next = setTimeline(next, { frame });
    if (next !== scene) store.replace(next);
  };
  viewport.controls.addEventListener('end', syncViewState);

  const selectedPoint = (): { curveId: string; index: number } | null => {
    const { curveId, pointIndex } = editor.selection;
    return curveId !== null && pointIndex !== null ? { curveId, index: pointIndex } : null;
  };
  const openScene = (scene: Scene, frame: number | null): void => {
    viewport.setCameraView(scene.view.camera);
    playback.seek(frame ?? scene.timeline.frame);
    editor.select({ curveId: null, objectId: null, pointIndex: null });
  };
  const actions = {
    openExample: (example: SampleScene) => {
      store.commit(example.scene);
      openScene(example.scene, null);
      notify(`${example.title}: ${example.description}`);
    },
    newCurve: () => {
      const added = addCurve(store.scene);
      if (added === null) {
        notify('This scene holds the most curves a link can carry.', 'error');
        return;
      }
      store.commit(added.scene);
      editor.select({ curveId: added.curveId, pointIndex: null });
      editor.setDrawMode(true);
      notify('New curve: click the work plane to place its points.');
    },
    deleteCurve: () => {
      const curveId = activeCurveId(store.scene, editor.selection.curveId);
      if (curveId === null) return;
      store.commit(removeCurve(store.scene, curveId));
      editor.select({ curveId: null, objectId: null, pointIndex: null });
    },
    undo: () => {
      if (store.undo()) syncViewState();
    },
    redo: () => {
      if (store.redo()) syncViewState();
    },
    insertPoint: () => {
      const selected = selectedPoint();
      if (selected === null) {
        notify('Select a point first: the new one goes between it and the next.');
        return;
      }
      const curve = store.scene.curves.find((c) => c.id === selected.curveId);
      if (curve !== undefined && curve.points.length >= SCENE_LIMITS.pointsPerCurve) {
        notify(`A curve holds at most ${SCENE_LIMITS.pointsPerCurve} points.`, 'error');
        return;
      }
      const next = insertAfter(store.scene, selected.curveId, selected.index);
      if (next === store.scene) return;
      store.commit(next);
      editor.select({ pointIndex: selected.index + 1 });
    },
    deletePoint: () => {
      const selected = selectedPoint();
      if (selected === null) return;
      store.commit(deletePoint(store.scene, selected.curveId, selected.index));
      const remaining =
        store.scene.curves.find((c) => c.id === selected.curveId)?.points.length ?? 0;
      editor.select({
        pointIndex: remaining === 0 ? null : Math.min(selected.index, remaining - 1),
      });
    },
    copyLink: () => void sharing.copyLink(),
    copyEmbedCode: () => void sharing.copyEmbedCode(),
  };

  const sharing = await startSharing({
    store,
    storage: options.storage === undefined ? safeLocalStorage() : options.storage,
    notices,
    onLoad: openScene,
  });
  root.classList.toggle('app--embed', sharing.embed);
  if (sharing.embed) {
    // From a course page to the full editor, with the same scene, in a new tab.
    const open = element('a', {
      className: 'overlay__open',
      text: 'Open in Motion Lab ↗',
      attributes: {
        target: '_blank',
        rel: 'noopener',
        title: 'Open this scene in the full editor',
      },
    });
    const refresh = (): void => {
      const state = parseHash(location.hash);
      const hash =
        state.scene === null ? '' : buildHash({ scene: state.scene, frame: state.frame });
      open.href = location.href.split('#')[0] + hash;
    };
    for (const event of ['pointerdown', 'focus', 'mouseenter'])
      open.addEventListener(event, refresh);
    refresh();
    viewportSlot.querySelector('.overlay')?.append(open);
  }

  // The side panel's column is reserved by the layout; its panels (which compute every
  // arc-length method of the curve) are loaded and mounted right after the first frame is on
  // screen, from their own chunk (side-panels.ts).
  let mountPanels = async (): Promise<void> => undefined;
  let orientationGizmo: OrientationGizmo | null = null;
  const toggleRotateGizmo = (): void => {
    if (orientationGizmo === null) return;
    orientationGizmo.setEnabled(!orientationGizmo.enabled);
    notify(
      !orientationGizmo.enabled
        ? 'Rotate gizmo off (R turns it on again).'
        : orientationGizmo.visible
          ? 'Rotate gizmo on: drag a ring to turn the selected key.'
          : 'Rotate gizmo on: select a key in the Orientation panel to turn it.',
    );
  };
  if (!sharing.embed) {
    const toolbar = toolbarSlot;
    mountToolbar(toolbar, store, editor, actions);
    mountPanels = async () => {
      const { mountSidePanels } = await import('./side-panels');
      orientationGizmo = mountSidePanels(
        main,
        context,
        store,
        editor,
        actions,
        viewport,
      ).orientationGizmo;
    };
    attachEditor(viewport, store, editor, notify);
    attachKeyboard(window, {
      togglePlay: () => playback.toggle(),
      step: (delta) => playback.step(delta),
      first: () => {
        playback.pause();
        playback.seek(0);
      },
      last: () => {
        playback.pause();
        playback.seek(store.scene.timeline.frames);
      },
      undo: actions.undo,
      redo: actions.redo,
      deletePoint: actions.deletePoint,
      insertPoint: actions.insertPoint,
      toggleDrawMode: () => editor.setDrawMode(!editor.drawMode),
      newCurve: actions.newCurve,
      toggleRotateGizmo,
      escape: () => {
        if (orientationGizmo?.leave()) return;
        if (editor.drawMode) editor.setDrawMode(false);
        else editor.select({ pointIndex: null });
      },
    });
  } else {
    toolbarSlot.remove();
    attachKeyboard(window, {
      togglePlay: () => playback.toggle(),
      step: (delta) => playback.step(delta),
      first: () => playback.seek(0),
      last: () => playback.seek(store.scene.timeline.frames),
      undo: () => undefined,
      redo: () => undefined,
      deletePoint: () => undefined,
      insertPoint: () => undefined,
      toggleDrawMode: () => undefined,
      newCurve: () => undefined,
      toggleRotateGizmo: () => undefined,
      escape: () => undefined,
    });
  }
  mountTimelineBar(timelineSlot, store, playback);

  // The view follows the store and the clock, batched to one update per animation frame.
  let sceneChanged = true;
  let frameChanged = true;
  let pausedFrameTimer: ReturnType<typeof setTimeout> | undefined;
  store.subscribe((scene) => {
    sceneChanged = true;
    playback.clamp();
    const { curveId, pointIndex } = editor.selection;
    if (curveId !== null) {
      const curve = scene.curves.find((c) => c.id === curveId);
      if (curve === undefined) editor.select({ curveId: null, pointIndex: null });
      else if (pointIndex !== null && pointIndex >= curve.points.length) {
        editor.select({ pointIndex: curve.points.length > 0 ? curve.points.length - 1 : null });
      }
    }
  });
  playback.onChange(() => {
    frameChanged = true;
    clearTimeout(pausedFrameTimer);
    if (!playback.playing) pausedFrameTimer = setTimeout(syncViewState, 200);
  });
  const layerContext = (): LayerContext => ({
    selectedObjectId: editor.selection.objectId,
    selectedCurveId: editor.selection.curveId,
  });
  fits.subscribe((state) => {
    if (state.kind === 'ready') sceneChanged = true;
  });
  editor.subscribe(() => {
    const { curveId, pointIndex } = editor.selection;
    curveLayer.setSelectedPoint(curveId, pointIndex);
    sceneChanged = true;
  });

  const stats = { ticks: 0, jsMilliseconds: 0, firstFrameMilliseconds: null as number | null };
  const renderTitle = (): void => {
    title.textContent = store.scene.title;
    title.hidden = store.scene.title === '';
  };
  let failures = 0;
  const tick = (now: number): void => {
    const start = performance.now();
    try {
      playback.tick(now);
      if (sceneChanged || frameChanged) {
        if (sceneChanged) renderTitle();
        sceneChanged = false;
        frameChanged = false;
        viewport.update(store.scene, playback.frame, layerContext());
      }
      if (viewport.renderIfNeeded() && stats.firstFrameMilliseconds === null) {
        stats.firstFrameMilliseconds = performance.now();
      }
    } catch (error) {
      // One failing frame (a layer's bug) must not stop the loop; say it once, not 60 times a second.
      if (failures === 0) notify(`Drawing failed: ${String(error)}`, 'error');
      failures += 1;
      console.error(error);
    } finally {
      stats.ticks += 1;
      stats.jsMilliseconds += performance.now() - start;
      requestAnimationFrame(tick);
    }
  };

  const autoplay = options.autoplay ?? !prefersReducedMotion();
  if (autoplay) playback.play();
  // The first frame is drawn right away, not one animation frame later. The
  // toolbar and the timeline took their height from the view since it was created: measure it
  // again first, so the first frame has the final size and the resize observer's first call
  // (which would reallocate the drawing buffer behind the first frame's draw) finds nothing to do.
  viewport.resize();
  // All layers are in the first frame for now: adding them in the frame after it (which cut the
  // programs linked before the first frame from 12 to 4) left the GPU process compiling their
  // shaders after the app said it was ready, and frames stalled for 0.5–2 s there (the CSP e2e
  // test's "later frames drawn" failed); see the report of issue 9 §3.
  addLaterLayers();
  tick(performance.now());
  await new Promise((resolve) => setTimeout(resolve, 0));
  await mountPanels();

  return {
    get frames() {
      return viewport.frames;
    },
    store,
    playback,
    editor,
    viewport,
    notices,
    sharing,
    fits,
    orientationGizmo: () => orientationGizmo,
    beads: (set) => beadLayer.positions(set),
    objectPositions: () => objectLayer.positions(),
    frameLab: frameLabLayer,
    cameras: cameraLayer,
    stats,
    screenPosition(point) {
      const rect = viewport.canvas.getBoundingClientRect();
      const v = viewport.camera.position
        .clone()
        .set(point[0], point[1], point[2])
        .project(viewport.camera);
      return {
        x: rect.left + ((v.x + 1) / 2) * rect.width,
        y: rect.top + ((1 - v.y) / 2) * rect.height,
      };
    },
    settled: () => sharing.settled(),
    readPixels() {
      // Read in the same task as the draw: without preserveDrawingBuffer the buffer is only
      // guaranteed until the frame is presented.
      viewport.update(store.scene, playback.frame, layerContext());
      viewport.render();
      const gl = viewport.renderer.getContext();
      const width = gl.drawingBufferWidth;
      const height = gl.drawingBufferHeight;
      const bytes = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, bytes);
      return { width, height, data: base64OfBytes(bytes) };
    },
  };
}

function safeLocalStorage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    // Storage can be blocked (privacy settings, a sandboxed iframe): work without it.
    return null;
  }
}
