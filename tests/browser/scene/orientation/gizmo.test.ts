// The rotate gizmo of orientation keys, on a real Viewport in Chromium: where the proxy sits and
// how it is turned, what a drag writes into the key and how undo takes it back, the orbit camera
// held still during a drag, the gizmo hidden when there is no key to turn, and the Orientation
// panel telling it which key is selected.
import {
  Color,
  Quaternion as ThreeQuaternion,
  Vector2,
  Vector3,
  type BufferGeometry,
  type Mesh,
  type MeshLambertMaterial,
} from 'three';
import { afterEach, describe, expect, it } from 'vitest';
import { fromAxisAngle } from '../../../../src/core/rotation/axis-angle';
import { radians } from '../../../../src/core/units';
import { createCurveSpec, createObject, createScene } from '../../../../src/sim/default-scene';
import { evaluateObject } from '../../../../src/sim/evaluate';
import type { OrientationSpec, Quaternion, Scene } from '../../../../src/sim/scene';
import { SceneStore } from '../../../../src/sim/store';
import {
  createOrientationGizmo,
  GIZMO_POSE_NAME,
  type OrientationGizmo,
} from '../../../../src/scene/orientation/gizmo';
import { screenUnit } from '../../../../src/scene/screen-scale';
import { Viewport } from '../../../../src/scene/viewport';
import type { AppContext, Panel } from '../../../../src/ui/context';
import { removeKey, setKeyRotation, withOrientation } from '../../../../src/sim/orientation/edits';
import { mountOrientationPanel } from '../../../../src/ui/orientation/panel';

const KEY_0: Quaternion = [1, 0, 0, 0];
/** 100° about a tilted axis: every component non-zero, so a w-first / w-last mix-up shows. */
const KEY_60: Quaternion = fromAxisAngle([1, 2, -2], radians((100 * Math.PI) / 180));

function testScene(): Scene {
  const curve = createCurveSpec({
    points: [
      [-2, 0, 0],
      [0, 1, 1],
      [2, 0, -1],
    ],
  });
  const orientation: OrientationSpec = {
    mode: 'keys',
    method: 'slerp',
    longPath: false,
    ghosts: false,
    keys: [
      { frame: 0, q: KEY_0 },
      { frame: 60, q: KEY_60 },
    ],
  };
  return createScene({
    curves: [curve],
    objects: [createObject(curve.id, { id: 'object-1', name: 'Arrow', orientation })],
    timeline: { frames: 120, fps: 30, loop: false, frame: 0 },
  });
}

const keyOf = (scene: Scene, frame: number): Quaternion =>
  scene.objects[0]!.orientation.keys.find((k) => k.frame === frame)!.q;

/** |q₁ · q₂| (three.js order on the left, [w, x, y, z] on the right): 1 for one rotation. */
const alignment = (a: ThreeQuaternion, b: Quaternion): number =>
  Math.abs(a.w * b[0] + a.x * b[1] + a.y * b[2] + a.z * b[3]);

let viewport: Viewport | null = null;
let gizmo: OrientationGizmo | null = null;
let panel: Panel | null = null;
afterEach(() => {
  panel?.dispose();
  gizmo?.dispose();
  viewport?.dispose();
  panel = gizmo = viewport = null;
  document.body.replaceChildren();
});

function setup() {
  const container = document.createElement('div');
  container.style.cssText = 'width: 480px; height: 360px';
  document.body.append(container);
  viewport = new Viewport(container);
  const store = new SceneStore(testScene());
  gizmo = createOrientationGizmo(viewport, store);
  return { view: viewport, store, gizmo };
}

/** What TransformControls does on a ring drag: dragging on, the proxy turned (objectChange), off. */
function drag(target: OrientationGizmo, turns: readonly ThreeQuaternion[]): void {
  const controls = target.controls!;
  controls.dragging = true;
  for (const turn of turns) {
    target.proxy.quaternion.copy(turn);
    controls.dispatchEvent({ type: 'objectChange' });
  }
  controls.dragging = false;
}

describe('orientation gizmo', () => {
  it('with no key selected is hidden and has not built its TransformControls yet', () => {
    const { view, gizmo } = setup();
    expect(gizmo.visible).toBe(false);
    expect(gizmo.proxy.visible).toBe(false);
    expect(gizmo.controls).toBeNull();
    expect(view.root.getObjectByName('orientation-gizmo')).toBeUndefined();
  });

  it('sits at the object’s evaluated position at the key’s frame, turned by the key', () => {
    const { view, store, gizmo } = setup();
    gizmo.selectKey({ objectId: 'object-1', frame: 60 });
    expect(gizmo.visible).toBe(true);
    const controls = gizmo.controls!;
    expect(controls.mode).toBe('rotate');
    expect(controls.object).toBe(gizmo.proxy);
    expect(view.root.getObjectByName('orientation-gizmo')?.visible).toBe(true);
    const scene = store.scene;
    const at = evaluateObject(scene, scene.objects[0]!, 60).position;
    expect(gizmo.proxy.position.toArray()).toEqual([...at]);
    // And not where the object is at the current frame 0: the key's own time on the path.
    const start = evaluateObject(scene, scene.objects[0]!, 0).position;
    expect(gizmo.proxy.position.distanceTo(new Vector3(...start))).toBeGreaterThan(1);
    expect(alignment(gizmo.proxy.quaternion, KEY_60)).toBeCloseTo(1, 14);
    const [w, x, y, z] = KEY_60;
    for (const [mine, theirs] of [
      [gizmo.proxy.quaternion.w, w],
      [gizmo.proxy.quaternion.x, x],
      [gizmo.proxy.quaternion.y, y],
      [gizmo.proxy.quaternion.z, z],
    ])
      expect(mine).toBeCloseTo(theirs!, 14);
  });

  it('shows the key’s pose inside the rings: the object’s colour, at its size on screen', () => {
    const { view, store, gizmo } = setup();
    gizmo.selectKey({ objectId: 'object-1', frame: 60 });
    view.render();
    const pose = gizmo.proxy.getObjectByName(GIZMO_POSE_NAME) as Mesh<
      BufferGeometry,
      MeshLambertMaterial
    >;
    expect(pose.material.color.getHexString()).toBe(
      new Color(store.scene.objects[0]!.color).getHexString(),
    );
    expect(pose.material.opacity).toBeLessThan(1);
    expect(pose.geometry.getAttribute('position').count).toBeGreaterThan(0);
    // Eight screen units, the moving objects' size, for the camera of the last draw.
    expect(pose.scale.x).toBeCloseTo(screenUnit(view.camera, view.controls.target) * 8, 12);
    // The world pose is the key's position and rotation.
    const world = new ThreeQuaternion();
    pose.getWorldQuaternion(world);
    expect(alignment(world, KEY_60)).toBeCloseTo(1, 14);
  });

  it('follows the store: the key turned elsewhere (the panel’s numbers) turns the proxy', () => {
    const { store, gizmo } = setup();
    gizmo.selectKey({ objectId: 'object-1', frame: 0 });
    const turned = fromAxisAngle([0, 0, 1], radians(0.7));
    store.update((scene) =>
      withOrientation(scene, 'object-1', (spec) => setKeyRotation(spec, 0, turned)),
    );
    expect(alignment(gizmo.proxy.quaternion, turned)).toBeCloseTo(1, 14);
  });

  it('a drag writes the turned rotation into the key, normalized and w first; one undo restores it', () => {
    const { view, store, gizmo } = setup();
    gizmo.selectKey({ objectId: 'object-1', frame: 60 });
    const steps = [0.2, 0.5, 0.9].map((angle) =>
      new ThreeQuaternion().setFromAxisAngle(new Vector3(0, 1, 0), angle),
    );
    // The last step as TransformControls might leave it: a hair off the unit sphere.
    const last = steps[2]!.clone();
    last.set(last.x * 1.001, last.y * 1.001, last.z * 1.001, last.w * 1.001);
    const controls = gizmo.controls!;
    controls.dragging = true;
    expect(view.controls.enabled).toBe(false);
    expect(gizmo.dragging).toBe(true);
    for (const turn of [steps[0]!, steps[1]!, last]) {
      gizmo.proxy.quaternion.copy(turn);
      controls.dispatchEvent({ type: 'objectChange' });
    }
    controls.dragging = false;
    expect(view.controls.enabled).toBe(true);
    expect(gizmo.dragging).toBe(false);

    const q = keyOf(store.scene, 60);
    const half = 0.45;
    expect(q[0]).toBeCloseTo(Math.cos(half), 15);
    expect(q[1]).toBeCloseTo(0, 15);
    expect(q[2]).toBeCloseTo(Math.sin(half), 15);
    expect(q[3]).toBeCloseTo(0, 15);
    expect(Math.hypot(...q)).toBeCloseTo(1, 15);
    // The other key is untouched, and the whole drag is one undo step.
    expect(keyOf(store.scene, 0)).toBe(KEY_0);
    expect(store.undo()).toBe(true);
    expect(keyOf(store.scene, 60)).toEqual(KEY_60);
    expect(store.canUndo).toBe(false);
    // Undo turns the proxy back too.
    expect(alignment(gizmo.proxy.quaternion, KEY_60)).toBeCloseTo(1, 14);
  });

  it('a press on a ring is the gizmo’s alone: the point editor and the orbit camera never see it', () => {
    const { view, store, gizmo } = setup();
    gizmo.selectKey({ objectId: 'object-1', frame: 0 });
    view.render();
    const controls = gizmo.controls!;
    // A screen point on the y ring, found with the gizmo's own picking.
    const rect = view.canvas.getBoundingClientRect();
    const centre = gizmo.proxy.position.clone().project(view.camera);
    let ring: { x: number; y: number } | null = null;
    for (let radius = 4; radius < 200 && ring === null; radius += 2) {
      for (let degrees = 90; degrees < 450 && ring === null; degrees += 5) {
        const x =
          rect.left +
          ((centre.x + 1) / 2) * rect.width +
          radius * Math.cos((degrees * Math.PI) / 180);
        const y =
          rect.top +
          ((1 - centre.y) / 2) * rect.height +
          radius * Math.sin((degrees * Math.PI) / 180);
        const ndc = view.pointerToNdc(x, y, new Vector2());
        controls.pointerHover({ x: ndc.x, y: ndc.y, button: 0 } as unknown as PointerEvent);
        if (controls.axis === 'Y') ring = { x, y };
      }
    }
    expect(ring).not.toBeNull();
    const editorPresses: PointerEvent[] = [];
    view.canvas.parentElement!.addEventListener('pointerdown', (e) => editorPresses.push(e), {
      capture: true,
    });
    let orbitStarts = 0;
    view.controls.addEventListener('start', () => (orbitStarts += 1));
    const fire = (type: string, dx: number) =>
      view.canvas.dispatchEvent(
        new PointerEvent(type, {
          bubbles: true,
          cancelable: true,
          pointerId: 1,
          pointerType: 'mouse',
          // As a browser sends them: a move changes no button (-1).
          button: type === 'pointermove' ? -1 : 0,
          buttons: type === 'pointerup' ? 0 : 1,
          clientX: ring!.x + dx,
          clientY: ring!.y,
        }),
      );
    fire('pointerdown', 0);
    expect(gizmo.dragging).toBe(true);
    expect(view.controls.enabled).toBe(false);
    for (const dx of [10, 20, 30, 40]) fire('pointermove', dx);
    fire('pointerup', 40);
    expect(gizmo.dragging).toBe(false);
    expect(view.controls.enabled).toBe(true);
    expect(editorPresses).toEqual([]);
    expect(orbitStarts).toBe(0);
    // Turned about y (the key was the identity, so its own axes are the world's).
    const q = keyOf(store.scene, 0);
    expect(Math.abs(q[2])).toBeGreaterThan(0.01);
    expect(q[1]).toBeCloseTo(0, 12);
    expect(q[3]).toBeCloseTo(0, 12);
    // A press away from the rings still reaches the editor.
    view.canvas.dispatchEvent(
      new PointerEvent('pointerdown', {
        bubbles: true,
        pointerId: 1,
        button: 0,
        clientX: rect.left + 2,
        clientY: rect.top + 2,
      }),
    );
    expect(editorPresses.length).toBe(1);
  });

  it('keeps the sign of the key it replaces (q and −q are one rotation)', () => {
    const { store, gizmo } = setup();
    gizmo.selectKey({ objectId: 'object-1', frame: 60 });
    const [w, x, y, z] = KEY_60;
    const opposite = new ThreeQuaternion(-x, -y, -z, -w);
    const a = new ThreeQuaternion().setFromAxisAngle(new Vector3(1, 0, 0), 0.01);
    drag(gizmo, [opposite.clone().multiply(a)]);
    const q = keyOf(store.scene, 60);
    expect(q[0] * w + q[1] * x + q[2] * y + q[3] * z).toBeGreaterThan(0.99);
  });

  it('two drags are two undo steps', () => {
    const { store, gizmo } = setup();
    gizmo.selectKey({ objectId: 'object-1', frame: 0 });
    const about = (angle: number) =>
      new ThreeQuaternion().setFromAxisAngle(new Vector3(0, 0, 1), angle);
    drag(gizmo, [about(0.1), about(0.2)]);
    drag(gizmo, [about(0.3), about(0.4)]);
    expect(keyOf(store.scene, 0)[3]).toBeCloseTo(Math.sin(0.2), 15);
    store.undo();
    expect(keyOf(store.scene, 0)[3]).toBeCloseTo(Math.sin(0.1), 15);
    store.undo();
    expect(keyOf(store.scene, 0)).toEqual(KEY_0);
  });

  it('Escape during a drag snaps the key back to where the drag began and hides the gizmo', () => {
    const { view, store, gizmo } = setup();
    gizmo.selectKey({ objectId: 'object-1', frame: 60 });
    const controls = gizmo.controls!;
    // TransformControls records where a drag starts on the press (internal fields, set here as
    // its pointerDown would); reset() returns there.
    const start = controls as unknown as Record<
      '_quaternionStart' | '_positionStart' | '_scaleStart',
      { copy(from: unknown): void }
    >;
    start._quaternionStart.copy(gizmo.proxy.quaternion);
    start._positionStart.copy(gizmo.proxy.position);
    start._scaleStart.copy(gizmo.proxy.scale);
    controls.dragging = true;
    gizmo.proxy.quaternion.setFromAxisAngle(new Vector3(0, 1, 0), 1);
    controls.dispatchEvent({ type: 'objectChange' });
    expect(alignment(new ThreeQuaternion(), keyOf(store.scene, 60))).toBeCloseTo(Math.cos(0.5), 12);
    expect(gizmo.leave()).toBe(true);
    expect(gizmo.enabled).toBe(false);
    expect(gizmo.visible).toBe(false);
    expect(controls.object).toBeUndefined();
    expect(view.controls.enabled).toBe(true);
    const q = keyOf(store.scene, 60);
    for (let i = 0; i < 4; i++) expect(q[i]).toBeCloseTo(KEY_60[i]!, 14);
    // Nothing left to leave: Escape goes on to the app's next meaning.
    expect(gizmo.leave()).toBe(false);
    gizmo.setEnabled(true);
    expect(gizmo.visible).toBe(true);
  });

  it('hides when the key or its object is deleted, and shows again when the key comes back', () => {
    const { store, gizmo } = setup();
    gizmo.selectKey({ objectId: 'object-1', frame: 60 });
    store.update((scene) => withOrientation(scene, 'object-1', (spec) => removeKey(spec, 60)));
    expect(gizmo.visible).toBe(false);
    expect(gizmo.controls!.enabled).toBe(false);
    store.undo();
    expect(gizmo.visible).toBe(true);
    store.update((scene) => ({ ...scene, objects: [] }));
    expect(gizmo.visible).toBe(false);
    gizmo.selectKey(null);
    store.undo();
    expect(gizmo.visible).toBe(false);
  });

  it('switches between the key’s own axes and the world’s, and tells its listeners', () => {
    const { gizmo } = setup();
    const heard: string[] = [];
    gizmo.onChange(() => heard.push(`${gizmo.enabled} ${gizmo.space}`));
    gizmo.setSpace('world');
    gizmo.selectKey({ objectId: 'object-1', frame: 0 });
    expect(gizmo.controls!.space).toBe('world');
    gizmo.setSpace('local');
    expect(gizmo.controls!.space).toBe('local');
    gizmo.setEnabled(false);
    expect(heard).toEqual(['true world', 'true world', 'true local', 'false local', 'false local']);
  });

  it('dispose takes the rings and the proxy out of the view', () => {
    const { view, gizmo: made } = setup();
    made.selectKey({ objectId: 'object-1', frame: 0 });
    made.dispose();
    gizmo = null;
    expect(view.root.getObjectByName('orientation-gizmo')).toBeUndefined();
    expect(view.root.getObjectByName('orientation-gizmo-proxy')).toBeUndefined();
  });
});

describe('orientation panel with the gizmo', () => {
  function mountWithGizmo() {
    const { store, gizmo } = setup();
    const context: AppContext = {
      store,
      getFrame: () => 0,
      setFrame: () => undefined,
      onFrame: () => () => undefined,
      getSelection: () => ({ curveId: null, objectId: null, pointIndex: null }),
      onSelection: () => () => undefined,
      notify: () => undefined,
      orientationGizmo: gizmo,
    };
    const host = document.createElement('div');
    document.body.append(host);
    panel = mountOrientationPanel(host, context);
    const keyButton = (frame: number): HTMLButtonElement =>
      [...host.querySelectorAll<HTMLButtonElement>('.orientation-keys button')].find((b) =>
        b.textContent?.startsWith(`frame ${frame}`),
      )!;
    const checkbox = [...host.querySelectorAll('label')]
      .find((l) => l.textContent?.includes('Rotate gizmo in the 3D view'))!
      .querySelector('input')!;
    return { store, gizmo, host, keyButton, checkbox };
  }

  it('shows the gizmo on the key picked in the panel, and hides it when the panel closes', () => {
    const { gizmo, keyButton } = mountWithGizmo();
    expect(gizmo.visible).toBe(false);
    keyButton(60).click();
    expect(gizmo.visible).toBe(true);
    expect(alignment(gizmo.proxy.quaternion, KEY_60)).toBeCloseTo(1, 14);
    keyButton(0).click();
    expect(alignment(gizmo.proxy.quaternion, KEY_0)).toBeCloseTo(1, 14);
    panel!.dispose();
    panel = null;
    expect(gizmo.visible).toBe(false);
  });

  it('a drag updates the panel’s numeric fields', () => {
    const { gizmo, host, keyButton } = mountWithGizmo();
    keyButton(0).click();
    drag(gizmo, [new ThreeQuaternion().setFromAxisAngle(new Vector3(0, 1, 0), Math.PI / 3)]);
    const angle = host.querySelector<HTMLInputElement>('input[name="angle"]')!;
    const axisY = host.querySelector<HTMLInputElement>('input[name="axis-y"]')!;
    expect(Number(angle.value)).toBeCloseTo(60, 3);
    expect(Number(axisY.value)).toBeCloseTo(1, 4);
  });

  it('its checkbox is the gizmo’s switch, both ways', () => {
    const { gizmo, keyButton, checkbox } = mountWithGizmo();
    keyButton(60).click();
    expect(checkbox.checked).toBe(true);
    checkbox.click();
    expect(gizmo.enabled).toBe(false);
    expect(gizmo.visible).toBe(false);
    gizmo.setEnabled(true);
    expect(checkbox.checked).toBe(true);
    expect(gizmo.visible).toBe(true);
  });
});
