/**
 * The lecture's first picture, live on the user's curves: beads at equal steps of the parameter
 * (Δu) and beads at equal steps of arc length (Δs), in two colours. Equal Δu bunch up where the
 * curve is slow; equal Δs are evenly spaced. Each set is one InstancedMesh (one draw call) however
 * many beads there are; the positions are recomputed only when a curve or the bead settings
 * change, the size follows the camera so beads stay visible at any zoom.
 */
import {
  Group,
  type InstancedMesh,
  IcosahedronGeometry,
  type Vector3,
  type PerspectiveCamera,
} from 'three';
import type { Vec3 } from '../../core/vector';
import type { Scene } from '../../sim/scene';
import { beadsOfCurve } from '../../sim/evaluate';
import { EQUAL_S_COLOR, EQUAL_U_COLOR } from '../../sim/arc-length/palette';
import type { LayerContext } from '../layer';
import type { CameraAwareLayer } from '../viewport';
import { screenUnit } from '../screen-scale';
import { InstancedPoints } from '../instanced-points';

export type BeadSet = 'equalU' | 'equalS';

export interface BeadLayer extends CameraAwareLayer {
  /** The bead centres as drawn, per set (copies; for tests and the benchmark). */
  positions(set: BeadSet): Vec3[];
  /** The InstancedMesh of a set (one draw call). */
  mesh(set: BeadSet): InstancedMesh;
}

/** Above this many beads in all, each bead is drawn with 20 triangles instead of 80. */
export const MANY_BEADS = 400;

export function createBeadLayer(): BeadLayer {
  const object = new Group();
  object.name = 'beads';
  // Beads are a few pixels across: an icosphere of 80 triangles looks round; past
  // MANY_BEADS the 20-triangle icosahedron keeps a software rasterizer interactive.
  const round = new IcosahedronGeometry(1, 1);
  const cheap = new IcosahedronGeometry(1, 0);
  const geometry = round;
  const sets: Record<BeadSet, InstancedPoints> = {
    equalU: new InstancedPoints(object, geometry, EQUAL_U_COLOR, 'beads at equal Δu', 64),
    equalS: new InstancedPoints(object, geometry, EQUAL_S_COLOR, 'beads at equal Δs', 64),
  };
  let scene: Scene | null = null;
  let dirty = true;
  let lastUnit = -1;

  return {
    object,
    update(next: Scene, _frame: number, _context: LayerContext) {
      if (scene !== null && next.curves === scene.curves && next.view.beads === scene.view.beads) {
        scene = next;
        return;
      }
      scene = next;
      const { count, equalU, equalS } = next.view.beads;
      const uPoints: Vec3[] = [];
      const sPoints: Vec3[] = [];
      for (const curve of next.curves) {
        if (curve.points.length < 2 || count === 0) continue;
        const beads = beadsOfCurve(curve, count);
        if (equalU) uPoints.push(...beads.equalU);
        if (equalS) sPoints.push(...beads.equalS);
      }
      const shape = uPoints.length + sPoints.length > MANY_BEADS ? cheap : round;
      sets.equalU.setGeometry(shape);
      sets.equalS.setGeometry(shape);
      sets.equalU.setCentres(uPoints);
      sets.equalS.setCentres(sPoints);
      dirty = true;
    },
    beforeRender(camera: PerspectiveCamera, target: Vector3) {
      const unit = screenUnit(camera, target);
      if (!dirty && unit === lastUnit) return;
      dirty = false;
      lastUnit = unit;
      // Equal-Δs beads a little larger, so where both sets coincide (the ends) both show.
      sets.equalU.place(unit * 0.55);
      sets.equalS.place(unit * 0.7);
    },
    positions: (set) => sets[set].positions(),
    mesh: (set) => sets[set].mesh,
    dispose() {
      sets.equalU.dispose();
      sets.equalS.dispose();
      round.dispose();
      cheap.dispose();
    },
  };
}
