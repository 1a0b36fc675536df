import { createCurveSpec, createObject, createScene } from '../../../src/sim/default-scene';
import type { Scene } from '../../../src/sim/scene';

/** Two curves and two objects ("Ball" on curve-1, "Arrow" on curve-2), 120 frames. */
export function twoObjectScene(): Scene {
  const c1 = createCurveSpec({
    id: 'curve-1',
    name: 'Path',
    points: [
      [0, 0, 0],
      [1, 0, 1],
      [3, 0, 0],
      [4, 0, 2],
    ],
  });
  const c2 = createCurveSpec({
    id: 'curve-2',
    name: 'Loop',
    points: [
      [0, 0, 0],
      [0, 1, 2],
      [2, 1, 2],
    ],
  });
  return createScene({
    curves: [c1, c2],
    objects: [
      createObject('curve-1', { id: 'object-1', name: 'Ball' }),
      createObject('curve-2', { id: 'object-2', name: 'Arrow' }),
    ],
  });
}
