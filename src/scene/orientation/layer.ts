/**
 * The orientation views of the selected object (else the first), in the 3D view:
 *
 * - ghosts: see-through copies of the object interpolated by lerp, nlerp and slerp at once,
 *   stacked above the object (one object length apart, so they never overlap) and labelled. The
 *   lerp ghost is drawn as the sandwich product q v q* really acts for |q| ≠ 1: rotated by q/|q|
 *   and scaled by |q|², so leaving the unit sphere is seen as the ghost shrinking mid-way;
 * - the body axes on the unit sphere: traces of the x, y, z axis tips over the whole timeline
 *   for the object's method, the current axes, and the keys (sphere.ts); beside
 *   squad or Bézier, the slerp chain through the same keys, faint, to show its corners;
 * - the quaternion path on S³ as rotation vectors in a ball of radius 2π, with dots at equal
 *   frame steps so constant speed is seen as even spacing (ball.ts).
 *
 * The ghosts are shown when the object's ghosts toggle is on and it has keys; the two pictures
 * whenever the object is keyed or the ghosts are on, next to each other beside the scene's curves
 * (in front of a flat curve as the scene's camera sees it, above an upright one), at a size
 * proportional to the scene. Paths are recomputed only when the
 * scene value changes; a frame change moves the ghosts and current markers only.
 */
import { Group, Quaternion as ThreeQuaternion, Vector3, type PerspectiveCamera } from 'three';
import { IDENTITY, type Quaternion } from '../../core/rotation/quaternion';
import { rotationVector } from '../../core/rotation/rotation-vector';
import type { Vec3 } from '../../core/vector';
import { evaluateObject } from '../../sim/evaluate';
import type { MovingObject, Scene } from '../../sim/scene';
import { timelinePosition } from '../../sim/timeline';
import type { LayerContext } from '../layer';
import { createRotationVectorBall } from './ball';
import { createGhost, type Ghost } from './ghost';
import { createTextLabel } from './label';
import {
  GHOST_METHODS,
  METHOD_COLORS,
  METHOD_LABELS,
  type GhostMethod,
} from '../../sim/orientation/palette';
import {
  orientationAt,
  orientationPath,
  sampleFrames,
  type OrientationAt,
} from '../../sim/orientation/paths';
import { createAxisSphere } from './sphere';
import { screenUnit } from '../screen-scale';
import { toThreeQuaternion } from '../three-adapter';
import type { CameraAwareLayer } from '../viewport';

/** The shell's moving objects are five screen units long (object-layer.ts); ghosts match them. */
const GHOST_SIZE = 5;
/** Ghost i sits (i + 1) · GHOST_SPACING object lengths above the object. */
const GHOST_SPACING = 1.35;
/** Samples of a path in 'tangent' mode, where each one is a full evaluation of the object. */
const TANGENT_SAMPLES = 240;
/** Most frame dots along the S³ path (every k-th frame beyond). */
const MAX_FRAME_DOTS = 120;

/** The world size of a screen unit before the first render has measured it. */
const DEFAULT_UNIT = 0.05;

const BALL_TEXT_KEYS =
  'Path on S³: rotation vector θ·n of q₁*·q\ninner sphere θ = 180°, outer θ = 360° (−q₁)';
const BALL_TEXT_TANGENT =
  'Path on S³: rotation vector θ·n of q(0)*·q\ninner sphere θ = 180°, outer θ = 360°';

export interface OrientationLayer extends CameraAwareLayer {
  /** The ghost of each method (tests read their world quaternions and scales). */
  ghost(method: GhostMethod): Group | null;
}

const rotation = new ThreeQuaternion();

export function createOrientationLayer(): OrientationLayer {
  const object = new Group();
  object.name = 'orientation-layer';
  const ghostGroup = new Group();
  ghostGroup.name = 'orientation-ghosts';
  object.add(ghostGroup);

  const sphere = createAxisSphere();
  const sphereLabel = createTextLabel('Body axes on the unit sphere\nx red · y green · z blue');
  const ball = createRotationVectorBall();
  const ballLabel = createTextLabel(BALL_TEXT_KEYS);
  const pictures = new Group();
  pictures.name = 'orientation-pictures';
  pictures.add(sphere.group, sphereLabel.sprite, ball.group, ballLabel.sprite);
  object.add(pictures);

  let ghosts = new Map<GhostMethod, { ghost: Ghost; label: ReturnType<typeof createTextLabel> }>();
  let ghostShape: MovingObject['shape'] | null = null;
  const buildGhosts = (shape: MovingObject['shape']): void => {
    for (const { ghost, label } of ghosts.values()) {
      ghostGroup.remove(ghost.group, label.sprite);
      ghost.dispose();
      label.dispose();
    }
    ghosts = new Map();
    for (const method of GHOST_METHODS) {
      const ghost = createGhost(`orientation-ghost-${method}`, METHOD_COLORS[method], shape);
      const label = createTextLabel(METHOD_LABELS[method], METHOD_COLORS[method]);
      ghostGroup.add(ghost.group, label.sprite);
      ghosts.set(method, { ghost, label });
    }
    ghostShape = shape;
  };

  let scene: Scene | null = null;
  let objectId: string | null = null;
  let position: Vec3 = [0, 0, 0];
  /** What the S³ picture is relative to: the first key, or the orientation at frame 0. */
  let reference: Quaternion = IDENTITY;
  const ghostStates = new Map<GhostMethod, OrientationAt>();
  let lastUnit = -1;
  let ghostsDirty = true;

  const rebuildPaths = (next: Scene, target: MovingObject): void => {
    const spec = target.orientation;
    const keyed = spec.mode === 'keys' && spec.keys.length > 0;
    let samples: Quaternion[];
    let frames: number[];
    if (keyed) {
      frames = sampleFrames(next.timeline.frames);
      samples = orientationPath(spec, spec.method, frames)!.samples.map((s) => s.rotation);
    } else {
      frames = sampleFrames(next.timeline.frames, TANGENT_SAMPLES);
      samples = frames.map((f) => evaluateObject(next, target, f).orientation);
    }
    const keys = keyed ? spec.keys.map((k) => k.q) : [];
    // Beside the smooth curves, the slerp chain through the same keys, to see its corners.
    const compare = keyed && (spec.method === 'squad' || spec.method === 'bezier');
    const chain = compare
      ? orientationPath(spec, 'slerp', frames)!.samples.map((s) => s.rotation)
      : null;
    sphere.setPath(samples, keys, chain);

    reference = keys[0] ?? samples[0] ?? IDENTITY;
    const path = samples.map((q) => rotationVector(reference, q));
    const step = Math.max(1, Math.ceil(next.timeline.frames / MAX_FRAME_DOTS));
    const dots: Vec3[] = [];
    for (let f = 0; f <= next.timeline.frames; f += step) {
      const q = keyed
        ? orientationAt(spec, f, spec.method)!.rotation
        : evaluateObject(next, target, f).orientation;
      dots.push(rotationVector(reference, q));
    }
    ball.setPath(
      path,
      dots,
      keys.map((q) => rotationVector(reference, q)),
      keyed ? METHOD_COLORS[spec.method] : '#1d2733',
      chain ? chain.map((q) => rotationVector(reference, q)) : null,
    );
    placePictures(next);
  };

  const placePictures = (next: Scene): void => {
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    for (const curve of next.curves) {
      for (const p of curve.points) {
        for (let i = 0; i < 3; i++) {
          min[i] = Math.min(min[i]!, p[i]!);
          max[i] = Math.max(max[i]!, p[i]!);
        }
      }
    }
    if (!Number.isFinite(min[0]!)) {
      min.fill(0);
      max.fill(0);
    }
    const size = [max[0]! - min[0]!, max[1]! - min[1]!, max[2]! - min[2]!] as const;
    const centre = [(min[0]! + max[0]!) / 2, (min[1]! + max[1]!) / 2, (min[2]! + max[2]!) / 2];
    const extent = Math.hypot(...size);
    const radius = Math.min(2.5, Math.max(0.5, 0.09 * extent));
    const ballRadius = 1.15 * radius;
    // The scene's camera decides the side: the pictures stand between the curves and the camera
    // (the lower part of the view), side by side across the view. A flat (ground) curve gets them
    // just above the ground in front of it; a curve drawn upright, above it.
    const { position: eye, target } = next.view.camera;
    let towardX = eye[0] - target[0];
    let towardZ = eye[2] - target[2];
    const horizontal = Math.hypot(towardX, towardZ);
    if (horizontal > 1e-9) {
      towardX /= horizontal;
      towardZ /= horizontal;
    } else {
      towardX = 0;
      towardZ = 1;
    }
    const reach = (Math.abs(towardX) * size[0] + Math.abs(towardZ) * size[2]) / 2;
    const flat = size[1] <= 0.5 * Math.max(size[0], size[2]);
    const out = flat ? reach + 1.3 * ballRadius : 0;
    const y = flat ? Math.max(min[1]!, 0) + 1.05 * ballRadius : max[1]! + 1.7 * ballRadius;
    const x = centre[0]! + towardX * out;
    const z = centre[2]! + towardZ * out;
    // Screen-right of a camera looking along −toward is (toward_z, 0, −toward_x).
    const side = 1.5 * ballRadius;
    sphere.group.position.set(x - towardZ * side, y, z + towardX * side);
    sphere.group.scale.setScalar(radius);
    ball.group.position.set(x + towardZ * side, y, z - towardX * side);
    ball.group.scale.setScalar(ballRadius / (2 * Math.PI));
    sphereLabel.setHeight(0.15 * radius);
    sphereLabel.sprite.position.copy(sphere.group.position).setY(y + 1.3 * radius);
    ballLabel.setHeight(0.15 * radius);
    ballLabel.sprite.position.copy(ball.group.position).setY(y + 1.25 * ballRadius);
  };

  const placeGhosts = (unit: number): void => {
    const size = unit * GHOST_SIZE;
    GHOST_METHODS.forEach((method, i) => {
      const entry = ghosts.get(method);
      const state = ghostStates.get(method);
      if (!entry || !state) return;
      const height = position[1] + (i + 1) * GHOST_SPACING * size;
      // q v q* for |q| ≠ 1 rotates by q/|q| and scales by |q|²: lerp's ghost shows both.
      const scale = method === 'lerp' ? size * state.norm * state.norm : size;
      entry.ghost.setPose(
        toThreeQuaternion(state.rotation, rotation),
        scale,
        position[0],
        height,
        position[2],
      );
      entry.label.setHeight(1.6 * unit);
      entry.label.sprite.position.set(position[0] + 0.9 * size, height, position[2]);
    });
  };

  return {
    object,
    ghost: (method) => ghosts.get(method)?.ghost.group ?? null,
    update(next: Scene, frame: number, context: LayerContext) {
      const target =
        next.objects.find((o) => o.id === context.selectedObjectId) ?? next.objects[0] ?? null;
      if (target === null) {
        object.visible = false;
        scene = next;
        objectId = null;
        return;
      }
      const spec = target.orientation;
      const keyed = spec.mode === 'keys' && spec.keys.length > 0;
      const showGhosts = spec.ghosts && keyed;
      const showPictures = spec.mode === 'keys' || spec.ghosts;
      object.visible = showGhosts || showPictures;
      ghostGroup.visible = showGhosts;
      pictures.visible = showPictures;
      if (!object.visible) {
        scene = next;
        objectId = target.id;
        return;
      }

      const sceneChanged = next !== scene || target.id !== objectId;
      if (sceneChanged && showPictures) rebuildPaths(next, target);
      scene = next;
      objectId = target.id;

      const at = timelinePosition(next.timeline, frame);
      // The frame the views show, next to them (end-to-end tests read it with the ghosts).
      object.userData.frame = at;
      const evaluated = evaluateObject(next, target, at);
      position = evaluated.position;
      const current = keyed
        ? orientationAt(spec, at, spec.method)!.rotation
        : evaluated.orientation;
      sphere.setCurrent(current);
      const markers = [
        {
          r: rotationVector(reference, current),
          color: keyed ? METHOD_COLORS[spec.method] : '#1d2733',
        },
      ];

      if (showGhosts) {
        if (ghostShape !== target.shape) buildGhosts(target.shape);
        for (const method of GHOST_METHODS) {
          const state = orientationAt(spec, at, method)!;
          ghostStates.set(method, state);
          markers.push({
            r: rotationVector(reference, state.rotation),
            color: METHOD_COLORS[method],
          });
        }
        ghostsDirty = true;
        // Poses are final here already (tests may read them before a render); only the size
        // follows the camera distance, refreshed in beforeRender.
        placeGhosts(lastUnit > 0 ? lastUnit : DEFAULT_UNIT);
      }
      ballLabel.setText(keyed ? BALL_TEXT_KEYS : BALL_TEXT_TANGENT);
      ball.setCurrent(markers);
    },
    beforeRender(camera: PerspectiveCamera, target: Vector3) {
      if (!ghostGroup.visible || !object.visible) return;
      const unit = screenUnit(camera, target);
      if (!ghostsDirty && unit === lastUnit) return;
      ghostsDirty = false;
      lastUnit = unit;
      placeGhosts(unit);
    },
    dispose() {
      for (const { ghost, label } of ghosts.values()) {
        ghost.dispose();
        label.dispose();
      }
      sphere.dispose();
      ball.dispose();
      sphereLabel.dispose();
      ballLabel.dispose();
    },
  };
}
