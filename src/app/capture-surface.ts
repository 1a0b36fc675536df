/**
 * The capture and surface layers in the 3D view, and the presses the Capture and Surface panels
 * ask for (ui/capture/pointer-tool.ts): a click on the surface mesh sets A or B; in record mode
 * a press, drag and release on the work plane records the pointer's path with its event times
 * (a real, noisy capture: every pointermove, coalesced events included) as the capture's
 * samples. These handlers run in the capture phase before the curve editor's, and only while a
 * tool is active, so they take the press from the editor and the orbit camera then and only then.
 */
import { Raycaster, Vector2 } from 'three';
import type { Vec3 } from '../core/vector';
import { createCaptureLayer, type CaptureLayer } from '../scene/capture/capture-layer';
import { pointerOnPlane, workPlaneThrough } from '../scene/curves/work-plane';
import { createSurfaceLayer, type SurfaceLayer } from '../scene/surface/surface-layer';
import type { Viewport } from '../scene/viewport';
import { setSamples } from '../sim/capture/edits';
import type { SceneStore } from '../sim/store';
import { setEndpoint } from '../sim/surface/edits';
import { pointerTool } from '../ui/capture/pointer-tool';

export interface CaptureSurfaceView {
  readonly captureLayer: CaptureLayer;
  readonly surfaceLayer: SurfaceLayer;
  dispose(): void;
}

export function attachCaptureSurface(
  viewport: Viewport,
  store: SceneStore,
  notify: (message: string, kind?: 'info' | 'error') => void,
): CaptureSurfaceView {
  const captureLayer = createCaptureLayer();
  const surfaceLayer = createSurfaceLayer();
  viewport.addLayer(captureLayer);
  viewport.addLayer(surfaceLayer);
  const canvas = viewport.canvas;
  const container = canvas.parentElement ?? canvas;
  const ndc = new Vector2();
  const raycaster = new Raycaster();
  let recording: { pointerId: number; times: number[]; points: Vec3[] } | null = null;

  const onPlane = (event: PointerEvent): Vec3 | null => {
    viewport.pointerToNdc(event.clientX, event.clientY, ndc);
    return pointerOnPlane(viewport.camera, ndc, workPlaneThrough(store.scene.view.workPlane, null));
  };

  const onPointerDown = (event: PointerEvent): void => {
    const mode = pointerTool.mode;
    if (mode === 'none' || event.button !== 0) return;
    event.stopImmediatePropagation();
    event.preventDefault();
    if (mode === 'record') {
      const p = onPlane(event);
      recording = { pointerId: event.pointerId, times: [], points: [] };
      if (p) {
        recording.times.push(event.timeStamp / 1000);
        recording.points.push(p);
      }
      canvas.setPointerCapture?.(event.pointerId);
      return;
    }
    viewport.pointerToNdc(event.clientX, event.clientY, ndc);
    raycaster.setFromCamera(ndc, viewport.camera);
    const hit = surfaceLayer.pick(raycaster);
    if (hit === null) {
      notify('Click on the surface to place the point.', 'info');
      return;
    }
    const next = setEndpoint(store.scene, mode === 'pick-a' ? 'a' : 'b', hit);
    if (next) store.commit(next);
    pointerTool.set('none');
  };

  const onPointerMove = (event: PointerEvent): void => {
    if (recording === null || event.pointerId !== recording.pointerId) return;
    event.stopImmediatePropagation();
    const events = event.getCoalescedEvents?.() ?? [event];
    for (const sample of events.length > 0 ? events : [event]) {
      const p = onPlane(sample);
      const t = sample.timeStamp / 1000;
      const last = recording.times[recording.times.length - 1];
      if (p === null || (last !== undefined && !(t > last))) continue;
      recording.times.push(t);
      recording.points.push(p);
    }
  };

  const onPointerUp = (event: PointerEvent): void => {
    if (recording === null || event.pointerId !== recording.pointerId) return;
    event.stopImmediatePropagation();
    const { times, points } = recording;
    recording = null;
    pointerTool.set('none');
    if (times.length < 2) {
      notify('Press and drag on the work plane to record a path.', 'info');
      return;
    }
    const start = times[0]!;
    const outcome = setSamples(
      store.scene,
      'recorded',
      times.map((t) => t - start),
      points,
    );
    if (!outcome.ok) notify(outcome.message, 'error');
    else {
      store.commit(outcome.scene);
      notify(`Recorded ${times.length} samples.`, 'info');
    }
  };

  container.addEventListener('pointerdown', onPointerDown, { capture: true });
  canvas.addEventListener('pointermove', onPointerMove, { capture: true });
  canvas.addEventListener('pointerup', onPointerUp, { capture: true });
  canvas.addEventListener('pointercancel', onPointerUp, { capture: true });
  return {
    captureLayer,
    surfaceLayer,
    dispose() {
      container.removeEventListener('pointerdown', onPointerDown, { capture: true });
      canvas.removeEventListener('pointermove', onPointerMove, { capture: true });
      canvas.removeEventListener('pointerup', onPointerUp, { capture: true });
      canvas.removeEventListener('pointercancel', onPointerUp, { capture: true });
    },
  };
}
