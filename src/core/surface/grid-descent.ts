/**
 * The lecture's "greedy" valley following on the sampled grid: from the vertex nearest A, step
 * to the lowest of the 8 neighbours while it is lower than the current vertex; stop at a local
 * minimum of the grid ('minimum'). Cost O(path length), 8 height comparisons a step.
 *
 * Towards B (optional): only the neighbours that bring the walk closer to B's vertex (in ground
 * distance) are candidates, and the lowest of them is taken even if it climbs; the walk then
 * always arrives ('reached-target'; at least one neighbour — the one towards B — is closer).
 * Greedy: it follows valleys locally but is not the shortest path; its steps take the 8 compass
 * directions only, and towards B it may zigzag between two valley-floor cells, so its length is
 * an upper bound that the table shows next to the smooth paths' (bench/surface.ts: 10.8 against
 * 5.4–6.5 between the two hills).
 */
import type { Vec3 } from '../vector';
import { gridPoint, nearestVertex, polylineLength, type HeightGrid } from './grid';
import { requireFinite } from '../errors';

export interface GridPath {
  readonly points: readonly Vec3[];
  /** Grid vertex (i, j) of each point. */
  readonly vertices: readonly (readonly [number, number])[];
  readonly length: number;
  readonly stop: 'minimum' | 'reached-target';
}

const NEIGHBOURS: readonly (readonly [number, number])[] = [
  [-1, -1],
  [0, -1],
  [1, -1],
  [-1, 0],
  [1, 0],
  [-1, 1],
  [0, 1],
  [1, 1],
];

export function gridDescent(
  grid: HeightGrid,
  a: readonly [number, number],
  target?: readonly [number, number],
): GridPath {
  requireFinite(a[0], 'A.x');
  requireFinite(a[1], 'A.z');
  let [i, j] = nearestVertex(grid, a[0], a[1]);
  const goal = target
    ? nearestVertex(grid, requireFinite(target[0], 'B.x'), requireFinite(target[1], 'B.z'))
    : null;
  const { nx, nz, heights, dx, dz } = grid;
  const vertices: [number, number][] = [[i, j]];
  const groundDistance = (p: number, q: number) =>
    goal ? Math.hypot((p - goal[0]) * dx, (q - goal[1]) * dz) : 0;
  let stop: GridPath['stop'] = 'minimum';
  for (let guard = 0; guard < nx * nz; guard++) {
    if (goal && i === goal[0] && j === goal[1]) {
      stop = 'reached-target';
      break;
    }
    const here = heights[j * nx + i]!;
    const distance = groundDistance(i, j);
    let best = -1;
    let bestHeight = goal ? Infinity : here;
    NEIGHBOURS.forEach(([di, dj], k) => {
      const p = i + di;
      const q = j + dj;
      if (p < 0 || q < 0 || p >= nx || q >= nz) return;
      if (goal && !(groundDistance(p, q) < distance)) return;
      const height = heights[q * nx + p]!;
      if (height < bestHeight) {
        bestHeight = height;
        best = k;
      }
    });
    if (best < 0) break;
    i += NEIGHBOURS[best]![0];
    j += NEIGHBOURS[best]![1];
    vertices.push([i, j]);
  }
  const points = vertices.map(([p, q]) => gridPoint(grid, p, q));
  return { points, vertices, length: polylineLength(points), stop };
}
