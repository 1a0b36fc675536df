/**
 * A geodesic between A and B on the surface mesh by the heat method (Crane, Weischedel &
 * Wardetzky, "Geodesics in Heat", ACM TOG 32(5), 2013), beyond the lecture: the shortest path
 * on the surface, to compare with the plane cut and the valley.
 *
 * Mesh: the sampled grid (grid.ts), each cell split into two triangles along alternating
 * diagonals (a "union jack" pattern, so no diagonal direction is favoured). With the cotangent
 * Laplacian L (Lu)ᵢ = ½ Σⱼ (cot αᵢⱼ + cot βᵢⱼ)(uᵢ − uⱼ) (positive semi-definite) and the lumped
 * mass M (a third of each adjacent triangle's area):
 * 1. heat: one backward-Euler step (M + tL)u = δ_B, t = h² (h the mean edge length, the paper's
 *    choice m = 1);
 * 2. per triangle X = −∇u/|∇u|, ∇u = (1/2A) Σᵢ uᵢ (N × eᵢ) (eᵢ the edge opposite vertex i);
 * 3. integrated divergence at each vertex ½ Σ (cot θ₁ (e₁·X) + cot θ₂ (e₂·X));
 * 4. Poisson: L φ = −div with φ_B = 0 (the pinned vertex makes the system positive definite).
 * Both systems are solved by banded Cholesky (band-cholesky.ts says why not conjugate
 * gradients): O(N·nx²) for N vertices, the cost that dominates (see bench/surface.ts). φ
 * approximates the distance from B; the paper reports O(h) convergence.
 *
 * The path: from A, gradient descent of φ on the surface — φ bilinear in each grid cell, its
 * surface gradient G⁻¹∇φ (G = I + ∇f∇fᵀ the metric of the height field, exact ∇f), midpoint
 * (RK2) steps of h/2 surface length — until within h of B, which is appended. Its length is the
 * 3D polyline's. A and B are snapped to their nearest vertices for the source and the start;
 * the returned path starts at A and ends at B themselves.
 *
 * Failures (typed): 'singular' when a factorization meets a non-positive pivot (obtuse triangles
 * of a very steep mesh can make cotangent weights negative); 'stalled' when the descent makes no
 * progress (∇φ = 0 away from B).
 */
import type { Vec3 } from '../vector';
import { bandCholeskyFactor, bandCholeskySolve } from './band-cholesky';
import { gridPoint, nearestVertex, polylineLength, type HeightGrid } from './grid';
import type { HeightField } from './height-field';
import { heightAt } from './surface-spec';

/** The eight neighbour directions of a grid vertex; OPPOSITE[k] is −DIRECTIONS[k]. */
const DIRECTIONS: readonly (readonly [number, number])[] = [
  [1, 0],
  [-1, 0],
  [0, 1],
  [0, -1],
  [1, 1],
  [-1, -1],
  [1, -1],
  [-1, 1],
];
const OPPOSITE = [1, 0, 3, 2, 5, 4, 7, 6];
const directionIndex = (di: number, dj: number): number =>
  DIRECTIONS.findIndex(([a, b]) => a === di && b === dj);

export interface HeatMesh {
  readonly grid: HeightGrid;
  /** Triangles as vertex index triples. */
  readonly triangles: Int32Array;
  /** Cotangent weights wᵢⱼ per vertex and direction (index v·8 + k), 0 where no edge. */
  readonly weights: Float64Array;
  /** Lumped mass per vertex. */
  readonly mass: Float64Array;
  /** Σⱼ wᵢⱼ per vertex (L's diagonal). */
  readonly degree: Float64Array;
  readonly meanEdge: number;
}

function position(grid: HeightGrid, v: number): Vec3 {
  return gridPoint(grid, v % grid.nx, Math.floor(v / grid.nx));
}

/** Mesh, cotangent Laplacian and mass matrix of a grid (O(N)). */
export function buildHeatMesh(grid: HeightGrid): HeatMesh {
  const { nx, nz } = grid;
  const count = nx * nz;
  const triangles = new Int32Array(2 * (nx - 1) * (nz - 1) * 3);
  let t = 0;
  for (let j = 0; j + 1 < nz; j++) {
    for (let i = 0; i + 1 < nx; i++) {
      const v00 = j * nx + i;
      const v10 = v00 + 1;
      const v01 = v00 + nx;
      const v11 = v01 + 1;
      const quad =
        (i + j) % 2 === 0 ? [v00, v10, v11, v00, v11, v01] : [v00, v10, v01, v10, v11, v01];
      for (const v of quad) triangles[t++] = v;
    }
  }
  const weights = new Float64Array(count * 8);
  const mass = new Float64Array(count);
  let edgeSum = 0;
  let edgeCount = 0;
  const p = new Float64Array(9);
  for (let f = 0; f < triangles.length; f += 3) {
    const ids = [triangles[f]!, triangles[f + 1]!, triangles[f + 2]!];
    ids.forEach((v, k) => p.set(position(grid, v), 3 * k));
    const area = triangleArea(p);
    for (let k = 0; k < 3; k++) {
      mass[ids[k]!]! += area / 3;
      // The angle at corner k is opposite the edge (k + 1, k + 2).
      const a = ids[(k + 1) % 3]!;
      const b = ids[(k + 2) % 3]!;
      const cot = cotangentAt(p, k, (k + 1) % 3, (k + 2) % 3);
      const da = directionIndex((b % nx) - (a % nx), Math.floor(b / nx) - Math.floor(a / nx));
      weights[a * 8 + da]! += 0.5 * cot;
      weights[b * 8 + OPPOSITE[da]!]! += 0.5 * cot;
      edgeSum += Math.hypot(
        p[3 * ((k + 1) % 3)]! - p[3 * ((k + 2) % 3)]!,
        p[3 * ((k + 1) % 3) + 1]! - p[3 * ((k + 2) % 3) + 1]!,
        p[3 * ((k + 1) % 3) + 2]! - p[3 * ((k + 2) % 3) + 2]!,
      );
      edgeCount++;
    }
  }
  const degree = new Float64Array(count);
  for (let v = 0; v < count; v++) {
    let sum = 0;
    for (let k = 0; k < 8; k++) sum += weights[v * 8 + k]!;
    degree[v] = sum;
  }
  return { grid, triangles, weights, mass, degree, meanEdge: edgeSum / edgeCount };
}

function triangleArea(p: Float64Array): number {
  const ax = p[3]! - p[0]!;
  const ay = p[4]! - p[1]!;
  const az = p[5]! - p[2]!;
  const bx = p[6]! - p[0]!;
  const by = p[7]! - p[1]!;
  const bz = p[8]! - p[2]!;
  return 0.5 * Math.hypot(ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx);
}

/** cot of the angle at corner k between the edges to corners a and b. */
function cotangentAt(p: Float64Array, k: number, a: number, b: number): number {
  const ux = p[3 * a]! - p[3 * k]!;
  const uy = p[3 * a + 1]! - p[3 * k + 1]!;
  const uz = p[3 * a + 2]! - p[3 * k + 2]!;
  const vx = p[3 * b]! - p[3 * k]!;
  const vy = p[3 * b + 1]! - p[3 * k + 1]!;
  const vz = p[3 * b + 2]! - p[3 * k + 2]!;
  const dot = ux * vx + uy * vy + uz * vz;
  const cross = Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
  return dot / cross;
}

/**
 * The lower band of αM + βL (band-cholesky.ts layout, width nx + 2): each vertex's neighbours at
 * offsets 1 (E), nx − 1 (NW), nx (N), nx + 1 (NE) above it give the entries of their rows. A
 * pinned vertex gets an identity row and column.
 */
function assembleBand(mesh: HeatMesh, alpha: number, beta: number, pinned: number): Float64Array {
  const { nx } = mesh.grid;
  const n = mesh.mass.length;
  const w = nx + 2;
  const last = w - 1;
  const band = new Float64Array(n * w);
  const upper: readonly (readonly [number, number])[] = [
    [0, 1],
    [2, nx],
    [4, nx + 1],
    [7, nx - 1],
  ];
  for (let v = 0; v < n; v++) {
    band[v * w + last] = v === pinned ? 1 : alpha * mesh.mass[v]! + beta * mesh.degree[v]!;
    if (v === pinned) continue;
    for (const [k, offset] of upper) {
      const weight = mesh.weights[v * 8 + k]!;
      const neighbour = v + offset;
      if (weight === 0 || neighbour === pinned || neighbour >= n) continue;
      band[neighbour * w + last - offset] = -beta * weight;
    }
  }
  return band;
}

export interface HeatDistance {
  /** φ per vertex ≈ geodesic distance from the source vertex. */
  readonly distance: Float64Array;
  readonly source: number;
  readonly ok: boolean;
}

/** Steps 1–4: the distance field from the vertex `source`. */
export function heatDistance(mesh: HeatMesh, source: number): HeatDistance {
  const count = mesh.mass.length;
  const w = mesh.grid.nx + 2;
  const t = mesh.meanEdge * mesh.meanEdge;
  // 1. (M + tL)u = δ.
  const heatBand = assembleBand(mesh, 1, t, -1);
  if (!bandCholeskyFactor(heatBand, count, w))
    return { distance: new Float64Array(count), source, ok: false };
  const u = new Float64Array(count);
  u[source] = 1;
  bandCholeskySolve(heatBand, count, w, u);
  // 2–3. X = −∇u/|∇u| per triangle, integrated divergence per vertex.
  const divergence = new Float64Array(count);
  const p = new Float64Array(9);
  const grid = mesh.grid;
  const tri = mesh.triangles;
  for (let f = 0; f < tri.length; f += 3) {
    const ids = [tri[f]!, tri[f + 1]!, tri[f + 2]!];
    ids.forEach((v, k) => p.set(position(grid, v), 3 * k));
    const e = (from: number, to: number): Vec3 => [
      p[3 * to]! - p[3 * from]!,
      p[3 * to + 1]! - p[3 * from + 1]!,
      p[3 * to + 2]! - p[3 * from + 2]!,
    ];
    const e01 = e(0, 1);
    const e02 = e(0, 2);
    const normal: Vec3 = [
      e01[1] * e02[2] - e01[2] * e02[1],
      e01[2] * e02[0] - e01[0] * e02[2],
      e01[0] * e02[1] - e01[1] * e02[0],
    ];
    const doubleArea = Math.hypot(normal[0], normal[1], normal[2]);
    const n: Vec3 = [normal[0] / doubleArea, normal[1] / doubleArea, normal[2] / doubleArea];
    // ∇u = (1/2A) Σ uᵢ (N × eᵢ), eᵢ opposite corner i, oriented (i + 1 → i + 2).
    let gx = 0;
    let gy = 0;
    let gz = 0;
    for (let k = 0; k < 3; k++) {
      const edge = e((k + 1) % 3, (k + 2) % 3);
      const uk = u[ids[k]!]!;
      gx += uk * (n[1] * edge[2] - n[2] * edge[1]);
      gy += uk * (n[2] * edge[0] - n[0] * edge[2]);
      gz += uk * (n[0] * edge[1] - n[1] * edge[0]);
    }
    const g = Math.hypot(gx, gy, gz);
    if (!(g > 0)) continue;
    const X: Vec3 = [-gx / g, -gy / g, -gz / g];
    for (let k = 0; k < 3; k++) {
      const a = (k + 1) % 3;
      const b = (k + 2) % 3;
      const ea = e(k, a);
      const eb = e(k, b);
      // cot θ₁ for the edge to a is the angle at b, and vice versa.
      const cotB = cotangentAt(p, b, k, a);
      const cotA = cotangentAt(p, a, k, b);
      divergence[ids[k]!]! +=
        0.5 *
        (cotB * (ea[0] * X[0] + ea[1] * X[1] + ea[2] * X[2]) +
          cotA * (eb[0] * X[0] + eb[1] * X[1] + eb[2] * X[2]));
    }
  }
  // 4. L φ = −div with φ_source = 0 (identity row and column there).
  const phi = new Float64Array(count);
  for (let v = 0; v < count; v++) phi[v] = v === source ? 0 : -divergence[v]!;
  const poissonBand = assembleBand(mesh, 0, 1, source);
  if (!bandCholeskyFactor(poissonBand, count, w)) return { distance: phi, source, ok: false };
  bandCholeskySolve(poissonBand, count, w, phi);
  return { distance: phi, source, ok: true };
}

export type HeatGeodesic =
  | {
      readonly ok: true;
      readonly points: readonly Vec3[];
      /** Length of the traced path on the surface. */
      readonly length: number;
      /** φ at A: the heat method's own estimate of the distance. */
      readonly distance: number;
    }
  | { readonly ok: false; readonly reason: 'singular' | 'stalled'; readonly message: string };

/** φ bilinear in the cell of (x, z), with its gradient in x and z. */
function interpolate(
  grid: HeightGrid,
  phi: Float64Array,
  x: number,
  z: number,
): readonly [number, number, number] {
  const { nx, nz, minX, minZ, dx, dz } = grid;
  const fi = Math.min(nx - 1 - 1e-9, Math.max(0, (x - minX) / dx));
  const fj = Math.min(nz - 1 - 1e-9, Math.max(0, (z - minZ) / dz));
  const i = Math.floor(fi);
  const j = Math.floor(fj);
  const s = fi - i;
  const r = fj - j;
  const v = j * nx + i;
  const p00 = phi[v]!;
  const p10 = phi[v + 1]!;
  const p01 = phi[v + nx]!;
  const p11 = phi[v + nx + 1]!;
  return [
    (1 - s) * (1 - r) * p00 + s * (1 - r) * p10 + (1 - s) * r * p01 + s * r * p11,
    ((1 - r) * (p10 - p00) + r * (p11 - p01)) / dx,
    ((1 - s) * (p01 - p00) + s * (p11 - p10)) / dz,
  ];
}

export function heatGeodesic(
  surface: HeightField,
  grid: HeightGrid,
  a: readonly [number, number],
  b: readonly [number, number],
  mesh: HeatMesh = buildHeatMesh(grid),
): HeatGeodesic {
  heightAt(surface, a[0], a[1], 'A');
  heightAt(surface, b[0], b[1], 'B');
  const [bi, bj] = nearestVertex(grid, b[0], b[1]);
  const field = heatDistance(mesh, bj * grid.nx + bi);
  if (!field.ok) {
    return {
      ok: false,
      reason: 'singular',
      message:
        'the mesh is too steep for the cotangent Laplacian (a factorization failed): use a finer grid',
    };
  }
  const phi = field.distance;
  const h = mesh.meanEdge;
  /** Surface-unit descent direction in (x, z): −G⁻¹∇φ / √(∇φᵀG⁻¹∇φ). */
  const direction = (x: number, z: number): readonly [number, number] | null => {
    const [, px, pz] = interpolate(grid, phi, x, z);
    const [fx, fz] = surface.gradient(x, z);
    const k = (fx * px + fz * pz) / (1 + fx * fx + fz * fz);
    const vx = px - k * fx;
    const vz = pz - k * fz;
    const norm = Math.sqrt(px * vx + pz * vz);
    return norm > 0 ? [-vx / norm, -vz / norm] : null;
  };
  const points: Vec3[] = [[a[0], surface.height(a[0], a[1]), a[1]]];
  let x = a[0];
  let z = a[1];
  const maxSteps = 8 * (grid.nx + grid.nz);
  let arrived = false;
  for (let step = 0; step < maxSteps; step++) {
    if (Math.hypot(b[0] - x, b[1] - z) <= h || interpolate(grid, phi, x, z)[0] <= h) {
      arrived = true;
      break;
    }
    const size = 0.5 * h;
    const k1 = direction(x, z);
    if (!k1) break;
    const k2 = direction(x + 0.5 * size * k1[0], z + 0.5 * size * k1[1]);
    if (!k2) break;
    x += size * k2[0];
    z += size * k2[1];
    points.push([x, surface.height(x, z), z]);
  }
  if (!arrived) {
    return {
      ok: false,
      reason: 'stalled',
      message: 'the descent of the distance field did not reach B',
    };
  }
  points.push([b[0], surface.height(b[0], b[1]), b[1]]);
  return {
    ok: true,
    points,
    length: polylineLength(points),
    distance: interpolate(grid, phi, a[0], a[1])[0],
  };
}
